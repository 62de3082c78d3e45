/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Themes: the shipped files load, colours parse, bad files give
 * "FILE:LINE: KEY: problem" with status 2. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plot/theme.h"
#include "testutil.h"

static void path_of(char *buf, size_t len, const char *rel) {
  snprintf(buf, len, "%s/%s", testutil_srcdir(), rel);
}

START_TEST(shipped_themes_load) {
  static const char *const names[] = {"paper", "dark", "print", "colorblind"};
  for (int i = 0; i < 4; i++) {
    char path[1024], err[512] = "";
    snprintf(path, sizeof path, "%s/themes/%s.theme", testutil_srcdir(),
             names[i]);
    theme t;
    int st = theme_load(path, &t, err, sizeof err);
    ck_assert_msg(st == 0, "%s: %s", path, err);
    ck_assert_str_eq(t.name, names[i]);
    ck_assert_int_ge(t.npalette, THEME_MIN_PALETTE);
    ck_assert_int_ge(t.nshading, THEME_MIN_SHADING);
    ck_assert(t.line_data > 0 && t.font_label > 0);
    ck_assert(theme_colormap_valid(t.colormap));
    ck_assert_int_ge(t.tui.ncurves, 1);
    /* by name, through $srcdir/themes */
    theme u;
    st = theme_load(names[i], &u, err, sizeof err);
    ck_assert_msg(st == 0, "%s: %s", names[i], err);
    ck_assert_str_eq(u.name, names[i]);
  }
}
END_TEST

START_TEST(paper_matches_default) {
  char path[1024], err[256];
  path_of(path, sizeof path, "themes/paper.theme");
  theme f, d;
  ck_assert_int_eq(theme_load(path, &f, err, sizeof err), 0);
  theme_default(&d);
  ck_assert_int_eq(f.npalette, d.npalette);
  for (int i = 0; i < d.npalette; i++) {
    ck_assert(fabs(f.palette[i].r - d.palette[i].r) < 1e-9);
    ck_assert(fabs(f.palette[i].g - d.palette[i].g) < 1e-9);
    ck_assert(fabs(f.palette[i].b - d.palette[i].b) < 1e-9);
  }
  ck_assert(fabs(f.background.r - 1) < 1e-12);
  for (int i = 0; i < THEME_ROLE_COUNT; i++) {
    ck_assert_msg(fabs(f.role[i].color.r - d.role[i].color.r) < 1e-9 &&
                      fabs(f.role[i].color.g - d.role[i].color.g) < 1e-9 &&
                      fabs(f.role[i].color.b - d.role[i].color.b) < 1e-9,
                  "role %s", theme_role_name(i));
    ck_assert_int_eq(f.role[i].dash, d.role[i].dash);
  }
}
END_TEST

START_TEST(print_uses_dashes) {
  char path[1024], err[256];
  path_of(path, sizeof path, "themes/print.theme");
  theme t;
  ck_assert_int_eq(theme_load(path, &t, err, sizeof err), 0);
  /* the first four slots, each solid and dashed (a report's variants),
   * are eight different lines: two inks times four dashes */
  theme_line l[8];
  for (int i = 0; i < 8; i++) l[i] = theme_curve_line(&t, i / 2, i % 2);
  for (int i = 0; i < 8; i++)
    for (int j = 0; j < i; j++)
      ck_assert_msg(l[i].dash != l[j].dash ||
                        fabs(l[i].color.r - l[j].color.r) > 0.25,
                    "slot %d/%d and %d/%d", i / 2, i % 2, j / 2, j % 2);
  for (int i = 0; i < t.npalette; i++) {
    ck_assert(fabs(t.palette[i].r - t.palette[i].g) < 1e-9);
    ck_assert(fabs(t.palette[i].g - t.palette[i].b) < 1e-9);
  }
}
END_TEST

/* A spectrum in the print theme (two inks): the total noise lies on the
 * dominant noise, so every noise differs from it in dash; the
 * non-gravitational acceleration runs beside the quantum noise in
 * noise_spec a), and they were both dotted (grey and black). */
START_TEST(print_spectrum_dashes) {
  char path[1024], err[256];
  path_of(path, sizeof path, "themes/print.theme");
  theme t;
  ck_assert_int_eq(theme_load(path, &t, err, sizeof err), 0);
  static const int noise[] = {THEME_ROLE_NOISE_AN, THEME_ROLE_NOISE_LPN,
                              THEME_ROLE_NOISE_QN, THEME_ROLE_NOISE_NG};
  int total = theme_role_line(&t, THEME_ROLE_TOTAL_NOISE, 0).dash;
  int ngref = theme_role_line(&t, THEME_ROLE_NG_REFERENCE, 0).dash;
  for (int i = 0; i < 4; i++) {
    theme_line a = theme_role_line(&t, noise[i], 0);
    ck_assert_msg(a.dash != total, "%s shares the total noise's dash",
                  theme_role_name(noise[i]));
    for (int j = 0; j < i; j++) {
      theme_line b = theme_role_line(&t, noise[j], 0);
      ck_assert_msg(a.dash != b.dash || fabs(a.color.r - b.color.r) > 0.25,
                    "%s and %s", theme_role_name(noise[i]),
                    theme_role_name(noise[j]));
    }
  }
  ck_assert_int_ne(theme_role_line(&t, THEME_ROLE_NOISE_QN, 0).dash, ngref);
}
END_TEST

/* A variant advances the slot's dash: distinct within a slot whatever
 * the slot's own dash (the colour-blind theme's slot 5 is dashed, and
 * its two delta_QN lines were both drawn dashed). */
START_TEST(variants_compose) {
  char path[1024], err[256];
  path_of(path, sizeof path, "themes/colorblind.theme");
  theme t;
  ck_assert_int_eq(theme_load(path, &t, err, sizeof err), 0);
  for (int slot = 0; slot < t.npalette; slot++)
    for (int v = 0; v < 4; v++)
      for (int w = 0; w < v; w++)
        ck_assert_int_ne(theme_curve_line(&t, slot, v).dash,
                         theme_curve_line(&t, slot, w).dash);
  ck_assert_int_eq(theme_curve_line(&t, 5, 0).dash, THEME_DASH_DASHED);
  ck_assert_int_eq(theme_curve_line(&t, 5, 1).dash, THEME_DASH_DOTTED);
  ck_assert_int_eq(theme_role_parse("design-point"), THEME_ROLE_DESIGN_POINT);
  ck_assert_int_eq(theme_role_parse("brown"), -1);
  ck_assert_str_eq(theme_role_name(THEME_ROLE_NG_REFERENCE), "ng-reference");
}
END_TEST

START_TEST(colours_parse) {
  theme_color c;
  ck_assert_int_eq(theme_color_parse("#ff8000", &c), 0);
  ck_assert(fabs(c.r - 1) < 1e-12 && fabs(c.g - 128 / 255.0) < 1e-12 &&
            c.b == 0 && c.a == 1);
  ck_assert_int_eq(theme_color_parse("#0000ff80", &c), 0);
  ck_assert(fabs(c.a - 128 / 255.0) < 1e-12 && c.b == 1);
  ck_assert_int_eq(theme_color_parse("Red", &c), 0);
  ck_assert(c.r == 1 && c.g == 0);
  ck_assert_int_eq(theme_color_parse("mauve", &c), 0);
  ck_assert_int_eq(theme_color_parse("blackish", &c), THEME_EINVAL);
  ck_assert_int_eq(theme_color_parse("#12345", &c), THEME_EINVAL);
  ck_assert_int_eq(theme_color_parse("#gg0000", &c), THEME_EINVAL);
  theme_tui_color k;
  ck_assert_int_eq(theme_tui_color_parse("cyan", &k), 0);
  ck_assert_int_eq(k, 6);
  ck_assert_int_eq(theme_tui_color_parse("default", &k), 0);
  ck_assert_int_eq(k, -1);
  ck_assert_int_eq(theme_tui_color_parse("208", &k), 0);
  ck_assert_int_eq(k, 208);
  ck_assert_int_eq(theme_tui_color_parse("256", &k), THEME_EINVAL);
  ck_assert_int_eq(theme_tui_color_parse("teal", &k), THEME_EINVAL);
  int d;
  ck_assert_int_eq(theme_dash_parse("dashdot", &d), 0);
  ck_assert_int_eq(d, THEME_DASH_DASHDOT);
  ck_assert_int_eq(theme_dash_parse("wavy", &d), THEME_EINVAL);
}
END_TEST

/* Loads a bad file and checks status 2 and the message's prefix. */
static void expect_error(const char *file, const char *line_key,
                         const char *problem) {
  char path[1024], err[512] = "", want[1100];
  path_of(path, sizeof path, file);
  theme t;
  memset(&t, 0x5a, sizeof t);
  theme before = t;
  int st = theme_load(path, &t, err, sizeof err);
  ck_assert_int_eq(st, THEME_EINVAL);
  snprintf(want, sizeof want, "%s:%s", path, line_key);
  ck_assert_msg(strncmp(err, want, strlen(want)) == 0, "got \"%s\", want \"%s\"",
                err, want);
  ck_assert_msg(strstr(err, problem) != NULL, "\"%s\" lacks \"%s\"", err,
                problem);
  ck_assert(memcmp(&t, &before, sizeof t) == 0); /* untouched */
}

START_TEST(bad_files) {
  expect_error("tests/data/themes/bad_color.theme", "9: axis: ",
               "unknown colour \"blackish\"");
  /* a missing top-level key is reported at the first line */
  expect_error("tests/data/themes/bad_missing.theme", "1: grid: ",
               "missing key");
  expect_error("tests/data/themes/bad_nested.theme", "19: font.tick: ",
               "missing key");
  expect_error("tests/data/themes/bad_syntax.theme", "17: ", "syntax error");
  expect_error("tests/data/themes/bad_role.theme", "26: roles.noise-qn: ",
               "unknown dash style \"wavy\"");
}
END_TEST

START_TEST(not_found) {
  char err[512] = "";
  theme t;
  ck_assert_int_eq(theme_load("no-such-theme", &t, err, sizeof err),
                   THEME_ENOTFOUND);
  ck_assert_ptr_nonnull(strstr(err, "no-such-theme"));
  ck_assert_int_eq(theme_load("/nonexistent/x.theme", &t, err, sizeof err),
                   THEME_ENOTFOUND);
  ck_assert_ptr_nonnull(strstr(err, "/nonexistent/x.theme"));
  ck_assert_int_eq(theme_load("", &t, err, sizeof err), THEME_EINVAL);
}
END_TEST

START_TEST(palette_wraps) {
  theme t;
  theme_default(&t);
  theme_color a = theme_palette(&t, 0), b = theme_palette(&t, t.npalette);
  ck_assert(a.r == b.r && a.g == b.g && a.b == b.b);
  theme_color m0 = theme_colormap("viridis", 0), m1 = theme_colormap("viridis", 1);
  ck_assert(m0.b > m0.g && m1.r > 0.9 && m1.g > 0.85);
  theme_color g = theme_colormap("gray", 0.5);
  ck_assert(fabs(g.r - g.g) < 1e-12);
  ck_assert(!theme_colormap_valid("rainbow"));
}
END_TEST

static Suite *suite(void) {
  Suite *s = suite_create("theme");
  TCase *tc = tcase_create("core");
  tcase_add_test(tc, shipped_themes_load);
  tcase_add_test(tc, paper_matches_default);
  tcase_add_test(tc, print_uses_dashes);
  tcase_add_test(tc, print_spectrum_dashes);
  tcase_add_test(tc, variants_compose);
  tcase_add_test(tc, colours_parse);
  tcase_add_test(tc, bad_files);
  tcase_add_test(tc, not_found);
  tcase_add_test(tc, palette_wraps);
  suite_add_tcase(s, tc);
  return s;
}

int main(void) { return testutil_run(suite()); }
