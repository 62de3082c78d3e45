/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The parameter registry: completeness, defaults, ranges, validation,
 * the alias L, suggestions and --set overrides. */
#include <stddef.h>
#include <string.h>

#include "config/registry.h"
#include "testutil.h"

static const char *const groups[] = {"orbit", "accelerometer", "laser",
                                     "optics", "tdi", "non-gravitational",
                                     "band", "conventions", NULL};

START_TEST(test_names_unique_and_complete) {
  size_t n = registry_count();
  ck_assert_uint_eq(n, 35); /* 34 fields and the alias L */
  for (size_t i = 0; i < n; i++) {
    const registry_param *r = registry_at(i);
    ck_assert_ptr_nonnull(r->name);
    ck_assert_ptr_nonnull(r->symbol);
    ck_assert_ptr_nonnull(r->ascii);
    ck_assert_ptr_nonnull(r->unit);
    ck_assert_msg(r->help && r->help[0] && !strchr(r->help, '\n'),
                  "%s: one help line", r->name);
    int known = 0;
    for (int g = 0; groups[g]; g++) known |= strcmp(groups[g], r->group) == 0;
    ck_assert_msg(known, "%s: unknown group %s", r->name, r->group);
    ck_assert_ptr_eq(registry_find(r->name), r);
    for (size_t j = i + 1; j < n; j++)
      ck_assert_str_ne(r->name, registry_at(j)->name);
  }
  ck_assert_ptr_null(registry_at(n));
}
END_TEST

/* Every field of georeport_params is set by exactly one parameter (the
 * alias L aside), so nothing in the struct escapes files and --set. */
START_TEST(test_every_field_once) {
  static const size_t fields[] = {
      offsetof(georeport_params, h), offsetof(georeport_params, v0),
      offsetof(georeport_params, inclination),
      offsetof(georeport_params, L12), offsetof(georeport_params, L23),
      offsetof(georeport_params, M), offsetof(georeport_params, disc_radius),
      offsetof(georeport_params, G),
      offsetof(georeport_params, a0), offsetof(georeport_params, fk),
      offsetof(georeport_params, lpn_model), offsetof(georeport_params, xT),
      offsetof(georeport_params, xc), offsetof(georeport_params, P0),
      offsetof(georeport_params, aperture), offsetof(georeport_params, w0),
      offsetof(georeport_params, wavelength),
      offsetof(georeport_params, pointing),
      offsetof(georeport_params, squeezing_db),
      offsetof(georeport_params, delta_pos),
      offsetof(georeport_params, ng_an), offsetof(georeport_params, ng_fn),
      offsetof(georeport_params, pair_sep),
      offsetof(georeport_params, drag_factor),
      offsetof(georeport_params, mass_ratio),
      offsetof(georeport_params, drift1), offsetof(georeport_params, drift2),
      offsetof(georeport_params, drift3), offsetof(georeport_params, fmin),
      offsetof(georeport_params, fmax), offsetof(georeport_params, tdi_noise),
      offsetof(georeport_params, leftover_lpn),
      offsetof(georeport_params, drift_delay),
      offsetof(georeport_params, an_model)};
  size_t nf = sizeof fields / sizeof fields[0], aliases = 0;
  for (size_t k = 0; k < nf; k++) {
    int hits = 0;
    for (size_t i = 0; i < registry_count(); i++) {
      const registry_param *r = registry_at(i);
      if (r->offset2 == REGISTRY_NO_OFFSET && r->offset == fields[k]) hits++;
    }
    ck_assert_int_eq(hits, 1);
  }
  for (size_t i = 0; i < registry_count(); i++)
    aliases += registry_at(i)->offset2 != REGISTRY_NO_OFFSET;
  ck_assert_uint_eq(registry_count(), nf + aliases);
  ck_assert_uint_eq(aliases, 1);
}
END_TEST

START_TEST(test_defaults_in_range) {
  georeport_params p;
  registry_defaults(&p);
  for (size_t i = 0; i < registry_count(); i++) {
    const registry_param *r = registry_at(i);
    ck_assert_msg(r->min <= r->max, "%s: min > max", r->name);
    ck_assert_msg((r->def >= r->min && r->def <= r->max) ||
                      (r->zero_ok && r->def == 0.0),
                  "%s: default %g outside [%g, %g]", r->name, r->def, r->min,
                  r->max);
    char err[256];
    ck_assert_msg(registry_set(&p, r, r->def, err, sizeof err) == 0, "%s: %s",
                  r->name, err);
    ck_assert(registry_get(&p, r) == r->def);
    if (r->step == STEP_LINEAR) ck_assert(r->lin_step > 0);
    if (r->step == STEP_LOG && !r->zero_ok) ck_assert(r->min > 0);
    if (r->kind == PARAM_CHOICE) {
      int n = 0;
      while (r->choices[n]) n++;
      ck_assert(r->max == n - 1);
    }
  }
}
END_TEST

START_TEST(test_default_values) {
  georeport_params p;
  registry_defaults(&p);
  ck_assert(p.h == 500e3 && p.v0 == 7600.0 && p.L12 == 200e3 &&
            p.L23 == 200e3 && p.M == 1e13 && p.G == 6.67e-11);
  ck_assert(p.a0 == 1e-10 && p.fk == 5e-3 && p.lpn_model == LPN_THERMAL);
  ck_assert(p.xT == 1e-15 && p.xc == 8e-9 && p.P0 == 25e-3);
  ck_assert(p.aperture == 0.05 && p.w0 == 2.5e-3 && p.wavelength == 1064e-9);
  ck_assert(p.pointing == 0.0 && p.squeezing_db == 7.0 &&
            p.delta_pos == 5e-3);
  ck_assert(p.ng_an == 2e-8 && p.ng_fn == 3e-2 && p.pair_sep == 1.0);
  ck_assert(p.drag_factor == 1.0 && p.mass_ratio == 2.0);
  ck_assert(p.drift1 == 0.0 && p.drift2 == 0.0 && p.drift3 == 0.0);
  ck_assert(p.fmin == 1e-12 && p.fmax == 0.0);
  ck_assert(p.tdi_noise == TDI_NOISE_DERIVATION &&
            p.leftover_lpn == LEFTOVER_PAPER &&
            p.drift_delay == DRIFT_DELAY_V0 && p.an_model == AN_PER_LINK);
}
END_TEST

/* Choice index = enum value of params.h. */
START_TEST(test_choice_names) {
  const registry_param *r = registry_find("lpn_model");
  ck_assert_str_eq(registry_choice_name(r, LPN_THERMAL), "thermal");
  ck_assert_str_eq(registry_choice_name(r, LPN_REQUIREMENT), "requirement");
  ck_assert_str_eq(registry_choice_name(r, LPN_NONE), "none");
  ck_assert_ptr_null(registry_choice_name(r, 3));
  ck_assert_ptr_null(registry_choice_name(r, -1));
  ck_assert_ptr_null(registry_choice_name(registry_find("h"), 0));
  r = registry_find("tdi_noise");
  ck_assert_str_eq(registry_choice_name(r, TDI_NOISE_PUBLISHED), "published");
  r = registry_find("leftover_lpn");
  ck_assert_str_eq(registry_choice_name(r, LEFTOVER_PESSIMISTIC),
                   "pessimistic");
  ck_assert_str_eq(registry_choice_name(r, LEFTOVER_RAW), "raw");
  r = registry_find("drift_delay");
  ck_assert_str_eq(registry_choice_name(r, DRIFT_DELAY_C), "c");
  r = registry_find("an_model");
  ck_assert_str_eq(registry_choice_name(r, AN_PER_SATELLITE),
                   "per-satellite");
}
END_TEST

START_TEST(test_find_and_suggest) {
  ck_assert_ptr_nonnull(registry_find("squeezing_db"));
  ck_assert_ptr_null(registry_find("XT"));
  ck_assert_ptr_null(registry_find(""));
  ck_assert_ptr_null(registry_find(NULL));
  ck_assert_str_eq(registry_suggest("a1"), "a0");
  ck_assert_str_eq(registry_suggest("XT"), "xT");
  ck_assert_str_eq(registry_suggest("lpnmodel"), "lpn_model");
  ck_assert_str_eq(registry_suggest("squeezing"), "squeezing_db");
  ck_assert_str_eq(registry_suggest("wavelenght"), "wavelength");
  ck_assert_ptr_null(registry_suggest("x"));
  ck_assert_ptr_null(registry_suggest("completely_unrelated"));
}
END_TEST

START_TEST(test_set_validates) {
  georeport_params p;
  registry_defaults(&p);
  char err[256];
  const registry_param *h = registry_find("h");
  ck_assert_int_ne(registry_set(&p, h, NAN, err, sizeof err), 0);
  ck_assert_ptr_nonnull(strstr(err, "NaN"));
  ck_assert_int_ne(registry_set(&p, h, INFINITY, err, sizeof err), 0);
  ck_assert_ptr_nonnull(strstr(err, "finite"));
  ck_assert_int_ne(registry_set(&p, h, -INFINITY, err, sizeof err), 0);
  ck_assert_int_ne(registry_set(&p, h, 0.0, err, sizeof err), 0);
  ck_assert_int_ne(registry_set(&p, h, 1e9, err, sizeof err), 0);
  ck_assert_ptr_nonnull(strstr(err, "out of range"));
  ck_assert_int_ne(registry_set(&p, h, -5e3, err, sizeof err), 0);
  ck_assert_ptr_nonnull(strstr(err, "negative length"));
  ck_assert(p.h == 500e3); /* untouched on failure */
  ck_assert_int_eq(registry_set(&p, h, 1e3, err, sizeof err), 0);
  ck_assert_int_eq(registry_set(&p, h, 1e8, err, sizeof err), 0);
  /* switching sources off */
  ck_assert_int_eq(registry_set(&p, registry_find("a0"), 0.0, err, sizeof err),
                   0);
  ck_assert_int_eq(
      registry_set(&p, registry_find("fmax"), 0.0, err, sizeof err), 0);
  ck_assert_int_ne(
      registry_set(&p, registry_find("a0"), -1e-12, err, sizeof err), 0);
  /* a mass ratio of 1 would make the DM combinations singular */
  const registry_param *mr = registry_find("mass_ratio");
  ck_assert_int_ne(registry_set(&p, mr, 1.0, err, sizeof err), 0);
  ck_assert_int_eq(registry_set(&p, mr, 1.5, err, sizeof err), 0);
}
END_TEST

START_TEST(test_set_choice_index) {
  georeport_params p;
  registry_defaults(&p);
  char err[256];
  const registry_param *r = registry_find("lpn_model");
  ck_assert_int_eq(registry_set(&p, r, 2.0, err, sizeof err), 0);
  ck_assert_int_eq(p.lpn_model, LPN_NONE);
  ck_assert_int_ne(registry_set(&p, r, 1.5, err, sizeof err), 0);
  ck_assert_ptr_nonnull(strstr(err, "thermal"));
  ck_assert_int_ne(registry_set(&p, r, 3.0, err, sizeof err), 0);
  ck_assert_int_ne(registry_set(&p, r, -1.0, err, sizeof err), 0);
  ck_assert_int_ne(registry_set(&p, r, NAN, err, sizeof err), 0);
  ck_assert_int_eq(p.lpn_model, LPN_NONE);
  ck_assert(registry_get(&p, r) == 2.0);
}
END_TEST

START_TEST(test_alias_L) {
  georeport_params p;
  registry_defaults(&p);
  char err[256];
  const registry_param *L = registry_find("L");
  ck_assert_ptr_nonnull(L);
  ck_assert_int_eq(registry_set(&p, L, 2e3, err, sizeof err), 0);
  ck_assert(p.L12 == 2e3 && p.L23 == 2e3);
  ck_assert(registry_get(&p, L) == 2e3);
  ck_assert_int_eq(registry_apply_override(&p, "L23=5 km", err, sizeof err),
                   0);
  ck_assert(p.L12 == 2e3 && p.L23 == 5e3);
  ck_assert(registry_get(&p, L) == p.L12);
}
END_TEST

START_TEST(test_overrides) {
  georeport_params p;
  registry_defaults(&p);
  char err[256];
  ck_assert_int_eq(registry_apply_override(&p, "L=2 km", err, sizeof err), 0);
  ck_assert(p.L12 == 2e3 && p.L23 == 2e3);
  ck_assert_int_eq(registry_apply_override(&p, "a0=1e-12", err, sizeof err),
                   0);
  ck_assert(p.a0 == 1e-12);
  ck_assert_int_eq(
      registry_apply_override(&p, "lpn_model=none", err, sizeof err), 0);
  ck_assert_int_eq(p.lpn_model, LPN_NONE);
  ck_assert_int_eq(registry_apply_override(&p, " h = 400 km ", err, sizeof err),
                   0);
  ck_assert(p.h == 400e3);
  ck_assert_int_eq(
      registry_apply_override(&p, "tdi_noise=published", err, sizeof err), 0);
  ck_assert_int_eq(p.tdi_noise, TDI_NOISE_PUBLISHED);
}
END_TEST

START_TEST(test_override_errors) {
  georeport_params p, before;
  registry_defaults(&p);
  before = p;
  char err[256];
  ck_assert_int_ne(registry_apply_override(&p, "a1=1e-12", err, sizeof err),
                   0);
  ck_assert_ptr_nonnull(strstr(err, "did you mean a0"));
  ck_assert_int_ne(registry_apply_override(&p, "h", err, sizeof err), 0);
  ck_assert_ptr_nonnull(strstr(err, "NAME=VALUE"));
  ck_assert_int_ne(registry_apply_override(&p, "L=200 kg", err, sizeof err),
                   0);
  ck_assert_ptr_nonnull(strstr(err, "L: "));
  ck_assert_ptr_nonnull(strstr(err, "expected m"));
  ck_assert_int_ne(registry_apply_override(&p, "h=-5 km", err, sizeof err), 0);
  ck_assert_ptr_nonnull(strstr(err, "negative length"));
  ck_assert_int_ne(registry_apply_override(&p, "h=", err, sizeof err), 0);
  ck_assert_int_ne(
      registry_apply_override(&p, "lpn_model=thermel", err, sizeof err), 0);
  ck_assert_ptr_nonnull(strstr(err, "requirement"));
  ck_assert(memcmp(&p, &before, sizeof p) == 0);
}
END_TEST

/* The band fmin .. fmax (fmax = 0: 45 v0/(2 pi h), 0.1089 Hz by
 * default) must not be empty; fmin = 1 used to reach the integrator and
 * come back as "invalid argument supplied by user", no parameter named. */
START_TEST(test_band_constraint) {
  georeport_params p;
  registry_defaults(&p);
  const char *names[REGISTRY_MAX_INVOLVED + 1];
  char err[512];
  ck_assert_int_eq(registry_check(&p, names, err, sizeof err), 0);
  ck_assert_ptr_null(names[0]);
  p.fmin = 0.108; /* just below the automatic limit */
  ck_assert_int_eq(registry_check(&p, names, err, sizeof err), 0);
  p.fmin = 0.109;
  ck_assert_int_eq(registry_check(&p, names, err, sizeof err), -1);
  ck_assert_str_eq(names[0], "fmin");
  ck_assert_str_eq(names[1], "h");
  ck_assert_str_eq(names[2], "v0");
  ck_assert_ptr_null(names[3]);
  ck_assert_msg(strstr(err, "upper limit 108.862 mHz (fmax = 0"), "%s", err);
  p.fmax = 0.2; /* an explicit limit lifts it */
  ck_assert_int_eq(registry_check(&p, names, err, sizeof err), 0);
  p.fmax = p.fmin;
  ck_assert_int_eq(registry_check(&p, names, err, sizeof err), -1);
  ck_assert_str_eq(names[1], "fmax");
  ck_assert(registry_involves(names, "fmax") && !registry_involves(names, "h"));
}
END_TEST

START_TEST(test_overrides_checked) {
  georeport_params p;
  registry_defaults(&p);
  char err[512];
  const char *one[] = {"fmin=1"};
  ck_assert_int_eq(registry_apply_overrides(&p, one, 1, err, sizeof err), -1);
  ck_assert_msg(strncmp(err, "--set fmin=1: fmin: fmin = 1 Hz is not below",
                        44) == 0, "%s", err);
  /* all assignments apply before the check: the order does not matter */
  const char *band[] = {"fmin=1e-2", "fmax=1"};
  registry_defaults(&p);
  ck_assert_int_eq(registry_apply_overrides(&p, band, 2, err, sizeof err), 0);
  /* the last assignment that takes part is named; L12 is in no constraint */
  const char *high[] = {"fmin=1e-3", "h=1e8", "L12=1e3"};
  registry_defaults(&p);
  ck_assert_int_eq(registry_apply_overrides(&p, high, 3, err, sizeof err), -1);
  ck_assert_msg(strncmp(err, "--set h=1e8: h: ", 16) == 0, "%s", err);
  const char *bad[] = {"h=-1"};
  ck_assert_int_eq(registry_apply_overrides(&p, bad, 1, err, sizeof err), -1);
  ck_assert_msg(strncmp(err, "--set: h: negative length", 25) == 0, "%s", err);
}
END_TEST

static Suite *registry_suite(void) {
  Suite *s = suite_create("registry");
  TCase *tc = tcase_create("core");
  tcase_add_test(tc, test_names_unique_and_complete);
  tcase_add_test(tc, test_every_field_once);
  tcase_add_test(tc, test_defaults_in_range);
  tcase_add_test(tc, test_default_values);
  tcase_add_test(tc, test_choice_names);
  tcase_add_test(tc, test_find_and_suggest);
  tcase_add_test(tc, test_set_validates);
  tcase_add_test(tc, test_set_choice_index);
  tcase_add_test(tc, test_alias_L);
  tcase_add_test(tc, test_overrides);
  tcase_add_test(tc, test_override_errors);
  tcase_add_test(tc, test_band_constraint);
  tcase_add_test(tc, test_overrides_checked);
  suite_add_tcase(s, tc);
  return s;
}

int main(void) { return testutil_run(registry_suite()); }
