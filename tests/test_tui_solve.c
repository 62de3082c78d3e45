/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The solve dialog's field resolution (issue 13) without a terminal:
 * "a0: field_resolution_km(T3)=1500" sets a0 where the field panel's
 * quick-look resolution (its settings, Love numbers and threshold) is
 * 1500 km; a target out of reach keeps the line open with what the range
 * gives; without Love numbers the line says so. */
#include "config.h"

#include <math.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "../src/tui/app.h"
#include "field/field.h"
#include "config/love_file.h"
#include "config/registry.h"
#include "testutil.h"

static double love[TUI_FIELD_DEGREE + 1];
static tui_app app;

static void teardown(void) { tui_app_free(&app); }

/* The view over every built-in formation, with the shipped Love
 * numbers k (or none). */
static void start(int with_love) {
  char err[1200];
  ck_assert_msg(love_file_load(TUI_FIELD_DEGREE, love, err, sizeof err) == 0, "%s", err);
  tui_config cfg = {.love = with_love ? love : NULL};
  mission_defaults(&cfg.m);
  ck_assert_msg(tui_app_init(&app, &cfg, 0, err, sizeof err) == 0, "%s", err);
}

static const engine_formation *t3(void) {
  for (int i = 0; i < app.nforms; i++)
    if (strcmp(app.forms[i].def.id, "T3") == 0) return &app.forms[i];
  ck_abort_msg("no T3");
  return NULL;
}

static void solve(const char *line) {
  snprintf(app.st->buf, sizeof app.st->buf, "%s", line);
  tui_app_solve(&app);
}

/* The resolution of T3 at the view's parameters, computed here. */
static double resolution_here(void) {
  field_problem pb;
  field_result r;
  ck_assert_int_eq(field_problem_init(&pb, t3(), &app.st->p, &app.field.s), 0);
  ck_assert_int_eq(field_quick_run(&pb, love, app.field.threshold, &r), 0);
  double km = r.resolution_km;
  field_result_free(&r);
  field_problem_free(&pb);
  return km;
}

START_TEST(test_field_resolution) {
  start(1);
  double a0 = app.st->p.a0;
  solve("a0: field_resolution_km(T3)=1500");
  ck_assert_msg(app.st->mode == TUI_MODE_NORMAL, "%s", app.st->edit_err);
  ck_assert_ptr_nonnull(strstr(app.st->status, "field_resolution_km(T3) = 1500 (solved)"));
  ck_assert(app.st->p.a0 != a0);
  ck_assert_rel(resolution_here(), 1500.0, 1e-9);
}
END_TEST

START_TEST(test_out_of_reach) {
  start(1);
  georeport_params before = app.st->p;
  solve("a0: field_resolution_km(T3)=100 km");
  ck_assert_int_eq(app.st->mode, TUI_MODE_SOLVE);
  /* degree 60 resolves 333 km at best: the range's good end is that */
  ck_assert_ptr_nonnull(strstr(app.st->edit_err, "the range gives < 333 to "));
  ck_assert(memcmp(&before, &app.st->p, sizeof before) == 0);
}
END_TEST

START_TEST(test_no_love) {
  start(0);
  solve("a0: field_resolution_km(T3)=1500");
  ck_assert_int_eq(app.st->mode, TUI_MODE_SOLVE);
  ck_assert_ptr_nonnull(strstr(app.st->edit_err, "needs the Love numbers"));
}
END_TEST

int main(void) {
  Suite *s = suite_create("tui_solve");
  TCase *tc = tcase_create("field");
  tcase_add_checked_fixture(tc, NULL, teardown);
  tcase_set_timeout(tc, 60);
  tcase_add_test(tc, test_field_resolution);
  tcase_add_test(tc, test_out_of_reach);
  tcase_add_test(tc, test_no_love);
  suite_add_tcase(s, tc);
  return testutil_run(s);
}
