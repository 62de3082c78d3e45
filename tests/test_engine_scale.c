/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Issue 13: a bound at another separation by rescaling
 * (engine_bound_rescaled, src/model/engine_scale.c) against binding there.
 * - Every built-in formation is homogeneous: from a bound at 200 km, the
 *   rescaled one at 10 m to 10 000 km is engine_bind's to 1e-12 in every
 *   number (delays, moments, phases, arms, quantum noise, levels), and
 *   its precise MDM equals the bound's to 1e-12, from short arms (the
 *   received power and delta_QN change with L) to long ones.
 * - A constant delay (drift1 = 10 m) is not a multiple of the arms: the
 *   rescaled bound differs, and engine_bound_same says so.
 * - Parameters other than the arms must be the reference's: GSL_EINVAL. */
#include <gsl/gsl_errno.h>
#include <math.h>

#include "config/registry.h"
#include "model/mdm.h"
#include "testutil.h"

static const double L[] = {10.0, 3.3e3, 1e5, 2e5, 8.7e5, 3e6, 1e7};
#define NL (sizeof L / sizeof L[0])

START_TEST(test_builtins_rescale) {
  const formation_def *def = formation_builtin(_i);
  engine_formation f;
  char err[200];
  georeport_params p;
  engine_bound ref;
  ck_assert_int_eq(engine_compile(def, &f, err, sizeof err), 0);
  registry_defaults(&p);
  ck_assert_int_eq(engine_bind(&f, &p, &ref), GSL_SUCCESS);
  for (size_t k = 0; k < NL; k++) {
    georeport_params q = p;
    engine_bound bound, scaled;
    double m1, m2;
    q.L12 = q.L23 = L[k];
    ck_assert_int_eq(engine_bind(&f, &q, &bound), GSL_SUCCESS);
    ck_assert_int_eq(engine_bound_rescaled(&f, &ref, &q, &scaled), GSL_SUCCESS);
    ck_assert_msg(engine_bound_same(&bound, &scaled, 1e-12),
                  "%s at L = %g m: the rescaled bound differs", def->id, L[k]);
    ck_assert_int_eq(mdm_minimum_mass(&bound, 1e-8, &m1), GSL_SUCCESS);
    ck_assert_int_eq(mdm_minimum_mass(&scaled, 1e-8, &m2), GSL_SUCCESS);
    ck_assert_rel(m2, m1, 1e-12);
    engine_bound_free(&bound);
    engine_bound_free(&scaled);
  }
  engine_bound_free(&ref);
  engine_formation_free(&f);
}
END_TEST

START_TEST(test_constant_delay_differs) {
  engine_formation f;
  char err[200];
  georeport_params p, q;
  engine_bound ref, bound, scaled;
  ck_assert_int_eq(engine_compile(formation_builtin_find("T6-DM"), &f, err, sizeof err), 0);
  registry_defaults(&p);
  p.drift1 = 10.0;
  q = p;
  q.L12 = q.L23 = 9e5;
  ck_assert_int_eq(engine_bind(&f, &p, &ref), GSL_SUCCESS);
  ck_assert_int_eq(engine_bind(&f, &q, &bound), GSL_SUCCESS);
  ck_assert_int_eq(engine_bound_rescaled(&f, &ref, &q, &scaled), GSL_SUCCESS);
  ck_assert_int_eq(engine_bound_same(&bound, &scaled, 1e-12), 0);
  ck_assert_int_eq(engine_bound_same(&bound, &bound, 0.0), 1);
  engine_bound_free(&scaled);
  q.a0 *= 2.0; /* not only the arms */
  ck_assert_int_eq(engine_bound_rescaled(&f, &ref, &q, &scaled), GSL_EINVAL);
  q = p;
  q.L12 = 2.0 * p.L12; /* the arms by different factors */
  ck_assert_int_eq(engine_bound_rescaled(&f, &ref, &q, &scaled), GSL_EINVAL);
  engine_bound_free(&bound);
  engine_bound_free(&ref);
  engine_formation_free(&f);
}
END_TEST

int main(void) {
  Suite *s = suite_create("engine_scale");
  TCase *tc = tcase_create("scale");
  tcase_set_timeout(tc, 120);
  tcase_add_loop_test(tc, test_builtins_rescale, 0, formation_builtin_count());
  tcase_add_test(tc, test_constant_delay_differs);
  suite_add_tcase(s, tc);
  return testutil_run(s);
}
