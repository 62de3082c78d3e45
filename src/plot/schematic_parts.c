/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Drawing primitives of the schematics. */
#include <math.h>
#include <stdio.h>

#include "plot_internal.h"
#include "schematic_internal.h"

theme_color sch_mix(theme_color a, theme_color b, double f) {
  theme_color c = {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g),
                   a.b + f * (b.b - a.b), a.a + f * (b.a - a.a)};
  return c;
}

theme_color sch_alpha(theme_color a, double alpha) {
  a.a = alpha;
  return a;
}

theme_line sch_noise_line(const sch_ctx *c, int which) {
  /* the theme's noise roles: their colours and dashes stay apart in
   * every theme (the print theme's are grey, told apart by dash) */
  static const int role[4] = {THEME_ROLE_NOISE_LPN, THEME_ROLE_NOISE_QN,
                              THEME_ROLE_NOISE_AN, THEME_ROLE_NOISE_NG};
  return theme_role_line(c->t, role[which & 3], 0);
}

theme_color sch_noise_color(const sch_ctx *c, int which) {
  return sch_noise_line(c, which).color;
}

void sch_text(const sch_ctx *c, double x, double y, const char *markup,
              double size, theme_color col, int anchor) {
  plot_text(c->cr, c->t, x, y, markup, size / c->s, col, anchor, 0, 0);
  double w, h;
  plot_text_size(c->cr, c->t, markup, size / c->s, 0, &w, &h);
  double fx = anchor % 3 * 0.5, fy = anchor / 3 * 0.5;
  plot_record_text(c->cr, x - fx * w, y - fy * h, w, h, markup);
}

double sch_text_width(const sch_ctx *c, const char *markup, double size) {
  double w = 0;
  plot_text_size(c->cr, c->t, markup, size / c->s, 0, &w, NULL);
  return w;
}

void sch_line(const sch_ctx *c, double x0, double y0, double x1, double y1,
              theme_color col, double w, int dash) {
  plot_style s = {col, w, dash, NULL, 0};
  cairo_save(c->cr);
  plot_apply_style(c->cr, c->t, &s);
  cairo_move_to(c->cr, x0, y0);
  cairo_line_to(c->cr, x1, y1);
  cairo_stroke(c->cr);
  cairo_restore(c->cr);
}

static void head(cairo_t *cr, double x, double y, double ang, double L) {
  cairo_move_to(cr, x, y);
  cairo_line_to(cr, x - L * cos(ang - 0.38), y - L * sin(ang - 0.38));
  cairo_line_to(cr, x - L * cos(ang + 0.38), y - L * sin(ang + 0.38));
  cairo_close_path(cr);
  cairo_fill(cr);
}

void sch_arrow(const sch_ctx *c, double x0, double y0, double x1, double y1,
               theme_color col, double w, int head_end, int head_start) {
  cairo_t *cr = c->cr;
  double ang = atan2(y1 - y0, x1 - x0), L = 3.5 + 2.2 * w;
  double len = hypot(x1 - x0, y1 - y0);
  if (len < 1e-9) return;
  double ux = (x1 - x0) / len, uy = (y1 - y0) / len;
  /* stop the shaft inside the heads so the tips stay sharp */
  double sx0 = x0 + (head_start ? ux * L * 0.8 : 0);
  double sy0 = y0 + (head_start ? uy * L * 0.8 : 0);
  double sx1 = x1 - (head_end ? ux * L * 0.8 : 0);
  double sy1 = y1 - (head_end ? uy * L * 0.8 : 0);
  sch_line(c, sx0, sy0, sx1, sy1, col, w, PLOT_DASH_SOLID);
  cairo_save(cr);
  plot_set_color(cr, col);
  if (head_end) head(cr, x1, y1, ang, L);
  if (head_start) head(cr, x0, y0, ang + M_PI, L);
  cairo_restore(cr);
}

void sch_dimension(const sch_ctx *c, double x0, double y0, double x1,
                   double y1, const char *label, int anchor) {
  theme_color fg = c->t->foreground;
  sch_arrow(c, x0, y0, x1, y1, fg, 0.6, 1, 1);
  double len = hypot(x1 - x0, y1 - y0);
  if (len > 0) {
    double nx = -(y1 - y0) / len * 3, ny = (x1 - x0) / len * 3;
    sch_line(c, x0 - nx, y0 - ny, x0 + nx, y0 + ny, fg, 0.6, 0);
    sch_line(c, x1 - nx, y1 - ny, x1 + nx, y1 + ny, fg, 0.6, 0);
  }
  if (label && *label)
    sch_text(c, (x0 + x1) / 2, (y0 + y1) / 2, label, c->t->font_label, fg,
             anchor);
}

void sch_satellite(const sch_ctx *c, double x, double y, double size,
                   theme_color body) {
  cairo_t *cr = c->cr;
  double bw = size, bh = size * 0.62, pw = size * 0.75, ph = size * 0.34;
  theme_color panel = {0.16, 0.25, 0.52, 1};
  if (c->t->background.r + c->t->background.g + c->t->background.b < 1.5)
    panel = (theme_color){0.35, 0.5, 0.85, 1};
  theme_color edge = c->t->foreground;
  cairo_save(cr);
  cairo_set_line_width(cr, 0.5);
  cairo_set_dash(cr, NULL, 0, 0);
  for (int s = -1; s <= 1; s += 2) {
    double px0 = s < 0 ? x - bw / 2 - pw : x + bw / 2;
    plot_set_color(cr, edge);
    cairo_move_to(cr, s < 0 ? px0 + pw : px0, y);
    cairo_line_to(cr, s < 0 ? x - bw / 2 : px0 + 0.01, y);
    cairo_stroke(cr);
    double gap = size * 0.08;
    double rx = s < 0 ? px0 : px0 + gap;
    double rw = pw - gap;
    cairo_rectangle(cr, rx, y - ph / 2, rw, ph);
    plot_set_color(cr, panel);
    cairo_fill_preserve(cr);
    plot_set_color(cr, edge);
    cairo_stroke(cr);
    theme_color grid = sch_alpha(c->t->background, 0.55);
    plot_set_color(cr, grid);
    cairo_set_line_width(cr, 0.3);
    for (int k = 1; k < 3; k++) {
      cairo_move_to(cr, rx + rw * k / 3, y - ph / 2);
      cairo_line_to(cr, rx + rw * k / 3, y + ph / 2);
    }
    cairo_move_to(cr, rx, y);
    cairo_line_to(cr, rx + rw, y);
    cairo_stroke(cr);
    cairo_set_line_width(cr, 0.5);
  }
  cairo_rectangle(cr, x - bw / 2, y - bh / 2, bw, bh);
  plot_set_color(cr, body);
  cairo_fill_preserve(cr);
  plot_set_color(cr, edge);
  cairo_stroke(cr);
  cairo_restore(cr);
}

static void rounded(cairo_t *cr, double x, double y, double w, double h,
                    double r) {
  if (r > w / 2) r = w / 2;
  if (r > h / 2) r = h / 2;
  cairo_new_sub_path(cr);
  cairo_arc(cr, x + w - r, y + r, r, -M_PI / 2, 0);
  cairo_arc(cr, x + w - r, y + h - r, r, 0, M_PI / 2);
  cairo_arc(cr, x + r, y + h - r, r, M_PI / 2, M_PI);
  cairo_arc(cr, x + r, y + r, r, M_PI, 3 * M_PI / 2);
  cairo_close_path(cr);
}

void sch_box(const sch_ctx *c, double x, double y, double w, double h,
             theme_color fill, theme_color stroke, const char *markup,
             double size) {
  theme_line l = {stroke, THEME_DASH_SOLID};
  sch_box_line(c, x, y, w, h, fill, l, markup, size);
}

void sch_box_line(const sch_ctx *c, double x, double y, double w, double h,
                  theme_color fill, theme_line stroke, const char *markup,
                  double size) {
  cairo_t *cr = c->cr;
  cairo_save(cr);
  rounded(cr, x, y, w, h, 3);
  plot_set_color(cr, fill);
  cairo_fill_preserve(cr);
  /* a dashed outline 0.8 pt wide on the page, to show its dash */
  plot_style st = {stroke.color, stroke.dash == THEME_DASH_SOLID
                                     ? 0.9 : 0.8 / c->s,
                   stroke.dash, NULL, 0};
  plot_apply_style(cr, c->t, &st);
  cairo_stroke(cr);
  cairo_restore(cr);
  if (markup && *markup)
    sch_text(c, x + w / 2, y + h / 2, markup, size, c->t->foreground,
             PLOT_ANCHOR_C);
}

void sch_ground(const sch_ctx *c, double x0, double x1, double y) {
  cairo_t *cr = c->cr;
  double w = x1 - x0, sag = w * 0.04;
  theme_color land = {0.55, 0.72, 0.45, 1}, sea = {0.72, 0.84, 0.95, 1};
  if (c->t->background.r + c->t->background.g + c->t->background.b < 1.5) {
    land = (theme_color){0.25, 0.4, 0.22, 1};
    sea = (theme_color){0.15, 0.25, 0.4, 1};
  }
  cairo_save(cr);
  cairo_move_to(cr, x0, y + sag);
  cairo_curve_to(cr, x0 + w / 3, y - sag / 3, x0 + 2 * w / 3, y - sag / 3,
                 x1, y + sag);
  cairo_line_to(cr, x1, y + sag + 14);
  cairo_line_to(cr, x0, y + sag + 14);
  cairo_close_path(cr);
  cairo_pattern_t *pat = cairo_pattern_create_linear(0, y - sag, 0, y + 14);
  cairo_pattern_add_color_stop_rgb(pat, 0, land.r, land.g, land.b);
  cairo_pattern_add_color_stop_rgb(pat, 1, sea.r, sea.g, sea.b);
  cairo_set_source(cr, pat);
  cairo_fill_preserve(cr);
  cairo_pattern_destroy(pat);
  /* fade the bottom edge into the background */
  cairo_restore(cr);
  cairo_save(cr);
  cairo_move_to(cr, x0, y + sag);
  cairo_curve_to(cr, x0 + w / 3, y - sag / 3, x0 + 2 * w / 3, y - sag / 3,
                 x1, y + sag);
  plot_set_color(cr, c->t->foreground);
  cairo_set_line_width(cr, 0.7);
  cairo_set_dash(cr, NULL, 0, 0);
  cairo_stroke(cr);
  cairo_restore(cr);
}

void sch_point_mass(const sch_ctx *c, double x, double y, double r) {
  cairo_t *cr = c->cr;
  /* large enough for its label at the tick size */
  r = fmax(r, 0.75 * c->t->font_tick / c->s);
  cairo_save(cr);
  cairo_pattern_t *pat =
      cairo_pattern_create_radial(x - r / 3, y - r / 3, r / 6, x, y, r);
  cairo_pattern_add_color_stop_rgb(pat, 0, 0.6, 0.55, 0.5);
  cairo_pattern_add_color_stop_rgb(pat, 1, 0.2, 0.17, 0.15);
  cairo_arc(cr, x, y, r, 0, 2 * M_PI);
  cairo_set_source(cr, pat);
  cairo_fill(cr);
  cairo_pattern_destroy(pat);
  cairo_restore(cr);
  theme_color white = {1, 1, 1, 1};
  sch_text(c, x, y, "<b>M</b>", c->t->font_tick, white, PLOT_ANCHOR_C);
}

void sch_value(char *buf, size_t len, double v, double scale,
               const char *unit) {
  char num[64];
  plot_format_number(v / scale, 3, 1, num, sizeof num);
  snprintf(buf, len, "%s %s", num, unit);
}
