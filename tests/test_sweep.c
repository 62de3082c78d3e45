/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Sweeps: the parallel run equals the point-by-point evaluation, and the
 * paper's trends hold along the sweeps (fig4new, fig5new). */
#include <gsl/gsl_errno.h>
#include <string.h>

#include "model/analysis.h"
#include "model/optics.h"
#include "config/registry.h"
#include "model/sweep.h"
#include "testutil.h"
#include "../src/model/optimum_cache.h"

#define NPTS 7

static engine_formation o2, t3;

static void setup(void) {
  char err[200];
  gsl_set_error_handler_off();
  ck_assert_int_eq(engine_compile(formation_builtin_find("O2"), &o2, err, sizeof err), 0);
  ck_assert_int_eq(engine_compile(formation_builtin_find("T3"), &t3, err, sizeof err), 0);
}

static void teardown(void) {
  engine_formation_free(&o2);
  engine_formation_free(&t3);
}

/* a0 from 1e-10 down by one decade per point */
static void a0_series(georeport_params *ps) {
  for (int i = 0; i < NPTS; i++) {
    registry_defaults(&ps[i]);
    ps[i].a0 = 1e-10 * pow(10.0, -i);
  }
}

START_TEST(test_names) {
  for (int q = 0; q < QUANTITY_COUNT; q++) {
    ck_assert_ptr_nonnull(sweep_quantity_name(q));
    ck_assert_int_eq(sweep_quantity_find(sweep_quantity_name(q)), q);
    ck_assert_ptr_nonnull(sweep_quantity_unit(q));
  }
  ck_assert_int_eq(sweep_quantity_find("no-such"), -1);
  ck_assert_ptr_null(sweep_quantity_name(QUANTITY_COUNT));
}
END_TEST

/* Threads change nothing: every point equals its own evaluation exactly. */
START_TEST(test_run_equals_points) {
  georeport_params ps[NPTS];
  double par[NPTS], one;
  a0_series(ps);
  sweep_spec s = {.quantity = QUANTITY_TDI_GAIN, .f = &t3, .ref = &o2};
  ck_assert_int_eq(sweep_run(&s, ps, NPTS, 2, par, NULL, NULL), GSL_SUCCESS);
  for (int i = 0; i < NPTS; i++) {
    ck_assert_int_eq(sweep_point(&s, &ps[i], &one), GSL_SUCCESS);
    ck_assert_rel(par[i], one, 0.0);
  }
}
END_TEST

/* MDM_sat_height sweeps mdm_opt and l_opt over the same points: each
 * optimum is searched once.  The first sweep stores every search, equal
 * to a fresh one; the second answers from the store (a planted entry
 * comes back as planted, which a second search would not give). */
START_TEST(test_optimum_searched_once) {
  georeport_params ps[NPTS];
  double mdm[3], L[2];
  a0_series(ps);
  sweep_spec s = {.quantity = QUANTITY_MDM_OPT, .f = &o2, .lmax = 3e6};
  ck_assert_int_eq(sweep_run(&s, ps, 3, 2, mdm, NULL, NULL), GSL_SUCCESS);
  for (int i = 0; i < 3; i++) {
    analysis_optimum o, fresh;
    int status = -1;
    ck_assert(optimum_cache_find(o2.optima, &ps[i], ANALYSIS_L_MIN, 3e6, &o, &status));
    ck_assert_int_eq(status, GSL_SUCCESS);
    ck_assert_int_eq(analysis_optimal_separation(&o2, &ps[i], ANALYSIS_L_MIN, 3e6, &fresh),
                     GSL_SUCCESS);
    ck_assert_rel(o.mdm, fresh.mdm, 0.0);
    ck_assert_rel(o.L, fresh.L, 0.0);
    ck_assert_rel(mdm[i], fresh.mdm, 0.0);
  }
  analysis_optimum planted = {.L = 1234.5, .mdm = 6.5e10};
  georeport_params q = ps[0];
  q.h = 321e3;
  optimum_cache_add(o2.optima, &q, ANALYSIS_L_MIN, 3e6, &planted, GSL_SUCCESS);
  s.quantity = QUANTITY_L_OPT;
  ck_assert_int_eq(sweep_point(&s, &q, &L[0]), GSL_SUCCESS);
  ck_assert_rel(L[0], 1234.5, 0.0);
  s.lmax = 0.0; /* another range is another search */
  ck_assert_int_eq(sweep_point(&s, &q, &L[1]), GSL_SUCCESS);
  ck_assert(L[1] != 1234.5);
}
END_TEST

/* fig4new: the TDI gain grows as a0 falls, and the non-destructive gain
 * is the plain one floored at 1. */
START_TEST(test_tdi_gain_trend) {
  georeport_params ps[NPTS];
  double g[NPTS], gnd[NPTS];
  a0_series(ps);
  sweep_spec s = {.quantity = QUANTITY_TDI_GAIN, .f = &t3, .ref = &o2};
  sweep_spec snd = s;
  snd.quantity = QUANTITY_TDI_GAIN_ND;
  ck_assert_int_eq(sweep_run(&s, ps, NPTS, 0, g, NULL, NULL), GSL_SUCCESS);
  ck_assert_int_eq(sweep_run(&snd, ps, NPTS, 0, gnd, NULL, NULL), GSL_SUCCESS);
  for (int i = 0; i < NPTS; i++) {
    ck_assert_rel(gnd[i], g[i] > 1.0 ? g[i] : 1.0, 1e-15);
    if (i > 0) ck_assert(g[i] > g[i - 1]);
  }
  ck_assert(g[0] < 1.0); /* a0 = 1e-10: TDI alone loses */
  ck_assert(g[2] > 1.0);   /* a0 = 1e-12: it wins a little */
  ck_assert(g[5] > 300.0); /* a0 = 1e-15: by orders of magnitude */
}
END_TEST

/* fig5new: from a0 = 1e-12 to 1e-15 TDI improves the optimal MDM by
 * nearly three orders of magnitude (to "almost 1e6 kg"), O2 hardly. */
START_TEST(test_three_orders) {
  georeport_params ps[2];
  double t[2], o[2];
  registry_defaults(&ps[0]);
  registry_defaults(&ps[1]);
  ps[0].a0 = 1e-12;
  ps[1].a0 = 1e-15;
  sweep_spec st = {.quantity = QUANTITY_MDM_OPT, .f = &t3};
  sweep_spec so = {.quantity = QUANTITY_MDM_OPT, .f = &o2};
  ck_assert_int_eq(sweep_run(&st, ps, 2, 0, t, NULL, NULL), GSL_SUCCESS);
  ck_assert_int_eq(sweep_run(&so, ps, 2, 0, o, NULL, NULL), GSL_SUCCESS);
  ck_assert(t[0] / t[1] > 500.0 && t[0] / t[1] < 1500.0);
  ck_assert(t[1] > 5e5 && t[1] < 2e6);
  ck_assert(o[0] / o[1] < 5.0);
}
END_TEST

START_TEST(test_optics_quantities) {
  georeport_params p;
  registry_defaults(&p);
  sweep_spec s = {.quantity = QUANTITY_DELTA_QN, .f = &o2};
  double v;
  ck_assert_int_eq(sweep_point(&s, &p, &v), GSL_SUCCESS);
  ck_assert_rel(v, optics_delta_qn(p.L12, 0, &p), 1e-15);
  s.quantity = QUANTITY_RECEIVED_POWER;
  optics_link link;
  optics_link_eval(p.L12, 0, &p, &link);
  ck_assert_int_eq(sweep_point(&s, &p, &v), GSL_SUCCESS);
  ck_assert_rel(v, link.received_power, 1e-15);
}
END_TEST

/* A gain without its reference formation is an error, not a number. */
START_TEST(test_missing_reference) {
  georeport_params p;
  registry_defaults(&p);
  sweep_spec s = {.quantity = QUANTITY_TDI_GAIN, .f = &t3};
  double v;
  ck_assert_int_ne(sweep_point(&s, &p, &v), GSL_SUCCESS);
  ck_assert(isnan(v));
}
END_TEST

static void progress(size_t done, size_t total, void *ctx) {
  size_t *last = ctx;
  ck_assert(done <= total);
  ck_assert(done >= *last);
  *last = done;
}

START_TEST(test_progress) {
  georeport_params ps[NPTS];
  double v[NPTS];
  size_t last = 0;
  a0_series(ps);
  sweep_spec s = {.quantity = QUANTITY_MDM, .f = &o2};
  ck_assert_int_eq(sweep_run(&s, ps, NPTS, 2, v, progress, &last), GSL_SUCCESS);
  ck_assert_uint_eq(last, NPTS);
}
END_TEST

int main(void) {
  Suite *s = suite_create("sweep");
  TCase *tc = tcase_create("sweep");
  tcase_add_checked_fixture(tc, setup, teardown);
  tcase_set_timeout(tc, 60);
  tcase_add_test(tc, test_names);
  tcase_add_test(tc, test_run_equals_points);
  tcase_add_test(tc, test_optimum_searched_once);
  tcase_add_test(tc, test_tdi_gain_trend);
  tcase_add_test(tc, test_three_orders);
  tcase_add_test(tc, test_optics_quantities);
  tcase_add_test(tc, test_missing_reference);
  tcase_add_test(tc, test_progress);
  suite_add_tcase(s, tc);
  return testutil_run(s);
}
