/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Searches over parameters: optimal separation (GSL Brent minimiser),
 * quantum-noise-limit requirements and equivalent accelerometer noise (GSL
 * Brent root finder), and the TDI SNR ratio. */
#include "model/analysis.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_min.h>
#include <gsl/gsl_roots.h>
#include <math.h>

#include "model/constants.h"

#include "model/mdm.h"
#include "model/mdm_rows.h"
#include "engine_internal.h"

#define SCAN_POINTS 9
#define SCAN_TOL 1e-4
#define MAX_ITER 100
/* ln L to 1e-3: near its minimum ln MDM is flat to second order, so an
 * objective good to ~1e-6 (the quick rule) cannot place it much better;
 * the MDM reported there is evaluated to ANALYSIS_TOL. */
#define OPT_LOG_TOL 1e-3
/* The requirements are design targets: four digits are plenty. */
#define REQ_TOL MDM_QUICK_TOL
#define ROOT_TOL 1e-10 /* in ln of the unknown, for every root here */

int analysis_mdm(const engine_formation *f, const georeport_params *p,
                 double rel_tol, double *mdm) {
  engine_bound b;
  int status = engine_bind(f, p, &b);
  if (status != GSL_SUCCESS) return status;
  status = mdm_minimum_mass(&b, rel_tol, mdm);
  engine_bound_free(&b);
  return status;
}

typedef struct {
  const engine_formation *f;
  georeport_params p;
  double tol;
  int status;
  engine_sort_order order; /* the terms' order, kept from L to L */
  mdm_rows *rows;          /* the transfers, kept from L to L      */
  engine_bound ref;        /* the first bound, when kept           */
  int scaling;             /* see bind_at                          */
} scan_ctx;

/* Binds agreeing with ref rescaled before ref stands in for binding: one.
 * A delay that is not a multiple of the arms (a constant c, a + b L, any
 * power but the first) agrees with its rescaled self at one other
 * separation only if it is c L there, by a coincidence of 1e-12. */
#define SCALE_CHECKS 1
#define SCALE_TOL 1e-12

/* The bound at c->p.  scaling: 0 no ref yet; 1 to SCALE_CHECKS, binds
 * that agreed with it; above, ref is rescaled instead of binding; -1 the
 * formation is not homogeneous (or out of memory): bind always. */
static int bind_at(scan_ctx *c, engine_bound *b) {
  if (c->scaling > SCALE_CHECKS &&
      engine_bound_rescaled(c->f, &c->ref, &c->p, b) == GSL_SUCCESS)
    return GSL_SUCCESS;
  int status = engine_bind_ordered(c->f, &c->p, &c->order, b);
  if (status != GSL_SUCCESS || c->scaling < 0 || c->scaling > SCALE_CHECKS)
    return status;
  if (c->scaling == 0) { /* a copy: the factor is 1 */
    c->scaling = engine_bound_rescaled(c->f, b, &c->p, &c->ref) == GSL_SUCCESS ? 1 : -1;
    return status;
  }
  engine_bound r;
  int same = engine_bound_rescaled(c->f, &c->ref, &c->p, &r) == GSL_SUCCESS;
  if (same) {
    same = engine_bound_same(&r, b, SCALE_TOL);
    engine_bound_free(&r);
  }
  if (!same) engine_bound_free(&c->ref); /* not homogeneous: bind always */
  c->scaling = same ? c->scaling + 1 : -1;
  return status;
}

/* The MDM with both arms set to exp(u). */
static int mdm_at(scan_ctx *c, double u, double tol, double *mdm) {
  engine_bound b;
  c->p.L12 = c->p.L23 = exp(u);
  int status = bind_at(c, &b);
  if (status != GSL_SUCCESS) return status;
  status = mdm_minimum_mass_rows(&b, tol, c->rows, mdm);
  engine_bound_free(&b);
  return status;
}

/* ln MDM as a function of ln L. */
static double log_mdm_of_log_l(double u, void *vctx) {
  scan_ctx *c = vctx;
  double mdm = GR_NAN;
  int status = mdm_at(c, u, c->tol, &mdm);
  if (status != GSL_SUCCESS) c->status = status;
  return log(mdm);
}

/* The bracket's three values are the scan's: set_with_values spares
 * three objectives (a sixth of a search). */
static int brent_min(scan_ctx *c, const double u[3], const double v[3],
                     double *xmin) {
  gsl_min_fminimizer *m = gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent);
  if (!m) return GSL_ENOMEM;
  gsl_function fn = {log_mdm_of_log_l, c};
  *xmin = u[1];
  int status = gsl_min_fminimizer_set_with_values(m, &fn, u[1], v[1], u[0],
                                                  v[0], u[2], v[2]);
  if (status != GSL_SUCCESS) {
    /* a flat scan (ties) keeps its best point; anything else failed */
    int flat = status == GSL_EINVAL && isfinite(gsl_min_fminimizer_f_minimum(m));
    gsl_min_fminimizer_free(m);
    return flat ? c->status : status;
  }
  int it = 0;
  do {
    status = gsl_min_fminimizer_iterate(m);
    if (status != GSL_SUCCESS) break;
    status = gsl_min_test_interval(gsl_min_fminimizer_x_lower(m),
                                   gsl_min_fminimizer_x_upper(m), OPT_LOG_TOL, 0.0);
  } while (status == GSL_CONTINUE && ++it < MAX_ITER);
  *xmin = gsl_min_fminimizer_x_minimum(m);
  gsl_min_fminimizer_free(m);
  if (status == GSL_SUCCESS) status = c->status; /* the refinement's own */
  return status == GSL_CONTINUE ? GSL_EMAXITER : status;
}

static int optimal_separation(scan_ctx *c, double lo, double hi,
                              analysis_optimum *out) {
  double u[SCAN_POINTS], v[SCAN_POINTS];
  int best = 0;
  for (int i = 0; i < SCAN_POINTS; i++) {
    u[i] = log(lo) + (log(hi) - log(lo)) * i / (SCAN_POINTS - 1);
    v[i] = log_mdm_of_log_l(u[i], c);
    if (v[i] < v[best]) best = i;
  }
  out->L = out->mdm = GR_NAN;
  out->at_bound = 0;
  out->why = ANALYSIS_WHY_FAILED;
  if (c->status != GSL_SUCCESS) return c->status;
  if (!isfinite(v[best])) { /* infinite everywhere: nothing to refine */
    out->why = ANALYSIS_WHY_UNDETECTABLE;
    out->mdm = HUGE_VAL;
    return GSL_SUCCESS;
  }
  double umin = u[best];
  /* the bracket (lower, minimum, upper) with its values */
  double bu[3] = {u[best > 0 ? best - 1 : 0], u[best], 0.0};
  double bv[3] = {v[best > 0 ? best - 1 : 0], v[best], 0.0};
  if (best < SCAN_POINTS - 1) {
    bu[2] = u[best + 1];
    bv[2] = v[best + 1];
  }
  if (best == 0 || best == SCAN_POINTS - 1) {
    /* the minimum may still lie inside the last interval: try its middle */
    int in = best == 0 ? 1 : SCAN_POINTS - 2;
    double mid = 0.5 * (u[best] + u[in]), vm = log_mdm_of_log_l(mid, c);
    if (c->status != GSL_SUCCESS) return c->status;
    if (!(vm < v[best])) out->at_bound = best == 0 ? -1 : 1;
    umin = mid;
    int end = best == 0 ? 0 : 2; /* the edge stays one end */
    bu[end] = u[best];
    bv[end] = v[best];
    bu[2 - end] = u[in];
    bv[2 - end] = v[in];
    bu[1] = mid;
    bv[1] = vm;
  }
  if (!out->at_bound) {
    int status = brent_min(c, bu, bv, &umin);
    if (status != GSL_SUCCESS) return status;
  } else {
    umin = u[best];
  }
  int status = mdm_at(c, umin, ANALYSIS_TOL, &out->mdm);
  if (status != GSL_SUCCESS) return status;
  out->L = c->p.L12;
  out->why = NULL;
  return GSL_SUCCESS;
}

int analysis_optimal_separation_with(const engine_formation *f,
                                     const georeport_params *p, double lo,
                                     double hi, const engine_bound *b,
                                     mdm_rows *rows, analysis_optimum *out) {
  scan_ctx c = {.f = f, .p = *p, .tol = SCAN_TOL, .status = GSL_SUCCESS,
                .order = {NULL, 0, 0}, .rows = rows ? rows : mdm_rows_new(),
                .scaling = 0};
  /* the caller's bound as the first reference: a copy (factor 1) */
  if (b && b->p.L12 == b->p.L23 &&
      engine_bound_rescaled(f, b, &b->p, &c.ref) == GSL_SUCCESS)
    c.scaling = 1;
  int status = optimal_separation(&c, lo, hi, out);
  engine_sort_order_free(&c.order);
  if (!rows) mdm_rows_free(c.rows);
  if (c.scaling > 0) engine_bound_free(&c.ref);
  return status;
}

int analysis_optimal_separation(const engine_formation *f,
                                const georeport_params *p, double lo,
                                double hi, analysis_optimum *out) {
  return analysis_optimal_separation_with(f, p, lo, hi, NULL, NULL, out);
}

/* ln of the eq:req1 integral over the eq:req2 one, as the noise constant
 * (x_T, x_c or a0) takes the value exp(u). */
typedef struct {
  const engine_formation *f;
  georeport_params p;
  int kind;
  double qn;
  int status;
  engine_bound *b; /* the shared bound, when no expression reads the
                      constant; NULL: bind at every trial value */
  mdm_rows *rows;  /* the transfers, shared by every integral here */
} req_ctx;

static double *req_field(georeport_params *p, int kind) {
  if (kind == NOISE_AN) return &p->a0;
  return p->lpn_model == LPN_REQUIREMENT ? &p->xc : &p->xT;
}

static const char *req_name(const georeport_params *p, int kind) {
  if (kind == NOISE_AN) return "a0";
  return p->lpn_model == LPN_REQUIREMENT ? "xc" : "xT";
}

static double log_ratio(double u, void *vctx) {
  req_ctx *c = vctx;
  double I = GR_NAN;
  int status;
  if (c->b) { /* the constant enters through the spectra only */
    *req_field(&c->b->p, c->kind) = exp(u);
    status = mdm_weighted_noise_rows(c->b, c->kind, REQ_TOL, c->rows, &I);
  } else {
    engine_bound b;
    *req_field(&c->p, c->kind) = exp(u);
    status = engine_bind(c->f, &c->p, &b);
    if (status == GSL_SUCCESS) {
      status = mdm_weighted_noise_rows(&b, c->kind, REQ_TOL, c->rows, &I);
      engine_bound_free(&b);
    }
  }
  if (status != GSL_SUCCESS) c->status = status;
  return log(I) - log(c->qn);
}

/* gsl_root_fsolver_set evaluates both ends and refuses (GSL_EINVAL) a
 * bracket without a sign change: checking it here first would evaluate
 * them twice (two of a requirement search's five objectives). */
static int brent_root(gsl_function *fn, double lo, double hi, double *root) {
  gsl_root_fsolver *s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  if (!s) return GSL_ENOMEM;
  int status = gsl_root_fsolver_set(s, fn, lo, hi), it = 0;
  if (status != GSL_SUCCESS) {
    gsl_root_fsolver_free(s);
    return status;
  }
  while (status == GSL_SUCCESS || status == GSL_CONTINUE) {
    if ((status = gsl_root_fsolver_iterate(s)) != GSL_SUCCESS) break;
    status = gsl_root_test_interval(gsl_root_fsolver_x_lower(s),
                                    gsl_root_fsolver_x_upper(s), ROOT_TOL, 0.0);
    if (status != GSL_CONTINUE || ++it >= MAX_ITER) break;
  }
  *root = gsl_root_fsolver_root(s);
  gsl_root_fsolver_free(s);
  return status == GSL_CONTINUE ? GSL_EMAXITER : status;
}

/* Every noise of one kind is linear in its constant (x_T, x_c, a0 scale
 * each of its spectra, and the rule's nodes and tail stop do not depend
 * on the scale), so while the bound is shared log_ratio is u + const to
 * rounding: one step of slope 1 from the centre lands on the root
 * (tests/test_fast_paths.c holds the residual there to 1e-9).  Anything
 * else (a formation reading the constant, a root outside the bracket)
 * goes to Brent. */
static int homogeneous_root(const req_ctx *c, double centre, double here,
                            double *root) {
  double u = centre - here;
  if (!c->b || !isfinite(u) || u < centre - 80.0 || u > centre + 40.0)
    return 0;
  *root = u;
  return 1;
}

/* Brent on log_ratio about the current value; see requirement. */
static double search(req_ctx *c, const char **why, int *status) {
  int kind = c->kind;
  *status = GSL_SUCCESS;
  *why = "not applicable: lpn_model = none, no laser noise to trade";
  if (kind == NOISE_LPN && c->p.lpn_model == LPN_NONE) return GR_NAN;
  double now = *req_field(&c->p, kind);
  double centre = log(now > 0.0 ? now : (kind == NOISE_AN ? 1e-12 : 1e-15));
  *why = "not applicable: no finite quantum noise to match";
  if (!(c->qn > 0.0) || !isfinite(c->qn)) return GR_NAN;
  double here = log_ratio(centre, c);
  *why = kind == NOISE_AN
             ? "not applicable: no accelerometer noise reaches the output"
             : "not applicable: no laser noise reaches the output";
  if (c->status == GSL_SUCCESS && here == -HUGE_VAL) return GR_NAN;
  *why = ANALYSIS_WHY_FAILED;
  gsl_function fn = {log_ratio, c};
  double root;
  *status = c->status;
  if (*status == GSL_SUCCESS && !homogeneous_root(c, centre, here, &root))
    *status = brent_root(&fn, centre - 80.0, centre + 40.0, &root);
  if (*status == GSL_SUCCESS) *status = c->status;
  if (*status != GSL_SUCCESS) return GR_NAN;
  *why = NULL;
  return exp(root);
}

/* The root, or NaN with why (and *status) where the formation has no
 * noise of that kind to trade or the search failed.  The caller's bound
 * serves every trial value unless the formation's own expressions read
 * the constant; its constant is put back after. */
static double requirement(const engine_formation *f, const georeport_params *p,
                          engine_bound *b, mdm_rows *rows, int kind, double qn,
                          const char **why, int *status) {
  req_ctx c = {.f = f, .p = *p, .kind = kind, .qn = qn, .status = GSL_SUCCESS,
               .rows = rows};
  if (!engine_reads_param(f, req_name(p, kind))) c.b = b;
  double saved = *req_field(&b->p, kind);
  double root = search(&c, why, status);
  *req_field(&b->p, kind) = saved;
  return root;
}

/* Both requirements missing, as a failed status leaves them. */
static void requirements_failed(analysis_requirements *out, int status) {
  out->xT = out->a0 = GR_NAN;
  out->xT_why = out->a0_why = ANALYSIS_WHY_FAILED;
  out->xT_status = out->a0_status = status;
}

int analysis_qn_requirements_with(const engine_formation *f,
                                  const georeport_params *p, engine_bound *b,
                                  mdm_rows *rows, analysis_requirements *out) {
  double qn;
  int status = mdm_weighted_noise_rows(b, NOISE_QN, REQ_TOL, rows, &qn);
  requirements_failed(out, status);
  if (status == GSL_SUCCESS) {
    out->xT = requirement(f, p, b, rows, NOISE_LPN, qn, &out->xT_why,
                          &out->xT_status);
    out->a0 = requirement(f, p, b, rows, NOISE_AN, qn, &out->a0_why,
                          &out->a0_status);
  }
  return status;
}

int analysis_qn_requirements(const engine_formation *f,
                             const georeport_params *p,
                             analysis_requirements *out) {
  engine_bound b;
  int status = engine_bind(f, p, &b);
  if (status != GSL_SUCCESS) {
    requirements_failed(out, status);
    return status;
  }
  mdm_rows *rows = mdm_rows_new(); /* NULL: integrate directly */
  status = analysis_qn_requirements_with(f, p, &b, rows, out);
  mdm_rows_free(rows);
  engine_bound_free(&b);
  return status;
}

typedef struct {
  const engine_formation *ref;
  georeport_params p;
  double target;  /* ln MDM of the formation */
  int status;
} equiv_ctx;

static double equiv_residual(double u, void *vctx) {
  equiv_ctx *c = vctx;
  double mdm = GR_NAN;
  c->p.a0 = exp(u);
  int status = analysis_mdm(c->ref, &c->p, 1e-10, &mdm);
  if (status != GSL_SUCCESS) c->status = status;
  return log(mdm) - c->target;
}

int analysis_equivalent_a0(const engine_formation *f,
                           const engine_formation *ref,
                           const georeport_params *p, double *a0) {
  double mdm;
  int status = analysis_mdm(f, p, 1e-10, &mdm);
  if (status != GSL_SUCCESS) return status;
  equiv_ctx c = {ref, *p, log(mdm), GSL_SUCCESS};
  gsl_function fn = {equiv_residual, &c};
  double root;
  status = brent_root(&fn, log(1e-22), log(1e-4), &root);
  if (status == GSL_SUCCESS) status = c.status;
  *a0 = status == GSL_SUCCESS ? exp(root) : GR_NAN;
  return status;
}

/* |s| / sqrt(S_AN + S_QN + S_NG): the SNR density without laser noise. */
static int snr_density(const engine_formation *f, const georeport_params *p,
                       double freq, double *out) {
  engine_bound b;
  engine_point pt;
  int status = engine_bind(f, p, &b);
  if (status != GSL_SUCCESS) return status;
  engine_eval(&b, freq, &pt);
  engine_bound_free(&b);
  *out = pt.signal / sqrt(pt.psd[NOISE_AN] + pt.psd[NOISE_QN] + pt.psd[NOISE_NG]);
  return GSL_SUCCESS;
}

int analysis_snr_ratio(const engine_formation *tdi,
                       const engine_formation *base,
                       const georeport_params *p, double f, double *ratio) {
  double a, b;
  int status = snr_density(tdi, p, f, &a);
  if (status == GSL_SUCCESS) status = snr_density(base, p, f, &b);
  *ratio = status == GSL_SUCCESS ? a / b : GR_NAN;
  return status;
}
