/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Values as users type and read them: unit suffixes with SI prefixes,
 * dimension errors, choices, engineering formatting, locale independence. */
#include <string.h>

#include "config/registry.h"
#include "locale_util.h"
#include "testutil.h"

static double parse_ok(const char *name, const char *text) {
  double v = NAN;
  char err[256] = "";
  int rc = registry_parse(registry_find(name), text, &v, err, sizeof err);
  ck_assert_msg(rc == 0, "%s '%s': %s", name, text, err);
  return v;
}

/* Returns the error message of a parse that must fail. */
static const char *parse_fails(const char *name, const char *text) {
  static char err[256];
  double v = 42.0;
  err[0] = '\0';
  int rc = registry_parse(registry_find(name), text, &v, err, sizeof err);
  ck_assert_msg(rc != 0, "%s '%s' parsed as %g", name, text, v);
  ck_assert_msg(err[0], "%s '%s': empty message", name, text);
  return err;
}

static const char *fmt(const char *name, double v) {
  static char buf[96];
  registry_format(registry_find(name), v, buf, sizeof buf);
  return buf;
}

/* Prefixed values are exact: one multiplication or division by a power
 * of ten, so "25 mW" is the double nearest 0.025. */
START_TEST(test_parse_si_prefixes) {
  ck_assert(parse_ok("L12", "200 km") == 200e3);
  ck_assert(parse_ok("L12", "200km") == 200e3);
  ck_assert(parse_ok("L12", "  200 km  ") == 200e3);
  ck_assert(parse_ok("L12", "200e3") == 200e3);
  ck_assert(parse_ok("P0", "25mW") == 25e-3);
  ck_assert(parse_ok("P0", "25 \xc2\xb5W") == 25e-6); /* micro sign */
  ck_assert(parse_ok("P0", "25 \xce\xbcW") == 25e-6); /* Greek mu   */
  ck_assert(parse_ok("P0", "25 uW") == 25e-6);
  ck_assert(parse_ok("P0", "2 W") == 2.0);
  ck_assert(parse_ok("delta_pos", "5 mm") == 5e-3);
  ck_assert(parse_ok("w0", "2.5 mm") == 2.5e-3);
  ck_assert(parse_ok("wavelength", "1064 nm") == 1064e-9);
  ck_assert(parse_ok("aperture", "25 cm") == 0.25);
  ck_assert(parse_ok("pointing", "1 mrad") == 1e-3);
  ck_assert(parse_ok("pointing", "1 urad") == 1e-6);
  ck_assert_rel(parse_ok("pointing", "0.5 deg"), 0.5 * M_PI / 180.0, 1e-15);
  ck_assert(parse_ok("fk", "5 mHz") == 5e-3);
  ck_assert(parse_ok("fmax", "1 kHz") == 1e3);
  ck_assert(parse_ok("v0", "7.6 km/s") == 7600.0);
  ck_assert(parse_ok("v0", "7600 m s^-1") == 7600.0);
  ck_assert(parse_ok("M", "1e13 kg") == 1e13);
  ck_assert(parse_ok("M", "10 Gg") == 1e7);
  ck_assert(parse_ok("M", "5e9") == 5e9);
  ck_assert(parse_ok("a0", "1e-12") == 1e-12);
  ck_assert(parse_ok("a0", "1 pm s^-2 Hz^-1/2") == 1e-12);
  ck_assert(parse_ok("a0", "100 pm s^-2 Hz^-1/2") == 1e-10);
  ck_assert(parse_ok("xc", "8 nm Hz^-1/2") == 8e-9);
  ck_assert(parse_ok("squeezing_db", "7 dB") == 7.0);
  ck_assert(parse_ok("squeezing_db", "7") == 7.0);
  ck_assert(parse_ok("drift1", "-3 m") == -3.0);
  ck_assert(parse_ok("xT", "1e-15") == 1e-15);
}
END_TEST

/* Issue 13: masses in tonnes as hydrology quotes them, typed and read. */
START_TEST(test_mass_units) {
  ck_assert(parse_ok("M", "0.3 Gt") == 3e11);
  ck_assert(parse_ok("M", "0.3Gt") == 3e11);
  ck_assert(parse_ok("M", "5 Mt") == 5e9);
  ck_assert(parse_ok("M", "2 kt") == 2e6);
  ck_assert(parse_ok("M", "7 t") == 7e3);
  ck_assert(strstr(parse_fails("M", "3 Tt"), "does not fit") != NULL);
  ck_assert(strstr(parse_fails("P0", "3 Gt"), "does not fit") != NULL);
  char buf[48];
  static const struct {
    double kg;
    const char *text;
  } cases[] = {{3.3257e11, "332.6 Mt"}, {1.44e12, "1.44 Gt"}, {950e3, "950 t"},
               {5.68e9, "5.68 Mt"},     {999.96e9, "1 Gt"}, {999.96e12, "1000 Gt"}, {2.5e6, "2.5 kt"},
               {500.0, "5.0e2 kg"},     {3e15, "3.0e15 kg"},  {-2e9, "-2 Mt"}};
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    registry_format_mass(cases[i].kg, buf, sizeof buf);
    ck_assert_str_eq(buf, cases[i].text);
  }
}
END_TEST

START_TEST(test_parse_errors) {
  const char *e = parse_fails("L12", "200 kg");
  ck_assert_ptr_nonnull(strstr(e, "'kg'"));
  ck_assert_ptr_nonnull(strstr(e, "expected m "));
  e = parse_fails("P0", "25 mm");
  ck_assert_ptr_nonnull(strstr(e, "expected W"));
  ck_assert_ptr_nonnull(strstr(parse_fails("h", "abc"), "not a number"));
  parse_fails("h", "");
  parse_fails("h", "km");
  parse_fails("h", "5 parsecs");
  parse_fails("h", "5 Km"); /* SI symbols are case sensitive */
  ck_assert_ptr_nonnull(strstr(parse_fails("xT", "1e-15 m"), "dimensionless"));
  parse_fails("squeezing_db", "7 mdB");
  parse_fails("squeezing_db", "7 W");
  ck_assert_ptr_nonnull(strstr(parse_fails("a0", "nan"), "finite"));
  parse_fails("a0", "inf");
  parse_fails("a0", "1e999");
  parse_fails("fk", "5 mHzz");
  parse_fails("pointing", "1 mdeg");
}
END_TEST

START_TEST(test_parse_choices) {
  ck_assert(parse_ok("lpn_model", "thermal") == LPN_THERMAL);
  ck_assert(parse_ok("lpn_model", "requirement") == LPN_REQUIREMENT);
  ck_assert(parse_ok("lpn_model", " none ") == LPN_NONE);
  ck_assert(parse_ok("lpn_model", "Thermal") == LPN_THERMAL);
  ck_assert(parse_ok("an_model", "per-satellite") == AN_PER_SATELLITE);
  ck_assert(parse_ok("drift_delay", "c") == DRIFT_DELAY_C);
  const char *e = parse_fails("lpn_model", "thermel");
  ck_assert_ptr_nonnull(strstr(e, "thermal, requirement, none"));
  parse_fails("lpn_model", "1");
  parse_fails("h", "thermal");
}
END_TEST

START_TEST(test_format_engineering) {
  ck_assert_str_eq(fmt("L12", 200e3), "200 km");
  ck_assert_str_eq(fmt("L12", 2e3), "2 km");
  ck_assert_str_eq(fmt("L12", 10.0), "10 m");
  ck_assert_str_eq(fmt("h", 1e8), "100000 km");
  ck_assert_str_eq(fmt("L12", 999999.9999), "1000 km"); /* carry */
  ck_assert_str_eq(fmt("P0", 25e-3), "25 mW");
  ck_assert_str_eq(fmt("P0", 25e-6), "25 \xc2\xb5W");
  ck_assert_str_eq(fmt("w0", 2.5e-3), "2.5 mm");
  ck_assert_str_eq(fmt("wavelength", 1064e-9), "1.064 \xc2\xb5m");
  ck_assert_str_eq(fmt("fk", 5e-3), "5 mHz");
  ck_assert_str_eq(fmt("fmax", 0.0), "0 Hz");
  ck_assert_str_eq(fmt("v0", 7600.0), "7.6 km/s");
  ck_assert_str_eq(fmt("pointing", 1e-6), "1 \xc2\xb5rad");
  ck_assert_str_eq(fmt("pointing", 0.0), "0 rad");
  ck_assert_str_eq(fmt("drift1", -0.5), "-500 mm");
  ck_assert_str_eq(fmt("a0", 1e-12), "1.0e-12 m s^-2 Hz^-1/2");
  ck_assert_str_eq(fmt("a0", 0.0), "0 m s^-2 Hz^-1/2");
  ck_assert_str_eq(fmt("ng_an", 2e-8), "2.0e-8 m s^-2 Hz^-1/2");
  ck_assert_str_eq(fmt("G", 6.67e-11), "6.67e-11 m^3 kg^-1 s^-2");
  ck_assert_str_eq(fmt("M", 1e13), "1.0e13 kg");
  ck_assert_str_eq(fmt("M", 1000.0), "1000 kg");
  ck_assert_str_eq(fmt("xT", 1e-15), "1.0e-15");
  ck_assert_str_eq(fmt("mass_ratio", 2.0), "2");
  ck_assert_str_eq(fmt("squeezing_db", 7.0), "7 dB");
  ck_assert_str_eq(fmt("lpn_model", 0.0), "thermal");
  ck_assert_str_eq(fmt("an_model", 1.0), "per-satellite");
  ck_assert_str_eq(fmt("lpn_model", 7.0), "(invalid 7)");
  ck_assert_str_eq(fmt("lpn_model", 1e300), "(invalid 1e+300)");
  ck_assert_str_eq(fmt("L12", INFINITY), "inf m");
  ck_assert_str_eq(fmt("a0", NAN), "nan m s^-2 Hz^-1/2");
}
END_TEST

/* What registry_format prints, registry_parse reads back (to the six
 * significant digits printed: half a unit of the sixth digit is up to
 * 5e-6 relative, e.g. 89 deg = 1.55334303 rad prints as 1.55334). */
START_TEST(test_format_parses_back) {
  for (size_t i = 0; i < registry_count(); i++) {
    const registry_param *r = registry_at(i);
    const double probes[] = {r->def, r->min, r->max};
    for (int k = 0; k < 3; k++) {
      char buf[96], err[256];
      double v = NAN;
      registry_format(r, probes[k], buf, sizeof buf);
      ck_assert_msg(registry_parse(r, buf, &v, err, sizeof err) == 0,
                    "%s: '%s': %s", r->name, buf, err);
      ck_assert_rel(v, probes[k], 5e-6);
    }
  }
}
END_TEST

START_TEST(test_locale_independent) {
  if (!locale_util_use_comma()) return;
  ck_assert(parse_ok("w0", "2.5 mm") == 2.5e-3);
  ck_assert(parse_ok("a0", "1.5e-12") == 1.5e-12);
  ck_assert_str_eq(fmt("w0", 2.5e-3), "2.5 mm");
  ck_assert_str_eq(fmt("G", 6.67e-11), "6.67e-11 m^3 kg^-1 s^-2");
  char err[256];
  georeport_params p;
  registry_defaults(&p);
  ck_assert_int_eq(registry_apply_override(&p, "xT=2.5e-16", err, sizeof err),
                   0);
  ck_assert(p.xT == 2.5e-16);
  ck_assert_int_ne(registry_set(&p, registry_find("lpn_model"), 1.5, err,
                                sizeof err),
                   0);
  ck_assert_ptr_nonnull(strstr(err, "1.5"));
  setlocale(LC_ALL, "C");
}
END_TEST

static Suite *units_suite(void) {
  Suite *s = suite_create("units");
  TCase *tc = tcase_create("core");
  tcase_add_test(tc, test_parse_si_prefixes);
  tcase_add_test(tc, test_parse_errors);
  tcase_add_test(tc, test_mass_units);
  tcase_add_test(tc, test_parse_choices);
  tcase_add_test(tc, test_format_engineering);
  tcase_add_test(tc, test_format_parses_back);
  tcase_add_test(tc, test_locale_independent);
  suite_add_tcase(s, tc);
  return s;
}

int main(void) { return testutil_run(units_suite()); }
