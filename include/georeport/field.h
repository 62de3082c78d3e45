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
#include "georeport/engine.h"
#include "georeport/engine_links.h"
#include "georeport/params.h"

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

/* k'_l for l = 0..degree from a table (ascending degrees from 0):
 * linear between tabulated degrees, k'_L L / l above the last one (the
 * 1/l asymptote, Farrell 1972).  Returns GSL_EINVAL for a table that
 * does not start at 0 or is not ascending. */
int field_love_interpolate(const int *deg, const double *k, int count,
                           int degree, double *love);

#endif
