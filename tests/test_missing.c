/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Issue 9: inputs that took minutes answer fast and say how good the
 * answer is; a missing or infinite figure says why.
 *  - the windowed rule (many oscillations) against a brute-force integral:
 *    the error is within the accuracy it reports (floor ANALYSIS_TOL);
 *  - fmax above the K0 cutoff integrates exactly what the cutoff does;
 *  - the off-centre aperture series stops early without changing a digit,
 *    and a beam that misses gives 0, fast;
 *  - results: an infinite MDM with the reason, "not applicable" apart
 *    from "failed", more than RESULTS_MAX_FORMATIONS refused. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_sf_gamma.h>
#include <math.h>
#include <string.h>

#include "model/engine.h"
#include "model/mdm.h"
#include "model/optics.h"
#include "config/registry.h"
#include "model/results.h"
#include "testutil.h"

static const engine_bound *brute_b;

static double brute_fn(double u, void *unused) {
  (void)unused;
  engine_point pt;
  double f = exp(u), t = engine_eval(brute_b, f, &pt);
  if (pt.signal == 0.0) return 0.0;
  double s = pt.signal / brute_b->p.M;
  return f * s * s / t;
}

/* 32 Gauss-Legendre points on every quarter oscillation: no shortcut. */
static double brute_integral(const engine_bound *b) {
  gsl_integration_glfixed_table *t = gsl_integration_glfixed_table_alloc(32);
  gsl_function fn = {brute_fn, NULL};
  double top = mdm_band_top(&b->p), P = 1.0 / b->longest_delay, sum = 0.0;
  double lo = log(b->p.fmin), mid = log(fmin(P / 8, top)), a = exp(mid);
  brute_b = b;
  for (int i = 0; i < 400; i++)
    sum += gsl_integration_glfixed(&fn, lo + (mid - lo) * i / 400,
                                   lo + (mid - lo) * (i + 1) / 400, t);
  int m = (int)ceil((top - a) / (P / 4));
  double h = (top - a) / m;
  for (int i = 0; i < m; i++)
    sum += gsl_integration_glfixed(&fn, log(a + i * h), log(a + (i + 1) * h), t);
  gsl_integration_glfixed_table_free(t);
  return sum;
}

static void bind(const char *id, const georeport_params *p,
                 engine_formation *f, engine_bound *b) {
  char err[256];
  ck_assert_int_eq(engine_compile(formation_builtin_find(id), f, err, sizeof err), 0);
  ck_assert_int_eq(engine_bind(f, p, b), 0);
}

static void set(georeport_params *p, const char *assignment) {
  char err[256];
  ck_assert_msg(registry_apply_override(p, assignment, err, sizeof err) == 0, "%s", err);
}

/* h = 1 km, L = 3000 km: 43 000 oscillations, the windowed rule. */
START_TEST(test_windowed_rule) {
  static const char *const ids[] = {"O2", "T3", "T3-DM"};
  georeport_params p;
  registry_defaults(&p);
  set(&p, "h=1 km");
  set(&p, "L=3000 km");
  engine_formation f;
  engine_bound b;
  bind(ids[_i], &p, &f, &b);
  double I, rel_err, ref = brute_integral(&b);
  ck_assert_int_eq(mdm_integral_acc(&b, ANALYSIS_TOL, &I, &rel_err), 0);
  ck_assert_msg(fabs(I - ref) <= fmax(rel_err, ANALYSIS_TOL) * ref,
                "%s: %.10g vs brute force %.10g, rel. error %.3g, reported %.3g",
                ids[_i], I, ref, fabs(I - ref) / ref, rel_err);
  ck_assert(rel_err < 1e-4);
  engine_bound_free(&b);
  engine_formation_free(&f);
}
END_TEST

/* fmax = 1 kHz: the band stops at the K0 cutoff, as with fmax = 0. */
START_TEST(test_band_cap) {
  georeport_params p, q;
  registry_defaults(&p);
  q = p;
  set(&q, "fmax=1 kHz");
  engine_formation f, g;
  engine_bound b, c;
  bind("T3", &p, &f, &b);
  bind("T3", &q, &g, &c);
  double a, z;
  ck_assert_int_eq(mdm_minimum_mass(&b, ANALYSIS_TOL, &a), 0);
  ck_assert_int_eq(mdm_minimum_mass(&c, ANALYSIS_TOL, &z), 0);
  ck_assert_rel(z, a, 1e-14);
  ck_assert_rel(mdm_band_top(&q), mdm_band_top(&p), 1e-15);
  engine_bound_free(&b);
  engine_bound_free(&c);
  engine_formation_free(&f);
  engine_formation_free(&g);
}
END_TEST

/* The printed series summed over the whole Poisson mass, as before. */
static double full_series(double a, double w, double d) {
  double x = 2 * a * a / (w * w), y = 2 * d * d / (w * w), sum = 0.0, mass = 0.0;
  unsigned kmax = (unsigned)(y + 12.0 * sqrt(y) + 40.0);
  for (unsigned k = 0; k <= kmax; k++) {
    double pk = gsl_ran_poisson_pdf(k, y);
    mass += pk;
    if (pk > 0.0) sum += pk * gsl_sf_gamma_inc_P(k + 1.0, x);
    if (k > y && 1.0 - mass < 1e-17) break;
  }
  return sum;
}

START_TEST(test_offset_series) {
  static const double cases[][3] = {/* a, w, d [m] */
                                    {0.05, 27.0, 0.0027}, {0.05, 27.0, 20.0},
                                    {0.05, 0.1, 0.2},     {1.0, 0.5, 3.0},
                                    {0.25, 27.0, 2700.0}, {5.0, 1.0, 0.5}};
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    double a = cases[i][0], w = cases[i][1], d = cases[i][2];
    ck_assert_rel(optics_transmission_offset(a, w, d), full_series(a, w, d), 1e-15);
  }
  /* 100 mrad at 200 km: y = 1e6, no light (the full series takes 1e6 terms) */
  ck_assert(optics_transmission_offset(0.05, 27.0, 2.0e4) == 0.0);
}
END_TEST

static const results_formation *row(const results_set *r, const char *id) {
  for (int i = 0; i < r->n; i++)
    if (strcmp(r->f[i].id, id) == 0) return &r->f[i];
  ck_abort_msg("no row %s", id);
  return NULL;
}

START_TEST(test_reasons) {
  static results_set r;
  georeport_params p;
  registry_defaults(&p);
  ck_assert_int_eq(results_compute(&p, NULL, 0, RESULTS_ALL, &r), 0);
  const results_formation *o2 = row(&r, "O2"), *dm = row(&r, "T3-DM");
  ck_assert_ptr_null(o2->mdm_why);
  ck_assert_ptr_null(o2->optimum.why);
  ck_assert_ptr_null(o2->req.xT_why);
  ck_assert_ptr_null(o2->req.a0_why);
  ck_assert(isnan(dm->req.a0));
  ck_assert_int_eq(dm->req.a0_status, GSL_SUCCESS);
  ck_assert_str_eq(dm->req.a0_why,
                   "not applicable: no accelerometer noise reaches the output");
  set(&p, "lpn_model=none");
  ck_assert_int_eq(results_compute(&p, NULL, 0, RESULTS_ALL, &r), 0);
  ck_assert(isnan(row(&r, "O2")->req.xT));
  ck_assert_ptr_nonnull(strstr(row(&r, "O2")->req.xT_why, "lpn_model = none"));
  set(&p, "lpn_model=thermal");
  set(&p, "pointing=100 mrad"); /* the beam misses: no light, no MDM */
  ck_assert_int_eq(results_compute(&p, NULL, 0, RESULTS_ALL, &r), 0);
  o2 = row(&r, "O2");
  ck_assert_int_eq(o2->status, GSL_SUCCESS);
  ck_assert(isinf(o2->mdm) && o2->mdm > 0 && o2->snr == 0.0);
  ck_assert_ptr_nonnull(strstr(o2->mdm_why, "no light received"));
  ck_assert_str_eq(o2->optimum.why, ANALYSIS_WHY_UNDETECTABLE);
  ck_assert_int_eq(o2->dominant, NOISE_QN);
  ck_assert(r.link_coherent.received_power == 0.0);
}
END_TEST

START_TEST(test_too_many_formations) {
  static results_set r;
  static engine_formation forms[RESULTS_MAX_FORMATIONS + 1];
  georeport_params p;
  registry_defaults(&p);
  ck_assert_int_eq(results_compute(&p, forms, RESULTS_MAX_FORMATIONS + 1,
                                   RESULTS_ALL, &r), GSL_EBADLEN);
  ck_assert_int_eq(r.n, 0);
}
END_TEST

static Suite *missing_suite(void) {
  Suite *s = suite_create("missing");
  TCase *tc = tcase_create("issue9");
  tcase_set_timeout(tc, 120);
  tcase_add_loop_test(tc, test_windowed_rule, 0, 3);
  tcase_add_test(tc, test_band_cap);
  tcase_add_test(tc, test_offset_series);
  tcase_add_test(tc, test_reasons);
  tcase_add_test(tc, test_too_many_formations);
  suite_add_tcase(s, tc);
  return s;
}

int main(void) {
  gsl_set_error_handler_off();
  return testutil_run(missing_suite());
}
