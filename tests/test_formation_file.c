/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* User formations from libconfig files: the shipped example and the
 * errors of broken files (file:line: setting: problem). */
#include <gsl/gsl_errno.h>
#include <string.h>

#include "model/engine.h"
#include "config/mission.h"
#include "config/registry.h"
#include "testutil.h"

static char err[1024];

/* Loads srcdir/rel, which must load. */
static void load_ok(const char *rel, formation_def *f) {
  char path[1024];
  snprintf(path, sizeof path, "%s/%s", testutil_srcdir(), rel);
  ck_assert_msg(formation_load(path, f, err, sizeof err) == 0, "%s", err);
}

START_TEST(test_example_t3) {
  formation_def f;
  load_ok("formations/example-t3.cfg", &f);
  ck_assert_str_eq(f.id, "T3-file");
  ck_assert_str_eq(f.symbol, "alpha^T_3");
  ck_assert_int_eq(f.tdi, 1);
  ck_assert_int_eq(f.squeezed, 0);
  ck_assert_int_eq(f.nsats, 3);
  ck_assert_str_eq(f.sats[0].position, "0"); /* a number, kept as text */
  ck_assert_str_eq(f.sats[2].position, "L12 + L23");
  ck_assert_str_eq(f.sats[1].laser, "C2");
  ck_assert_str_eq(f.sats[0].laser, "");
  ck_assert_int_eq(f.sats[0].accelerometer, 1);
  ck_assert_str_eq(f.sats[0].mass, "");
  ck_assert_int_eq(f.nmeas, 2);
  ck_assert_int_eq(f.meas[0].kind, MEAS_ROUND_TRIP);
  ck_assert_str_eq(f.meas[1].at, "S2");
  ck_assert_str_eq(f.meas[1].from, "S3");
  ck_assert_int_eq(f.nterms, 4);
  ck_assert_str_eq(f.terms[1].coef, "-1");
  ck_assert_str_eq(f.terms[2].meas, "phi21");
  ck_assert_str_eq(f.terms[2].delay, "2*T23");
  ck_assert_str_eq(f.terms[0].delay, "");
}
END_TEST

/* The file's T3 is the built-in T3: same spectra, arms equal or not. */
START_TEST(test_example_matches_builtin) {
  formation_def f;
  load_ok("formations/example-t3.cfg", &f);
  const formation_def *ref = formation_builtin_find("T3");
  ck_assert_ptr_nonnull(ref);
  engine_formation ef, er;
  ck_assert_msg(engine_compile(&f, &ef, err, sizeof err) == 0, "%s", err);
  ck_assert_msg(engine_compile(ref, &er, err, sizeof err) == 0, "%s", err);
  georeport_params p;
  registry_defaults(&p);
  p.L23 = 150e3;
  engine_bound bf, br;
  ck_assert_int_eq(engine_bind(&ef, &p, &bf), 0);
  ck_assert_int_eq(engine_bind(&er, &p, &br), 0);
  for (double hz = 1e-5; hz < 1.0; hz *= 3.7) {
    engine_point a, b;
    ck_assert_rel(engine_eval(&bf, hz, &a), engine_eval(&br, hz, &b), 1e-12);
    ck_assert_rel(a.signal, b.signal, 1e-12);
  }
  engine_bound_free(&bf);
  engine_bound_free(&br);
  engine_formation_free(&ef);
  engine_formation_free(&er);
}
END_TEST

static const struct {
  const char *file, *prefix, *fragment;
} bad[] = {
    {"bad_link.cfg", ":8: measurements[1].from: ", "unknown satellite 'S4'"},
    {"bad_key.cfg", ":4: satellites[2].positon: ", "did you mean 'position'"},
    {"bad_kind.cfg", ":4: measurements[1].kind: ", "unknown kind 'two-way'"},
    {"bad_term.cfg", ":6: measurements[2].terms[2].meas: ",
     "only earlier measurements"},
    {"missing_id.cfg", ": id: ", "missing"},
    /* expressions: checked at load, with the line of their setting */
    {"bad_div_zero.cfg", ":6: combination[1].coef: ",
     "division by zero at column 2 of \"1/0\""},
    {"bad_nan.cfg", ":4: satellites[2].position: ", "division by zero"},
    {"bad_overflow.cfg", ":6: combination[1].coef: ",
     "the result is not a finite number"},
    {"bad_huge_number.cfg", ":6: combination[1].coef: ",
     "not a finite number (too large for a double)"},
    {"bad_symbol.cfg", ":6: combination[1].delay: ",
     "unknown symbol 'T23x' at column 3 of \"2*T23x\""},
};

START_TEST(test_bad_formation) {
  char path[1024], expect[1200];
  snprintf(path, sizeof path, "%s/tests/data/formations/%s",
           testutil_srcdir(), bad[_i].file);
  formation_def f;
  memset(&f, 0x5a, sizeof f);
  unsigned char before = ((unsigned char *)&f)[0];
  ck_assert_int_eq(formation_load(path, &f, err, sizeof err), 2);
  snprintf(expect, sizeof expect, "%s%s", path, bad[_i].prefix);
  ck_assert_msg(strncmp(err, expect, strlen(expect)) == 0,
                "got '%s', expected it to start with '%s'", err, expect);
  ck_assert_msg(strstr(err, bad[_i].fragment), "'%s' lacks '%s'", err,
                bad[_i].fragment);
  ck_assert_int_eq(((unsigned char *)&f)[0], before); /* out untouched */
}
END_TEST

/* Constants that are finite can still make a value that is not: the
 * engine refuses to bind rather than compute with it. */
START_TEST(test_not_finite_at_bind) {
  formation_def f;
  load_ok("tests/data/formations/symbol_inf.cfg", &f);
  engine_formation ef;
  ck_assert_msg(engine_compile(&f, &ef, err, sizeof err) == 0, "%s", err);
  georeport_params p;
  registry_defaults(&p);
  engine_bound b;
  ck_assert_int_eq(engine_bind(&ef, &p, &b), GSL_EDOM); /* drift1 = 0 */
  p.drift1 = 2.0;
  ck_assert_int_eq(engine_bind(&ef, &p, &b), 0);
  engine_bound_free(&b);
  engine_formation_free(&ef);
}
END_TEST

START_TEST(test_missing_formation_file) {
  formation_def f;
  ck_assert_int_eq(formation_load("/nonexistent/f.cfg", &f, err, sizeof err),
                   2);
  ck_assert_ptr_nonnull(strstr(err, "/nonexistent/f.cfg"));
}
END_TEST

static Suite *formation_file_suite(void) {
  Suite *s = suite_create("formation_file");
  TCase *tc = tcase_create("core");
  tcase_add_test(tc, test_example_t3);
  tcase_add_test(tc, test_example_matches_builtin);
  tcase_add_loop_test(tc, test_bad_formation, 0,
                      (int)(sizeof bad / sizeof bad[0]));
  tcase_add_test(tc, test_not_finite_at_bind);
  tcase_add_test(tc, test_missing_formation_file);
  suite_add_tcase(s, tc);
  return s;
}

int main(void) { return testutil_run(formation_file_suite()); }
