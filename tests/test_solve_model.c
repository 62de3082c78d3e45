/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* solve.h (issue 13): result names parse as --print --json writes them,
 * bad ones say what is wrong; solve_run finds a root that reproduces the
 * target (linear and log parameters), picks the bracket nearest the
 * current value, and says what the range gives when none reaches it. */
#include <gsl/gsl_errno.h>
#include <string.h>

#include "model/solve.h"
#include "testutil.h"

static engine_formation o2;

static void setup(void) {
  char err[200];
  gsl_set_error_handler_off();
  ck_assert_int_eq(engine_compile(formation_builtin_find("O2"), &o2, err, sizeof err), 0);
}

static void teardown(void) { engine_formation_free(&o2); }

START_TEST(test_names) {
  solve_result_name rn;
  char err[256], label[64];
  double target;
  ck_assert_int_eq(solve_parse_name("qn_share(O2)", &rn, err, sizeof err), 0);
  ck_assert_str_eq(rn.q->name, "qn_share");
  ck_assert_str_eq(rn.form, "O2");
  ck_assert_int_eq(rn.q->noise, NOISE_QN);
  ck_assert_int_eq(solve_parse_name("tdi_gain", &rn, err, sizeof err), 0);
  ck_assert_str_eq(rn.form, "");
  ck_assert_int_eq(solve_parse_goal("mdm_kg(T3)=0.3 Gt", &rn, &target, err, sizeof err), 0);
  ck_assert(target == 3e11);
  solve_result_label(&rn, label, sizeof label);
  ck_assert_str_eq(label, "mdm_kg(T3)");
  ck_assert_int_eq(solve_parse_name("mdm_kgg(T3)", &rn, err, sizeof err), -1);
  ck_assert_msg(strstr(err, "did you mean mdm_kg?") != NULL, "%s", err);
  ck_assert_int_eq(solve_parse_name("snr", &rn, err, sizeof err), -1);
  ck_assert_msg(strstr(err, "needs a formation") != NULL, "%s", err);
  ck_assert_int_eq(solve_parse_name("tdi_gain(O2)", &rn, err, sizeof err), -1);
  ck_assert_int_eq(solve_parse_name("snr(O2", &rn, err, sizeof err), -1);
  ck_assert_int_eq(solve_parse_goal("snr(O2)", &rn, &target, err, sizeof err), -1);
  ck_assert_int_eq(solve_parse_goal("snr(O2)=x", &rn, &target, err, sizeof err), -1);
  for (size_t i = 0; i < solve_quantity_count(); i++) /* unique names */
    for (size_t j = 0; j < i; j++)
      ck_assert_str_ne(solve_quantity_at(i)->name, solve_quantity_at(j)->name);
}
END_TEST

/* SNR of O2 by a0 (log) and by squeezing_db (linear, no effect on O2:
 * unreachable, flat range reported) */
START_TEST(test_solve_snr) {
  georeport_params p;
  registry_defaults(&p);
  solve_result_name rn;
  char err[256];
  ck_assert_int_eq(solve_parse_name("snr(O2)", &rn, err, sizeof err), 0);
  solve_outcome so;
  ck_assert_int_eq(solve_run(&rn, 1000.0, registry_find("a0"), &p, &o2, 1, NULL, &so), 0);
  ck_assert_rel(so.achieved, 1000.0, 1e-9);
  georeport_params q = p;
  q.a0 = so.value;
  static results_set r;
  ck_assert_int_eq(results_compute(&q, &o2, 1, 0, &r), 0);
  ck_assert_rel(r.f[0].snr, 1000.0, 1e-9);
  ck_assert_int_eq(solve_run(&rn, 1000.0, registry_find("squeezing_db"), &p, &o2, 1, NULL, &so),
                   GSL_EDOM);
  ck_assert_rel(so.min, so.max, 1e-12); /* O2 has no squeezed light */
  ck_assert(so.lo == 0.0 && so.hi == 30.0);
  ck_assert_int_eq(solve_run(&rn, 1e30, registry_find("a0"), &p, &o2, 1, NULL, &so), GSL_EDOM);
  ck_assert(so.max < 1e30 && so.max > so.min);
  ck_assert_int_eq(solve_run(&rn, 1000.0, registry_find("lpn_model"), &p, &o2, 1, NULL, &so),
                   GSL_EINVAL);
}
END_TEST

/* MDM against L is U-shaped: two separations give the same MDM; the one
 * nearer the current L is found. */
START_TEST(test_nearest_bracket) {
  georeport_params p;
  registry_defaults(&p);
  static results_set r;
  ck_assert_int_eq(results_compute(&p, &o2, 1, RESULTS_OPTIMUM, &r), 0);
  double target = 2.0 * r.f[0].optimum.mdm, lopt = r.f[0].optimum.L;
  solve_result_name rn;
  char err[256];
  ck_assert_int_eq(solve_parse_name("mdm_kg(O2)", &rn, err, sizeof err), 0);
  solve_outcome lo, hi;
  p.L12 = p.L23 = lopt / 100.0;
  ck_assert_int_eq(solve_run(&rn, target, registry_find("L"), &p, &o2, 1, NULL, &lo), 0);
  p.L12 = p.L23 = lopt * 100.0;
  ck_assert_int_eq(solve_run(&rn, target, registry_find("L"), &p, &o2, 1, NULL, &hi), 0);
  ck_assert(lo.value < lopt && hi.value > lopt);
  ck_assert_rel(lo.achieved, target, 1e-8);
  ck_assert_rel(hi.achieved, target, 1e-8);
}
END_TEST

int main(void) {
  Suite *s = suite_create("solve");
  TCase *tc = tcase_create("solve");
  tcase_add_checked_fixture(tc, setup, teardown);
  tcase_set_timeout(tc, 60);
  tcase_add_test(tc, test_names);
  tcase_add_test(tc, test_solve_snr);
  tcase_add_test(tc, test_nearest_bracket);
  suite_add_tcase(s, tc);
  return testutil_run(s);
}
