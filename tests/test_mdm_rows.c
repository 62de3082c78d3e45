/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Issue 13: the transfers a search remembers (src/model/mdm_rows.c).
 * - Across a walk of separations (the optimum's scan and refinement) and
 *   of noise constants (the requirements), the quick MDM and weighted
 *   noise integrals with the rows equal those without to 1e-12: the rows
 *   hold the same transfers, from another bound of the same family.
 * - They do serve: each bound of such a walk fits the first.
 * - Rows that keep points (the interactive view's memo) give the precise
 *   rule's integrals to 1e-12 over a walk; others keep none.
 * - A bound that is not the first scaled gets none: a constant delay
 *   (drift1 = 10 m offsets the DM formations' clocks), the noise light
 *   times doubled (tdi_noise = published), another formation. */
#include <gsl/gsl_errno.h>
#include <math.h>

#include "config/registry.h"
#include "model/mdm.h"
#include "model/mdm_rows.h"
#include "testutil.h"

static const char *const ids[] = {"O2", "T3", "T3-DM", "T6-DM", "TDI-alpha"};
#define NIDS (sizeof ids / sizeof ids[0])

static void compile(const char *id, engine_formation *f) {
  char err[200];
  ck_assert_int_eq(engine_compile(formation_builtin_find(id), f, err, sizeof err), 0);
}

/* The quick MDM of f at p, with rows (and whether the bound fitted) and
 * without. */
static void both(const engine_formation *f, const georeport_params *p,
                 mdm_rows *rows, double *with, double *without, int *fit) {
  engine_bound b;
  ck_assert_int_eq(engine_bind(f, p, &b), GSL_SUCCESS);
  *fit = mdm_rows_fit(rows, &b);
  ck_assert_int_eq(mdm_minimum_mass_rows(&b, MDM_QUICK_TOL, rows, with), GSL_SUCCESS);
  ck_assert_int_eq(mdm_minimum_mass(&b, MDM_QUICK_TOL, without), GSL_SUCCESS);
  engine_bound_free(&b);
}

START_TEST(test_separation_walk) {
  /* the scan's decades, then back and forth as Brent goes */
  static const double L[] = {2e5, 1e1, 1e3, 1e5, 1.78e6, 1e7, 9e5,
                             6e5, 9.3e5, 8.69e5, 8.7e5, 3e6, 2e5};
  engine_formation f;
  georeport_params p;
  double worst = 0.0;
  compile(ids[_i], &f);
  registry_defaults(&p);
  mdm_rows *rows = mdm_rows_new();
  ck_assert_ptr_nonnull(rows);
  for (size_t k = 0; k < sizeof L / sizeof L[0]; k++) {
    double with, without;
    int fit;
    p.L12 = p.L23 = L[k];
    both(&f, &p, rows, &with, &without, &fit);
    ck_assert_msg(fit, "%s at L = %g m: a built-in formation scales", ids[_i], L[k]);
    ck_assert_msg(testutil_rel_ok(with, without, 1e-12),
                  "%s at L = %g m: %.15g with the rows, %.15g without", ids[_i],
                  L[k], with, without);
    worst = fmax(worst, fabs(with / without - 1.0));
  }
  printf("%s: rows within %.2g over %zu separations\n", ids[_i], worst,
         sizeof L / sizeof L[0]);
  mdm_rows_free(rows);
  engine_formation_free(&f);
}
END_TEST

/* Rows that keep points (the interactive view's memo): the precise MDM
 * at a walk of separations and noise constants, with them and without,
 * to 1e-12; rows that do not keep points give none. */
START_TEST(test_points_walk) {
  static const double L[] = {8.7e5, 8.71e5, 1e7, 8.7e5, 2e5};
  engine_formation f;
  georeport_params p;
  compile(ids[_i], &f);
  registry_defaults(&p);
  mdm_rows *rows = mdm_rows_new(), *plain = mdm_rows_new();
  ck_assert_ptr_nonnull(rows);
  ck_assert_ptr_nonnull(plain);
  mdm_rows_keep_points(rows);
  for (size_t k = 0; k < sizeof L / sizeof L[0]; k++) {
    engine_bound b;
    double with, without;
    p.L12 = p.L23 = L[k];
    p.a0 = k % 2 ? 2e-10 : 1e-10;
    ck_assert_int_eq(engine_bind(&f, &p, &b), GSL_SUCCESS);
    ck_assert_int_eq(mdm_minimum_mass_rows(&b, 1e-8, rows, &with), GSL_SUCCESS);
    ck_assert_int_eq(mdm_minimum_mass(&b, 1e-8, &without), GSL_SUCCESS);
    ck_assert_msg(testutil_rel_ok(with, without, 1e-12),
                  "%s at L = %g m: %.15g with the points, %.15g without", ids[_i],
                  L[k], with, without);
    ck_assert_int_eq(mdm_rows_fit(plain, &b), 1);
    ck_assert_ptr_null(mdm_rows_point(plain, &b, log(1e-3)));
    engine_bound_free(&b);
  }
  mdm_rows_free(rows);
  mdm_rows_free(plain);
  engine_formation_free(&f);
}
END_TEST

/* Past the caps: 3000 separations, each adding a first panel (it starts
 * at fmin), every fifth and the last thousand a precise MDM's new nodes:
 * the rows start afresh on the way (at 1024 panels twice, at 8192 points
 * twice, counted once by hand) and stay right. */
START_TEST(test_caps) {
  engine_formation f;
  georeport_params p;
  double worst = 0.0;
  compile("T3", &f);
  registry_defaults(&p);
  mdm_rows *rows = mdm_rows_new();
  mdm_rows_keep_points(rows);
  for (int k = 0; k < 3000; k++) {
    engine_bound b;
    double with, without;
    p.L12 = p.L23 = 1e5 * exp(0.0008 * k);
    double tol = k < 2000 && k % 5 ? MDM_QUICK_TOL : 1e-8; /* then points only */
    ck_assert_int_eq(engine_bind(&f, &p, &b), GSL_SUCCESS);
    ck_assert_int_eq(mdm_minimum_mass_rows(&b, tol, rows, &with), GSL_SUCCESS);
    ck_assert_int_eq(mdm_minimum_mass(&b, tol, &without), GSL_SUCCESS);
    ck_assert_msg(testutil_rel_ok(with, without, 1e-12), "L = %g m: %.15g, %.15g",
                  p.L12, with, without);
    worst = fmax(worst, fabs(with / without - 1.0));
    engine_bound_free(&b);
  }
  printf("T3: within %.2g over 3000 separations past the caps\n", worst);
  mdm_rows_free(rows);
  engine_formation_free(&f);
}
END_TEST

/* The requirements' walk: one bound, its noise constants changed. */
START_TEST(test_noise_constant_walk) {
  static const double a0[] = {1e-10, 1e-13, 1e-8, 3e-12};
  engine_formation f;
  georeport_params p;
  engine_bound b;
  compile(ids[_i], &f);
  registry_defaults(&p);
  ck_assert_int_eq(engine_bind(&f, &p, &b), GSL_SUCCESS);
  mdm_rows *rows = mdm_rows_new();
  for (size_t k = 0; k < sizeof a0 / sizeof a0[0]; k++)
    for (int kind = 0; kind < NOISE_COUNT; kind++) {
      double with, without;
      b.p.a0 = a0[k];
      b.p.xT = 1e-12 * a0[k] / 1e-10;
      ck_assert_int_eq(mdm_weighted_noise_rows(&b, kind, MDM_QUICK_TOL, rows, &with),
                       GSL_SUCCESS);
      ck_assert_int_eq(mdm_weighted_noise_tol(&b, kind, MDM_QUICK_TOL, &without),
                       GSL_SUCCESS);
      ck_assert_int_eq(mdm_rows_fit(rows, &b), 1);
      ck_assert_msg(testutil_rel_ok(with, without, 1e-12),
                    "%s %s at a0 = %g: %.15g with the rows, %.15g without",
                    ids[_i], engine_noise_name(kind), a0[k], with, without);
    }
  mdm_rows_free(rows);
  engine_bound_free(&b);
  engine_formation_free(&f);
}
END_TEST

/* The first bound of p at L = 200 km, then one of q at 900 km: does it
 * fit, and is the integral still the direct one? */
static int second_fits(const engine_formation *f, const engine_formation *g,
                       const georeport_params *p, const georeport_params *q) {
  mdm_rows *rows = mdm_rows_new();
  double with, without;
  int fit;
  both(f, p, rows, &with, &without, &fit);
  ck_assert_int_eq(fit, 1);
  georeport_params r = *q;
  r.L12 = r.L23 = 9e5;
  both(g, &r, rows, &with, &without, &fit);
  ck_assert_msg(fit ? testutil_rel_ok(with, without, 1e-12) : with == without,
                "%.17g with the rows (fit %d), %.17g without", with, fit, without);
  mdm_rows_free(rows);
  return fit;
}

START_TEST(test_refused) {
  engine_formation dm, o2;
  georeport_params p, q;
  compile("T6-DM", &dm);
  compile("O2", &o2);
  registry_defaults(&p);
  q = p;
  ck_assert_int_eq(second_fits(&dm, &dm, &p, &q), 1); /* the control */
  p.drift1 = q.drift1 = 10.0; /* D1 = 10 m / v0 whatever L is */
  ck_assert_int_eq(second_fits(&dm, &dm, &p, &q), 0);
  registry_defaults(&p);
  q = p;
  q.tdi_noise = p.tdi_noise == TDI_NOISE_PUBLISHED ? TDI_NOISE_DERIVATION
                                                   : TDI_NOISE_PUBLISHED;
  ck_assert_int_eq(second_fits(&dm, &dm, &p, &q), 0);
  ck_assert_int_eq(second_fits(&dm, &o2, &p, &p), 0);
  engine_formation_free(&dm);
  engine_formation_free(&o2);
}
END_TEST

int main(void) {
  Suite *s = suite_create("mdm_rows");
  TCase *tc = tcase_create("rows");
  tcase_set_timeout(tc, 120);
  tcase_add_loop_test(tc, test_separation_walk, 0, NIDS);
  tcase_add_loop_test(tc, test_noise_constant_walk, 0, NIDS);
  tcase_add_loop_test(tc, test_points_walk, 0, NIDS);
  tcase_add_test(tc, test_refused);
  tcase_add_test(tc, test_caps);
  suite_add_tcase(s, tc);
  return testutil_run(s);
}
