/* minmass, SNR and the noise budget: integrals over the signal band. */
#include "georeport/mdm.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <math.h>

#include "georeport/constants.h"

#include "georeport/spectra.h"

#define MDM_MAX_POINTS 170
#define MDM_MAX_NULLS 150
#define MDM_LIMIT 2000
#define BUDGET_NODES 24
#define QUICK_NODES 12
#define QUICK_WAVES 4.0 /* oscillations per 12-point panel */

/* Break points in ln f: a few wide intervals below the first signal null,
 * where the integrand is smooth in ln f and rises steeply, then every
 * multiple of 1/T, T the longest delay of the signal combination, so that
 * no interval holds more than one oscillation.  Erratum 8: the band starts
 * at fmin (1e-12 Hz), not at 1e-4 Hz. */
static int break_points(const engine_bound *b, double *u) {
  static const double below[] = {1e-4, 0.03, 0.3};
  double lo = b->p.fmin, hi = spectra_band_fmax(&b->p);
  double spacing = b->longest_delay > 0.0 ? 1.0 / b->longest_delay : hi;
  int n = 0;
  if (!(lo > 0.0) || !(hi > lo)) return 0;
  u[n++] = log(lo);
  double first = fmin(spacing, hi);
  for (size_t i = 0; i < sizeof below / sizeof below[0]; i++)
    if (below[i] * first > lo) u[n++] = log(below[i] * first);
  int nulls = (int)fmin(floor(hi / spacing), MDM_MAX_NULLS);
  double step = hi / spacing > MDM_MAX_NULLS ? hi / MDM_MAX_NULLS : spacing;
  for (int k = 1; k <= nulls; k++)
    if (k * step < hi && k * step > lo) u[n++] = log(k * step);
  u[n++] = log(hi);
  return n;
}

typedef struct {
  const engine_bound *b;
  int kind;          /* -1: |a/M|^2 / S_T; else sqrt(S_kind) |a|   */
} integrand_ctx;

static double snr_integrand(double u, void *vctx) {
  const integrand_ctx *c = vctx;
  double f = exp(u);
  engine_point pt;
  double total = engine_eval(c->b, f, &pt);
  if (c->kind >= 0) return f * sqrt(pt.psd[c->kind]) * pt.signal;
  if (pt.signal == 0.0) return 0.0;
  double s = pt.signal / c->b->p.M;
  return f * s * s / total;
}

/* A fixed Gauss-Legendre rule of `nodes` points on panels of at most
 * per_panel oscillations of the signal (an interval holds several once the
 * break points are capped).  With QUICK_NODES and QUICK_WAVES: enough for
 * the few digits of a scan, at a fraction of the adaptive cost. */
static int integrate_fixed(const engine_bound *b, const double *u, int n,
                           gsl_function *fn, size_t nodes, double per_panel,
                           double *out) {
  gsl_integration_glfixed_table *t = gsl_integration_glfixed_table_alloc(nodes);
  if (!t) return GSL_ENOMEM;
  double sum = 0.0;
  for (int i = 0; i + 1 < n; i++) {
    double waves = (exp(u[i + 1]) - exp(u[i])) * b->longest_delay;
    int panels = waves > per_panel ? (int)ceil(waves / per_panel) : 1;
    double h = (u[i + 1] - u[i]) / panels;
    for (int k = 0; k < panels; k++)
      sum += gsl_integration_glfixed(fn, u[i] + k * h, u[i] + (k + 1) * h, t);
  }
  gsl_integration_glfixed_table_free(t);
  *out = sum;
  return GSL_SUCCESS;
}

/* Thousands of oscillations (a 10 000 km formation in a 50 km orbit) can
 * defeat qagp's bisection.  A 24-point rule on every single oscillation
 * then decides: its value stands when it lies within qagp's error bar. */
static int confirm_fixed(const engine_bound *b, const double *u, int n,
                         gsl_function *fn, double adaptive, double err,
                         double *out) {
  double fine;
  int status = integrate_fixed(b, u, n, fn, 24, 1.0, &fine);
  if (status != GSL_SUCCESS) return status;
  if (!(fabs(fine - adaptive) <= 1e-6 * fabs(fine) + 2.0 * err))
    return GSL_EROUND;
  *out = fine;
  return GSL_SUCCESS;
}

static int integrate(const engine_bound *b, int kind, double rel_tol,
                     double *out) {
  double u[MDM_MAX_POINTS];
  int n = break_points(b, u);
  if (n < 2) return GSL_EINVAL;
  integrand_ctx ctx = {b, kind};
  gsl_function fn = {snr_integrand, &ctx};
  if (rel_tol >= MDM_QUICK_TOL)
    return integrate_fixed(b, u, n, &fn, QUICK_NODES, QUICK_WAVES, out);
  gsl_integration_workspace *ws = gsl_integration_workspace_alloc(MDM_LIMIT);
  if (!ws) return GSL_ENOMEM;
  double err;
  int status = gsl_integration_qagp(&fn, u, (size_t)n, 0.0, rel_tol, MDM_LIMIT,
                                    ws, out, &err);
  gsl_integration_workspace_free(ws);
  /* Rounding stopped the bisection near the goal: the value is good to
   * the error qagp reports, so keep it when that is within reach. */
  if (status == GSL_EROUND && err <= 100.0 * rel_tol * fabs(*out))
    status = GSL_SUCCESS;
  if (status == GSL_EROUND || status == GSL_EMAXITER)
    status = confirm_fixed(b, u, n, &fn, *out, err, out);
  return status;
}

int mdm_integral(const engine_bound *b, double rel_tol, double *out) {
  return integrate(b, -1, rel_tol, out);
}

int mdm_minimum_mass(const engine_bound *b, double rel_tol, double *mdm) {
  double I;
  int status = mdm_integral(b, rel_tol, &I);
  *mdm = status == GSL_SUCCESS ? 3.0 / sqrt(4.0 * I) : GR_NAN;
  return status;
}

int mdm_snr(const engine_bound *b, double rel_tol, double *snr) {
  double I;
  int status = mdm_integral(b, rel_tol, &I);
  *snr = status == GSL_SUCCESS ? sqrt(4.0 * I) * b->p.M : GR_NAN;
  return status;
}

int mdm_weighted_noise_tol(const engine_bound *b, int kind, double rel_tol,
                           double *out) {
  if (kind < 0 || kind >= NOISE_COUNT) return GSL_EINVAL;
  return integrate(b, kind, rel_tol, out);
}

int mdm_weighted_noise(const engine_bound *b, int kind, double *out) {
  return mdm_weighted_noise_tol(b, kind, 1e-6, out);
}

/* A fixed Gauss-Legendre rule per break-point interval: the shares need
 * three digits, not the MDM's eight. */
int mdm_noise_budget(const engine_bound *b, double share[NOISE_COUNT]) {
  double u[MDM_MAX_POINTS], acc[NOISE_COUNT] = {0}, sum = 0.0;
  int n = break_points(b, u);
  gsl_integration_glfixed_table *t = gsl_integration_glfixed_table_alloc(BUDGET_NODES);
  if (n < 2 || !t) {
    if (t) gsl_integration_glfixed_table_free(t);
    return n < 2 ? GSL_EINVAL : GSL_ENOMEM;
  }
  for (int i = 0; i + 1 < n; i++)
    for (size_t j = 0; j < BUDGET_NODES; j++) {
      double x, w;
      engine_point pt;
      gsl_integration_glfixed_point(u[i], u[i + 1], j, &x, &w, t);
      double f = exp(x), total = engine_eval(b, f, &pt);
      if (total <= 0.0 || pt.signal == 0.0) continue;
      double s = pt.signal / b->p.M, base = w * f * s * s / total;
      for (int k = 0; k < NOISE_COUNT; k++) acc[k] += base * pt.psd[k] / total;
    }
  gsl_integration_glfixed_table_free(t);
  for (int k = 0; k < NOISE_COUNT; k++) sum += acc[k];
  for (int k = 0; k < NOISE_COUNT; k++) share[k] = sum > 0.0 ? acc[k] / sum : 0.0;
  return GSL_SUCCESS;
}
