/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The public C API (georeport.h) as a user links it (libgeoreport.la):
 * statuses and messages of refused input, a refused call changing
 * nothing, user formations, the lists, and results that agree with the
 * model's own calls (MDM with and without the full evaluation). */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "georeport/georeport.h"
#include "testutil.h"

static georeport_mission *m;

static void setup(void) { m = georeport_mission_new(); }
static void teardown(void) { georeport_mission_free(m); }

#define ck_assert_refused(call, status, words)                              \
  do {                                                                      \
    ck_assert_int_eq((call), (status));                                     \
    ck_assert_msg(strstr(georeport_last_error(m), (words)),                 \
                  "message '%s' lacks '%s'", georeport_last_error(m), words); \
  } while (0)

START_TEST(test_set_units_and_refusals) {
  double v;
  ck_assert_int_eq(georeport_set(m, "L", "300 km"), GEOREPORT_OK);
  ck_assert_str_eq(georeport_last_error(m), "");
  ck_assert_int_eq(georeport_get(m, "L23", &v), GEOREPORT_OK);
  ck_assert(v == 300e3);
  ck_assert_refused(georeport_set(m, "Lx", "3 km"), GEOREPORT_ENOTFOUND,
                    "unknown parameter 'Lx'");
  ck_assert_refused(georeport_set(m, "L", "3 kg"), GEOREPORT_EINVAL,
                    "L: unit 'kg' does not fit");
  ck_assert_refused(georeport_set_value(m, "a0", NAN), GEOREPORT_EINVAL, "a0");
  ck_assert_refused(georeport_set_value(m, "lpn_model", 7), GEOREPORT_EINVAL,
                    "lpn_model");
  ck_assert_int_eq(georeport_set(m, "fmax", "1 mHz"), GEOREPORT_OK);
  ck_assert_refused(georeport_set(m, "fmin", "10 mHz"), GEOREPORT_EINVAL,
                    "not below fmax");
  ck_assert_int_eq(georeport_get(m, "fmin", &v), GEOREPORT_OK);
  ck_assert(v == 1e-12); /* refused: unchanged */
  char buf[64];
  ck_assert_int_eq(georeport_format(m, "lpn_model", buf, sizeof buf), 0);
  ck_assert_str_eq(buf, "thermal");
}
END_TEST

START_TEST(test_loading) {
  ck_assert_refused(georeport_load_preset(m, "nope"), GEOREPORT_ENOTFOUND,
                    "unknown preset 'nope'");
  ck_assert_refused(georeport_load_string(m, "version = 1;\nmission = { h = "
                                             "-5; };\n", "text"),
                    GEOREPORT_EINVAL, "text:2");
  ck_assert_int_eq(georeport_load_string(
                       m, "version = 1;\nmission = { a0 = 1e-12; };\n", NULL),
                   GEOREPORT_OK);
  double a0, h;
  georeport_get(m, "a0", &a0);
  georeport_get(m, "h", &h);
  ck_assert(a0 == 1e-12 && h == 500e3); /* over the values already there */
  ck_assert_int_eq(georeport_load_preset(m, "grace-fo"), GEOREPORT_OK);
  georeport_get(m, "a0", &a0);
  ck_assert(a0 == 1e-10); /* a preset replaces every parameter */
  ck_assert_refused(georeport_load_file(m, "/nonexistent/m.cfg"),
                    GEOREPORT_EINVAL, "/nonexistent/m.cfg");
}
END_TEST

START_TEST(test_user_formation) {
  char path[1024];
  snprintf(path, sizeof path, "%s/formations/example-t3.cfg",
           testutil_srcdir());
  int builtins = georeport_formation_count(NULL);
  ck_assert_int_eq(georeport_load_formation_file(m, path), GEOREPORT_OK);
  ck_assert_int_eq(georeport_formation_count(m), builtins + 1);
  georeport_formation f;
  ck_assert_int_eq(georeport_formation_at(m, 0, &f), GEOREPORT_OK);
  ck_assert(f.user);
  double kg;
  ck_assert_int_eq(georeport_mdm(m, f.id, &kg), GEOREPORT_OK);
  ck_assert(kg > 0);
  ck_assert_refused(georeport_load_formation_file(m, path), GEOREPORT_EINVAL,
                    "already defined");
  ck_assert_refused(georeport_mdm(m, "X9", &kg), GEOREPORT_ENOTFOUND,
                    "unknown formation 'X9'");
}
END_TEST

START_TEST(test_evaluate_agrees) {
  const char *ids[] = {"O2", "T3"};
  ck_assert_int_eq(georeport_evaluate(m, ids, 2), GEOREPORT_OK);
  ck_assert_int_eq(georeport_result_count(m), 2);
  georeport_row o2, t3;
  georeport_summary s;
  ck_assert_int_eq(georeport_result_row(m, 0, &o2), 0);
  ck_assert_int_eq(georeport_result_row(m, 1, &t3), 0);
  ck_assert_int_eq(georeport_result_summary(m, &s), 0);
  ck_assert_str_eq(t3.id, "T3");
  ck_assert(o2.ok && t3.ok);
  /* tdi_gain is MDM(O2) / MDM(T3), to the MDMs' accuracy 1e-8 */
  ck_assert_rel(s.tdi_gain, o2.mdm_kg / t3.mdm_kg, 2e-8);
  double share = 0;
  for (int k = 0; k < GEOREPORT_NOISE_COUNT; k++) share += t3.noise_share[k];
  ck_assert_rel(share, 1.0, 1e-12);
  ck_assert_str_eq(georeport_noise_name(t3.dominant_noise), "an");
  ck_assert_refused(georeport_result_row(m, 2, &o2), GEOREPORT_ERANGE, "row 2");
  const char *twice[] = {"T3", "T3"};
  ck_assert_refused(georeport_evaluate(m, twice, 2), GEOREPORT_EINVAL,
                    "requested twice");
  double kg;
  ck_assert_int_eq(georeport_mdm(m, "T3", &kg), 0);
  ck_assert(kg == t3.mdm_kg);
}
END_TEST

START_TEST(test_spectrum_and_sweep) {
  double f[2] = {1e-3, 1e-2}, sig[2], noise[2 * GEOREPORT_NOISE_COUNT], tot[2];
  ck_assert_int_eq(georeport_spectrum(m, "T3", f, 2, sig, noise, tot), 0);
  for (int i = 0; i < 2; i++) {
    double sum = 0;
    for (int k = 0; k < GEOREPORT_NOISE_COUNT; k++)
      sum += noise[k * 2 + i] * noise[k * 2 + i];
    ck_assert_rel(tot[i], sqrt(sum), 1e-12); /* independent sources */
  }
  double zero[1] = {0};
  ck_assert_refused(georeport_spectrum(m, "T3", zero, 1, NULL, NULL, NULL),
                    GEOREPORT_EINVAL, "frequency 0");
  double L[2] = {200e3, -1}, out[2];
  ck_assert_refused(georeport_sweep(m, "T3", "mdm", "L", L, 2, out),
                    GEOREPORT_EINVAL, "L (value 1)");
  ck_assert_refused(georeport_sweep(m, "T3", "mass", "L", L, 1, out),
                    GEOREPORT_ENOTFOUND, "unknown quantity 'mass'");
  ck_assert_int_eq(georeport_sweep(m, "T3", "mdm", "L", L, 1, out), 0);
  double kg;
  georeport_mdm(m, "T3", &kg);
  ck_assert_rel(out[0], kg, 1e-8); /* both at ANALYSIS_TOL */
}
END_TEST

START_TEST(test_lists_and_statuses) {
  georeport_param p;
  ck_assert_int_eq(georeport_param_at(georeport_param_count(), &p),
                   GEOREPORT_ERANGE);
  ck_assert_int_eq(georeport_param_at(0, &p), GEOREPORT_OK);
  ck_assert_str_eq(p.name, "h");
  const char *name, *unit;
  ck_assert_int_eq(georeport_quantity_at(0, &name, &unit), 0);
  ck_assert_str_eq(name, "mdm");
  ck_assert_int_eq(georeport_preset_at(0, &name, NULL), 0);
  ck_assert_str_eq(name, "grace-fo");
  ck_assert_str_eq(georeport_strerror(GEOREPORT_ENOTFOUND), "not found");
  ck_assert_str_eq(georeport_strerror(99), "unknown status");
  ck_assert_str_eq(georeport_version(), PACKAGE_VERSION);
}
END_TEST

/* georeport_field checks its settings with --field's table: the same
 * limits and words as the command line (tests/test_python.py compares
 * them with the program's). */
static void field_refused(georeport_field_settings s, const char *words) {
  ck_assert_refused(georeport_field(m, "T3", &s, NULL, NULL, NULL, NULL, NULL,
                                    NULL),
                    GEOREPORT_EINVAL, words);
}

START_TEST(test_field_settings_checked) {
  georeport_field_settings d, s;
  georeport_field_defaults(&d);
  s = d, s.days = 0.5; /* less than one arc */
  field_refused(s, "days, --field --days: 0.5 days hold no whole --arc");
  s = d, s.arc_s = s.days = 400 * 86400.0; /* --arc's limit: 366 days */
  field_refused(s, "arc_s, --field --arc: expected a number above 0 and at "
                   "most 3.16224e+07 s, got '34560000'");
  s = d, s.step_s = 1e-3;
  field_refused(s, "step_s, --field --step: 86400000 samples per --arc");
  s = d, s.degree = 361;
  field_refused(s, "degree, --field --degree: expected an integer from 2 to 360");
  s = d, s.white_asd = -1;
  field_refused(s, "white_asd, --field --noise: expected white:ASD");
  s = d, s.ewh_threshold_m = NAN;
  field_refused(s, "ewh_threshold_m, --field --ewh-threshold: expected a "
                   "number above 0");
}
END_TEST

int main(void) {
  Suite *s = suite_create("api");
  TCase *tc = tcase_create("api");
  tcase_add_checked_fixture(tc, setup, teardown);
  tcase_set_timeout(tc, 60);
  tcase_add_test(tc, test_set_units_and_refusals);
  tcase_add_test(tc, test_loading);
  tcase_add_test(tc, test_user_formation);
  tcase_add_test(tc, test_evaluate_agrees);
  tcase_add_test(tc, test_spectrum_and_sweep);
  tcase_add_test(tc, test_lists_and_statuses);
  tcase_add_test(tc, test_field_settings_checked);
  suite_add_tcase(s, tc);
  return testutil_run(s);
}
