/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Solve for a parameter (see solve.h).  The result names follow
 * --print --json (README.md); the one table below maps each to where
 * results_compute leaves it and which of its parts it needs. */
#include "config.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include "config/cfgdoc.h"
#include "model/solve.h"
#include "solve_field.h"

#define RF(field) offsetof(results_formation, field)
#define RS(field) offsetof(results_set, field)

static const solve_quantity quantities[] = {
    {"mdm_kg", "kg", 1, 0, -1, RF(mdm), 0},
    {"snr", "", 1, 0, -1, RF(snr), 0},
    {"optimal_separation_m", "m", 1, RESULTS_OPTIMUM, -1, RF(optimum.L), 0},
    {"mdm_at_optimum_kg", "kg", 1, RESULTS_OPTIMUM, -1, RF(optimum.mdm), 0},
    {"an_share", "", 1, 0, NOISE_AN, 0, 0},
    {"lpn_share", "", 1, 0, NOISE_LPN, 0, 0},
    {"qn_share", "", 1, 0, NOISE_QN, 0, 0},
    {"ng_share", "", 1, 0, NOISE_NG, 0, 0},
    {"qn_limit_xT", "", 1, RESULTS_REQUIREMENTS, -1, RF(req.xT), 0},
    {"qn_limit_a0", "m s^-2 Hz^-1/2", 1, RESULTS_REQUIREMENTS, -1, RF(req.a0), 0},
    {"tdi_gain", "", 0, 0, -1, RS(tdi_gain), 0},
    {"tdi_gain_nondestructive", "", 0, 0, -1, RS(tdi_gain_nondestructive), 0},
    {"snr_ratio_at_peak", "", 0, 0, -1, RS(snr_ratio), 0},
    {"received_power_w", "W", 0, 0, -1, RS(link_coherent.received_power), 0},
    {"delta_qn_m_rthz", "m Hz^-1/2", 0, 0, -1, RS(link_coherent.delta_qn), 0},
    {"delta_qn_squeezed_m_rthz", "m Hz^-1/2", 0, 0, -1, RS(link.delta_qn), 0},
    /* as --field --json names it, prefixed: not a part of --print */
    {"field_resolution_km", "km", 1, 0, -1, 0, 1},
};
#define NQ (sizeof quantities / sizeof quantities[0])

size_t solve_quantity_count(void) { return NQ; }

const solve_quantity *solve_quantity_at(size_t i) {
  return i < NQ ? &quantities[i] : NULL;
}

static const solve_quantity *find_quantity(const char *name) {
  for (size_t i = 0; i < NQ; i++)
    if (strcmp(quantities[i].name, name) == 0) return &quantities[i];
  return NULL;
}

static void unknown_name(const char *name, char *err, size_t errlen) {
  cfg_suggestion s;
  cfg_suggest_init(&s);
  for (size_t i = 0; i < NQ; i++) cfg_suggest_try(&s, name, quantities[i].name);
  const char *best = cfg_suggest_result(&s, name);
  if (best)
    cfg_snprintf(err, errlen, "unknown result '%s'; did you mean %s?", name,
                 best);
  else
    cfg_snprintf(err, errlen,
                 "unknown result '%s' (known: mdm_kg(ID), snr(ID), "
                 "qn_share(ID), an_share(ID), tdi_gain, ...)",
                 name);
}

/* Splits "name(ID)" into name and ID; 0, or -1 on a malformed text. */
static int split_name(const char *text, char *name, size_t nlen, char *form,
                      size_t flen) {
  const char *open = strchr(text, '(');
  size_t n = open ? (size_t)(open - text) : strlen(text);
  while (n > 0 && text[n - 1] == ' ') n--;
  if (n == 0 || n >= nlen) return -1;
  memcpy(name, text, n);
  name[n] = '\0';
  form[0] = '\0';
  if (!open) return 0;
  const char *close = strchr(open, ')');
  size_t m = close ? (size_t)(close - open - 1) : 0;
  if (!close || close[1] != '\0' || m == 0 || m >= flen) return -1;
  memcpy(form, open + 1, m);
  form[m] = '\0';
  return 0;
}

int solve_parse_name(const char *text, solve_result_name *out, char *err,
                     size_t errlen) {
  char name[64];
  while (*text == ' ') text++;
  if (split_name(text, name, sizeof name, out->form, sizeof out->form)) {
    cfg_snprintf(err, errlen, "'%s': expected NAME or NAME(FORMATION)", text);
    return -1;
  }
  out->q = find_quantity(name);
  if (!out->q) {
    unknown_name(name, err, errlen);
    return -1;
  }
  if (out->q->per_formation && !out->form[0]) {
    cfg_snprintf(err, errlen, "%s needs a formation: %s(O2), %s(T3), ...",
                 name, name, name);
    return -1;
  }
  if (!out->q->per_formation && out->form[0]) {
    cfg_snprintf(err, errlen, "%s belongs to no formation: write %s", name,
                 name);
    return -1;
  }
  return 0;
}

/* The target in the result's unit ("0.3 Gt" for a mass), read by the
 * registry's one value parser. */
static int parse_target(const solve_quantity *q, const char *text,
                        double *out, char *err, size_t errlen) {
  registry_param r = {.name = q->name, .unit = q->unit, .kind = PARAM_REAL};
  char why[200];
  if (registry_parse(&r, text, out, why, sizeof why) == 0) return 0;
  cfg_snprintf(err, errlen, "%s: %s", q->name, why);
  return -1;
}

int solve_parse_goal(const char *text, solve_result_name *out, double *target,
                     char *err, size_t errlen) {
  const char *eq = strrchr(text, '=');
  char name[96];
  size_t n = eq ? (size_t)(eq - text) : 0;
  if (!eq || n >= sizeof name) {
    cfg_snprintf(err, errlen,
                 "'%.60s': expected RESULT=VALUE, e.g. \"qn_share(O2)=0.5\"",
                 text);
    return -1;
  }
  memcpy(name, text, n);
  name[n] = '\0';
  if (solve_parse_name(name, out, err, errlen)) return -1;
  return parse_target(out->q, eq + 1, target, err, errlen);
}

void solve_result_label(const solve_result_name *rn, char *buf, size_t len) {
  if (rn->form[0])
    cfg_snprintf(buf, len, "%s(%s)", rn->q->name, rn->form);
  else
    cfg_snprintf(buf, len, "%s", rn->q->name);
}

static double field_at(const void *base, size_t offset) {
  double v;
  memcpy(&v, (const char *)base + offset, sizeof v);
  return v;
}

double solve_result_value(const solve_result_name *rn, const results_set *r) {
  if (rn->q->field) return (double)NAN;
  if (!rn->q->per_formation) return field_at(r, rn->q->offset);
  for (int i = 0; i < r->n; i++) {
    const results_formation *f = &r->f[i];
    if (strcmp(f->id, rn->form) != 0) continue;
    if (f->status != GSL_SUCCESS) return (double)NAN;
    return rn->q->noise >= 0 ? f->share[rn->q->noise]
                             : field_at(f, rn->q->offset);
  }
  return (double)NAN;
}

/* The scan variable u: log10 of the value for a log-stepped parameter. */
typedef struct {
  const solve_result_name *rn;
  const registry_param *param;
  georeport_params p;
  const engine_formation *forms;
  int n;
  const solve_field *field;
  const engine_formation *field_form; /* the formation of rn, for field */
  int logscale;
  double target;
  results_set *r;       /* heap: a few kB */
  int status;           /* first failure of an evaluation */
  int evaluations;
} solve_ctx;

static double value_of(const solve_ctx *c, double u) {
  return c->logscale ? pow(10.0, u) : u;
}

/* The result at parameter value v; NaN (and c->status) when it fails. */
static double result_at(solve_ctx *c, double v) {
  char err[160];
  georeport_params q = c->p;
  c->evaluations++;
  if (v < c->param->min) v = c->param->min; /* pow() may round past */
  if (v > c->param->max) v = c->param->max;
  if (registry_set(&q, c->param, v, err, sizeof err)) return (double)NAN;
  int rc = 0;
  if (c->rn->q->field) {
    double km = solve_field_resolution(c->field, c->field_form, &q, &rc);
    if (!rc) return km;
    if (!c->status) c->status = rc;
    return (double)NAN;
  }
  rc = results_compute(&q, c->forms, c->n, c->rn->q->what, c->r);
  if (rc) {
    if (!c->status) c->status = rc;
    return (double)NAN;
  }
  return solve_result_value(c->rn, c->r);
}

static double residual(double u, void *ctx) {
  solve_ctx *c = ctx;
  return result_at(c, value_of(c, u)) - c->target;
}

typedef struct {
  int m;                          /* points */
  double u[SOLVE_SCAN_MAX + 1];
  double y[SOLVE_SCAN_MAX + 1];   /* the result */
  double g[SOLVE_SCAN_MAX + 1];   /* result - target */
} solve_scan;

static void scan(solve_ctx *c, double ulo, double uhi, solve_scan *s,
                 solve_outcome *out) {
  double span = uhi - ulo;
  int m = c->logscale ? (int)ceil(span * SOLVE_SCAN_PER_DECADE)
                      : SOLVE_SCAN_LINEAR;
  if (m < 2) m = 2;
  if (m > SOLVE_SCAN_MAX) m = SOLVE_SCAN_MAX;
  s->m = m + 1;
  out->min = (double)INFINITY;
  out->max = -(double)INFINITY;
  for (int i = 0; i <= m; i++) {
    s->u[i] = i == m ? uhi : ulo + span * i / m;
    /* the result kept apart: result - target loses it for a far target */
    s->y[i] = result_at(c, value_of(c, s->u[i]));
    s->g[i] = s->y[i] - c->target;
    if (isfinite(s->y[i])) {
      out->min = fmin(out->min, s->y[i]);
      out->max = fmax(out->max, s->y[i]);
    }
  }
  out->at_lo = s->y[0];
  out->at_hi = s->y[m];
}

/* The bracket [u[k], u[k+1]] with a sign change nearest u0; -1: none. */
static int nearest_bracket(const solve_scan *s, double u0) {
  int best = -1;
  double dist = (double)INFINITY;
  for (int k = 0; k + 1 < s->m; k++) {
    double a = s->g[k], b = s->g[k + 1];
    if (!isfinite(a) || !isfinite(b) || (a > 0) == (b > 0)) continue;
    if (a == 0 && b == 0) continue;
    double d = fabs(0.5 * (s->u[k] + s->u[k + 1]) - u0);
    if (d < dist) {
      dist = d;
      best = k;
    }
  }
  return best;
}

/* Brent on [a, b], where the residual changes sign. */
static int refine(solve_ctx *c, double a, double b, double *root) {
  gsl_function fn = {residual, c};
  gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  if (!s) return GSL_ENOMEM;
  int rc = gsl_root_fsolver_set(s, &fn, a, b);
  if (rc == GSL_SUCCESS) rc = GSL_CONTINUE;
  for (int it = 0; rc == GSL_CONTINUE && it < SOLVE_MAX_ITER; it++) {
    rc = gsl_root_fsolver_iterate(s);
    if (rc) break;
    double lo = gsl_root_fsolver_x_lower(s), hi = gsl_root_fsolver_x_upper(s);
    /* log10 to 1e-13: the value to 3e-13 relative; linear: 1e-13 of it */
    rc = c->logscale ? gsl_root_test_interval(lo, hi, 1e-13, 0)
                     : gsl_root_test_interval(lo, hi, 0, 1e-13);
  }
  if (rc == GSL_CONTINUE) rc = GSL_EMAXITER;
  *root = gsl_root_fsolver_root(s);
  gsl_root_fsolver_free(s);
  return c->status ? c->status : rc;
}

/* A root exactly on a scan point needs no refinement. */
static int solve_bracket(solve_ctx *c, const solve_scan *s, int k,
                         double *root) {
  if (s->g[k] == 0) return *root = s->u[k], GSL_SUCCESS;
  if (s->g[k + 1] == 0) return *root = s->u[k + 1], GSL_SUCCESS;
  return refine(c, s->u[k], s->u[k + 1], root);
}

static int solve_in(solve_ctx *c, solve_outcome *out) {
  const registry_param *r = c->param;
  double ulo = c->logscale ? log10(r->min) : r->min;
  double uhi = c->logscale ? log10(r->max) : r->max;
  double cur = registry_get(&c->p, r);
  double u0 = c->logscale ? (cur > 0 ? log10(cur) : ulo) : cur;
  solve_scan *s = malloc(sizeof *s);
  if (!s) return GSL_ENOMEM;
  scan(c, ulo, uhi, s, out);
  int k = nearest_bracket(s, u0);
  int rc = GSL_EDOM;
  if (k >= 0) {
    c->status = 0; /* failures elsewhere in the scan do not matter */
    double root;
    rc = solve_bracket(c, s, k, &root);
    if (rc == GSL_SUCCESS) {
      out->value = value_of(c, root);
      out->achieved = result_at(c, out->value);
      if (c->status) rc = c->status;
    }
  } else if (c->status && !isfinite(out->min)) {
    rc = c->status; /* nothing could be computed at all */
  }
  free(s);
  return rc;
}

/* The formation of a per-formation result among forms; NULL: none. */
static const engine_formation *formation_of(const solve_result_name *rn,
                                            const engine_formation *forms,
                                            int n) {
  for (int i = 0; forms && i < n; i++)
    if (strcmp(forms[i].def.id, rn->form) == 0) return &forms[i];
  return NULL;
}

int solve_run(const solve_result_name *rn, double target,
              const registry_param *param, const georeport_params *p,
              const engine_formation *forms, int n, const solve_field *field,
              solve_outcome *out) {
  memset(out, 0, sizeof *out);
  out->value = out->achieved = (double)NAN;
  if (param->kind != PARAM_REAL || !isfinite(target) || !rn->q)
    return GSL_EINVAL;
  const engine_formation *ff = rn->q->field ? formation_of(rn, forms, n) : NULL;
  if (rn->q->field && (!field || !ff)) return GSL_EINVAL;
  out->lo = param->min;
  out->hi = param->max;
  solve_ctx c = {.rn = rn, .param = param, .p = *p, .forms = forms, .n = n,
                 .field = field, .field_form = ff,
                 .logscale = param->step == STEP_LOG && param->min > 0,
                 .target = target};
  c.r = malloc(sizeof *c.r);
  if (!c.r) return GSL_ENOMEM;
  int rc = solve_in(&c, out);
  out->evaluations = c.evaluations;
  free(c.r);
  return rc;
}
