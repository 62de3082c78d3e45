/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Issue 13 (speed): the short cuts of the result set keep its numbers.
 * - A quantum-noise requirement found in one step of slope 1 (analysis.c,
 *   homogeneous_root) solves eq:req1 = eq:req2: the weighted noise at the
 *   root equals the quantum one to 1e-9 (the root is good to 1e-10 in ln).
 * - The scans' quick rule, which stops in the K0 tail at 1e-8 of the sum,
 *   stays within 1e-7 of the same rule on the whole band (it is asked
 *   for 1e-4; the tail falls geometrically, so 3e-8 at most).
 * - The headline's TDI gain is the ratio of the rows' MDMs, bit for bit
 *   the MDMs computed on their own.
 * - A bind that reuses an earlier bind's sort order (the optimum's trial
 *   separations) is bit for bit a fresh bind, also when that order is
 *   stale or garbage.
 * Over formations short and long, at the registry's extremes of the
 * parameters the searches read. */
#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "model/analysis.h"
#include "model/mdm.h"
#include "config/registry.h"
#include "model/results.h"
#include "testutil.h"
#include "../src/model/engine_internal.h"

static const char *const ids[] = {"O2", "T3", "T3-DM", "T6-DM", "TDI-alpha"};
#define NIDS (sizeof ids / sizeof ids[0])

/* The parameters a requirement or a scan depends on most. */
static const char *const walked[] = {"h", "L", "a0", "P0", "aperture", "xT",
                                     "fk", "ng_an", "lpn_model", "an_model",
                                     "tdi_noise", "leftover_lpn"};
#define NWALKED (sizeof walked / sizeof walked[0])

static int set_value(georeport_params *p, const registry_param *r, int k) {
  char why[200];
  double v;
  if (r->kind == PARAM_CHOICE) {
    for (int j = 0; j <= k; j++) /* NULL-terminated: never read past it */
      if (!r->choices[j]) return -1;
    v = k;
  } else {
    if (k > 2) return -1;
    v = k == 0 ? r->min : k == 2 ? r->max : sqrt(r->min * r->max);
    if (r->min <= 0.0) v = k == 1 ? 0.5 * (r->min + r->max) : v;
  }
  return registry_set(p, r, v, why, sizeof why);
}

/* ln(I_kind / I_QN) at the root: eq:req1 over eq:req2. */
static double req_residual(const engine_formation *f, georeport_params p,
                           int kind, double root) {
  engine_bound b;
  double I, qn;
  if (kind == NOISE_AN) p.a0 = root;
  else if (p.lpn_model == LPN_REQUIREMENT) p.xc = root;
  else p.xT = root;
  ck_assert_int_eq(engine_bind(f, &p, &b), GSL_SUCCESS);
  ck_assert_int_eq(mdm_weighted_noise_tol(&b, kind, MDM_QUICK_TOL, &I), GSL_SUCCESS);
  ck_assert_int_eq(mdm_weighted_noise_tol(&b, NOISE_QN, MDM_QUICK_TOL, &qn), GSL_SUCCESS);
  engine_bound_free(&b);
  return log(I / qn);
}

/* 1 when the point was compared, 0 when it cannot be bound (a
 * constraint shared by every path). */
static int check_point(const engine_formation *f, const georeport_params *p,
                       double *worst_req, double *worst_quick) {
  analysis_requirements req;
  if (analysis_qn_requirements(f, p, &req) != GSL_SUCCESS) return 0;
  double roots[2] = {req.xT, req.a0};
  int kinds[2] = {NOISE_LPN, NOISE_AN};
  for (int k = 0; k < 2; k++) {
    if (!isfinite(roots[k])) continue;
    double r = fabs(req_residual(f, *p, kinds[k], roots[k]));
    ck_assert_msg(r <= 1e-9, "%s: %s requirement %g off by %.3g in ln",
                  f->def.id, kinds[k] == NOISE_AN ? "a0" : "laser", roots[k], r);
    if (r > *worst_req) *worst_req = r;
  }
  engine_bound b;
  double cut, full;
  if (engine_bind(f, p, &b) != GSL_SUCCESS) return 0;
  int s1 = mdm_integral(&b, MDM_QUICK_TOL, &cut);
  int s2 = mdm_integral_full_band(&b, MDM_QUICK_TOL, &full);
  engine_bound_free(&b);
  ck_assert_int_eq(s1, s2);
  if (s1 != GSL_SUCCESS || full == 0.0) return 0;
  double rel = fabs(cut / full - 1.0);
  ck_assert_msg(rel <= 1e-7, "%s: quick rule %.12g, on the whole band %.12g (rel %.3g)",
                f->def.id, cut, full, rel);
  if (rel > *worst_quick) *worst_quick = rel;
  return 1;
}

START_TEST(test_requirements_and_scans) {
  engine_formation f;
  char err[200];
  static const double lengths[] = {200e3, 3e6};
  double worst_req = 0.0, worst_quick = 0.0;
  int compared = 0;
  gsl_set_error_handler_off();
  ck_assert_int_eq(engine_compile(formation_builtin_find(ids[_i]), &f, err, sizeof err), 0);
  for (size_t w = 0; w < NWALKED; w++) {
    const registry_param *r = registry_find(walked[w]);
    ck_assert_msg(r != NULL, "no parameter %s", walked[w]);
    for (int k = 0; k < 8; k++)
      for (size_t l = 0; l < sizeof lengths / sizeof lengths[0]; l++) {
        georeport_params p;
        registry_defaults(&p);
        p.L12 = p.L23 = lengths[l];
        if (set_value(&p, r, k) != 0) continue;
        compared += check_point(&f, &p, &worst_req, &worst_quick);
      }
  }
  engine_formation_free(&f);
  printf("%s: %d points, requirements within %.2g in ln, quick rule within %.2g\n",
         ids[_i], compared, worst_req, worst_quick);
  ck_assert_int_gt(compared, 40); /* the walk did walk */
}
END_TEST

START_TEST(test_headline_from_rows) {
  static results_set r;
  georeport_params p;
  registry_defaults(&p);
  ck_assert_int_eq(results_compute(&p, NULL, 0, 0, &r), GSL_SUCCESS);
  double m[2];
  const char *hl[2] = {"O2", "T3"};
  for (int i = 0; i < 2; i++) {
    engine_formation f;
    char err[200];
    ck_assert_int_eq(engine_compile(formation_builtin_find(hl[i]), &f, err, sizeof err), 0);
    ck_assert_int_eq(analysis_mdm(&f, &p, ANALYSIS_TOL, &m[i]), GSL_SUCCESS);
    engine_formation_free(&f);
  }
  ck_assert(r.tdi_gain == m[0] / m[1]);
}
END_TEST

/* Every built-in formation compiled, and freed. */
static engine_formation *compile_builtins(int n) {
  engine_formation *forms = calloc((size_t)n, sizeof *forms);
  char err[200];
  ck_assert_ptr_nonnull(forms);
  for (int i = 0; i < n; i++)
    ck_assert_int_eq(engine_compile(formation_builtin(i), &forms[i], err, sizeof err), 0);
  return forms;
}

static void free_formations(engine_formation *forms, int n) {
  for (int i = 0; i < n; i++) engine_formation_free(&forms[i]);
  free(forms);
}

/* The interactive view's worker adds the searches to the rows it has:
 * the same numbers, bit for bit, as the whole set at once, also where a
 * requirement does not apply (lpn_model = none). */
static void same_row(const results_formation *a, const results_formation *b) {
  const double x[] = {a->mdm, a->snr, a->mdm_ewh, a->optimum.L,
                      a->optimum.mdm, a->req.xT, a->req.a0};
  const double y[] = {b->mdm, b->snr, b->mdm_ewh, b->optimum.L,
                      b->optimum.mdm, b->req.xT, b->req.a0};
  ck_assert_str_eq(a->id, b->id);
  ck_assert_int_eq(a->status, b->status);
  ck_assert(memcmp(x, y, sizeof x) == 0);
  ck_assert(memcmp(a->share, b->share, sizeof a->share) == 0);
  ck_assert_int_eq(a->optimum.at_bound, b->optimum.at_bound);
  ck_assert((a->req.xT_why == NULL) == (b->req.xT_why == NULL));
}

START_TEST(test_searches_added_to_rows) {
  static results_set whole, rows;
  static const char *const sets[] = {NULL, "lpn_model=none"};
  int n = formation_builtin_count();
  engine_formation *forms = compile_builtins(n);
  char err[200];
  for (int k = 0; k < 2; k++) {
    georeport_params p;
    registry_defaults(&p);
    if (sets[k])
      ck_assert_int_eq(registry_apply_override(&p, sets[k], err, sizeof err), 0);
    ck_assert_int_eq(results_compute(&p, forms, n, RESULTS_ALL, &whole), GSL_SUCCESS);
    ck_assert_int_eq(results_compute(&p, forms, n, 0, &rows), GSL_SUCCESS);
    ck_assert_int_eq(results_add_searches(&p, forms, n, RESULTS_ALL, &rows), GSL_SUCCESS);
    for (int i = 0; i < n; i++) same_row(&whole.f[i], &rows.f[i]);
    ck_assert(whole.tdi_gain == rows.tdi_gain);
  }
  ck_assert_int_eq(results_add_searches(NULL, NULL, n, RESULTS_ALL, &rows), GSL_EINVAL);
  free_formations(forms, n);
}
END_TEST

/* rel to 0 means equal (NaN where a requirement does not apply) */
static int near_or_same(double a, double b, double tol) {
  if (isnan(a) || isnan(b)) return isnan(a) && isnan(b);
  return a == b || fabs(a - b) <= tol * fmax(fabs(a), fabs(b));
}

/* The interactive view's worker keeps each formation's transfers from
 * keystroke to keystroke (results_memo): a walk of changes, some that
 * keep them (a0, M, the arms), some that do not (tdi_noise, a drift, a
 * wider band), ending where it began.  Every search's number is the one
 * a fresh results_compute gives, to 1e-9 (the optimum's L: Brent's path
 * may turn on the last bits of an objective) and 1e-12 (its MDM, the
 * requirements); the rows' MDMs and budgets, bit for bit. */
START_TEST(test_searches_with_memo) {
  static results_set fresh, kept;
  static const char *const steps[] = {"a0=2e-10", "a0=4e-10", "M=3e13",
                                      "L12=300e3", "tdi_noise=published",
                                      "drift1=10", "drift1=0", "fmax=0.5",
                                      "a0=1e-10"};
  int n = formation_builtin_count();
  engine_formation *forms = compile_builtins(n);
  char err[200];
  results_memo *memo = results_memo_new(n);
  ck_assert_ptr_nonnull(memo);
  georeport_params p;
  registry_defaults(&p);
  for (size_t k = 0; k <= sizeof steps / sizeof steps[0]; k++) {
    if (k > 0)
      ck_assert_int_eq(registry_apply_override(&p, steps[k - 1], err, sizeof err), 0);
    p.L23 = p.L12;
    ck_assert_int_eq(results_compute(&p, forms, n, RESULTS_ALL, &fresh), GSL_SUCCESS);
    ck_assert_int_eq(results_compute(&p, forms, n, 0, &kept), GSL_SUCCESS);
    ck_assert_int_eq(results_add_searches_memo(&p, forms, n, RESULTS_ALL, &kept, memo),
                     GSL_SUCCESS);
    for (int i = 0; i < n; i++) {
      const results_formation *a = &fresh.f[i], *b = &kept.f[i];
      ck_assert(a->mdm == b->mdm && memcmp(a->share, b->share, sizeof a->share) == 0);
      ck_assert_msg(near_or_same(a->optimum.L, b->optimum.L, 1e-9) &&
                        near_or_same(a->optimum.mdm, b->optimum.mdm, 1e-12) &&
                        near_or_same(a->req.xT, b->req.xT, 1e-12) &&
                        near_or_same(a->req.a0, b->req.a0, 1e-12),
                    "%s after %s: optimum %.17g / %.17g m, %.17g / %.17g kg, "
                    "x_T %.17g / %.17g, a0 %.17g / %.17g", a->id,
                    k ? steps[k - 1] : "nothing", a->optimum.L, b->optimum.L,
                    a->optimum.mdm, b->optimum.mdm, a->req.xT, b->req.xT,
                    a->req.a0, b->req.a0);
      ck_assert_int_eq(a->optimum.at_bound, b->optimum.at_bound);
    }
  }
  ck_assert_int_eq(results_add_searches_memo(&p, forms, n - 1, RESULTS_ALL, &kept, memo),
                   GSL_EINVAL);
  results_memo_free(memo);
  free_formations(forms, n);
}
END_TEST

static void same_transfer(const engine_transfer *a, const engine_transfer *b) {
  size_t n = (size_t)a->nterms * sizeof(double);
  ck_assert_int_eq(a->nterms, b->nterms);
  ck_assert(memcmp(a->coef, b->coef, n) == 0 && memcmp(a->big, b->big, n) == 0 &&
            memcmp(a->small, b->small, n) == 0);
  ck_assert(memcmp(a->mom, b->mom, sizeof a->mom) == 0);
}

static void same_bound(const engine_bound *a, const engine_bound *b) {
  same_transfer(&a->sig, &b->sig);
  ck_assert_int_eq(a->nsrc, b->nsrc);
  for (int i = 0; i < a->nsrc; i++) same_transfer(&a->src[i].h, &b->src[i].h);
}

/* Each list's order reversed, lengths kept (see engine_sort_order). */
static void reverse_lists(engine_sort_order *o) {
  for (int pos = 0; pos < o->n; pos += 1 + o->idx[pos])
    for (int a = pos + 1, b = pos + o->idx[pos]; a < b; a++, b--) {
      int t = o->idx[a];
      o->idx[a] = o->idx[b];
      o->idx[b] = t;
    }
}

START_TEST(test_bind_reuses_order) {
  static const double lengths[] = {200e3, 3e6, 10.0, 3e6, 1e7};
  engine_formation f;
  engine_sort_order order = {NULL, 0, 0};
  char err[200];
  ck_assert_int_eq(engine_compile(formation_builtin_find(ids[_i]), &f, err, sizeof err), 0);
  for (size_t l = 0; l < sizeof lengths / sizeof lengths[0]; l++) {
    georeport_params p;
    engine_bound fresh, reused;
    registry_defaults(&p);
    p.L12 = p.L23 = lengths[l];
    p.pair_sep = l == 2 ? 1e3 : p.pair_sep; /* an order the next must redo */
    if (l == 3) reverse_lists(&order); /* wrong: the bind must notice */
    ck_assert_int_eq(engine_bind(&f, &p, &fresh), GSL_SUCCESS);
    ck_assert_int_eq(engine_bind_ordered(&f, &p, &order, &reused), GSL_SUCCESS);
    same_bound(&fresh, &reused);
    engine_bound_free(&fresh);
    engine_bound_free(&reused);
  }
  engine_sort_order_free(&order);
  engine_formation_free(&f);
}
END_TEST

int main(void) {
  Suite *s = suite_create("fast_paths");
  TCase *tc = tcase_create("fast_paths");
  tcase_set_timeout(tc, 300);
  tcase_add_loop_test(tc, test_requirements_and_scans, 0, NIDS);
  tcase_add_test(tc, test_headline_from_rows);
  tcase_add_test(tc, test_searches_added_to_rows);
  tcase_add_test(tc, test_searches_with_memo);
  tcase_add_loop_test(tc, test_bind_reuses_order, 0, NIDS);
  suite_add_tcase(s, tc);
  return testutil_run(s);
}
