/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* minmass, SNR and the noise budget: integrals over the signal band. */
#include "model/mdm.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_integration.h>
#include <math.h>

#include "model/constants.h"
#include "model/mdm_adapt.h"
#include "model/mdm_rows.h"

#include "model/spectra.h"

#define MDM_MAX_POINTS 160 /* the ends, a ladder, MDM_MAX_NULLS nulls */
#define MDM_MAX_NULLS 150
#define MDM_LIMIT 2000
#define BUDGET_NODES 24
#define QUICK_NODES 12
/* On an interval of one oscillation (between two signal nulls), 8 points
 * integrate a period of cos to 1e-10: the scans' objective needs 1e-4
 * (the optimum's MDM stays within 6e-6 of the minimum,
 * tests/test_optimum_walk.c), and long formations are mostly such
 * intervals (O2 at 10 000 km: 147 of 153). */
#define QUICK_WAVE_NODES 8
#define QUICK_WAVES 4.0 /* oscillations per 12-point panel */

/* The K0 knee f_h = v0 / (2 pi h): above it the signal falls
 * exponentially. */
static double k0_knee(const georeport_params *p) {
  return p->v0 / (2.0 * M_PI * p->h);
}

/* The band's top: fmax, but never above the K0 cutoff: beyond it the
 * signal is below 1e-21 of its peak (GR_K0_CUTOFF), so integrating on
 * would add nothing but oscillations to resolve (fmax = 1 kHz took
 * minutes). */
double mdm_band_top(const georeport_params *p) {
  double cutoff = GR_K0_CUTOFF * k0_knee(p);
  return fmin(spectra_band_fmax(p), cutoff);
}

/* Break points in ln f.  Erratum 8: the band starts at fmin (1e-12 Hz),
 * not at 1e-4 Hz.
 * - Every multiple of 1/T, T the longest delay of the signal combination,
 *   so that no interval holds more than one oscillation (capped at
 *   MDM_MAX_NULLS: a long formation in a low orbit has 10^6).
 * - Below the first null, where the integrand is smooth in ln f and rises
 *   steeply (as f^6 at the defaults) to its peak, a ladder of intervals
 *   narrowing towards the null.  The adaptive rule (mdm_adapt) takes each
 *   rung of its ladder at the first try, 15 points, where bisecting the
 *   old three wide ones cost 4 to 6 more (O2 at the defaults: 120
 *   evaluations, was 252).  The fixed quick rule's ladder has a rung at
 *   1e-3 of the null, not 1e-4: the signal's peak then has a rung of its
 *   own, and the optimum of O2 with the registry's largest laser noise
 *   moves from 4e-2 off in ln L to 4e-4 (tests/test_optimum_walk.c). */
static const double precise_ladder[] = {1e-3, 0.01, 0.05, 0.15, 0.3, 0.6};
static const double quick_ladder[] = {1e-3, 0.03, 0.15, 0.4};
#define RUNGS(l) (int)(sizeof l / sizeof l[0])

/* ln lo, then ln of the points strictly inside (lo, hi), which come in
 * order (the ladder's below the first null, the nulls above it), ln hi. */
static int inside(const double *f, int n, double lo, double hi, double *u) {
  int m = 0;
  u[m++] = log(lo);
  for (int i = 0; i < n; i++)
    if (f[i] > lo && f[i] < hi) u[m++] = log(f[i]);
  u[m++] = log(hi);
  return m;
}

static int break_points(const engine_bound *b, int quick, double *u) {
  const double *ladder = quick ? quick_ladder : precise_ladder;
  int rungs = quick ? RUNGS(quick_ladder) : RUNGS(precise_ladder);
  double f[MDM_MAX_POINTS];
  double lo = b->p.fmin, hi = mdm_band_top(&b->p);
  double spacing = b->longest_delay > 0.0 ? 1.0 / b->longest_delay : hi;
  int n = 0;
  if (!(lo > 0.0) || !(hi > lo)) return 0;
  double first = fmin(spacing, hi);
  for (int i = 0; i < rungs; i++) f[n++] = ladder[i] * first;
  int nulls = (int)fmin(floor(hi / spacing), MDM_MAX_NULLS);
  double step = hi / spacing > MDM_MAX_NULLS ? hi / MDM_MAX_NULLS : spacing;
  for (int k = 1; k <= nulls; k++) f[n++] = k * step;
  return inside(f, n, lo, hi, u);
}

typedef struct {
  const engine_bound *b;
  int kind;          /* -1: |a/M|^2 / S_T; else sqrt(S_kind) |a|   */
  mdm_rows *rows;    /* the fixed rule's transfers, when b fits them */
  double *acc, *lost; /* the noise budget's sums (kind -1), or NULL */
} integrand_ctx;

/* The noise budget at one node of weight w (mdm_noise_budget): each
 * kind's share of the integrand, and where the total is infinite the
 * kinds that make it so. */
static void budget_point(const integrand_ctx *c, const engine_point *pt,
                         double w, double value) {
  if (isinf(pt->total))
    for (int k = 0; k < NOISE_COUNT; k++) c->lost[k] += isinf(pt->psd[k]) ? w : 0.0;
  if (!isfinite(pt->total) || pt->total <= 0.0 || value == 0.0) return;
  for (int k = 0; k < NOISE_COUNT; k++) c->acc[k] += w * value * pt->psd[k] / pt->total;
}

/* h2: the transfers at f = e^u (mdm_rows), or NULL: evaluate them; w:
 * the node's weight, for the budget. */
static double integrand_at(const integrand_ctx *c, double u, const double *h2,
                           double w) {
  double f = exp(u), v;
  engine_point pt;
  double total = h2 ? engine_eval_transfers(c->b, f, h2, &pt)
                    : engine_eval(c->b, f, &pt);
  if (c->kind >= 0) return f * sqrt(pt.psd[c->kind]) * pt.signal;
  if (pt.signal == 0.0) {
    v = 0.0;
  } else {
    double s = pt.signal / c->b->p.M;
    v = f * s * s / total;
  }
  if (c->acc) budget_point(c, &pt, w, v);
  return v;
}

static double snr_integrand(double u, void *vctx) {
  const integrand_ctx *c = vctx;
  const double *h2 = c->rows ? mdm_rows_point(c->rows, c->b, u) : NULL;
  return integrand_at(c, u, h2, 0.0);
}

/* The Gauss-Legendre rule t on [ua, ub], with the rows' transfers when
 * the context has them. */
static double fixed_panel(const integrand_ctx *c, double ua, double ub,
                          const gsl_integration_glfixed_table *t) {
  const double *h2 = c->rows ? mdm_rows_panel(c->rows, c->b, ua, ub, t) : NULL;
  size_t width = (size_t)c->b->nsrc + 1;
  double sum = 0.0;
  for (size_t j = 0; j < t->n; j++) {
    double u, w;
    gsl_integration_glfixed_point(ua, ub, j, &u, &w, t);
    sum += w * integrand_at(c, u, h2 ? h2 + j * width : NULL, w);
  }
  return sum;
}

/* Above the K0 knee f_h = v0 / (2 pi h) the signal falls as e^(-f/f_h)
 * per unit f_h, so its square by e^-2 and faster: once an interval there
 * (the fixed rule: two in a row) adds less than TAIL_REL of the sum, the
 * rest of the band (up to e^-90 of the peak at the cutoff) adds less
 * still; the precise rule stops so in mdm_adapt's first pass.  A long
 * formation's scan point then stops at a quarter of its ~150 intervals.  TAIL_REL where the tail decides the precise
 * rule's band; a scan's four digits need TAIL_REL_QUICK only (the rest
 * of a tail falling by e^-0.6 per interval or faster adds 3 times the
 * last part at most). */
#define TAIL_REL 1e-12
#define TAIL_REL_QUICK 1e-8
/* mdm_adapt widens its pieces in the tail once one adds less than this
 * fraction of the goal: their error bars, at most twice what they add,
 * then sum to a few hundredths of it. */
#define TAIL_WIDEN 1e-2

static int in_tail(const engine_bound *b, double u_hi, double part,
                   double sum, double rel) {
  return exp(u_hi) > 2.0 * k0_knee(&b->p) && fabs(part) < rel * fabs(sum);
}

/* A fixed Gauss-Legendre rule of `nodes` points on panels of at most
 * per_panel oscillations of the signal (an interval holds several once the
 * break points are capped).  With QUICK_NODES and QUICK_WAVES: enough for
 * the few digits of a scan, at a fraction of the adaptive cost; `tail`
 * > 0: stop in the signal's exponential tail (in_tail at that level). */
static int integrate_fixed(const engine_bound *b, const double *u, int n,
                           const integrand_ctx *ctx, size_t nodes, size_t wave_nodes,
                           double per_panel, double tail, int *stop,
                           double *out) {
  gsl_integration_glfixed_table *t = gsl_integration_glfixed_table_alloc(nodes);
  gsl_integration_glfixed_table *tw = gsl_integration_glfixed_table_alloc(wave_nodes);
  if (!t || !tw) {
    if (t) gsl_integration_glfixed_table_free(t);
    if (tw) gsl_integration_glfixed_table_free(tw);
    return GSL_ENOMEM;
  }
  double sum = 0.0;
  int small = 0, i; /* intervals in a row in the tail */
  for (i = 0; i + 1 < n && small < 2; i++) {
    double waves = (exp(u[i + 1]) - exp(u[i])) * b->longest_delay;
    int panels = waves > per_panel ? (int)ceil(waves / per_panel) : 1;
    double h = (u[i + 1] - u[i]) / panels, part = 0.0;
    const gsl_integration_glfixed_table *ti =
        exp(u[i]) * b->longest_delay >= 0.99 && waves <= 1.01 ? tw : t;
    for (int k = 0; k < panels; k++)
      part += fixed_panel(ctx, u[i] + k * h, u[i] + (k + 1) * h, ti);
    sum += part;
    small = tail > 0.0 && in_tail(b, u[i + 1], part, sum, tail) ? small + 1 : 0;
  }
  if (stop) *stop = i; /* u[i]: the last break point reached */
  gsl_integration_glfixed_table_free(t);
  gsl_integration_glfixed_table_free(tw);
  *out = sum;
  return GSL_SUCCESS;
}

/* Thousands of oscillations (a 10 000 km formation in a 50 km orbit) can
 * defeat the adaptive rule's bisection.  A 24-point rule on every single
 * oscillation then decides: its value stands, good to the adaptive rule's
 * error bar when the two agree, else to their difference, which rel_err
 * reports. */
static int confirm_fixed(const engine_bound *b, const double *u, int n,
                         const integrand_ctx *ctx, double adaptive, double err,
                         double *out, double *rel_err) {
  double fine;
  int status = integrate_fixed(b, u, n, ctx, 24, 24, 1.0, 0.0, NULL, &fine);
  if (status != GSL_SUCCESS) return status;
  if (!(fabs(fine - adaptive) <= 1e-6 * fabs(fine) + 2.0 * err))
    *rel_err = fine != 0.0 ? fabs(fine - adaptive) / fabs(fine) : HUGE_VAL;
  *out = fine;
  return GSL_SUCCESS;
}

/* Resolving every oscillation costs ~20 evaluations each; beyond this
 * many (h = 1 km with L = 100 000 km has 10^6, a formation delay of 1e9 s
 * 10^8) the windowed rule below takes over, at a bounded cost. */
#define WAVE_BUDGET 1.0e3
#define WAVE_BUDGET_QUICK 5.0e2
/* Below f T = window_rule.below the oscillations are resolved one by one;
 * above, a window of a few of them is narrow (< 4 %) against f. */
#define PANEL_LOG_WIDTH 0.25 /* in ln f, for the smooth mean */

typedef struct {
  size_t points;  /* quick: Gauss-Legendre points per oscillation;
                     0: GSL's adaptive qag on each (the precise rule) */
  size_t nodes;   /* per ln-f panel of the mean                     */
  int waves;      /* oscillations per window (multiple of 1, 2, 4)  */
  double below;   /* f T up to which oscillations go one by one     */
} window_rule;

/* The DM formations' integrand has narrow peaks within an oscillation
 * (noise nulls): a fixed rule of even 32 points misses them by 1e-4,
 * so the precise rule adapts within each oscillation. */
static const window_rule precise_rule = {0, 8, 4, 1000.0};
static const window_rule quick_rule = {8, 4, 2, 100.0};
#define WAVE_LIMIT 64 /* qag subintervals per oscillation */

typedef struct {
  gsl_function *fn;
  gsl_integration_glfixed_table *t; /* quick                      */
  gsl_integration_workspace *ws;    /* precise                    */
  double tol, abs_tol;              /* per oscillation            */
  double err;                       /* sum of qag's error bars    */
} wave_rule;

/* int F df over [e^ua, e^ub], about one oscillation. */
static double one_wave(wave_rule *w, double ua, double ub) {
  if (!w->ws) return gsl_integration_glfixed(w->fn, ua, ub, w->t);
  double v, e;
  gsl_integration_qag(w->fn, ua, ub, w->abs_tol, w->tol, WAVE_LIMIT,
                      GSL_INTEG_GAUSS21, w->ws, &v, &e);
  w->err += e; /* a failed subdivision still bounds its error here */
  return v;
}

/* Mean of the integrand (in f) over `waves` oscillations centred on f. */
static double window_mean(wave_rule *w, double f, double period, int waves) {
  double a = f - 0.5 * waves * period, sum = 0.0;
  for (int k = 0; k < waves; k++)
    sum += one_wave(w, log(a + k * period), log(a + (k + 1) * period));
  return sum / (waves * period);
}

/* int_fa^fb F df as the integral of F's moving mean over a window of
 * whole oscillations: the mean is smooth, so a few Gauss-Legendre nodes
 * per ln-f panel take it, and the difference from the exact integral
 * telescopes to O(window^2 F') at the ends (Euler-Maclaurin).  With
 * `waves` and half as many: est gets their difference, the accuracy the
 * window reached (delays that are not multiples of one another beat). */
static double windowed(wave_rule *w, double ua, double ub, double period,
                       const window_rule *r,
                       const gsl_integration_glfixed_table *nt, double *est) {
  int panels = (int)ceil((ub - ua) / PANEL_LOG_WIDTH);
  double h = (ub - ua) / panels, sum = 0.0, half = 0.0, bars = 0.0;
  for (int k = 0; k < panels; k++)
    for (size_t j = 0; j < r->nodes; j++) {
      double x, wt;
      gsl_integration_glfixed_point(ua + k * h, ua + (k + 1) * h, j, &x, &wt, nt);
      double f = exp(x), e0 = w->err;
      sum += wt * f * window_mean(w, f, period, r->waves);
      bars += wt * f * (w->err - e0) / (r->waves * period);
      if (est) half += wt * f * window_mean(w, f, period, r->waves / 2);
    }
  if (est) *est += fabs(sum - half) + bars;
  return sum;
}

/* The integrand repeats in f with 1 / (transit part of the signal's delay
 * span): light times only modulate it slowly, and a window of the full
 * span's period would leave a fraction L/(c T) of a period over (2e-5 of
 * the integral for T3-DM, h = 1 km, L = 3000 km).  A span made mostly of
 * the small part (a formation file's constant delay) sets it itself. */
static double oscillation_delay(const engine_bound *b) {
  double lo = 0.0, hi = 0.0;
  for (int k = 0; k < b->sig.nterms; k++) {
    lo = fmin(lo, b->sig.big[k]);
    hi = fmax(hi, b->sig.big[k]);
  }
  return hi - lo > 0.5 * b->longest_delay ? hi - lo : b->longest_delay;
}

static void wave_rule_free(wave_rule *w) {
  if (w->t) gsl_integration_glfixed_table_free(w->t);
  if (w->ws) gsl_integration_workspace_free(w->ws);
}

/* The bounded-cost rule: oscillations one by one up to f T = r->below
 * (break interval by break interval), the windowed mean on ln-f panels
 * above (the break points there are capped, not nulls). */
static int integrate_windowed(const engine_bound *b, const double *u, int n,
                              gsl_function *fn, const window_rule *r,
                              double rel_tol, double scale, double *out,
                              double *est) {
  /* scale: the integral roughly (the quick rule's); the oscillations in
   * K0's tail, 1e-30 of it, then need no digits of their own */
  double count = r->below + ceil((u[n - 1] - u[0]) / PANEL_LOG_WIDTH) *
                                (double)r->nodes * 1.5 * r->waves;
  wave_rule w = {fn, NULL, NULL, 0.1 * rel_tol, 1e-3 * rel_tol * fabs(scale) / count, 0.0};
  if (r->points) w.t = gsl_integration_glfixed_table_alloc(r->points);
  else w.ws = gsl_integration_workspace_alloc(WAVE_LIMIT);
  gsl_integration_glfixed_table *nt = gsl_integration_glfixed_table_alloc(r->nodes);
  if (!(w.t || w.ws) || !nt) {
    wave_rule_free(&w);
    if (nt) gsl_integration_glfixed_table_free(nt);
    return GSL_ENOMEM;
  }
  double period = 1.0 / oscillation_delay(b);
  double us = fmin(u[n - 1], fmax(u[0], log(r->below * period)));
  double sum = 0.0;
  if (est) *est = 0.0;
  for (int i = 0; i + 1 < n && u[i] < us; i++) {
    double a = u[i], c = fmin(u[i + 1], us);
    double waves = (exp(c) - exp(a)) * b->longest_delay;
    int panels = waves > 1.0 ? (int)ceil(waves) : 1;
    for (int k = 0; k < panels; k++)
      sum += one_wave(&w, a + k * (c - a) / panels, a + (k + 1) * (c - a) / panels);
  }
  if (est) *est += w.err;
  if (u[n - 1] > us) sum += windowed(&w, us, u[n - 1], period, r, nt, est);
  wave_rule_free(&w);
  gsl_integration_glfixed_table_free(nt);
  *out = sum;
  return GSL_SUCCESS;
}

static double total_waves(const engine_bound *b, const double *u, int n) {
  return (exp(u[n - 1]) - exp(u[0])) * b->longest_delay;
}

/* rel_err: the relative accuracy reached (an estimate).  mdm_adapt's goal
 * is rel_tol; where rounding stops it short, or the windowed rule is used,
 * the value stands with the accuracy it has, and the caller reports it. */
static int integrate(const engine_bound *b, int kind, double rel_tol,
                     int tail, mdm_rows *rows, double *out, double *rel_err) {
  double u[MDM_MAX_POINTS], err = 0.0;
  int quick = rel_tol >= MDM_QUICK_TOL;
  int n = break_points(b, quick, u);
  *rel_err = 0.0;
  if (n == 0 && b->p.fmin >= mdm_band_top(&b->p)) { /* an empty band */
    *out = 0.0;
    return GSL_SUCCESS;
  }
  if (n < 2) return GSL_EINVAL;
  integrand_ctx ctx = {b, kind, NULL, NULL, NULL};
  gsl_function fn = {snr_integrand, &ctx};
  if (total_waves(b, u, n) > (quick ? WAVE_BUDGET_QUICK : WAVE_BUDGET)) {
    double scale = 0.0;
    int status = integrate_windowed(b, u, n, &fn, &quick_rule, rel_tol, 0.0,
                                    &scale, NULL);
    if (status == GSL_SUCCESS && !quick)
      status = integrate_windowed(b, u, n, &fn, &precise_rule, rel_tol, scale,
                                  out, &err);
    if (quick) *out = scale;
    *rel_err = quick || *out == 0.0 ? 0.0 : err / fabs(*out);
    return status;
  }
  /* (the windowed rule's nodes are not kept: many, and new each time) */
  ctx.rows = mdm_rows_fit(rows, b) ? rows : NULL;
  if (quick) {
    return integrate_fixed(b, u, n, &ctx, QUICK_NODES, QUICK_WAVE_NODES, QUICK_WAVES,
                           tail ? TAIL_REL_QUICK : 0.0, NULL, out);
  }
  mdm_adapt_goal goal = {rel_tol, MDM_LIMIT, log(2.0 * k0_knee(&b->p)),
                         tail ? TAIL_REL : 0.0, tail ? TAIL_WIDEN * rel_tol : 0.0};
  mdm_adapt_result r;
  int status = mdm_adapt(&fn, u, n, &goal, &r);
  *out = r.value;
  if (status == GSL_SUCCESS || status == GSL_ENOMEM) return status;
  /* Rounding or the piece budget stopped the bisection near the goal: the
   * value is good to the error bars; keep it when that is within 100
   * rel_tol and say how good it is. */
  if (r.err <= 100.0 * rel_tol * fabs(*out)) {
    if (r.err > rel_tol * fabs(*out)) *rel_err = r.err / fabs(*out);
    return GSL_SUCCESS;
  }
  return confirm_fixed(b, u, r.stop + 1, &ctx, *out, r.err, out, rel_err);
}

int mdm_integral_acc(const engine_bound *b, double rel_tol, double *out,
                     double *rel_err) {
  return integrate(b, -1, rel_tol, 1, NULL, out, rel_err);
}

int mdm_integral_full_band(const engine_bound *b, double rel_tol, double *out) {
  double rel_err;
  return integrate(b, -1, rel_tol, 0, NULL, out, &rel_err);
}

int mdm_integral(const engine_bound *b, double rel_tol, double *out) {
  double rel_err;
  return integrate(b, -1, rel_tol, 1, NULL, out, &rel_err);
}

/* I = 0 (no signal in the band, or no light: infinite quantum noise)
 * gives an infinite MDM: the mass is undetectable, not unknown. */
int mdm_minimum_mass_acc(const engine_bound *b, double rel_tol, double *mdm,
                         double *rel_err) {
  double I;
  int status = mdm_integral_acc(b, rel_tol, &I, rel_err);
  *mdm = status == GSL_SUCCESS ? 3.0 / sqrt(4.0 * I) : GR_NAN;
  return status;
}

int mdm_minimum_mass_rows(const engine_bound *b, double rel_tol,
                          mdm_rows *rows, double *mdm) {
  double I, rel_err;
  int status = integrate(b, -1, rel_tol, 1, rows, &I, &rel_err);
  *mdm = status == GSL_SUCCESS ? 3.0 / sqrt(4.0 * I) : GR_NAN;
  return status;
}

int mdm_minimum_mass(const engine_bound *b, double rel_tol, double *mdm) {
  double rel_err;
  return mdm_minimum_mass_acc(b, rel_tol, mdm, &rel_err);
}

int mdm_snr(const engine_bound *b, double rel_tol, double *snr) {
  double I;
  int status = mdm_integral(b, rel_tol, &I);
  *snr = status == GSL_SUCCESS ? sqrt(4.0 * I) * b->p.M : GR_NAN;
  return status;
}

int mdm_weighted_noise_tol(const engine_bound *b, int kind, double rel_tol,
                           double *out) {
  double rel_err;
  if (kind < 0 || kind >= NOISE_COUNT) return GSL_EINVAL;
  return integrate(b, kind, rel_tol, 1, NULL, out, &rel_err);
}

int mdm_weighted_noise_rows(const engine_bound *b, int kind, double rel_tol,
                            mdm_rows *rows, double *out) {
  double rel_err;
  if (kind < 0 || kind >= NOISE_COUNT) return GSL_EINVAL;
  return integrate(b, kind, rel_tol, 1, rows, out, &rel_err);
}

int mdm_weighted_noise(const engine_bound *b, int kind, double *out) {
  return mdm_weighted_noise_tol(b, kind, 1e-6, out);
}

/* The shares normalised; where the signal weight is nowhere finite, the
 * kinds that made the noise infinite share it. */
static void budget_shares(double *acc, const double *lost, double share[NOISE_COUNT]) {
  double sum = 0.0;
  for (int k = 0; k < NOISE_COUNT; k++) sum += acc[k];
  if (sum == 0.0)
    for (int k = 0; k < NOISE_COUNT; k++) sum += (acc[k] = lost[k]);
  for (int k = 0; k < NOISE_COUNT; k++) share[k] = sum > 0.0 ? acc[k] / sum : 0.0;
}

/* More oscillations than the quick rule resolves one by one: a fixed
 * 24-point rule per capped break interval (not held to three digits). */
static int budget_capped(const engine_bound *b, const double *u, int n,
                         double *acc, double *lost) {
  gsl_integration_glfixed_table *t = gsl_integration_glfixed_table_alloc(BUDGET_NODES);
  if (!t) return GSL_ENOMEM;
  integrand_ctx ctx = {b, -1, NULL, acc, lost};
  for (int i = 0; i + 1 < n; i++)
    for (size_t j = 0; j < BUDGET_NODES; j++) {
      double x, w;
      gsl_integration_glfixed_point(u[i], u[i + 1], j, &x, &w, t);
      integrand_at(&ctx, x, NULL, w);
    }
  gsl_integration_glfixed_table_free(t);
  return GSL_SUCCESS;
}

/* The shares need three digits, not the MDM's eight: the quick rule's
 * nodes and tail stop, half the 24 points per interval it replaced
 * (tests/test_budget_walk.c). */
int mdm_noise_budget(const engine_bound *b, double share[NOISE_COUNT]) {
  double u[MDM_MAX_POINTS], acc[NOISE_COUNT] = {0}, lost[NOISE_COUNT] = {0}, I;
  int n = break_points(b, 1, u), status;
  if (n == 0 && b->p.fmin >= mdm_band_top(&b->p)) { /* an empty band */
    for (int k = 0; k < NOISE_COUNT; k++) share[k] = 0.0;
    return GSL_SUCCESS;
  }
  if (n < 2) return GSL_EINVAL;
  if (total_waves(b, u, n) > WAVE_BUDGET_QUICK) {
    status = budget_capped(b, u, n, acc, lost);
  } else {
    integrand_ctx ctx = {b, -1, NULL, acc, lost};
    status = integrate_fixed(b, u, n, &ctx, QUICK_NODES, QUICK_WAVE_NODES,
                             QUICK_WAVES, TAIL_REL_QUICK, NULL, &I);
  }
  if (status == GSL_SUCCESS) budget_shares(acc, lost, share);
  return status;
}
