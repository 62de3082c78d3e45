/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Issue 13: the adaptive 15-point Kronrod driver of the MDM integrals
 * (src/model/mdm_adapt.c) against closed forms.
 * - The MDM integrand's shape in u = ln f: a power rise e^(6u) cut off by
 *   a double exponential, int e^(6u) exp(-e^u) du = Gamma(6) = 120, to
 *   the requested 1e-8 and 1e-12, from one interval and from several.
 * - A narrow peak inside one wide interval, which a first pass of 15
 *   points misses: the bisection must find it (2e-3 wide Lorentzian).
 * - The error bars are honest: the result is within them.
 * - The tail stop leaves out only what it may (< 1e-12 of the sum).
 * - Widening in a slowly decaying oscillating tail keeps the goal and
 *   spends fewer evaluations than one piece per oscillation.
 * - A piece budget too small gives GSL_EMAXITER with the best value. */
#include <gsl/gsl_errno.h>
#include <math.h>

#include "model/mdm_adapt.h"
#include "testutil.h"

static long calls;

static double gamma6(double u, void *p) {
  (void)p;
  calls++;
  return exp(6.0 * u - exp(u));
}

/* pi/w arctan-normalised: int over [-1, 1] of w / (x^2 + w^2). */
static double lorentz(double x, void *p) {
  double w = *(const double *)p;
  calls++;
  return w / ((x - 0.3) * (x - 0.3) + w * w);
}

static double lorentz_exact(double w) {
  return atan((1.0 - 0.3) / w) + atan((1.0 + 0.3) / w);
}

START_TEST(test_gamma_one_interval) {
  gsl_function fn = {gamma6, NULL};
  double u[] = {-30.0, 5.0};
  const double tols[] = {1e-8, 1e-12};
  for (int k = 0; k < 2; k++) {
    mdm_adapt_goal g = {tols[k], 2000, HUGE_VAL, 0.0, 0.0};
    mdm_adapt_result r;
    ck_assert_int_eq(mdm_adapt(&fn, u, 2, &g, &r), GSL_SUCCESS);
    /* -30 cuts off e^-180 of the sum, nothing at these tolerances */
    ck_assert_rel(r.value, 120.0, tols[k]);
    ck_assert(fabs(r.value - 120.0) <= r.err + 1e-13 * 120.0);
    ck_assert(r.err <= tols[k] * fabs(r.value));
  }
}
END_TEST

/* Break points that resolve the shape (the MDM rule's ladder does that
 * for its integrand): every interval passes at the first try, 15 points
 * each, and nothing is bisected. */
START_TEST(test_gamma_ladder_first_pass) {
  gsl_function fn = {gamma6, NULL};
  double u[] = {-30.0, -4.0, -2.0, -1.0, 0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 5.0};
  int n = (int)(sizeof u / sizeof u[0]);
  mdm_adapt_goal g = {1e-8, 2000, HUGE_VAL, 0.0, 0.0};
  mdm_adapt_result r;
  calls = 0;
  ck_assert_int_eq(mdm_adapt(&fn, u, n, &g, &r), GSL_SUCCESS);
  ck_assert_rel(r.value, 120.0, 1e-8);
  ck_assert_int_eq(r.pieces, n - 1);
  ck_assert_int_eq(calls, 15 * (n - 1));
}
END_TEST

START_TEST(test_hidden_peak) {
  double w = 2e-3;
  gsl_function fn = {lorentz, &w};
  double u[] = {-1.0, 1.0};
  mdm_adapt_goal g = {1e-8, 2000, HUGE_VAL, 0.0, 0.0};
  mdm_adapt_result r;
  ck_assert_int_eq(mdm_adapt(&fn, u, 2, &g, &r), GSL_SUCCESS);
  ck_assert_rel(r.value, lorentz_exact(w), 1e-8);
  ck_assert(r.pieces > 8); /* it did bisect towards the peak */
}
END_TEST

/* Above tail_from, an interval under tail_rel of the sum ends
 * the first pass; what it leaves is below that, relative. */
START_TEST(test_tail_stop) {
  gsl_function fn = {gamma6, NULL};
  double u[40];
  int n = 0;
  for (double x = -10.0; x <= 9.5; x += 0.5) u[n++] = x;
  mdm_adapt_goal g = {1e-10, 2000, log(20.0), 1e-12, 0.0};
  mdm_adapt_result r;
  ck_assert_int_eq(mdm_adapt(&fn, u, n, &g, &r), GSL_SUCCESS);
  ck_assert_int_lt(r.stop, n - 1); /* it stopped short of the top */
  ck_assert_rel(r.value, 120.0, 1e-10);
  ck_assert(u[r.stop] > log(20.0));
}
END_TEST

/* e^(-a u) (1 + sin(2 pi u) / 2) on [0, U], one break point per period:
 * the shape of TDI-alpha's tail at 10 000 km (e^-0.2 to e^-0.3 per
 * oscillation). */
static double wavy(double u, void *p) {
  (void)p;
  calls++;
  return exp(-0.3 * u) * (1.0 + 0.5 * sin(2.0 * M_PI * u));
}

static double wavy_exact(double U) {
  double a = 0.3, b = 2.0 * M_PI;
  return (1.0 - exp(-a * U)) / a +
         0.5 * (b - exp(-a * U) * (a * sin(b * U) + b * cos(b * U))) / (a * a + b * b);
}

START_TEST(test_tail_widening) {
  gsl_function fn = {wavy, NULL};
  double u[201];
  for (int k = 0; k <= 200; k++) u[k] = k;
  mdm_adapt_goal plain = {1e-10, 2000, 1.0, 1e-14, 0.0};
  mdm_adapt_goal wide = plain;
  wide.widen_rel = 1e-2 * plain.rel_tol;
  mdm_adapt_result r0, r1;
  calls = 0;
  ck_assert_int_eq(mdm_adapt(&fn, u, 201, &plain, &r0), GSL_SUCCESS);
  long c0 = calls;
  calls = 0;
  ck_assert_int_eq(mdm_adapt(&fn, u, 201, &wide, &r1), GSL_SUCCESS);
  ck_assert_rel(r0.value, wavy_exact(200.0), 1e-10);
  ck_assert_rel(r1.value, wavy_exact(200.0), 1e-10);
  ck_assert(r1.err <= 1e-10 * r1.value);
  /* one piece per period from 1e-12 of the sum down to 1e-14: 15 periods
   * at e^-0.3 each, where the widened pass takes four pieces */
  ck_assert_msg(calls < c0 - 100, "widened %ld evaluations, plain %ld", calls, c0);
  ck_assert(u[r1.stop] > u[r0.stop] - 1.0);
}
END_TEST

START_TEST(test_budget_exhausted) {
  double w = 1e-6;
  gsl_function fn = {lorentz, &w};
  double u[] = {-1.0, 1.0};
  mdm_adapt_goal g = {1e-10, 4, HUGE_VAL, 0.0, 0.0};
  mdm_adapt_result r;
  ck_assert_int_eq(mdm_adapt(&fn, u, 2, &g, &r), GSL_EMAXITER);
  ck_assert_int_eq(r.pieces, 4);
  ck_assert(isfinite(r.value) && r.err > 1e-10 * fabs(r.value));
}
END_TEST

int main(void) {
  Suite *s = suite_create("mdm_adapt");
  TCase *tc = tcase_create("closed_forms");
  tcase_add_test(tc, test_gamma_one_interval);
  tcase_add_test(tc, test_gamma_ladder_first_pass);
  tcase_add_test(tc, test_hidden_peak);
  tcase_add_test(tc, test_tail_stop);
  tcase_add_test(tc, test_tail_widening);
  tcase_add_test(tc, test_budget_exhausted);
  suite_add_tcase(s, tc);
  return testutil_run(s);
}
