/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Gravity-field error analysis of a formation (issue 10, doc/field.md).
 *
 * Nominal circular Keplerian orbits of radius R + h and inclination i,
 * node on the inertial x axis at t = 0; the leader at argument of
 * latitude n t, each further satellite trailing by the chord of its arm.
 * The Earth-fixed frame is the inertial one rotated by omega t.  The
 * observable of a raw link is the line-of-sight projection of the
 * difference of the two satellites' gravitational accelerations; the
 * formation's observable is the engine's combination of its links
 * (engine_links.h), delays applied in the Fourier domain.  Unknowns are
 * the fully normalised C_lm, S_lm, 2 <= l <= N, in the order
 *   l = 2..N, m = 0..l: C_lm, then S_lm for m >= 1.
 * Each arc of n samples is periodic: generalised least squares in the
 * Fourier domain, bins 1 .. (n-1)/2 (the DC term, a bias per arc, and the
 * Nyquist bin, where a delay is undefined, are dropped), weight 4 dt /
 * (n S(f_k)) on the real and the imaginary part, S the one-sided PSD of
 * the observable's noise.  Arcs are independent: their normals add.
 * Pure: no I/O, no globals; the caller supplies the Love numbers. */
#ifndef GEOREPORT_FIELD_H
#define GEOREPORT_FIELD_H
#include <stddef.h>
#include "model/engine.h"
#include "model/engine_links.h"
#include "model/params.h"

#define FIELD_MIN_DEGREE 2
#define FIELD_MAX_DEGREE 360
#define FIELD_MIN_SAMPLES 10     /* per arc                               */
#define FIELD_RHO_AVE 5517.0     /* mean Earth density [kg m^-3]          */
#define FIELD_RHO_W 1000.0       /* water density [kg m^-3]               */
#define FIELD_HALF_WAVELENGTH_KM 20000.0 /* resolution = this / l         */
#define FIELD_SINGULAR_RCOND 1e-14 /* below: the normal matrix is singular */

/* What the caller chooses; the Earth constants are those of --sim3d. */
typedef struct {
  int degree;          /* N                                            */
  double arc;          /* arc length [s]                               */
  double step;         /* sampling interval [s]                        */
  double days;         /* span of the arcs [days]                      */
  double white_asd;    /* > 0: white noise of this one-sided ASD of the
                          line-of-sight difference [m s^-2 Hz^-1/2];
                          0: the formation's total noise PSD S_T / 4    */
  double gm, radius, omega;
} field_settings;

typedef struct {
  int at, from;        /* satellite indices                            */
} field_link;

typedef struct {
  int link;            /* index into links                             */
  double coef, delay;
} field_term;

/* A formation's recovery problem: geometry, combination, noise. */
typedef struct {
  field_settings s;
  double semi_major, inclination, mean_motion;
  size_t nsamples;     /* per arc                                       */
  int narcs;
  size_t nunknowns;
  int *pl, *pm, *ps;   /* degree, order, 1 for S of each unknown        */
  int nsats;
  double lag[FORMATION_MAX_SATS]; /* argument of latitude behind the
                                     leader [rad]                       */
  int nlinks;
  field_link links[FORMATION_MAX_MEAS];
  int nterms;
  field_term terms[ENGINE_LINKS_MAX_TERMS];
  size_t nbins;        /* bins 1..nbins enter the fit                   */
  double *psd;         /* psd[k]: one-sided noise PSD at k/(n dt)       */
} field_problem;

/* Builds the problem of formation f (compiled) at parameters p (h,
 * inclination, arm lengths).  Returns 0; GSL_EINVAL for settings out of
 * range (degree, fewer than FIELD_MIN_SAMPLES per arc, step <= 0, ASD
 * < 0, no whole arc in days) or a link of zero length; GSL_EDOM when the
 * formation's noise PSD is not positive and finite at a bin; GSL_ENOMEM. */
int field_problem_init(field_problem *pb, const engine_formation *f,
                       const georeport_params *p, const field_settings *s);
void field_problem_free(field_problem *pb);

/* Which registry parameters a formation's problem reads, so that a
 * caller remembering results can key them on those alone: every one but
 * the signal's and the MDM's (M, G, disc_radius, fmin, fmax), unless the
 * formation's own expressions read them; and which of them are noise
 * constants that one kind's PSD is proportional to the square of (a0:
 * the accelerometers', xT and xc: the lasers', engine_eval), unless the
 * expressions read them too. */
#define FIELD_MAX_PARAMS 64
typedef struct {
  int n;                              /* registry_count()               */
  unsigned char read[FIELD_MAX_PARAMS];
  unsigned char constant[FIELD_MAX_PARAMS];
  int scaled[NOISE_COUNT];            /* 1: the kind's constants are     */
} field_inputs;

/* Returns 0, or GSL_EINVAL when the registry has more than
 * FIELD_MAX_PARAMS parameters. */
int field_inputs_init(field_inputs *in, const engine_formation *f);
/* 1 when a and b agree bit for bit in every parameter in reads (but the
 * noise constants when but_constants): field_problem_init then builds
 * the same problem from both (with but_constants: up to the constants'
 * PSDs). */
int field_inputs_equal(const field_inputs *in, const georeport_params *a,
                       const georeport_params *b, int but_constants);

/* A formation's noise PSD per kind at a problem's bins (over 4, as the
 * problem's), with the noise constants at 1: problems that differ from
 * it only in those constants (a0, xT, xc) take their PSD from it, each
 * kind times its constant squared, instead of evaluating the engine at
 * every bin again (field_problem_init_noise). */
typedef struct {
  georeport_params p;        /* made at (the constants as given)       */
  size_t nsamples, nbins;    /* of an arc                              */
  double step;               /* sampling interval [s]                  */
  double *psd[NOISE_COUNT];  /* [k], k = 1..nbins, unit constants      */
} field_noise;

/* For f at p with settings s (white_asd is not looked at).  Returns 0,
 * GSL_EINVAL (settings), an engine_bind status or GSL_ENOMEM; free with
 * field_noise_free after either. */
int field_noise_init(field_noise *nz, const field_inputs *in, const engine_formation *f,
                     const georeport_params *p, const field_settings *s);
void field_noise_free(field_noise *nz);
/* field_problem_init with the noise PSD summed from nz (made for f with
 * these settings, at parameters field_inputs_equal(in, &nz->p, p, 1));
 * equal to field_problem_init's to rounding (a few ulp per bin).  The
 * white noise of s->white_asd > 0 ignores nz.  Statuses as
 * field_problem_init; GSL_EBADLEN when nz's bins are not the problem's
 * (another arc or step). */
int field_problem_init_noise(field_problem *pb, const engine_formation *f,
                             const georeport_params *p, const field_settings *s,
                             const field_inputs *in, const field_noise *nz);

/* Earth-fixed position of satellite sat at time t. */
void field_position(const field_problem *pb, int sat, double t, double x[3]);

/* Seconds spent per stage. */
typedef struct {
  double partials, ffts, accumulation, solution;
} field_timing;

/* Adds arc's normal equations to nmat (nunknowns^2, column-major, upper
 * triangle).  With truth (nunknowns coefficients) or noise (nsamples
 * values of the observable's noise, time domain) also adds A^T W y to
 * rhs, y the observable those give.  Returns 0 or GSL_ENOMEM. */
int field_arc_accumulate(const field_problem *pb, int arc, double *nmat,
                         double *rhs, const double *truth,
                         const double *noise, field_timing *tm);

/* Cholesky of the Jacobi-scaled normals (destroyed): x = N^-1 rhs when
 * rhs is given (in place), sigma = sqrt(diag N^-1), and the 1-norm
 * condition number of the scaled matrix.  GSL_ESING (with condition
 * set) when the matrix is not positive definite or its reciprocal
 * condition is below FIELD_SINGULAR_RCOND. */
int field_solve(size_t n, double *nmat, double *rhs, double *sigma,
                double *condition);

/* Per-degree error spectra, index l - 2. */
typedef struct {
  int degree;
  size_t nunknowns, observations;
  double condition;
  double *sigma;                 /* per unknown                         */
  double *rms, *geoid, *cumulative_geoid, *ewh, *cumulative_ewh;
  double resolution_km;          /* NAN: threshold not reached by N     */
  double threshold;              /* --ewh-threshold [m]                 */
  field_timing timing;
} field_result;

/* love[l], l = 0..degree: load Love numbers k'_l.  rms_l = sqrt(sum_m
 * (sC^2 + sS^2)/(2l+1)); geoid_l = R sqrt(sum_m); ewh_l = R rho_ave /
 * (3 rho_w) (2l+1)/(1+k'_l) sqrt(sum_m); the cumulative curves are
 * root-sum-squares over degrees 2..l.  The resolution is 20000 km / l*,
 * l* where the cumulative EWH reaches threshold, log-linear between the
 * bracketing degrees (l* = 2 when degree 2 already exceeds it). */
int field_summarise(const field_problem *pb, const double *love,
                    double threshold, field_result *r);
void field_result_free(field_result *r);

/* Whole run: every arc, the solve and the summary.  progress (may be
 * NULL) is told after each arc.  Returns 0, GSL_ESING (r->condition
 * set), or GSL_ENOMEM. */
int field_run(const field_problem *pb, const double *love, double threshold,
              void (*progress)(int done, int total, void *ctx), void *ctx,
              field_result *r);

/* The quick-look method (doc/field.md, "The quick-look method"): the
 * time-wise semi-analytical (torus) estimate of the formal errors
 * field_run gives for the same problem (orbit, formation, noise PSD,
 * degree, mission length narcs x arc), from lumped coefficients along the
 * nominal orbit and a normal matrix block-diagonal per order and parity.
 * Fills r as field_run does (timing: partials = the lumped coefficients,
 * Legendre functions and FFTs, ffts = 0, accumulation = the blocks'
 * normals, solution = their solves; condition = the largest block's).
 * Returns 0, GSL_ESING (a block not positive definite, r->condition set)
 * or GSL_ENOMEM.  A reusable workspace: src/field/field_quick.h. */
int field_quick_run(const field_problem *pb, const double *love, double threshold,
                    field_result *r);

/* The two halves of field_run, for shards: field_accumulate adds the
 * normals of the arcs a with a mod nshards == shard - 1 (shard = 1..
 * nshards; 1/1 is every arc) to nmat, telling progress after each;
 * field_finish solves nmat (destroyed) and summarises into r, whose
 * timing it adds to.  Statuses as field_run. */
int field_accumulate(const field_problem *pb, int shard, int nshards,
                     double *nmat, void (*progress)(int done, int total, void *ctx),
                     void *ctx, field_timing *tm);
int field_finish(const field_problem *pb, double *nmat, const double *love,
                 double threshold, field_result *r);
/* The number of arcs of narcs that shard K of N holds. */
int field_shard_arcs(int shard, int nshards, int narcs);

/* Shard files (doc/field.md, "Shard files"): the normal equations of a
 * shard's arcs for each formation of a run, little-endian, a 64-byte
 * header, a table of formations, the packed upper triangles, a CRC-32.
 * Encoding and decoding work on memory buffers; the caller does the I/O. */
#define FIELD_SHARD_MAGIC "GRFLDNEQ"
#define FIELD_SHARD_VERSION 1
#define FIELD_SHARD_HEADER 64
#define FIELD_SHARD_ID_LEN 24    /* = FORMATION_ID_LEN                  */
#define FIELD_SHARD_MAX_FORMS 64
#define FIELD_ORDER_LMCS 1       /* l = 2..N, m = 0..l, C_lm then S_lm  */

typedef struct {
  int degree, order;             /* order: FIELD_ORDER_LMCS             */
  int shard, nshards;            /* K of N                              */
  int narcs, shard_arcs;         /* arcs of the run, arcs of the shard  */
  unsigned long long mission;    /* field_mission_hash                  */
  int nforms;
  size_t nunknowns;
  char id[FIELD_SHARD_MAX_FORMS][FIELD_SHARD_ID_LEN];
  unsigned long long observations[FIELD_SHARD_MAX_FORMS];
} field_shard_info;

/* Bytes of the file h describes. */
size_t field_shard_size(const field_shard_info *h);
/* Writes h and nmat[f] (nunknowns^2, column-major, upper triangle used)
 * for f = 0..nforms-1 into buf (field_shard_size(h) bytes). */
void field_shard_encode(const field_shard_info *h, const double *const *nmat,
                        unsigned char *buf);
/* Checks buf (len bytes) and reads its header into h.  Returns 0;
 * GSL_EINVAL for what is no shard of this version (magic, byte order,
 * version, order scheme, inconsistent counts); GSL_EBADLEN when len is
 * not the size the header gives (truncated or extended); GSL_ESANITY
 * when the CRC-32 does not match (corrupted). */
int field_shard_decode(const unsigned char *buf, size_t len, field_shard_info *h);
/* field_shard_decode's checks of the header alone: buf holds the first
 * min(len, FIELD_SHARD_HEADER) bytes of a file of len bytes.  A reader
 * calls it before allocating len bytes, so that a file whose header does
 * not give its size is refused without being read. */
int field_shard_check_header(const unsigned char *buf, size_t len,
                             field_shard_info *h);
/* Adds formation f's normals of the checked buf to nmat (upper). */
void field_shard_add(const unsigned char *buf, const field_shard_info *h, int f,
                     double *nmat);
/* 64-bit FNV-1a of text, continuing from h (start: FIELD_FNV_OFFSET). */
#define FIELD_FNV_OFFSET 0xcbf29ce484222325ULL
unsigned long long field_fnv1a(unsigned long long h, const char *text);
/* The mission hash: FNV-1a over the canonical text of every registry
 * parameter of p, and of each problem's settings, geometry, combination
 * and noise PSD per bin (%.17g), under its formation's id.  Equal for
 * runs whose normals are equal by construction. */
unsigned long long field_mission_hash(const georeport_params *p,
                                      const field_problem *pbs,
                                      const char *const *ids, int n);

/* k'_l for l = 0..degree from a table (ascending degrees from 0):
 * linear between tabulated degrees, k'_L L / l above the last one (the
 * 1/l asymptote, Farrell 1972).  Returns GSL_EINVAL for a table that
 * does not start at 0 or is not ascending. */
int field_love_interpolate(const int *deg, const double *k, int count,
                           int degree, double *love);

#endif
