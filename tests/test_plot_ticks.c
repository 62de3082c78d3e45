/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Tick generation, label formatting, markup and axis transforms. */
#include <math.h>
#include <string.h>

#include "plot/plot.h"
#include "locale_util.h"
#include "testutil.h"

static int count_major(const plot_ticks *t) {
  int n = 0;
  for (int i = 0; i < t->n; i++) n += t->t[i].major;
  return n;
}

static const plot_tick *find_tick(const plot_ticks *t, double v) {
  for (int i = 0; i < t->n; i++)
    if (fabs(t->t[i].value - v) <= 1e-9 * fmax(1e-300, fabs(v)) ||
        (v == 0 && fabs(t->t[i].value) < 1e-12))
      return &t->t[i];
  return NULL;
}

static const char *label_at(const plot_ticks *t, double v) {
  const plot_tick *k = find_tick(t, v);
  ck_assert_msg(k != NULL, "no tick at %g", v);
  return k ? k->label : "";
}

static int major_at(const plot_ticks *t, double v) {
  const plot_tick *k = find_tick(t, v);
  ck_assert_msg(k != NULL, "no tick at %g", v);
  return k ? k->major : -1;
}

static void assert_sorted_in(const plot_ticks *t, double lo, double hi) {
  for (int i = 0; i < t->n; i++) {
    ck_assert_msg(t->t[i].value >= lo - 1e-9 * fabs(hi - lo) &&
                      t->t[i].value <= hi + 1e-9 * fabs(hi - lo),
                  "tick %g outside [%g, %g]", t->t[i].value, lo, hi);
    if (i) ck_assert(t->t[i].value > t->t[i - 1].value);
    if (t->t[i].major) ck_assert(t->t[i].label[0] != '\0');
    else ck_assert(t->t[i].label[0] == '\0');
  }
}

START_TEST(linear_basic) {
  plot_ticks t;
  ck_assert_int_eq(plot_ticks_linear(0, 10, 6, &t), 0);
  assert_sorted_in(&t, 0, 10);
  ck_assert_rel(t.step, 2, 1e-12);
  ck_assert_int_eq(count_major(&t), 6);
  ck_assert_str_eq(label_at(&t, 0), "0");
  ck_assert_str_eq(label_at(&t, 10), "10");
  ck_assert_int_eq(major_at(&t, 1), 0); /* minor between 0 and 2 */
}
END_TEST

START_TEST(linear_odd_ranges) {
  plot_ticks t;
  ck_assert_int_eq(plot_ticks_linear(0.37, 0.41, 6, &t), 0);
  assert_sorted_in(&t, 0.37, 0.41);
  ck_assert_rel(t.step, 0.01, 1e-9);
  ck_assert_int_eq(count_major(&t), 5);
  ck_assert_str_eq(label_at(&t, 0.37), "0.37");
  ck_assert_str_eq(label_at(&t, 0.40), "0.40");

  ck_assert_int_eq(plot_ticks_linear(-3, 17, 6, &t), 0);
  assert_sorted_in(&t, -3, 17);
  ck_assert_rel(t.step, 5, 1e-12);
  ck_assert_str_eq(label_at(&t, 0), "0");
  ck_assert_str_eq(label_at(&t, 15), "15");
  ck_assert_int_eq(major_at(&t, -2), 0);
  ck_assert_ptr_null(find_tick(&t, -5));
  /* every major is a multiple of the step, 1-2-5 */
  for (int i = 0; i < t.n; i++)
    if (t.t[i].major) {
      double k = t.t[i].value / t.step;
      ck_assert(fabs(k - round(k)) < 1e-9);
    }
  /* tiny and huge numbers use powers of ten */
  ck_assert_int_eq(plot_ticks_linear(0, 4e-7, 5, &t), 0);
  ck_assert_str_eq(label_at(&t, 2e-7), "2×10<sup>-7</sup>");
  ck_assert_int_eq(plot_ticks_linear(0, 3e5, 4, &t), 0);
  ck_assert_str_eq(label_at(&t, 1e5), "10<sup>5</sup>");
}
END_TEST

START_TEST(linear_reversed_degenerate) {
  plot_ticks a, b;
  ck_assert_int_eq(plot_ticks_linear(17, -3, 6, &a), 0);
  ck_assert_int_eq(plot_ticks_linear(-3, 17, 6, &b), 0);
  ck_assert_int_eq(a.n, b.n);
  for (int i = 0; i < a.n; i++) ck_assert(a.t[i].value == b.t[i].value);
  ck_assert_int_eq(plot_ticks_linear(5, 5, 6, &a), 0);
  ck_assert(count_major(&a) >= 2);
  ck_assert_ptr_nonnull(find_tick(&a, 5));
  ck_assert_int_eq(plot_ticks_linear(0, 0, 6, &a), 0);
  ck_assert(count_major(&a) >= 2);
  ck_assert_int_eq(plot_ticks_linear((double)NAN, 1, 6, &a), PLOT_EINVAL);
  ck_assert_int_eq(plot_ticks_linear(0, (double)INFINITY, 6, &a), PLOT_EINVAL);
}
END_TEST

START_TEST(log_many_decades) {
  plot_ticks t;
  ck_assert_int_eq(plot_ticks_log(1e-18, 1e-10, 6, &t), 0);
  assert_sorted_in(&t, 1e-18, 1e-10);
  ck_assert_int_eq(count_major(&t), 9);
  ck_assert_str_eq(label_at(&t, 1e-12), "10<sup>-12</sup>");
  ck_assert_str_eq(label_at(&t, 1e-18), "10<sup>-18</sup>");
  ck_assert_int_eq(major_at(&t, 3e-15), 0);
  /* 2..9 minors in every decade: 8 decades x 8 */
  ck_assert_int_eq(t.n - count_major(&t), 64);
  /* very many decades: fewer labels, no minors */
  ck_assert_int_eq(plot_ticks_log(1e-30, 1e10, 6, &t), 0);
  ck_assert(count_major(&t) <= 9);
  ck_assert(count_major(&t) >= 4);
  ck_assert(t.step > 1);
  ck_assert_str_eq(label_at(&t, 1), "10<sup>0</sup>");
}
END_TEST

START_TEST(log_one_decade) {
  plot_ticks t;
  ck_assert_int_eq(plot_ticks_log(1, 10, 6, &t), 0);
  assert_sorted_in(&t, 1, 10);
  ck_assert_str_eq(label_at(&t, 2), "2");
  ck_assert_str_eq(label_at(&t, 5), "5");
  ck_assert_int_eq(major_at(&t, 3), 0);
  ck_assert(count_major(&t) >= 3);
  /* under one decade, far from 1: mantissa times a power of ten */
  ck_assert_int_eq(plot_ticks_log(2e-13, 9e-13, 6, &t), 0);
  assert_sorted_in(&t, 2e-13, 9e-13);
  ck_assert(count_major(&t) >= 3);
  ck_assert_str_eq(label_at(&t, 5e-13), "5×10<sup>-13</sup>");
  /* a narrow range falls back to linear ticks */
  ck_assert_int_eq(plot_ticks_log(0.37, 0.41, 6, &t), 0);
  assert_sorted_in(&t, 0.37, 0.41);
  ck_assert(count_major(&t) >= 3);
  ck_assert_ptr_nonnull(find_tick(&t, 0.39));
}
END_TEST

/* One label format an axis (fignewreg a): 10^6, 5x10^5, 2x10^5, 10^5,
 * then 50000, 20000): across 10^5 or 10^-3 every label is a power of
 * ten; within them every label is plain. */
START_TEST(log_one_format_per_axis) {
  static const double ranges[][2] = {{3e3, 1.2e6}, {2e-4, 0.05}, {2, 300},
                                     {0.5, 40}, {4e4, 3e5}};
  for (size_t r = 0; r < sizeof ranges / sizeof ranges[0]; r++) {
    plot_ticks t;
    ck_assert_int_eq(plot_ticks_log(ranges[r][0], ranges[r][1], 6, &t), 0);
    int power = 0, plain = 0;
    for (int i = 0; i < t.n; i++) {
      if (!t.t[i].label[0]) continue;
      if (strstr(t.t[i].label, "<sup>")) power++;
      else plain++;
    }
    ck_assert_msg(power == 0 || plain == 0,
                  "%g..%g: %d labels in powers of ten, %d plain",
                  ranges[r][0], ranges[r][1], power, plain);
    ck_assert_int_ge(power + plain, PLOT_MIN_LABELS);
  }
  plot_ticks t;
  ck_assert_int_eq(plot_ticks_log(3e3, 1.2e6, 6, &t), 0);
  ck_assert_str_eq(label_at(&t, 5e4), "5×10<sup>4</sup>");
  ck_assert_str_eq(label_at(&t, 1e4), "10<sup>4</sup>");
  ck_assert_int_eq(plot_ticks_log(2, 300, 6, &t), 0);
  ck_assert_str_eq(label_at(&t, 20), "20");
}
END_TEST

START_TEST(log_reversed_invalid) {
  plot_ticks a, b;
  ck_assert_int_eq(plot_ticks_log(1e-10, 1e-18, 6, &a), 0);
  ck_assert_int_eq(plot_ticks_log(1e-18, 1e-10, 6, &b), 0);
  ck_assert_int_eq(a.n, b.n);
  ck_assert_int_eq(plot_ticks_log(0, 1, 6, &a), PLOT_EINVAL);
  ck_assert_int_eq(plot_ticks_log(-1, 1, 6, &a), PLOT_EINVAL);
  ck_assert_int_eq(plot_ticks_log(1, (double)NAN, 6, &a), PLOT_EINVAL);
  ck_assert_int_eq(plot_ticks_log(1e-12, 1e-12, 6, &a), 0);
  ck_assert_ptr_nonnull(find_tick(&a, 1e-12));
}
END_TEST

START_TEST(format_labels) {
  char b[64];
  plot_format_tick(1e-12, 1, 1, b, sizeof b);
  ck_assert_str_eq(b, "10<sup>-12</sup>");
  plot_format_tick(1e3, 1, 1, b, sizeof b);
  ck_assert_str_eq(b, "10<sup>3</sup>");
  plot_format_tick(2e-12, 1, 1, b, sizeof b);
  ck_assert_str_eq(b, "2×10<sup>-12</sup>");
  plot_format_tick(0.375, 0.005, 0, b, sizeof b);
  ck_assert_str_eq(b, "0.375");
  plot_format_tick(1e-17, 0.5, 0, b, sizeof b);
  ck_assert_str_eq(b, "0");
  plot_format_tick(-3, 1, 0, b, sizeof b);
  ck_assert_str_eq(b, "-3");
  plot_format_number(1.23456e-12, 3, 1, b, sizeof b);
  ck_assert_str_eq(b, "1.23×10<sup>-12</sup>");
  plot_format_number(1.23456e-12, 3, 0, b, sizeof b);
  ck_assert_str_eq(b, "1.23e-12");
  plot_format_number(200e3, 3, 0, b, sizeof b);
  ck_assert_str_eq(b, "2e5");
  plot_format_number(2500, 3, 0, b, sizeof b);
  ck_assert_str_eq(b, "2500");
  plot_format_number(0.025, 2, 0, b, sizeof b);
  ck_assert_str_eq(b, "0.025");
  plot_format_number((double)NAN, 3, 0, b, sizeof b);
  ck_assert_str_eq(b, "NaN");
  /* truncation is safe and reports the full length */
  char s[6];
  int n = plot_format_number(1.5e-12, 2, 1, s, sizeof s);
  ck_assert_int_gt(n, 5);
  ck_assert_int_eq((int)strlen(s), 5);
}
END_TEST

START_TEST(format_locale_independent) {
  if (!locale_util_use_comma()) return;
  char b[64];
  plot_format_tick(0.375, 0.005, 0, b, sizeof b);
  ck_assert_str_eq(b, "0.375");
  plot_format_number(1.5e-12, 2, 1, b, sizeof b);
  ck_assert_str_eq(b, "1.5×10<sup>-12</sup>");
  plot_ticks t;
  plot_ticks_linear(0.37, 0.41, 6, &t);
  ck_assert_str_eq(label_at(&t, 0.38), "0.38");
  setlocale(LC_ALL, "C");
}
END_TEST

START_TEST(markup_from_ascii) {
  static const char *const cases[][2] = {
      {"alpha^T_3", "α<sup>T</sup><sub>3</sub>"},
      {"alpha^T_3,DM", "α<sup>T</sup><sub>3,DM</sub>"},
      {"alpha^T_3 (L1)", "α<sup>T</sup><sub>3</sub> (L1)"},
      {"m s^-2 Hz^-1/2", "m s<sup>-2</sup> Hz<sup>-1/2</sup>"},
      {"Delta_1 & delta_QN < mu", "Δ<sub>1</sub> &amp; δ<sub>QN</sub> &lt; µ"},
      {"1/sqrt(Hz)", "1/√Hz"},
      {"x^{2}_{ab}", "x<sup>2</sup><sub>ab</sub>"},
  };
  char b[128];
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    plot_markup_from_ascii(cases[i][0], b, sizeof b);
    ck_assert_str_eq(b, cases[i][1]);
  }
  plot_markup_escape("a<b>&", b, sizeof b);
  ck_assert_str_eq(b, "a&lt;b&gt;&amp;");
}
END_TEST

START_TEST(axis_transforms) {
  plot_axis a = {0};
  a.scale = PLOT_LINEAR;
  a.min = -3;
  a.max = 17;
  ck_assert_rel(plot_axis_frac(&a, -3), 0, 1e-15);
  ck_assert_rel(plot_axis_frac(&a, 7), 0.5, 1e-15);
  ck_assert_rel(plot_axis_value(&a, 0.25), 2, 1e-15);
  ck_assert(isnan(plot_axis_frac(&a, (double)NAN)));
  a.scale = PLOT_LOG;
  a.min = 1e-18;
  a.max = 1e-10;
  ck_assert_rel(plot_axis_frac(&a, 1e-14), 0.5, 1e-12);
  ck_assert_rel(plot_axis_value(&a, 0.25), 1e-16, 1e-12);
  ck_assert(isnan(plot_axis_frac(&a, 0)));
  ck_assert(isnan(plot_axis_frac(&a, -1)));
  /* reversed axis */
  a.min = 1e-10;
  a.max = 1e-18;
  ck_assert_rel(plot_axis_frac(&a, 1e-10), 0, 1e-12);
  ck_assert_rel(plot_axis_frac(&a, 1e-18), 1, 1e-12);

  /* page transforms of laid-out axes round-trip */
  theme t;
  theme_default(&t);
  cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 300, 200);
  cairo_t *cr = cairo_create(s);
  plot_axes ax;
  plot_axes_init(&ax, cr, &t, 0, 0, 300, 200);
  ax.xa.scale = PLOT_LOG;
  ax.xa.min = 1e3;
  ax.xa.max = 1e6;
  ax.ya.min = 0;
  ax.ya.max = 10;
  char err[128];
  ck_assert_int_eq(plot_axes_layout(&ax, err, sizeof err), 0);
  ck_assert(ax.pw > 100 && ax.ph > 100);
  ck_assert_rel(plot_x_to_page(&ax, 1e3), ax.px, 1e-12);
  ck_assert_rel(plot_x_to_page(&ax, 1e6), ax.px + ax.pw, 1e-12);
  ck_assert_rel(plot_y_to_page(&ax, 0), ax.py + ax.ph, 1e-12);
  ck_assert_rel(plot_y_to_page(&ax, 10), ax.py, 1e-12);
  ck_assert_rel(plot_page_to_x(&ax, plot_x_to_page(&ax, 3.3e4)), 3.3e4, 1e-12);
  ck_assert_rel(plot_page_to_y(&ax, plot_y_to_page(&ax, 7.5)), 7.5, 1e-12);
  /* bad ranges are reported */
  ax.xa.min = -1;
  ck_assert_int_eq(plot_axes_layout(&ax, err, sizeof err), PLOT_EINVAL);
  ck_assert_ptr_nonnull(strstr(err, "log"));
  ax.xa.min = 1;
  ax.xa.max = (double)INFINITY;
  ck_assert_int_eq(plot_axes_layout(&ax, err, sizeof err), PLOT_EINVAL);
  cairo_destroy(cr);
  cairo_surface_destroy(s);
}
END_TEST

START_TEST(marching_squares) {
  /* z = x + y on a 3x3 grid: level 2 is the anti-diagonal */
  double x[3] = {0, 1, 2}, y[3] = {0, 1, 2}, z[9];
  for (int j = 0; j < 3; j++)
    for (int i = 0; i < 3; i++) z[j * 3 + i] = x[i] + y[j];
  plot_grid g = {3, 3, x, y, z, 0, 0, 0};
  size_t n = plot_marching_squares(&g, 1.5, NULL, NULL);
  ck_assert_uint_eq(n, 3);
  ck_assert_uint_eq(plot_marching_squares(&g, 10, NULL, NULL), 0);
  z[4] = (double)NAN; /* cells touching a NaN are skipped */
  ck_assert_uint_eq(plot_marching_squares(&g, 1.5, NULL, NULL), 0);
}
END_TEST

static void first_x(double x0, double y0, double x1, double y1, void *ctx) {
  (void)y0;
  (void)x1;
  (void)y1;
  double *x = ctx;
  if (isnan(*x)) *x = x0;
}

/* z = 10^x at x = 1, 2 (one cell): the contour of 10^1.5 lies halfway,
 * x = 1.5, when z is interpolated in log (a log colour scale), at
 * x = 1 + (10^1.5 - 10)/90 = 1.24 in linear z, and at sqrt(2), halfway
 * in log x, on a log x axis. */
START_TEST(marching_squares_log) {
  double x[2] = {1, 2}, y[2] = {0, 1}, z[4] = {10, 100, 10, 100};
  double level = pow(10.0, 1.5), at;
  plot_grid g = {2, 2, x, y, z, 0, 0, 1};
  at = (double)NAN;
  ck_assert_uint_eq(plot_marching_squares(&g, level, first_x, &at), 1);
  ck_assert_double_eq_tol(at, 1.5, 1e-12);
  g.zlog = 0;
  at = (double)NAN;
  plot_marching_squares(&g, level, first_x, &at);
  ck_assert_double_eq_tol(at, 1.0 + (level - 10.0) / 90.0, 1e-12);
  g.zlog = g.xlog = 1;
  at = (double)NAN;
  plot_marching_squares(&g, level, first_x, &at);
  ck_assert_double_eq_tol(at, sqrt(2.0), 1e-12);
  /* zero or negative values have no log: those cells are skipped */
  z[0] = 0.0;
  ck_assert_uint_eq(plot_marching_squares(&g, level, NULL, NULL), 0);
}
END_TEST

/* Issue 12: every range gets 4 to 10 labelled ticks, inside the range,
 * with distinct labels -- log axes from 1e-300 to 1e300 and within one
 * decade, linear axes with negatives, across 0 and far from 0. */
static void assert_labelled(const plot_ticks *t, double lo, double hi,
                            const char *what) {
  int n = count_major(t);
  ck_assert_msg(n >= PLOT_MIN_LABELS && n <= PLOT_MAX_LABELS,
                "%s [%g, %g]: %d labelled ticks", what, lo, hi, n);
  assert_sorted_in(t, lo, hi);
  for (int i = 0; i < t->n; i++)
    for (int j = i + 1; t->t[i].major && j < t->n; j++)
      ck_assert_msg(!t->t[j].major || strcmp(t->t[i].label, t->t[j].label),
                    "%s [%g, %g]: label %s twice", what, lo, hi,
                    t->t[i].label);
}

START_TEST(labelled_ticks_any_range) {
  static const double logr[][2] = {
      {1e-185, 1e-3}, {1e-300, 1e300}, {1e-18, 1e-10}, {1e-30, 1e10},
      {1, 10},        {2e-13, 9e-13},  {0.37, 0.41},   {1.001, 1.002},
      {1, 100},       {0.11, 999},     {0.5, 5000},    {3e-7, 4e-7},
      {1e-12, 1e-12}, {7.3e5, 7.31e5}, {1e-95, 1e-3},  {1e-200, 1e-180}};
  static const double linr[][2] = {
      {0, 10},    {-3, 17},     {-17, -3},     {-1e-9, 1e-9},
      {0.37, 0.41}, {-1e300, 1e300}, {1e6, 1e6 + 1}, {-5, 5},
      {0, 4e-7},  {1, 1.000001}, {-0.001, 0.0035}, {5, 5}};
  plot_ticks t;
  for (int target = 0; target <= 12; target += 3) {
    for (size_t i = 0; i < sizeof logr / sizeof logr[0]; i++) {
      ck_assert_int_eq(plot_ticks_log(logr[i][0], logr[i][1], target, &t), 0);
      double lo = logr[i][0], hi = logr[i][1];
      if (lo == hi) lo /= sqrt(10.0), hi *= sqrt(10.0);
      assert_labelled(&t, lo, hi, "log");
    }
    for (size_t i = 0; i < sizeof linr / sizeof linr[0]; i++) {
      ck_assert_int_eq(plot_ticks_linear(linr[i][0], linr[i][1], target, &t),
                       0);
      double lo = linr[i][0], hi = linr[i][1];
      if (lo == hi) lo -= fabs(lo) / 10, hi += fabs(hi) / 10;
      assert_labelled(&t, lo, hi, "linear");
    }
  }
  /* the mission report's first figure: labels over the whole axis */
  ck_assert_int_eq(plot_ticks_log(1e-185, 1e-3, 6, &t), 0);
  ck_assert_int_eq(major_at(&t, 1e-20), 1);
  ck_assert_int_eq(major_at(&t, 1e-180), 1);
}
END_TEST

/* Ten decades: minors at 2..9 x 10^n when a decade has 30 pt or more,
 * only the decades (labelled or not) when it has less. */
START_TEST(log_minors_thinned_on_short_axes) {
  plot_ticks t;
  plot_ticks_log(1e-5, 1e5, 6, &t);
  ck_assert_ptr_nonnull(find_tick(&t, 2e-3));
  int before = t.n, majors = count_major(&t);
  plot_ticks_thin_log(&t, 1e-5, 1e5, 10 * PLOT_LOG_MINOR_DECADE_PT);
  ck_assert_int_eq(t.n, before); /* 30 pt a decade: kept */
  plot_ticks_thin_log(&t, 1e-5, 1e5, 150.0);
  ck_assert_int_eq(count_major(&t), majors);
  ck_assert_int_eq(t.n, 11); /* 1e-5 .. 1e5, every decade */
  ck_assert_ptr_null(find_tick(&t, 2e-3));
  ck_assert_ptr_nonnull(find_tick(&t, 1e-3));
  assert_sorted_in(&t, 1e-5, 1e5);
}
END_TEST

static Suite *suite(void) {
  Suite *s = suite_create("plot_ticks");
  TCase *tc = tcase_create("core");
  tcase_add_test(tc, linear_basic);
  tcase_add_test(tc, linear_odd_ranges);
  tcase_add_test(tc, linear_reversed_degenerate);
  tcase_add_test(tc, log_many_decades);
  tcase_add_test(tc, log_one_decade);
  tcase_add_test(tc, log_reversed_invalid);
  tcase_add_test(tc, labelled_ticks_any_range);
  tcase_add_test(tc, format_labels);
  tcase_add_test(tc, format_locale_independent);
  tcase_add_test(tc, markup_from_ascii);
  tcase_add_test(tc, axis_transforms);
  tcase_add_test(tc, marching_squares);
  tcase_add_test(tc, marching_squares_log);
  tcase_add_test(tc, log_one_format_per_axis);
  tcase_add_test(tc, log_minors_thinned_on_short_axes);
  suite_add_tcase(s, tc);
  return s;
}

int main(void) { return testutil_run(suite()); }
