/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Rendering: pixels of known curves, fills and heat maps on a small image
 * surface; output files (sizes, pages, atomic writes, determinism). */
#define _GNU_SOURCE 1 /* memmem */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "plot/plot.h"
#include "testutil.h"

#define W 240
#define H 180

typedef struct {
  cairo_surface_t *s;
  cairo_t *cr;
  theme t;
  plot_axes ax;
} canvas;

static void canvas_open(canvas *c, int xlog, int ylog) {
  theme_default(&c->t);
  c->s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, W, H);
  c->cr = cairo_create(c->s);
  plot_set_color(c->cr, c->t.background);
  cairo_paint(c->cr);
  plot_axes_init(&c->ax, c->cr, &c->t, 0, 0, W, H);
  c->ax.grid = 0;
  c->ax.legend_pos = PLOT_LEGEND_NONE;
  c->ax.xa.scale = xlog ? PLOT_LOG : PLOT_LINEAR;
  c->ax.xa.min = xlog ? 1 : 0;
  c->ax.xa.max = xlog ? 1e4 : 10;
  c->ax.ya.scale = ylog ? PLOT_LOG : PLOT_LINEAR;
  c->ax.ya.min = ylog ? 1 : 0;
  c->ax.ya.max = ylog ? 1e4 : 10;
  char err[128];
  ck_assert_int_eq(plot_axes_layout(&c->ax, err, sizeof err), 0);
  plot_axes_draw(&c->ax);
}

static void canvas_close(canvas *c) {
  cairo_destroy(c->cr);
  cairo_surface_destroy(c->s);
}

/* Colour of the pixel containing page point (x, y), 0..1 (opaque). */
static theme_color pixel(canvas *c, double x, double y) {
  cairo_surface_flush(c->s);
  int i = (int)floor(x), j = (int)floor(y);
  ck_assert(i >= 0 && j >= 0 && i < W && j < H);
  const unsigned char *d = cairo_image_surface_get_data(c->s);
  int stride = cairo_image_surface_get_stride(c->s);
  uint32_t v = *(const uint32_t *)(d + j * stride + 4 * i);
  theme_color col = {((v >> 16) & 255) / 255.0, ((v >> 8) & 255) / 255.0,
                     (v & 255) / 255.0, ((v >> 24) & 255) / 255.0};
  return col;
}

static int same(theme_color a, theme_color b, double tol) {
  return fabs(a.r - b.r) <= tol && fabs(a.g - b.g) <= tol &&
         fabs(a.b - b.b) <= tol;
}

#define ck_color(c, want, tol)                                              \
  do {                                                                      \
    theme_color g_ = (c), w_ = (want);                                      \
    ck_assert_msg(same(g_, w_, tol), "pixel %.3f %.3f %.3f, want %.3f %.3f " \
                  "%.3f", g_.r, g_.g, g_.b, w_.r, w_.g, w_.b);              \
  } while (0)

START_TEST(horizontal_line_pixels) {
  canvas c;
  canvas_open(&c, 0, 0);
  double x[2] = {0, 10}, y[2] = {5, 5};
  plot_style s = plot_style_palette(&c.t, 1, NULL);
  s.width = 3;
  ck_assert_int_eq(plot_line(&c.ax, x, y, 2, &s), 0);
  double Y = plot_y_to_page(&c.ax, 5);
  for (double xv = 1; xv < 10; xv += 1.5) {
    double X = plot_x_to_page(&c.ax, xv);
    ck_color(pixel(&c, X, Y), c.t.palette[1], 0.02);
    ck_color(pixel(&c, X, Y - 6), c.t.background, 0.02);
    ck_color(pixel(&c, X, Y + 6), c.t.background, 0.02);
  }
  canvas_close(&c);
}
END_TEST

/* A right axis of 1 .. 1e4 (log) beside the left 0 .. 10: a line at 100
 * against it lies at mid-height, where the left axis reads 5, and its
 * tick labels leave the data box narrower than without it. */
START_TEST(right_axis_line_pixels) {
  canvas c;
  theme_default(&c.t);
  c.s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, W, H);
  c.cr = cairo_create(c.s);
  plot_set_color(c.cr, c.t.background);
  cairo_paint(c.cr);
  plot_axes_init(&c.ax, c.cr, &c.t, 0, 0, W, H);
  c.ax.grid = 0;
  c.ax.legend_pos = PLOT_LEGEND_NONE;
  c.ax.xa.min = 0;
  c.ax.xa.max = 10;
  c.ax.ya.min = 0;
  c.ax.ya.max = 10;
  c.ax.y2_on = 1;
  c.ax.y2a.scale = PLOT_LOG;
  c.ax.y2a.min = 1;
  c.ax.y2a.max = 1e4;
  plot_axis_set_label(&c.ax.y2a, "right", NULL);
  char err[128];
  ck_assert_int_eq(plot_axes_layout(&c.ax, err, sizeof err), 0);
  double pw_with = c.ax.pw;
  plot_axes_draw(&c.ax);
  double x[2] = {0, 10}, y[2] = {100, 100};
  plot_style s = plot_style_palette(&c.t, 1, NULL);
  s.width = 3;
  s.right = 1;
  ck_assert_int_eq(plot_line(&c.ax, x, y, 2, &s), 0);
  double Y = plot_y2_to_page(&c.ax, 100);
  ck_assert_double_eq_tol(Y, plot_y_to_page(&c.ax, 5), 1e-9);
  for (double xv = 1; xv < 10; xv += 1.5) {
    double X = plot_x_to_page(&c.ax, xv);
    ck_color(pixel(&c, X, Y), c.t.palette[1], 0.02);
    ck_color(pixel(&c, X, Y - 6), c.t.background, 0.02);
  }
  canvas_close(&c);
  canvas plain;
  canvas_open(&plain, 0, 0);
  ck_assert(pw_with < plain.ax.pw - 10);
  canvas_close(&plain);
}
END_TEST

START_TEST(diagonal_line_on_log_axes) {
  canvas c;
  canvas_open(&c, 1, 1);
  /* y = x is the box diagonal; a NaN and a zero break the line */
  double x[6] = {1, 10, 100, 300, 1000, 1e4};
  double y[6] = {1, 10, 100, (double)NAN, 1000, 1e4};
  plot_style s = plot_style_palette(&c.t, 0, NULL);
  s.width = 3;
  ck_assert_int_eq(plot_line(&c.ax, x, y, 6, &s), 0);
  double vals[3] = {3, 30, 3000};
  for (int k = 0; k < 3; k++) {
    double X = plot_x_to_page(&c.ax, vals[k]), Y = plot_y_to_page(&c.ax, vals[k]);
    ck_color(pixel(&c, X, Y), c.t.palette[0], 0.05);
    ck_color(pixel(&c, X + 8, Y), c.t.background, 0.02);
  }
  /* the gap 100 .. 1000 around the NaN */
  double X = plot_x_to_page(&c.ax, 316), Y = plot_y_to_page(&c.ax, 316);
  ck_color(pixel(&c, X, Y), c.t.background, 0.02);
  canvas_close(&c);
}
END_TEST

START_TEST(filled_band) {
  canvas c;
  canvas_open(&c, 0, 0);
  double x[3] = {0, 5, 10}, y0[3] = {2, 2, 2}, y1[3] = {4, 4, 4};
  theme_color fill = {0.1, 0.7, 0.2, 1};
  ck_assert_int_eq(plot_fill_between(&c.ax, x, y0, y1, 3, NULL, fill, "band"),
                   0);
  ck_color(pixel(&c, plot_x_to_page(&c.ax, 5), plot_y_to_page(&c.ax, 3)),
           fill, 0.02);
  ck_color(pixel(&c, plot_x_to_page(&c.ax, 5), plot_y_to_page(&c.ax, 6)),
           c.t.background, 0.02);
  ck_color(pixel(&c, plot_x_to_page(&c.ax, 5), plot_y_to_page(&c.ax, 1)),
           c.t.background, 0.02);
  ck_assert_int_eq(c.ax.nlegend, 1);
  canvas_close(&c);
}
END_TEST

START_TEST(masked_fill_stops_at_crossing) {
  canvas c;
  canvas_open(&c, 0, 0);
  /* signal y1 falls through the noise y0 = 5 at x = 5: shade x < 5 only */
  enum { N = 11 };
  double x[N], noise[N], sig[N];
  unsigned char mask[N];
  for (int i = 0; i < N; i++) {
    x[i] = i;
    noise[i] = 5;
    sig[i] = 10 - i;
    mask[i] = sig[i] > noise[i];
  }
  theme_color fill = {0.9, 0.2, 0.2, 1};
  ck_assert_int_eq(plot_fill_between(&c.ax, x, noise, sig, N, mask, fill,
                                     NULL), 0);
  ck_color(pixel(&c, plot_x_to_page(&c.ax, 2), plot_y_to_page(&c.ax, 6)),
           fill, 0.02);
  /* between the last masked point (4) and the crossing (5) */
  ck_color(pixel(&c, plot_x_to_page(&c.ax, 4.5), plot_y_to_page(&c.ax, 5.2)),
           fill, 0.02);
  ck_color(pixel(&c, plot_x_to_page(&c.ax, 7), plot_y_to_page(&c.ax, 4.5)),
           c.t.background, 0.02);
  ck_color(pixel(&c, plot_x_to_page(&c.ax, 7), plot_y_to_page(&c.ax, 5.5)),
           c.t.background, 0.02);
  canvas_close(&c);
}
END_TEST

START_TEST(hatch_and_reference_lines) {
  canvas c;
  canvas_open(&c, 0, 0);
  ck_assert_int_eq(plot_hatch_region(&c.ax, (double)NAN, 3, (double)NAN,
                                     (double)NAN, "infeasible"), 0);
  /* some hatch-coloured pixels left of x = 3, none right of it */
  int left = 0, right = 0;
  for (double yv = 0.5; yv < 10; yv += 0.25)
    for (double xv = 0.2; xv < 10; xv += 0.2) {
      theme_color p = pixel(&c, plot_x_to_page(&c.ax, xv),
                            plot_y_to_page(&c.ax, yv));
      if (!same(p, c.t.background, 0.1)) {
        if (xv < 2.9) left++;
        if (xv > 3.2) right++;
      }
    }
  ck_assert_int_gt(left, 20);
  ck_assert_int_eq(right, 0);
  plot_style s = plot_style_palette(&c.t, 2, "ref");
  s.width = 3;
  ck_assert_int_eq(plot_vline(&c.ax, 7, &s, NULL), 0);
  ck_color(pixel(&c, plot_x_to_page(&c.ax, 7), plot_y_to_page(&c.ax, 5)),
           c.t.palette[2], 0.02);
  ck_assert_int_eq(plot_hline(&c.ax, 8, &s, NULL), 0);
  ck_color(pixel(&c, plot_x_to_page(&c.ax, 5), plot_y_to_page(&c.ax, 8)),
           c.t.palette[2], 0.02);
  canvas_close(&c);
}
END_TEST

START_TEST(heatmap_cells) {
  canvas c;
  canvas_open(&c, 0, 0);
  double x[2] = {2.5, 7.5}, y[2] = {2.5, 7.5}, z[4] = {1, 2, 3, 4};
  plot_grid g = {2, 2, x, y, z, 0, 0, 0};
  plot_heatmap_opts o = {0, (double)NAN, (double)NAN, "MDM", "kg", NULL};
  char err[128];
  ck_assert_int_eq(plot_heatmap(&c.ax, &g, &o, err, sizeof err), 0);
  ck_color(pixel(&c, plot_x_to_page(&c.ax, 2), plot_y_to_page(&c.ax, 2)),
           theme_colormap(c.t.colormap, 0), 0.02);
  ck_color(pixel(&c, plot_x_to_page(&c.ax, 8), plot_y_to_page(&c.ax, 8)),
           theme_colormap(c.t.colormap, 1), 0.02);
  ck_assert(c.ax.cb_set && c.ax.cb_min == 1 && c.ax.cb_max == 4);
  double lv[1] = {2.5};
  plot_style s = plot_style_palette(&c.t, 4, NULL);
  ck_assert_int_eq(plot_contours(&c.ax, &g, lv, 1, &s, 1, err, sizeof err), 0);
  z[0] = -1;
  o.log = 1;
  o.zmin = -1;
  ck_assert_int_eq(plot_heatmap(&c.ax, &g, &o, err, sizeof err), PLOT_EINVAL);
  canvas_close(&c);
}
END_TEST

START_TEST(legend_avoids_data) {
  canvas c;
  canvas_open(&c, 0, 0);
  c.ax.legend_pos = PLOT_LEGEND_AUTO;
  /* data fills the top half: the legend must go to the bottom */
  enum { N = 50 };
  double x[N], y[N];
  plot_style s = plot_style_palette(&c.t, 0, "curve");
  for (int k = 0; k < 8; k++) {
    for (int i = 0; i < N; i++) {
      x[i] = 10.0 * i / (N - 1);
      y[i] = 6 + k * 0.5;
    }
    plot_line(&c.ax, x, y, N, &s);
    s.label = NULL;
  }
  plot_axes_finish(&c.ax);
  /* the legend (frame, sample line, text) lands in the empty bottom half */
  int dark_bottom = 0;
  for (double yv = 0.5; yv < 4.5; yv += 0.1)
    for (double xv = 0.5; xv < 9.5; xv += 0.1) {
      theme_color p = pixel(&c, plot_x_to_page(&c.ax, xv),
                            plot_y_to_page(&c.ax, yv));
      if (!same(p, c.t.background, 0.15)) dark_bottom++;
    }
  ck_assert_int_gt(dark_bottom, 10);
  canvas_close(&c);
}
END_TEST

/* A reference line's label goes where it crosses no curve: a curve
 * across the top pushes it to the bottom of its line (mission report:
 * "design" ran through the curves at the top). */
START_TEST(ref_label_avoids_curves) {
  canvas c;
  canvas_open(&c, 0, 0);
  double x[2] = {0, 10}, y[2] = {8.5, 8.5};
  plot_style s = plot_style_palette(&c.t, 0, NULL);
  plot_line(&c.ax, x, y, 2, &s);
  plot_style v = plot_style_palette(&c.t, 1, NULL);
  ck_assert_int_eq(plot_vline(&c.ax, 5, &v, "design point"), 0);
  /* ink of the label's colour right of the line: low, not high */
  int top = 0, bottom = 0;
  double X = plot_x_to_page(&c.ax, 5);
  for (double yv = 0.2; yv < 9.8; yv += 0.05)
    for (double dx = 3; dx < 10; dx += 0.5) {
      theme_color p = pixel(&c, X + dx, plot_y_to_page(&c.ax, yv));
      if (same(p, v.color, 0.3)) ++*(yv < 5 ? &bottom : &top);
    }
  ck_assert_int_gt(bottom, 5);
  ck_assert_int_eq(top, 0);
  canvas_close(&c);
}
END_TEST

/* A curve running just above a horizontal reference line along its
 * whole length: the label goes below the line (the "1 cm EWH" of the
 * mission report's field figure sat on a curve above it). */
START_TEST(ref_label_takes_the_other_side) {
  canvas c;
  canvas_open(&c, 0, 0);
  double X0 = plot_x_to_page(&c.ax, 0), X1 = plot_x_to_page(&c.ax, 10);
  double Y = plot_y_to_page(&c.ax, 5);
  double x[2] = {0, 10};
  double yc = plot_page_to_y(&c.ax, Y - 6); /* 6 pt above the line */
  double y[2] = {yc, yc};
  plot_style s = plot_style_palette(&c.t, 0, NULL);
  plot_line(&c.ax, x, y, 2, &s);
  plot_style v = plot_style_palette(&c.t, 1, NULL);
  ck_assert_int_eq(plot_hline(&c.ax, 5, &v, "1 cm EWH"), 0);
  int above = 0, below = 0;
  for (double X = X0 + 1; X < X1 - 1; X += 0.5)
    for (double d = 2; d < 5; d += 0.5) {
      above += same(pixel(&c, X, Y - d), v.color, 0.3);
      below += same(pixel(&c, X, Y + d), v.color, 0.3);
    }
  ck_assert_int_gt(below, 5);
  ck_assert_int_eq(above, 0);
  canvas_close(&c);
}
END_TEST

/* Curves just above and just below along the whole line: no place beside
 * it is free, and its text becomes a legend entry in the line's style. */
START_TEST(ref_label_to_legend_when_hemmed_in) {
  canvas c;
  canvas_open(&c, 0, 0);
  double Y = plot_y_to_page(&c.ax, 5);
  double x[2] = {0, 10};
  plot_style s = plot_style_palette(&c.t, 0, NULL);
  for (int k = -1; k <= 1; k += 2) {
    double yc = plot_page_to_y(&c.ax, Y + 6 * k), y[2] = {yc, yc};
    plot_line(&c.ax, x, y, 2, &s);
  }
  plot_style v = plot_style_palette(&c.t, 1, NULL);
  v.dash = PLOT_DASH_DOTTED;
  int n0 = c.ax.nlegend;
  ck_assert_int_eq(plot_hline(&c.ax, 5, &v, "1 cm EWH"), 0);
  ck_assert_int_eq(c.ax.nlegend, n0 + 1);
  ck_assert_str_eq(c.ax.legend[n0].text, "1 cm EWH");
  ck_assert_int_eq(c.ax.legend[n0].style.dash, PLOT_DASH_DOTTED);
  canvas_close(&c);
}
END_TEST

/* The legend picker, on boxes and segments in page points. */
static const plot_rect BOX = {0, 0, 200, 100};
enum { LW = 50, LH = 30 };

START_TEST(legend_pick_free_corner) {
  plot_rect r;
  /* nothing drawn: the asked-for corner, else NE */
  ck_assert_int_eq(plot_legend_pick(&BOX, LW, LH, PLOT_LEGEND_SW, NULL, 0,
                                    NULL, NULL, &r), PLOT_LEGEND_SW);
  ck_assert_int_eq(plot_legend_pick(&BOX, LW, LH, PLOT_LEGEND_AUTO, NULL, 0,
                                    NULL, NULL, &r), PLOT_LEGEND_NE);
  ck_assert(r.x + r.w <= BOX.w && r.y >= 0 && r.w == LW && r.h == LH);
  /* a curve crossing the top-right corner: the top-left one */
  plot_seg ne = {120, 0, 200, 40};
  ck_assert_int_eq(plot_legend_pick(&BOX, LW, LH, PLOT_LEGEND_AUTO, &ne, 1,
                                    NULL, NULL, &r), PLOT_LEGEND_NW);
  /* a vertical line through the asked-for SW corner: not there */
  plot_seg v = {20, 0, 20, 100};
  ck_assert_int_ne(plot_legend_pick(&BOX, LW, LH, PLOT_LEGEND_SW, &v, 1,
                                    NULL, NULL, &r), PLOT_LEGEND_SW);
  /* a curve passing 1 pt beside a corner's box still counts (margin) */
  plot_legend_rect(&BOX, LW, LH, PLOT_LEGEND_NE, &r);
  plot_seg near = {(float)(r.x - 1), 0, (float)(r.x - 1), 100};
  ck_assert_int_ne(plot_legend_pick(&BOX, LW, LH, PLOT_LEGEND_NE, &near, 1,
                                    NULL, NULL, &r), PLOT_LEGEND_NE);
}
END_TEST

START_TEST(legend_pick_outside) {
  plot_rect r;
  /* two horizontal lines through the top and bottom bands, one through
   * the middle: every corner and edge middle is covered */
  plot_seg s[3] = {{0, 20, 200, 20}, {0, 80, 200, 80}, {0, 50, 200, 50}};
  ck_assert_int_eq(plot_legend_pick(&BOX, LW, LH, PLOT_LEGEND_AUTO, s, 3,
                                    NULL, NULL, &r), PLOT_LEGEND_OUTSIDE);
  /* a legend bigger than the box never goes inside */
  ck_assert_int_eq(plot_legend_pick(&BOX, 300, LH, PLOT_LEGEND_AUTO, NULL, 0,
                                    NULL, NULL, &r), PLOT_LEGEND_OUTSIDE);
}
END_TEST

/* A legend below the axes: as many columns as fit, each as wide as its
 * widest entry (not the widest of all: noise_spec a)'s one long entry
 * kept it to one column). */
START_TEST(legend_columns_fit) {
  const double ew[7] = {90, 60, 50, 55, 40, 140, 70};
  double colw[7];
  /* two columns: 90 (0 2 4 6) + 140 (1 3 5) = 230 */
  ck_assert_int_eq(plot_legend_columns(ew, 7, 240, colw), 2);
  ck_assert_double_eq(colw[0], 90);
  ck_assert_double_eq(colw[1], 140);
  /* three need 90 (0 3 6) + 60 (1 4) + 140 (2 5) = 290, four and five
   * 355 (five tried first) */
  ck_assert_int_eq(plot_legend_columns(ew, 7, 354, colw), 3);
  ck_assert_double_eq(colw[1], 60);
  ck_assert_int_eq(plot_legend_columns(ew, 7, 289, colw), 2);
  ck_assert_int_eq(plot_legend_columns(ew, 7, 355, colw), 5);
  /* nothing fits: one column, the widest entry */
  ck_assert_int_eq(plot_legend_columns(ew, 7, 10, colw), 1);
  ck_assert_double_eq(colw[0], 140);
  ck_assert_int_eq(plot_legend_columns(ew, 1, 1000, colw), 1);
}
END_TEST

START_TEST(cover_length_clips) {
  plot_rect r = {10, 10, 20, 20};
  plot_seg s[3] = {{0, 20, 100, 20},  /* 20 pt inside                */
                   {0, 0, 40, 40},    /* diagonal: 20 sqrt 2 inside   */
                   {50, 50, 60, 60}}; /* outside                      */
  ck_assert_double_eq_tol(plot_cover_length(&r, s, 3), 20 + 20 * sqrt(2),
                          1e-4);
}
END_TEST

/* A reference line on the right edge (x = max) or beyond it is drawn as
 * a marker inside the box, not hidden under the frame. */
START_TEST(reference_line_on_edge_marked) {
  for (int k = 0; k < 2; k++) {
    canvas c;
    canvas_open(&c, 0, 0);
    plot_style s = plot_style_palette(&c.t, 1, NULL);
    ck_assert_int_eq(plot_vline(&c.ax, k ? 10.0 : 25.0, &s, NULL), 0);
    int coloured = 0;
    for (double dx = 2; dx < 8; dx += 0.5)
      for (double dy = 1; dy < 10; dy += 0.5)
        if (same(pixel(&c, c.ax.px + c.ax.pw - dx, c.ax.py + dy), s.color,
                 0.2))
          coloured++;
    ck_assert_msg(coloured > 5, "no marker for a line at %s", k ? "x = max"
                                                                : "x > max");
    canvas_close(&c);
  }
}
END_TEST

/* A figure with text, markup, lines, fills, a heat map and a legend. */
static void draw_figure(cairo_t *cr, const theme *t, double w, double h) {
  plot_set_color(cr, t->background);
  cairo_paint(cr);
  plot_axes ax;
  plot_axes_init(&ax, cr, t, 0, 0, w, h);
  ax.xa.scale = PLOT_LOG;
  ax.xa.min = 1e-4;
  ax.xa.max = 1;
  ax.ya.scale = PLOT_LOG;
  ax.ya.min = 1e-16;
  ax.ya.max = 1e-8;
  ax.colorbar = 1;
  plot_axis_set_label(&ax.xa, "Frequency", "Hz");
  plot_axis_set_label(&ax.ya, "ASD", "m s<sup>-2</sup> Hz<sup>-1/2</sup>");
  snprintf(ax.title, sizeof ax.title, "α<sup>T</sup><sub>3</sub> test");
  char err[128];
  ck_assert_int_eq(plot_axes_layout(&ax, err, sizeof err), 0);
  plot_axes_draw(&ax);
  double gx[3] = {1e-3, 1e-2, 1e-1}, gy[3] = {1e-14, 1e-12, 1e-10}, gz[9];
  for (int i = 0; i < 9; i++) gz[i] = 1.0 + i;
  plot_grid g = {3, 3, gx, gy, gz, 0, 0, 0};
  plot_heatmap_opts o = {1, (double)NAN, (double)NAN, "z", "kg", NULL};
  ck_assert_int_eq(plot_heatmap(&ax, &g, &o, err, sizeof err), 0);
  double x[64], y[64], y2[64];
  for (int i = 0; i < 64; i++) {
    x[i] = pow(10, -4 + 4.0 * i / 63);
    y[i] = 1e-12 * (1 + 1e-3 / x[i]);
    y2[i] = 1e-10 * exp(-x[i] / 0.05);
  }
  plot_style s = plot_style_palette(t, 0, "a<sub>0</sub> noise");
  plot_line(&ax, x, y, 64, &s);
  s = plot_style_palette(t, 1, "signal");
  s.dash = PLOT_DASH_DASHED;
  plot_line(&ax, x, y2, 64, &s);
  plot_fill_between(&ax, x, y, y2, 64, NULL, t->shading[0], "SNR &gt; 1");
  plot_axes_finish(&ax);
}

static int slurp(const char *path, char **buf, size_t *n) {
  FILE *f = fopen(path, "rb");
  if (!f) return -1;
  fseek(f, 0, SEEK_END);
  long len = ftell(f);
  fseek(f, 0, SEEK_SET);
  *buf = malloc((size_t)len + 1);
  *n = fread(*buf, 1, (size_t)len, f);
  (*buf)[*n] = '\0';
  fclose(f);
  return 0;
}

static void render_file(const char *path, int fmt, int pages) {
  theme t;
  theme_default(&t);
  plot_output o;
  char err[256];
  ck_assert_int_eq(plot_surface_open(&o, path, fmt, 300, 220, 0, err,
                                     sizeof err), 0);
  plot_surface_set_title(&o, "test", "determinism");
  for (int p = 0; p < pages; p++) {
    if (p) ck_assert_int_eq(plot_surface_next_page(&o, err, sizeof err), 0);
    draw_figure(o.cr, &t, 300, 220);
  }
  ck_assert_msg(plot_surface_close(&o, err, sizeof err) == 0, "%s", err);
}

static char tmpdir[256];

static void make_tmpdir(void) {
  snprintf(tmpdir, sizeof tmpdir, "/tmp/georeport-plot-XXXXXX");
  ck_assert_ptr_nonnull(mkdtemp(tmpdir));
}

static int dir_entries(const char *dir) {
  char cmd[512];
  snprintf(cmd, sizeof cmd, "ls -A '%s' | wc -l", dir);
  FILE *p = popen(cmd, "r");
  int n = -1;
  if (p) {
    if (fscanf(p, "%d", &n) != 1) n = -1;
    pclose(p);
  }
  return n;
}

START_TEST(deterministic_pdf_svg) {
  make_tmpdir();
  setenv("SOURCE_DATE_EPOCH", "1700000000", 1);
  for (int fmt = PLOT_FMT_PDF; fmt <= PLOT_FMT_SVG; fmt++) {
    char a[300], b[300];
    snprintf(a, sizeof a, "%s/a.%s", tmpdir, plot_format_ext(fmt));
    snprintf(b, sizeof b, "%s/b.%s", tmpdir, plot_format_ext(fmt));
    render_file(a, fmt, 1);
    render_file(b, fmt, 1);
    char *da, *db;
    size_t na, nb;
    ck_assert_int_eq(slurp(a, &da, &na), 0);
    ck_assert_int_eq(slurp(b, &db, &nb), 0);
    ck_assert_uint_gt(na, 1000);
    ck_assert_msg(na == nb && memcmp(da, db, na) == 0,
                  "%s and %s differ", a, b);
    if (fmt == PLOT_FMT_PDF)
      ck_assert_ptr_nonnull(memmem(da, na, "20231114221320", 14));
    else
      ck_assert_ptr_nonnull(strstr(da, "width=\"300pt\""));
    free(da);
    free(db);
    unlink(a);
    unlink(b);
  }
  unsetenv("SOURCE_DATE_EPOCH");
  ck_assert_int_eq(dir_entries(tmpdir), 0); /* no temporary files left */
  rmdir(tmpdir);
}
END_TEST

START_TEST(png_size_and_pages) {
  make_tmpdir();
  char p[300];
  snprintf(p, sizeof p, "%s/f.png", tmpdir);
  render_file(p, PLOT_FMT_PNG, 1);
  cairo_surface_t *s = cairo_image_surface_create_from_png(p);
  ck_assert_int_eq(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
  ck_assert_int_eq(cairo_image_surface_get_width(s), 625);  /* 300pt@150 */
  ck_assert_int_eq(cairo_image_surface_get_height(s), 459); /* 220pt@150 */
  cairo_surface_destroy(s);
  unlink(p);
  snprintf(p, sizeof p, "%s/m.pdf", tmpdir);
  render_file(p, PLOT_FMT_PDF, 3);
  char *d;
  size_t n;
  ck_assert_int_eq(slurp(p, &d, &n), 0);
  ck_assert_msg(memmem(d, n, "/Count 3", 8) != NULL, "%s: not 3 pages", p);
  free(d);
  unlink(p);
  /* pages only exist in PDF */
  theme t;
  theme_default(&t);
  plot_output o;
  char err[256];
  snprintf(p, sizeof p, "%s/x.svg", tmpdir);
  ck_assert_int_eq(plot_surface_open(&o, p, PLOT_FMT_SVG, 100, 100, 0, err,
                                     sizeof err), 0);
  ck_assert_int_eq(plot_surface_next_page(&o, err, sizeof err), PLOT_EINVAL);
  /* nothing at the final name until closed */
  ck_assert_int_ne(access(p, F_OK), 0);
  plot_surface_abort(&o);
  ck_assert_int_ne(access(p, F_OK), 0);
  ck_assert_int_eq(dir_entries(tmpdir), 0);
  rmdir(tmpdir);
}
END_TEST

START_TEST(output_errors) {
  plot_output o;
  char err[256] = "";
  ck_assert_int_eq(plot_surface_open(&o, "/nonexistent-dir/x.pdf", PLOT_FMT_PDF,
                                     100, 100, 0, err, sizeof err), PLOT_EIO);
  ck_assert_ptr_nonnull(strstr(err, "/nonexistent-dir/x.pdf"));
  ck_assert_int_eq(plot_surface_open(&o, "/tmp/x.pdf", 7, 100, 100, 0, err,
                                     sizeof err), PLOT_EINVAL);
  ck_assert_int_eq(plot_surface_open(&o, "/tmp/x.png", PLOT_FMT_PNG, -1, 100, 0,
                                     err, sizeof err), PLOT_EINVAL);
  int f;
  ck_assert_int_eq(plot_format_parse("SVG", &f), 0);
  ck_assert_int_eq(f, PLOT_FMT_SVG);
  ck_assert_int_eq(plot_format_parse("gif", &f), PLOT_EINVAL);
  ck_assert_str_eq(plot_format_ext(PLOT_FMT_PNG), "png");
  unsetenv("SOURCE_DATE_EPOCH");
  ck_assert(plot_source_date_epoch() == 946684800LL);
}
END_TEST

START_TEST(markup_text_sizes) {
  /* superscripts are smaller than their base (Pango 1.50 would size them
   * from the context default), and bad markup falls back to plain text */
  theme t;
  theme_default(&t);
  cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 10, 10);
  cairo_t *cr = cairo_create(s);
  double w0, h0, w1, h1, w2, h2;
  plot_text_size(cr, &t, "10", 10, 0, &w0, &h0);
  plot_text_size(cr, &t, "10<sup>-12</sup>", 10, 0, &w1, &h1);
  plot_text_size(cr, &t, "10-12", 10, 0, &w2, &h2);
  ck_assert(h0 > 5 && h0 < 20);
  ck_assert(h1 < 1.6 * h0);
  ck_assert(w1 > w0 && w1 < w2);
  plot_text_size(cr, &t, "a <b unclosed", 10, 0, &w1, &h1);
  ck_assert(w1 > w0 && h1 < 1.6 * h0);
  /* a theme family that does not exist falls back to Sans */
  snprintf(t.font_family, sizeof t.font_family, "No Such Font Family");
  plot_text_size(cr, &t, "10", 10, 0, &w1, &h1);
  ck_assert(fabs(h1 - h0) < 0.35 * h0);
  /* wrapping */
  theme_default(&t);
  plot_text_size(cr, &t, "a long caption that certainly needs wrapping here",
                 10, 60, &w1, &h1);
  ck_assert(w1 <= 61 && h1 > 2 * h0);
  cairo_destroy(cr);
  cairo_surface_destroy(s);
}
END_TEST

static Suite *suite(void) {
  Suite *s = suite_create("plot_render");
  TCase *tc = tcase_create("core");
  tcase_set_timeout(tc, 60);
  tcase_add_test(tc, horizontal_line_pixels);
  tcase_add_test(tc, right_axis_line_pixels);
  tcase_add_test(tc, diagonal_line_on_log_axes);
  tcase_add_test(tc, filled_band);
  tcase_add_test(tc, masked_fill_stops_at_crossing);
  tcase_add_test(tc, hatch_and_reference_lines);
  tcase_add_test(tc, heatmap_cells);
  tcase_add_test(tc, legend_avoids_data);
  tcase_add_test(tc, legend_pick_free_corner);
  tcase_add_test(tc, legend_pick_outside);
  tcase_add_test(tc, legend_columns_fit);
  tcase_add_test(tc, ref_label_avoids_curves);
  tcase_add_test(tc, ref_label_takes_the_other_side);
  tcase_add_test(tc, ref_label_to_legend_when_hemmed_in);
  tcase_add_test(tc, cover_length_clips);
  tcase_add_test(tc, reference_line_on_edge_marked);
  tcase_add_test(tc, deterministic_pdf_svg);
  tcase_add_test(tc, png_size_and_pages);
  tcase_add_test(tc, output_errors);
  tcase_add_test(tc, markup_text_sizes);
  suite_add_tcase(s, tc);
  return s;
}

int main(void) { return testutil_run(suite()); }
