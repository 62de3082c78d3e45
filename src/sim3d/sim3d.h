/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The 3D simulation of appendix apen:phaseestSNL: satellites in a
 * spherical-harmonic gravity field (eq:grav_pot), the inter-satellite
 * range with quantum noise, and the least-squares estimate of one
 * coefficient.  Pure model code: no I/O, no globals; every function that
 * can fail returns a GSL status (GSL_SUCCESS = 0).
 *
 * Conventions: fully normalised coefficients in geodesy's 4 pi
 * normalisation (the mean square of P_nm(sin lat) cos(m lon) over the
 * sphere is 1); coefficient (n, m) is stored at sim3d_index(n, m).
 * Positions in metres, inertial frame = Earth-fixed frame at t = 0, Earth
 * rotating about z at omega. */
#ifndef GEOREPORT_SIM3D_H
#define GEOREPORT_SIM3D_H
#include <stddef.h>
#include <gsl/gsl_rng.h>
#include "model/params.h"

/* Default Earth (GGM03S / EGM conventions). */
#define SIM3D_GM 3.986004415e14        /* m^3 s^-2 */
#define SIM3D_RADIUS 6378136.3         /* m        */
#define SIM3D_OMEGA 7.2921150e-5       /* rad/s    */
#define SIM3D_C20 (-4.841692638330e-4) /* normalised, = -J2/sqrt5 */
#define SIM3D_KAULA 1e-5               /* sigma_n = SIM3D_KAULA / n^2 */
#define SIM3D_MAX_DEGREE 360

/* ---- gravity field ------------------------------------------------ */
typedef struct {
  int nmax;              /* maximum degree                        */
  double gm, radius, omega;
  double *c, *s;         /* sim3d_index(n, m), n <= nmax          */
} sim3d_field;

static inline size_t sim3d_index(int n, int m) {
  return (size_t)n * (size_t)(n + 1) / 2 + (size_t)m;
}
static inline size_t sim3d_ncoef(int nmax) { return sim3d_index(nmax + 1, 0); }

/* All coefficients zero except C00 = 1; Earth GM, R, omega. */
int sim3d_field_init(sim3d_field *f, int nmax);
void sim3d_field_free(sim3d_field *f);
/* dst (uninitialised) = src truncated or zero-padded to degree nmax. */
int sim3d_field_copy(sim3d_field *dst, const sim3d_field *src, int nmax);
/* Built-in field: C20 of the Earth and, for every other (n >= 2, m)
 * coefficient, a Gaussian of standard deviation SIM3D_KAULA / n^2 from
 * mt19937 seeded with seed, drawn in (n, m, C then S) order so that the
 * low degrees do not depend on nmax. */
int sim3d_field_default(sim3d_field *f, int nmax, unsigned long seed);

/* A coefficient name: "Cnm"/"Snm" with one digit each for degree and
 * order ("C55", "S31"), or "C:n:m" for any degree ("C:12:3").  Returns
 * GSL_SUCCESS or GSL_EINVAL (bad name, m > n, n < 2, S with m = 0). */
typedef struct {
  int is_s, n, m;
} sim3d_coef;
int sim3d_coef_parse(const char *text, sim3d_coef *out);
/* "C55" or "C:12:3" into buf. */
void sim3d_coef_format(const sim3d_coef *k, char *buf, size_t len);
double *sim3d_coef_slot(sim3d_field *f, const sim3d_coef *k);

/* ---- potential and acceleration ----------------------------------- */
typedef struct sim3d_workspace sim3d_workspace;
sim3d_workspace *sim3d_workspace_alloc(int nmax);
void sim3d_workspace_free(sim3d_workspace *w);
/* V and grad V at Earth-fixed position x (degrees above the workspace's
 * nmax are ignored), by src/sphharm (sphharm_sum_*). */
double sim3d_potential(const sim3d_field *f, sim3d_workspace *w,
                       const double x[3]);
void sim3d_gravity(const sim3d_field *f, sim3d_workspace *w,
                   const double x[3], double a[3]);
/* The same acceleration a (to the bit) and, in the same pass over the
 * Legendre functions, the gradient tensor g[i][j] = d a_i / d x_j, both
 * Earth-fixed; analytic and regular at the poles. */
void sim3d_gravity_gradient(const sim3d_field *f, sim3d_workspace *w,
                            const double x[3], double a[3], double g[3][3]);

/* ---- orbits --------------------------------------------------------- */
#define SIM3D_MAX_SAT 3
/* The longest fixed rk8pd step of the estimation's propagations: on a
 * 95 min orbit (n h)^9 ~ 1e-11 per step; the one-day formal errors at
 * 60 s and 10 s steps agree to 1e-10 at 200 km and 1e-8 at 1 km, and
 * the same step sequence in truth and model keeps the rest smooth in the
 * parameters, so that it cancels in the fit (doc/sim3d.md,
 * tests/test_sim3d_estimate.c). */
#define SIM3D_FIXED_STEP 60.0
typedef struct {
  double epsabs, epsrel;   /* odeiv2 tolerances (m, m/s)           */
  double hstart;           /* first step [s]                       */
  int substeps;            /* > 0: fixed steps, this many per sample;
                              0: sim3d_propagate adaptive, deviations
                              fixed at <= SIM3D_FIXED_STEP; < 0: adaptive */
} sim3d_tolerance;
void sim3d_tolerance_default(sim3d_tolerance *t);

/* Samples of nsat states (x, y, z, vx, vy, vz; inertial) at t = k step. */
typedef struct {
  size_t n;
  int nsat;
  double step;
  double *y;               /* n * nsat * 6                          */
} sim3d_track;
void sim3d_track_free(sim3d_track *t);
static inline const double *sim3d_track_state(const sim3d_track *t, size_t k,
                                              int sat) {
  return t->y + (k * (size_t)t->nsat + (size_t)sat) * 6;
}

/* Circular orbits of radius R + height and inclination incl (node at
 * x, satellite 0 at the node), the others trailing along track with
 * chords sep[0] (0-1) and sep[1] (1-2). */
void sim3d_initial_states(const sim3d_field *f, double height, double incl,
                          int nsat, const double sep[2], double *y0);
/* A chord of a circular orbit of radius a = R + height is at most its
 * diameter 2a: the largest separation the formation can fly. */
double sim3d_max_chord(const sim3d_field *f, double height);
/* The period of that circular orbit, 2 pi sqrt(a^3 / GM) [s]. */
double sim3d_orbit_period(const sim3d_field *f, double height);
/* Integrates with rk8pd (gsl_odeiv2_driver), samples every step for arc
 * seconds (n = floor(arc/step) + 1 samples, t = 0 included). */
int sim3d_propagate(const sim3d_field *f, int nsat, const double *y0,
                    double arc, double step, const sim3d_tolerance *tol,
                    sim3d_track *out);

/* Encke's method (sim3d_encke.c): the orbits in the field prior + dc x
 * (coefficient k = 1) from initial states y0 + dy0 (dy0 NULL: y0), as the
 * prior (reference) orbit ref from y0 and the deviation dev = orbit - ref,
 * integrated together, so that the change of the range is not lost in
 * the rounding of absolute positions (~1e-6 m over a day).  Fixed rk8pd
 * steps of <= SIM3D_FIXED_STEP unless tol->substeps says otherwise. */
int sim3d_propagate_deviation(const sim3d_field *prior, const sim3d_coef *k,
                              double dc, int nsat, const double *y0,
                              const double *dy0, double arc, double step,
                              const sim3d_tolerance *tol, sim3d_track *ref,
                              sim3d_track *dev);

/* Variational equations (sim3d_variational.c): the prior orbit ref and
 * its sensitivities, one track of d state / d p per parameter p:
 * col[0] d/dC of coefficient k; with states, col[1 + 6 s + j] d/d y0[6 s
 * + j] (x, y, z, vx, vy, vz of satellite s), zero for the other
 * satellites.  Same fixed steps as sim3d_propagate_deviation. */
typedef struct {
  int npar;
  sim3d_track *col;
} sim3d_sensitivity;
void sim3d_sensitivity_free(sim3d_sensitivity *s);
int sim3d_propagate_sensitivity(const sim3d_field *prior, const sim3d_coef *k,
                                int nsat, const double *y0, int states,
                                double arc, double step,
                                const sim3d_tolerance *tol, sim3d_track *ref,
                                sim3d_sensitivity *sens);

/* ---- measurement ---------------------------------------------------- */
typedef enum {
  SIM3D_OBS_RANGE = 0,     /* |x1 - x0|                              */
  SIM3D_OBS_RANGE_RATE = 1,/* d/dt |x1 - x0| (sim3d_observe); the
                              estimation derives it from the range as
                              from the phase: the spectral derivative
                              of the range series, signal and noise,
                              fitted by GLS (sim3d_gls.c)          */
  SIM3D_OBS_TDI = 2        /* three satellites, see sim3d_observe    */
} sim3d_obs;
/* The noise-free series (n values).  TDI: the combination TDIcomb of
 * the two links 1-0 and 1-2 measured at the middle satellite 1 (0-based;
 * the paper's 2-1 and 2-3),
 * X(t) = [r10 - r12](t) - [r10(t - 2 tau12) - r12(t - 2 tau10)], with the
 * light-time delays 2 tau (< 7 ms up to 1000 km) applied by first-order
 * Taylor expansion
 * (r(t - d) = r(t) - d r'(t); the neglected d^2 r''/2 is < 1e-12 m),
 * then summed over samples (S_k = sum_{j<=k} X_j), which whitens the
 * differenced noise: see sim3d_noise. */
int sim3d_observe(const sim3d_track *t, sim3d_obs obs, double *out);
/* The change of that series from orbits ref to ref + dev, computed
 * without cancellation. */
int sim3d_observe_change(const sim3d_track *ref, const sim3d_track *dev,
                         sim3d_obs obs, double *out);
/* The first-order change of that series when the states of ref move by
 * d (a track of derivatives, e.g. a sensitivity column): its partial. */
int sim3d_observe_linear(const sim3d_track *ref, const sim3d_track *d,
                         sim3d_obs obs, double *out);
/* The quantum noise on the range, ASD [m/sqrt(Hz), one-sided], of a link
 * of quantum noise level delta_qn (optics_delta_qn, eq:SNspec):
 * SIM3D_QN_DUAL, the 1D model's (sn_aspec): the link is two one-way
 * measurements, one per satellite, each of noise delta_qn, whose sum is
 * the round trip 2 r: sqrt2 delta_qn on 2 r, delta_qn / sqrt2 on r;
 * SIM3D_QN_SINGLE: delta_qn on r (one measurement of the range; the 3D
 * simulation's convention before issue 9), sqrt2 times more. */
#define SIM3D_QN_DUAL 0
#define SIM3D_QN_SINGLE 1
double sim3d_range_asd(double delta_qn, int qn_convention);
/* Range noise of white noise of ASD asd [m/sqrt(Hz), one-sided] sampled
 * at fs = 1/step: sigma = asd sqrt(fs / 2). */
double sim3d_range_sigma(double asd, double step);

/* ---- coloured noise (sim3d_colored.c) ----------------------------- */
/* A stationary Gaussian series of n samples is drawn in the frequency
 * domain on the grid f_k = k / (n step), k = 1 .. n/2, and brought to
 * the time domain by GSL's mixed-radix FFT (any n).  The DC term is 0
 * and nothing is drawn below 1 / (n step): the arc is the lowest
 * frequency, i.e. the series is high-passed at 1/arc, has zero mean and
 * no trend (it is periodic over the arc). */
typedef double (*sim3d_asd_fn)(double f, const void *ctx);
typedef struct sim3d_colored sim3d_colored;
sim3d_colored *sim3d_colored_alloc(size_t n);
void sim3d_colored_free(sim3d_colored *w);
/* hc (n entries, GSL halfcomplex order) = random Fourier coefficients
 * whose series has the one-sided ASD asd(f, ctx) [unit Hz^-1/2]. */
void sim3d_colored_draw(const sim3d_colored *w, double step, sim3d_asd_fn asd,
                        const void *ctx, gsl_rng *rng, double *hc);
/* hc -> time series, in place. */
int sim3d_colored_series(sim3d_colored *w, double *hc);
/* In place: x (n samples at step) <- its spectral derivative, DFT times
 * i 2 pi f with the DC and Nyquist bins zeroed: how a range-rate
 * measurement differentiates the range noise. */
int sim3d_spectral_derivative(sim3d_colored *w, double step, double *x);
/* One-sided periodogram 2 |X_k|^2 step / n of series x (destroyed) at
 * f_k, k = 0 .. n/2 (n/2 + 1 values in psd); E psd_k = S(f_k). */
int sim3d_colored_periodogram(sim3d_colored *w, double step, double *x,
                              double *psd);
/* Range-noise ASDs [m Hz^-1/2] (ctx: georeport_params): one satellite's
 * accelerometer noise spectra_an_single double-integrated, and one
 * laser's phase noise spectra_laser_raw, both / (2 pi f)^2. */
double sim3d_accel_range_asd(double f, const void *params);
double sim3d_laser_range_asd(double f, const void *params);

/* ---- estimation ----------------------------------------------------- */
typedef struct {
  sim3d_coef coef;         /* the changed coefficient (C55)          */
  double change;           /* relative change of the truth (0.01)    */
  int degree;              /* field degree used                      */
  double arc, step;        /* [s]                                    */
  int realisations;        /* K                                      */
  int noise_free;
  unsigned long seed;
  int nsat;                /* 2, or 3 for TDI                         */
  sim3d_obs obs;
  int squeezed;            /* squeezing_db applies                   */
  double inclination;      /* [rad]                                  */
  sim3d_tolerance tol;
  int accel_noise;         /* add accelerometer noise (a0, fk)       */
  int laser_noise;         /* add laser phase noise (lpn_model, xT, xc) */
  int states;              /* estimate the initial states too        */
  int ols;                 /* with coloured noise: ordinary least
                              squares instead of the default GLS
                              (not for the range rate)             */
  int qn_convention;       /* SIM3D_QN_DUAL (default) or SIM3D_QN_SINGLE:
                              see sim3d_range_asd                  */
  int linearised;          /* no truth orbit and no iterations: the
                              estimate is the truth plus the linear
                              estimator's response to the noise (the
                              noise-free floor is not computed: NaN) */
} sim3d_config;
void sim3d_config_default(sim3d_config *c);
/* The fixed integration step of c's propagations [s] (<= SIM3D_FIXED_STEP
 * and <= the sampling step); the step of a period shorter than
 * SIM3D_STEPS_PER_ORBIT of them is not resolved (a Jupiter-mass point of
 * 1 km radius: 2 s), which sim3d_geometry_check refuses. */
#define SIM3D_STEPS_PER_ORBIT 50
double sim3d_integration_step(const sim3d_config *c);
/* GSL_SUCCESS if every separation that c flies (L12, and L23 with three
 * satellites) is positive and at most sim3d_max_chord and the orbit's
 * period spans SIM3D_STEPS_PER_ORBIT integration steps; else GSL_EDOM. */
int sim3d_geometry_check(const georeport_params *p, const sim3d_field *f,
                         const sim3d_config *c);

typedef struct {
  double truth, prior, estimate;  /* estimate: realisation 0 (noise-free
                                     estimate with noise_free)       */
  double noise_free_estimate;
  double relative_error;          /* mean over K of |C - C^|/|C|       */
  double precision;               /* 1 / relative_error               */
  double rms_relative_error;      /* sqrt(mean ((C - C^)/C)^2)         */
  double noise_relative_error;    /* rms of the noise part (C^ - C^0)/C:
                                     the total minus the noise-free floor */
  double noise_relative_error_se; /* its standard error from the scatter
                                     of the K realisations (delta method
                                     on the mean square); NaN for K < 2 */
  double formal_relative_error;   /* sigma_C / |C| from the normal matrix */
  double noise_free_relative_error;
  double partial_rms;             /* rms of d obs / d(C/C_truth) [m]    */
  double sep12, sep23;            /* [m]                               */
  double delta_qn[2];             /* per link [m Hz^-1/2]              */
  double range_noise[2];          /* per link [m]                      */
  double obs_noise;               /* sigma of one fitted sample [m]    */
  size_t samples;
  int degree, iterations, realisations;
  int parameters;                 /* fitted: 1, + 6 per satellite with
                                     states, + 1 offset with TDI       */
  const char *failure;            /* on a failed status: the step that
                                     failed, in words (static)       */
} sim3d_result;

/* The geometry part of a case (propagations, partials, noise-free fit):
 * independent of the noise level, so a sweep over apertures and squeezing
 * computes it once per separation.  Parameters: 0 the coefficient as
 * C / C_truth; with states, 1 + 6 s + j the initial state j of satellite s
 * [m, m/s]; with TDI, last, the offset of the running sum [m]. */
typedef struct {
  size_t n;
  int npar;
  int offset;              /* the offset's column, or -1              */
  double *jac;             /* n * npar, the partials d obs / d p       */
  double *gain;            /* n: the fit's coefficient (C^ - C)/C_truth =
                              sum_k gain_k (noise)_k, to first order   */
  double truth, prior, estimate;  /* estimate NaN when linearised     */
  int iterations, degree;
  double sep12, sep23;
  const char *failure;     /* on a failed status: the step, in words   */
} sim3d_solution;
void sim3d_solution_free(sim3d_solution *s);
/* Adds the coloured noises enabled in c to the fitted series noise[]
 * (s->n samples): accelerometer noise of every satellite and the
 * laser noise of the measuring satellite 1, through the range or the
 * TDI combination (see sim3d_colored.c).  hc and acc: s->n doubles of
 * scratch. */
int sim3d_colored_add(const sim3d_solution *s, const georeport_params *p,
                      const sim3d_config *c, sim3d_colored *w, gsl_rng *rng,
                      double *hc, double *acc, double *noise);

/* The one-sided PSD [m^2/Hz] at f of the coloured noise that
 * sim3d_colored_add puts into the fitted series (nyquist: of the real
 * Nyquist bin); 0 with neither enabled. */
double sim3d_colored_psd(const sim3d_solution *s, const georeport_params *p,
                         const sim3d_config *c, double f, int nyquist);

/* Generalised least squares (sim3d_gls.c) for white noise of variance
 * white_var per sample plus the coloured noise enabled in c: the gain
 * row (s->n; (C^ - C)/C_truth = gain . noise) and the formal relative
 * error.  w: FFT tables for s->n samples. */
int sim3d_gls_gain(const sim3d_solution *s, const georeport_params *p,
                   const sim3d_config *c, double white_var, sim3d_colored *w,
                   double *gain, double *formal);

/* prior: the known field (degree >= c->degree is truncated to it);
 * separations from p->L12 (and p->L23), height from p->h. */
int sim3d_solve(const georeport_params *p, const sim3d_field *prior,
                const sim3d_config *c, sim3d_solution *out);
/* Noise of the fitted series for a link noise level; K realisations. */
int sim3d_solution_noise(const sim3d_solution *s, const georeport_params *p,
                         const sim3d_config *c, sim3d_result *r);
/* solve + noise. */
int sim3d_run(const georeport_params *p, const sim3d_field *prior,
              const sim3d_config *c, sim3d_result *r);

/* ---- sweeps ---------------------------------------------------------- */
/* Points in separation-major order: index = (isep * nap + iap) * nsq + isq. */
typedef struct {
  const double *separations; size_t nsep;   /* L12 = L23 = separation */
  const double *apertures; size_t nap;      /* receiving aperture radius */
  const int *squeezed; size_t nsq;          /* 0 / 1                  */
} sim3d_sweep_spec;
typedef struct {
  double separation, aperture;
  int squeezed;
  int status;                               /* GSL status of the point */
  sim3d_result r;
} sim3d_sweep_point;
size_t sim3d_sweep_count(const sim3d_sweep_spec *s);
/* Part k of nparts (0-based): points [*first, *first + *count). */
void sim3d_sweep_shard(const sim3d_sweep_spec *s, size_t k, size_t nparts,
                       size_t *first, size_t *count);
/* Computes points first .. first + count - 1 into out[0 .. count-1] on
 * threads threads (0: all cores), one separation per task; progress as
 * in parallel_for (done and total count separations). Returns the first
 * failing point's status or GSL_SUCCESS. */
int sim3d_sweep(const georeport_params *p, const sim3d_field *prior,
                const sim3d_config *c, const sim3d_sweep_spec *s,
                size_t first, size_t count, int threads,
                void (*progress)(size_t done, size_t total, void *),
                void *pctx, sim3d_sweep_point *out);
/* The paper's grids, 15 separations log-spaced over three decades:
 * fig_3Dapersq, 1 km to 1000 km (x apertures 5, 15, 25 cm x squeezing
 * off/on), and Fig:TDI_SNlim, 10 km to 10 000 km (aperture 25 cm, no
 * squeezing; needs c->nsat = 3 and SIM3D_OBS_TDI). */
void sim3d_sweep_aperture_spec(sim3d_sweep_spec *s);
void sim3d_sweep_tdi_spec(sim3d_sweep_spec *s);

#endif
