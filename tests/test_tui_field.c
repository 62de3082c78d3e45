/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The interactive view's field panel (issue 11) without a terminal: the
 * field results (src/tui/field.c) reproduce field_quick_run for the
 * view's settings, Kaula's rule carries field_summarise's per-degree
 * factors, the cumulative rms is the root-sum-square of rms_l, the
 * baseline of every kind (pinned, another mission, another formation),
 * the memory of quick looks, the worker thread
 * gives what the synchronous path gives and drops stale work, no Love
 * numbers is said; and the keys v and c. */
#include "config.h"

#include <fcntl.h>
#include <math.h>
#include <string.h>
#include <unistd.h>

#include <gsl/gsl_errno.h>

#include "../src/tui/field.h"
#include "../src/tui/state.h"
#include "config/registry.h"
#include "sim3d/sim3d.h"
#include "testutil.h"

#define N TUI_FIELD_DEGREE
#define TOL 1e-12

static engine_formation forms[2]; /* O2, T3 */
static double love[N + 1];
static tui_field fd;

static void setup(void) {
  const char *ids[2] = {"O2", "T3"};
  char err[200];
  for (int i = 0; i < 2; i++)
    ck_assert_int_eq(engine_compile(formation_builtin_find(ids[i]), &forms[i], err,
                                    sizeof err), 0);
  /* the shape of the shipped k'_l; any values do: the panel must pass
   * them on as field_quick_run takes them */
  for (int l = 0; l <= N; l++) love[l] = l < 2 ? 0.0 : -0.6 / l;
}

static void teardown(void) {
  tui_field_free(&fd);
  for (int i = 0; i < 2; i++) engine_formation_free(&forms[i]);
}

/* The view's curves against field_quick_run run here on the same
 * problem (the settings the view uses, read back from fd). */
static void check_against_quick(const tui_field_curves *c, int row,
                                const georeport_params *p) {
  field_problem pb;
  field_result r;
  ck_assert_int_eq(c->status, GSL_SUCCESS);
  ck_assert_int_eq(field_problem_init(&pb, &forms[row], p, &fd.s), 0);
  ck_assert_int_eq(field_quick_run(&pb, love, fd.threshold, &r), 0);
  double cum = 0.0;
  for (int l = 2; l <= N; l++) {
    int i = l - 2;
    cum += r.rms[i] * r.rms[i];
    ck_assert_rel(c->v[2 * TUI_FK_RMS][i], r.rms[i], TOL);
    ck_assert_rel(c->v[2 * TUI_FK_RMS + 1][i], sqrt(cum), TOL);
    ck_assert_rel(c->v[2 * TUI_FK_GEOID][i], r.geoid[i], TOL);
    ck_assert_rel(c->v[2 * TUI_FK_GEOID + 1][i], r.cumulative_geoid[i], TOL);
    ck_assert_rel(c->v[2 * TUI_FK_EWH][i], r.ewh[i], TOL);
    ck_assert_rel(c->v[2 * TUI_FK_EWH + 1][i], r.cumulative_ewh[i], TOL);
  }
  ck_assert_rel(c->resolution_km, r.resolution_km, TOL);
  field_result_free(&r);
  field_problem_free(&pb);
}

START_TEST(test_matches_quick_run) {
  georeport_params p;
  registry_defaults(&p);
  ck_assert_int_eq(tui_field_init(&fd, forms, 2, love, 0, -1), 0);
  ck_assert_int_eq(fd.s.degree, N);
  tui_field_request(&fd, &p, 0, 0);
  ck_assert(tui_field_fresh(&fd, -1));
  for (int row = 0; row < 2; row++) check_against_quick(&fd.shown[row], row, &p);
  /* T3 and O2 differ: the row is the formation's */
  ck_assert(fabs(fd.shown[0].v[0][N - 2] / fd.shown[1].v[0][N - 2] - 1) > 1e-3);
}
END_TEST

/* Kaula: rms_l = 1e-5/l^2; geoid_l = R sqrt(2l+1) rms_l and EWH_l =
 * R rho_ave/(3 rho_w) (2l+1)/(1+k'_l) sqrt(2l+1) rms_l (field.h's
 * summary of 2l+1 coefficients of that error); cumulative: RSS. */
START_TEST(test_kaula) {
  ck_assert_int_eq(tui_field_init(&fd, forms, 2, love, 0, -1), 0);
  const tui_field_curves *k = &fd.kaula;
  ck_assert_int_eq(k->status, GSL_SUCCESS);
  double R = SIM3D_RADIUS, cg = 0.0, ce = 0.0;
  for (int l = 2; l <= N; l++) {
    int i = l - 2;
    double rms = 1e-5 / ((double)l * l), geoid = R * sqrt(2.0 * l + 1) * rms;
    double ewh = R * FIELD_RHO_AVE / (3 * FIELD_RHO_W) * (2.0 * l + 1) / (1 + love[l]) *
                 sqrt(2.0 * l + 1) * rms;
    cg += geoid * geoid;
    ce += ewh * ewh;
    ck_assert_rel(k->v[2 * TUI_FK_RMS][i], rms, TOL);
    ck_assert_rel(k->v[2 * TUI_FK_GEOID][i], geoid, TOL);
    ck_assert_rel(k->v[2 * TUI_FK_GEOID + 1][i], sqrt(cg), TOL);
    ck_assert_rel(k->v[2 * TUI_FK_EWH][i], ewh, TOL);
    ck_assert_rel(k->v[2 * TUI_FK_EWH + 1][i], sqrt(ce), TOL);
  }
}
END_TEST

/* b: the baseline's curves stay those of the pinned parameters while
 * the parameters move on. */
START_TEST(test_baseline_pinned) {
  georeport_params p, q;
  registry_defaults(&p);
  q = p;
  q.h = 400e3;
  ck_assert_int_eq(tui_field_init(&fd, forms, 2, love, 0, -1), 0);
  ck_assert_ptr_null(tui_field_baseline_of(&fd, 0));
  tui_field_request(&fd, &p, 0, 0);
  tui_field_baseline(&fd, TUI_FIELD_BASE_PARAMS, &p, -1, "pinned");
  tui_field_request(&fd, &q, 1, 0);
  for (int row = 0; row < 2; row++) {
    check_against_quick(tui_field_baseline_of(&fd, row), row, &p);
    check_against_quick(&fd.shown[row], row, &q);
  }
  tui_field_baseline(&fd, TUI_FIELD_BASE_NONE, NULL, -1, "");
  ck_assert_ptr_null(tui_field_baseline_of(&fd, 0));
}
END_TEST

/* B MISSION: another mission's parameters, each row against the same
 * formation there, or (B grace-fo:T3) every row against one formation
 * there; B ID: every row against that formation at the current
 * parameters, following them. */
START_TEST(test_baseline_kinds) {
  georeport_params p, other, q;
  registry_defaults(&p);
  other = q = p;
  other.L12 = other.L23 = 100e3;
  other.a0 = 3e-11;
  q.h = 450e3;
  ck_assert_int_eq(tui_field_init(&fd, forms, 2, love, 0, -1), 0);
  tui_field_request(&fd, &p, 0, 0);
  tui_field_baseline(&fd, TUI_FIELD_BASE_PARAMS, &other, -1, "other");
  for (int row = 0; row < 2; row++)
    check_against_quick(tui_field_baseline_of(&fd, row), row, &other);
  tui_field_baseline(&fd, TUI_FIELD_BASE_PARAMS, &other, 1, "other:T3");
  ck_assert_str_eq(fd.base_name, "other:T3");
  for (int row = 0; row < 2; row++)
    check_against_quick(tui_field_baseline_of(&fd, row), 1, &other);
  tui_field_baseline(&fd, TUI_FIELD_BASE_FORMATION, NULL, 0, "O2");
  tui_field_request(&fd, &q, 1, 1);
  for (int row = 0; row < 2; row++)
    check_against_quick(tui_field_baseline_of(&fd, row), 0, &q);
  ck_assert(tui_field_fresh(&fd, -1));
}
END_TEST

/* The memory: parameters seen before, or that differ only in what no
 * problem reads (M, the point mass of the SNR), give the curves computed
 * then in a fraction of their time; parameters the problem reads that
 * leave a formation's problem as it was (L23 for O2) give them by the
 * problem; a parameter that changes the noise (a0) gives new ones. */
START_TEST(test_memo) {
  georeport_params p, m, a, l;
  registry_defaults(&p);
  m = a = l = p;
  m.M = 3 * p.M;
  a.a0 = 2 * p.a0;
  l.L23 = 2 * p.L23;
  ck_assert_int_eq(tui_field_init(&fd, forms, 2, love, 0, -1), 0);
  tui_field_request(&fd, &p, 0, 0);
  tui_field_curves first = fd.shown[1], first0 = fd.shown[0];
  tui_field_request(&fd, &a, 1, 0);
  check_against_quick(&fd.shown[1], 1, &a);
  ck_assert(fabs(fd.shown[1].v[0][N - 2] / first.v[0][N - 2] - 1) > 1e-3);
  tui_field_request(&fd, &p, 2, 0); /* back: remembered by the parameters */
  ck_assert_uint_eq(fd.shown[1].gen, 2);
  ck_assert_mem_eq(fd.shown[1].v, first.v, sizeof first.v);
  ck_assert(fd.shown[1].cpu_ms < 0.1 * first.cpu_ms);
  tui_field_request(&fd, &m, 3, 0); /* M is no input: by the parameters */
  ck_assert_mem_eq(fd.shown[1].v, first.v, sizeof first.v);
  ck_assert(fd.shown[1].cpu_ms < 0.1 * first.cpu_ms);
  check_against_quick(&fd.shown[1], 1, &m);
  tui_field_request(&fd, &l, 4, 0); /* O2 reads no L23: by the problem */
  ck_assert_mem_eq(fd.shown[0].v, first0.v, sizeof first0.v);
  ck_assert(fd.shown[0].cpu_ms < 0.5 * first0.cpu_ms);
  check_against_quick(&fd.shown[0], 0, &l);
  check_against_quick(&fd.shown[1], 1, &l);
  double by_problem = fd.shown[0].cpu_ms;
  tui_field_request(&fd, &p, 5, 0);
  tui_field_request(&fd, &l, 6, 0); /* L23 again: by the parameters now */
  ck_assert_mem_eq(fd.shown[0].v, first0.v, sizeof first0.v);
  ck_assert(fd.shown[0].cpu_ms < 0.2 * by_problem);
}
END_TEST

/* The rows on screen go first, then the others once each; rows out of
 * range or repeated are dropped. */
START_TEST(test_order) {
  ck_assert_int_eq(tui_field_init(&fd, forms, 2, love, 0, -1), 0);
  ck_assert_int_eq(fd.norder, 2);
  ck_assert_int_eq(fd.order[0], 0);
  int shown[] = {1, 1, 7, -1};
  tui_field_order(&fd, shown, 4);
  ck_assert_int_eq(fd.norder, 2);
  ck_assert_int_eq(fd.order[0], 1);
  ck_assert_int_eq(fd.order[1], 0);
  tui_field_order(&fd, NULL, 0);
  ck_assert_int_eq(fd.order[0], 0);
  ck_assert_int_eq(fd.order[1], 1);
}
END_TEST

/* The worker: the newest of two quick requests, through the wake pipe. */
START_TEST(test_worker) {
  georeport_params p, q;
  int pfd[2];
  char byte;
  registry_defaults(&p);
  q = p;
  q.L12 = q.L23 = 100e3;
  ck_assert_int_eq(pipe(pfd), 0);
  ck_assert_int_eq(tui_field_init(&fd, forms, 2, love, 1, pfd[1]), 0);
  tui_field_request(&fd, &p, 0, 1);
  tui_field_request(&fd, &q, 1, 1);
  ck_assert_int_eq(tui_field_wait(&fd, 1, 120.0), 0);
  ck_assert_int_eq(read(pfd[0], &byte, 1), 1);
  ck_assert_int_eq(tui_field_wait(&fd, -1, 120.0), 0);
  for (int row = 0; row < 2; row++) {
    ck_assert_uint_eq(fd.shown[row].gen, 1);
    check_against_quick(&fd.shown[row], row, &q);
  }
  tui_field_free(&fd);
  close(pfd[0]);
  close(pfd[1]);
}
END_TEST

START_TEST(test_no_love) {
  georeport_params p;
  registry_defaults(&p);
  ck_assert_int_eq(tui_field_init(&fd, forms, 2, NULL, 0, -1), 0);
  tui_field_request(&fd, &p, 0, 0);
  ck_assert_int_eq(fd.have_love, 0);
  ck_assert_int_eq(fd.shown[0].status, GSL_EFAILED);
  ck_assert_int_eq(fd.kaula.status, GSL_EFAILED);
}
END_TEST

/* v toggles the panel; c cycles the six quantities (showing the panel
 * first if it is hidden) and names each with its unit. */
START_TEST(test_keys) {
  static tui_state st;
  georeport_params p;
  registry_defaults(&p);
  tui_state_init(&st, &p, 2, "");
  ck_assert_int_eq(st.field_view, 0);
  tui_state_key(&st, 'v', NULL);
  ck_assert_int_eq(st.field_view, 1);
  ck_assert_ptr_nonnull(strstr(st.status, "rms_l [1]"));
  tui_state_key(&st, 'v', NULL);
  ck_assert_int_eq(st.field_view, 0);
  tui_state_key(&st, 'c', NULL);
  ck_assert_int_eq(st.field_view, 1);
  ck_assert_int_eq(st.field_q, 0);
  static const char *const want[] = {"rms_2..l [1]", "N_l [m]", "N_2..l [m]",
                                     "EWH_l [m]", "EWH_2..l [m]", "rms_l [1]"};
  for (int k = 0; k < 6; k++) {
    tui_state_key(&st, 'c', NULL);
    ck_assert_int_eq(st.field_q, (k + 1) % TUI_FQ_COUNT);
    ck_assert_msg(strstr(st.status, want[k]), "%s lacks %s", st.status, want[k]);
  }
  ck_assert_uint_eq(st.param_gen, 0); /* the keys change no parameter */
}
END_TEST

static Suite *suite(void) {
  Suite *s = suite_create("tui_field");
  TCase *tc = tcase_create("core");
  tcase_add_checked_fixture(tc, setup, teardown);
  tcase_set_timeout(tc, 300);
  tcase_add_test(tc, test_matches_quick_run);
  tcase_add_test(tc, test_kaula);
  tcase_add_test(tc, test_baseline_pinned);
  tcase_add_test(tc, test_baseline_kinds);
  tcase_add_test(tc, test_memo);
  tcase_add_test(tc, test_order);
  tcase_add_test(tc, test_worker);
  tcase_add_test(tc, test_no_love);
  tcase_add_test(tc, test_keys);
  suite_add_tcase(s, tc);
  return s;
}

int main(void) { return testutil_run(suite()); }
