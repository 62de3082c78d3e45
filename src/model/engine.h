/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The formation engine: one mechanism that turns any formation_def into
 * the complex transfer functions of the signal and of every independent
 * noise source, and sums the sources in power.
 *
 * Model (doc/model.md, "The formation engine"):
 *  - satellite k sees the point mass a(f) e^{-i w x_k / v0} (acc_0);
 *  - a raw link measures the range acceleration 2 (a_lead - a_trail)
 *    (main-text factor, erratum 1) plus one quantum-noise term at the
 *    level of its own arm length, one accelerometer term (an_model =
 *    per-link) and its laser terms: round trip C_i(t - 2 tau + o_j) -
 *    C_i(t + o_i), one way C_j(t - tau + o_j) - C_i(t + o_i);
 *  - satellites without an accelerometer feel the stationary drag with a
 *    1/mass coupling; measurements flagged ng_residual add one
 *    independent NGfreqspec term;
 *  - derived measurements and the output combination are flattened into
 *    (coefficient, delay) lists per source;
 *  - tdi_noise = published evaluates the light-time part of combination
 *    delays at twice its value for noise sources (erratum 2). */
#ifndef GEOREPORT_ENGINE_H
#define GEOREPORT_ENGINE_H
#include <stddef.h>
#include "model/expr.h"
#include "model/formation.h"
#include "model/params.h"

typedef enum {
  NOISE_AN = 0,   /* accelerometer                         */
  NOISE_LPN = 1,  /* laser phase (and left-over after TDI) */
  NOISE_QN = 2,   /* quantum                               */
  NOISE_NG = 3,   /* non-gravitational acceleration        */
  NOISE_COUNT = 4
} noise_kind_t;

const char *engine_noise_name(int kind);  /* "an" "lpn" "qn" "ng" */

/* A formation with its expressions compiled and ids resolved: depends on
 * the definition only, not on parameter values. */
typedef struct {
  formation_def def;
  expr_program *prog;                      /* all compiled expressions   */
  int nprog;
  int sat_pos[FORMATION_MAX_SATS];         /* indices into prog          */
  int sat_mass[FORMATION_MAX_SATS];
  int sat_offset[FORMATION_MAX_SATS];
  int sat_laser[FORMATION_MAX_SATS];       /* laser index or -1          */
  int nlasers;
  int meas_at[FORMATION_MAX_MEAS], meas_from[FORMATION_MAX_MEAS];
  int meas_ng[FORMATION_MAX_MEAS];         /* prog index, -1 none, -2 arm */
  int sub_meas[FORMATION_MAX_MEAS][FORMATION_MAX_SUBTERMS];
  int sub_coef[FORMATION_MAX_MEAS][FORMATION_MAX_SUBTERMS];
  int sub_delay[FORMATION_MAX_MEAS][FORMATION_MAX_SUBTERMS];
  int out_meas[FORMATION_MAX_TERMS];
  int out_coef[FORMATION_MAX_TERMS];
  int out_delay[FORMATION_MAX_TERMS];
  struct optimum_cache *optima;            /* searches done (sweep.c), or
                                              NULL; engine_formation_free
                                              frees it                   */
} engine_formation;

/* Compiles def.  Returns 0 or GSL_EINVAL with a message naming the
 * offending satellite, measurement or term. */
int engine_compile(const formation_def *def, engine_formation *out,
                   char *err, size_t errlen);
void engine_formation_free(engine_formation *f);
/* Checks one expression of a formation as engine_compile will read it
 * (its symbols, a finite constant part), for loaders that name where the
 * text came from.  Returns 0 or GSL_EINVAL with the problem in err. */
int engine_expr_check(const char *text, char *err, size_t errlen);

/* A transfer function H(w) = sum_k c_k e^{-i w (B_k + l_k)}, each delay
 * split into a large part B (satellite transit times) and a small one l
 * (light travel and drift times).  TDI makes H cancel to many orders
 * (|H| ~ w^3 tau_S^2 tau_L at low frequency, tau_L^2 for T3-DM), so the
 * direct sum would lose up to ten digits; instead
 *  - at low frequency (w half_span <= 1) H is the Taylor series of its
 *    mixed moments sum_k c_k B_k^n l_k^m, each one that vanishes within
 *    rounding set to exactly zero;
 *  - above, terms are grouped by B and each group's small-delay sum is
 *    taken from its own moments.
 * See engine_transfer.c. */
#define ENGINE_NMOM 20     /* orders of the low-frequency series      */
#define ENGINE_MMAX 5      /* orders of l kept in the mixed moments   */
#define ENGINE_NSMALL 20   /* orders of a group's small-delay series  */
typedef struct {
  int nterms;
  double *coef, *big, *small; /* big relative to centre               */
  double centre;              /* mid large delay [s]                  */
  double half_span;           /* max |big + small| after centring [s] */
  double mom[ENGINE_NMOM];    /* sum over the moments of order p / p! */
  double scale;               /* sum |c_k|: bounds the series' tail   */
  int ngroups;
  int *gstart;                /* first term of group g (ngroups + 1)  */
  double *gmom;               /* ngroups x ENGINE_NSMALL              */
  double *gspan;              /* max |l| in group g                   */
  double *gscale;             /* sum |c_k| in group g                 */
  int *gphase;                /* group g's delay in the phase table   */
} engine_transfer;

/* Builds the series of h from its terms (storage from engine_bind). */
void engine_transfer_prepare(engine_transfer *h);
/* |H(w)|^2; phase holds cos and sin of w times each delay of the bound's
 * phase table (engine_phases), shared by all its transfers. */
double engine_transfer_norm2(const engine_transfer *h, double w,
                             const double *phase);

/* One independent noise source after flattening. */
typedef struct {
  int kind;        /* noise_kind_t                                     */
  int shape;       /* ENGINE_SHAPE_* (engine_internal.h)               */
  double level;    /* delta_QN, NG distance, AN scale ...               */
  int same_as;     /* an earlier source with the identical transfer, or
                      -1: a link's QN, AN and NG terms share one         */
  int meas;        /* the raw link whose arm sets the level (QN, NG
                      residual), else -1                                 */
  engine_transfer h;
} engine_source;

/* A compiled formation bound to one parameter set: numbers only. */
typedef struct {
  georeport_params p;
  int tdi;
  engine_transfer sig;          /* multiplies the single-satellite a(f) */
  int nsrc;
  engine_source *src;
  unsigned shapes;              /* bit s: a source of shape s (engine_internal.h) */
  double arm[FORMATION_MAX_MEAS];       /* raw link lengths [m], 0 derived */
  double delta_qn[FORMATION_MAX_MEAS];  /* per raw link                    */
  double longest_delay;                 /* largest signal delay [s]        */
  int nphase;                           /* distinct group delays           */
  double *phase_delay;                  /* (absolute, not centred) [s]     */
  double *pool;                         /* storage behind the arrays       */
  size_t pool_bytes;
} engine_bound;

int engine_bind(const engine_formation *f, const georeport_params *p,
                engine_bound *out);

/* Each satellite's distance behind the leader [m] (pos) and relative mass
 * for p, f->def.nsats of each: the expressions and symbols engine_bind
 * uses.  GSL_EDOM when a position is not finite or a mass not > 0
 * (engine_satellites.c). */
int engine_satellites(const engine_formation *f, const georeport_params *p,
                      double *pos, double *mass);
void engine_bound_free(engine_bound *b);

/* The bound of f at p from ref, a bound of f at the same parameters but
 * both arms (p's L12 and L23 are ref's times one factor s): ref's delays
 * times s, the arms' quantum noise and NG distances evaluated at p
 * (engine_scale.c).  Exact for a homogeneous formation (every delay a
 * multiple of the arms: the built-in ones), which the caller establishes
 * with engine_bound_same against engine_bind; GSL_EINVAL when p is not
 * ref's with scaled arms. */
int engine_bound_rescaled(const engine_formation *f, const engine_bound *ref,
                          const georeport_params *p, engine_bound *out);
/* 1 when two bounds have the same structure and their numbers agree to
 * tol relative (a moment one zeroed as cancelled and the other kept, to
 * 1e-12 of its terms' size). */
int engine_bound_same(const engine_bound *a, const engine_bound *b, double tol);
/* 1 when b's transfers are a's with every delay s = b's longest delay
 * over a's times a's (the same sources, coefficients to tol, delays s
 * times to tol): at f, b's transfers are a's at s f. */
int engine_transfers_scaled(const engine_bound *a, const engine_bound *b, double tol);
/* A deep copy of a (engine_bound_free frees it). */
int engine_bound_copy(const engine_bound *a, engine_bound *out);

/* 1 when one of f's expressions reads the registry parameter `name`.
 * A bound that no expression ties to a noise constant (a0, xT, xc) is
 * the same for every value of it: only b.p's copy changes. */
int engine_reads_param(const engine_formation *f, const char *name);

/* Spectra at f: |signal| [m s^-2 Hz^-1] and the noise PSDs per kind
 * [m^2 s^-4 Hz^-1]; returns the total PSD. */
typedef struct {
  double signal;
  double psd[NOISE_COUNT];
  double total;
} engine_point;
double engine_eval(const engine_bound *b, double f, engine_point *out);
/* engine_eval in two halves.  engine_transfers: |H|^2 of the signal
 * (h2[0]) and of every source (h2[1 + i]), nsrc + 1 values, the costly
 * part, which reads f only through w times the delays.  A bound whose
 * delays are all s times another's (engine_bound_scaled) has at f the
 * other's transfers at s f.  engine_eval_transfers: the spectra at f
 * from them. */
void engine_transfers(const engine_bound *b, double f, double *h2);
double engine_eval_transfers(const engine_bound *b, double f, const double *h2,
                             engine_point *out);

/* cos and sin of w d for every delay of the phase table: 2 nphase values. */
void engine_phases(const engine_bound *b, double w, double *out);

/* Transfer |H(f)| of the signal combination alone (multiplies |a(f)|). */
double engine_signal_transfer(const engine_bound *b, double f);

#endif
