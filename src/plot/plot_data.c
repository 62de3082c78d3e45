/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Curves, filled bands, hatched regions and reference lines. */
#include <math.h>
#include <stdlib.h>

#include "plot_internal.h"

/* Page coordinates are kept within this distance of the box so that huge
 * values do not reach cairo's fixed-point limits. */
#define FAR 2000.0
/* Reference lines closer than this to the frame are drawn as markers. */
#define EDGE 1.5

static double clampf(double v, double lo, double hi) {
  return v < lo ? lo : v > hi ? hi : v;
}

static int page_point(const plot_axes *ax, int right, double x, double y,
                      double *X, double *Y) {
  const plot_axis *ya = right && ax->y2_on ? &ax->y2a : &ax->ya;
  double fx = plot_axis_frac(&ax->xa, x), fy = plot_axis_frac(ya, y);
  if (!isfinite(fx) || !isfinite(fy)) return 0;
  *X = clampf(ax->px + fx * ax->pw, ax->px - FAR, ax->px + ax->pw + FAR);
  *Y = clampf(ax->py + ax->ph - fy * ax->ph, ax->py - FAR,
              ax->py + ax->ph + FAR);
  return 1;
}

static void clip_box(const plot_axes *ax) {
  cairo_rectangle(ax->cr, ax->px, ax->py, ax->pw, ax->ph);
  cairo_clip(ax->cr);
}

/* Curves are recorded for the legend as chords of about this length:
 * within the legend's margin of the drawn line. */
#define CHORD 2.0

/* Records the chord from the last recorded point (*rx, *ry) to (X, Y). */
static void chord(plot_axes *ax, double *rx, double *ry, double X, double Y) {
  if (X != *rx || Y != *ry) plot_seg_add(ax, *rx, *ry, X, Y);
  *rx = X;
  *ry = Y;
}

int plot_line(plot_axes *ax, const double *x, const double *y, size_t n,
              const plot_style *s) {
  if (!ax->laid_out || !x || !y || !s) return PLOT_EINVAL;
  cairo_t *cr = ax->cr;
  cairo_save(cr);
  clip_box(ax);
  plot_apply_style(cr, ax->t, s);
  int open = 0;
  double px = 0, py = 0, rx = 0, ry = 0;
  for (size_t i = 0; i < n; i++) {
    double X, Y;
    if (!page_point(ax, s->right, x[i], y[i], &X, &Y)) {
      if (open) chord(ax, &rx, &ry, px, py);
      open = 0;
      continue;
    }
    if (open) {
      cairo_line_to(cr, X, Y);
      if (hypot(X - rx, Y - ry) >= CHORD) chord(ax, &rx, &ry, X, Y);
    } else {
      cairo_move_to(cr, X, Y);
      rx = X;
      ry = Y;
      plot_seg_add(ax, X, Y, X, Y); /* a lone point is data too */
    }
    open = 1;
    px = X;
    py = Y;
  }
  if (open) chord(ax, &rx, &ry, px, py);
  cairo_stroke(cr);
  cairo_restore(cr);
  plot_legend_add(ax, 0, s, s->label);
  return PLOT_OK;
}

/* Fractions along x and the two edges at point i; 0 if not drawable. */
static int band_point(const plot_axes *ax, const double *x, const double *y0,
                      const double *y1, size_t i, double *fx, double *f0,
                      double *f1) {
  *fx = plot_axis_frac(&ax->xa, x[i]);
  *f0 = y0 ? plot_axis_frac(&ax->ya, y0[i]) : 0.0;
  *f1 = plot_axis_frac(&ax->ya, y1[i]);
  return isfinite(*fx) && isfinite(*f0) && isfinite(*f1);
}

static double PX(const plot_axes *ax, double fx) {
  return clampf(ax->px + fx * ax->pw, ax->px - FAR, ax->px + ax->pw + FAR);
}
static double PY(const plot_axes *ax, double fy) {
  return clampf(ax->py + ax->ph - fy * ax->ph, ax->py - FAR,
                ax->py + ax->ph + FAR);
}

/* The crossing of the edges between points a and b (both drawable), as
 * a fraction t in [0,1] from a; -1 if the edge gap does not change sign. */
static double crossing(double a0, double a1, double b0, double b1) {
  double da = a1 - a0, db = b1 - b0;
  if ((da > 0) == (db > 0) || da == db) return -1;
  return da / (da - db);
}

static void fill_run(plot_axes *ax, const double *x, const double *y0,
                     const double *y1, size_t n, const unsigned char *mask,
                     size_t i0, size_t i1) {
  cairo_t *cr = ax->cr;
  double fx[2], fa[2], fb[2];
  /* left end: crossing with the previous (unmasked) point */
  double lx = (double)NAN, ly = (double)NAN, rx = (double)NAN, ry = (double)NAN;
  band_point(ax, x, y0, y1, i0, &fx[1], &fa[1], &fb[1]);
  if (mask && i0 > 0 && band_point(ax, x, y0, y1, i0 - 1, &fx[0], &fa[0], &fb[0])) {
    double t = crossing(fa[0], fb[0], fa[1], fb[1]);
    if (t >= 0) {
      lx = fx[0] + t * (fx[1] - fx[0]);
      ly = fa[0] + t * (fa[1] - fa[0]);
    }
  }
  band_point(ax, x, y0, y1, i1, &fx[0], &fa[0], &fb[0]);
  if (mask && i1 + 1 < n &&
      band_point(ax, x, y0, y1, i1 + 1, &fx[1], &fa[1], &fb[1])) {
    double t = crossing(fa[0], fb[0], fa[1], fb[1]);
    if (t >= 0) {
      rx = fx[0] + t * (fx[1] - fx[0]);
      ry = fa[0] + t * (fa[1] - fa[0]);
    }
  }
  int first = 1;
  if (isfinite(lx)) {
    cairo_move_to(cr, PX(ax, lx), PY(ax, ly));
    first = 0;
  }
  for (size_t i = i0; i <= i1; i++) {
    double a, b, c;
    band_point(ax, x, y0, y1, i, &a, &b, &c);
    if (first) cairo_move_to(cr, PX(ax, a), PY(ax, c));
    else cairo_line_to(cr, PX(ax, a), PY(ax, c));
    first = 0;
  }
  if (isfinite(rx)) cairo_line_to(cr, PX(ax, rx), PY(ax, ry));
  for (size_t i = i1 + 1; i-- > i0;) {
    double a, b, c;
    band_point(ax, x, y0, y1, i, &a, &b, &c);
    cairo_line_to(cr, PX(ax, a), PY(ax, b));
  }
  cairo_close_path(cr);
}

int plot_fill_between(plot_axes *ax, const double *x, const double *y0,
                      const double *y1, size_t n, const unsigned char *mask,
                      theme_color fill, const char *label) {
  if (!ax->laid_out || !x || !y1) return PLOT_EINVAL;
  cairo_t *cr = ax->cr;
  cairo_save(cr);
  clip_box(ax);
  size_t i = 0;
  while (i < n) {
    double a, b, c;
    if ((mask && !mask[i]) || !band_point(ax, x, y0, y1, i, &a, &b, &c)) {
      i++;
      continue;
    }
    size_t j = i;
    while (j + 1 < n && (!mask || mask[j + 1]) &&
           band_point(ax, x, y0, y1, j + 1, &a, &b, &c))
      j++;
    fill_run(ax, x, y0, y1, n, mask, i, j);
    i = j + 1;
  }
  plot_set_color(cr, fill);
  cairo_set_fill_rule(cr, CAIRO_FILL_RULE_WINDING);
  plot_occ_path(ax, 1);
  cairo_fill(cr);
  cairo_restore(cr);
  plot_style s = {fill, 0, PLOT_DASH_SOLID, NULL, 0};
  plot_legend_add(ax, 1, &s, label);
  return PLOT_OK;
}

void plot_hatch_fill(cairo_t *cr, double x, double y, double w, double h,
                     theme_color c, double sp, double lw) {
  cairo_save(cr);
  cairo_rectangle(cr, x, y, w, h);
  cairo_clip(cr);
  theme_color light = c;
  light.a *= 0.10;
  plot_set_color(cr, light);
  cairo_paint(cr);
  plot_set_color(cr, c);
  cairo_set_line_width(cr, lw);
  cairo_set_dash(cr, NULL, 0, 0);
  /* lines x - y = const at 45 degrees, anchored to the page origin so
   * neighbouring regions line up */
  double k0 = floor((x - (y + h)) / sp), k1 = ceil((x + w - y) / sp);
  for (double k = k0; k <= k1; k++) {
    double c0 = k * sp; /* X - Y = c0 */
    cairo_move_to(cr, y + c0, y);
    cairo_line_to(cr, y + h + c0, y + h);
  }
  cairo_stroke(cr);
  cairo_restore(cr);
}

int plot_hatch_region(plot_axes *ax, double x0, double x1, double y0,
                      double y1, const char *label) {
  if (!ax->laid_out) return PLOT_EINVAL;
  double fx0 = isnan(x0) ? 0 : plot_axis_frac(&ax->xa, x0);
  double fx1 = isnan(x1) ? 1 : plot_axis_frac(&ax->xa, x1);
  double fy0 = isnan(y0) ? 0 : plot_axis_frac(&ax->ya, y0);
  double fy1 = isnan(y1) ? 1 : plot_axis_frac(&ax->ya, y1);
  if (!isfinite(fx0) || !isfinite(fx1) || !isfinite(fy0) || !isfinite(fy1))
    return PLOT_EINVAL;
  double X0 = clampf(PX(ax, fmin(fx0, fx1)), ax->px, ax->px + ax->pw);
  double X1 = clampf(PX(ax, fmax(fx0, fx1)), ax->px, ax->px + ax->pw);
  double Y0 = clampf(PY(ax, fmax(fy0, fy1)), ax->py, ax->py + ax->ph);
  double Y1 = clampf(PY(ax, fmin(fy0, fy1)), ax->py, ax->py + ax->ph);
  if (X1 > X0 && Y1 > Y0) {
    plot_hatch_fill(ax->cr, X0, Y0, X1 - X0, Y1 - Y0, ax->t->hatch, 4.0,
                    0.7);
    cairo_new_path(ax->cr);
    cairo_rectangle(ax->cr, X0, Y0, X1 - X0, Y1 - Y0);
    plot_occ_path(ax, 1);
    cairo_new_path(ax->cr);
  }
  plot_style s = {ax->t->hatch, 0, PLOT_DASH_SOLID, NULL, 0};
  plot_legend_add(ax, 2, &s, label);
  return PLOT_OK;
}

/* Where beside its line a label box of w x h goes: on the side first
 * named (across[0]; across[1] the other, if it stays inside the box),
 * at the usual end (the top of a vertical line, the right of a
 * horizontal one), the other end, the middle or the quarters, wherever
 * it crosses the least of the curves and labels drawn (the "1 cm EWH"
 * of a field figure sat on a curve at all three places of one side). */
static double label_place(const plot_axes *ax, int vertical,
                          const double across[2], double w, double h,
                          double *at_across, double *at_along) {
  double len = vertical ? ax->ph : ax->pw, ext = vertical ? h : w;
  double start = vertical ? ax->py : ax->px;
  double lo = vertical ? ax->px : ax->py, hi = lo + (vertical ? ax->pw : ax->ph);
  double wide = vertical ? w : h; /* the box's extent across the line */
  double end = vertical ? start + 4 : start + len - 4 - ext;
  double other = vertical ? start + len - 4 - ext : start + 4;
  const double at[5] = {end, other, start + (len - ext) / 2,
                        start + (len - ext) / 4, start + 3 * (len - ext) / 4};
  double least = HUGE_VAL;
  *at_across = across[0];
  *at_along = at[0];
  for (int side = 0; side < 2; side++) {
    if (side && (across[1] < lo || across[1] + wide > hi)) continue;
    for (int k = 0; k < 5; k++) {
      plot_rect r = vertical ? (plot_rect){across[side], at[k], w, h}
                             : (plot_rect){at[k], across[side], w, h};
      double c = plot_cover_length(&r, ax->seg, ax->nseg);
      if (c < least - 1e-9) {
        least = c;
        *at_across = across[side];
        *at_along = at[k];
      }
    }
  }
  return least;
}

/* The text of a reference line beside it, where it crosses nothing
 * drawn, recorded so that the legend leaves it readable; where every
 * place beside the line crosses a curve (the 1 cm EWH line of
 * design_field runs between two curves), a legend entry instead. */
static void ref_text(plot_axes *ax, int vertical, double f, double X0,
                     double Y0, const plot_style *s, const char *text) {
  cairo_t *cr = ax->cr;
  double tw, th, fs = ax->t->font_legend, a, b;
  plot_text_size(cr, ax->t, text, fs, 0, &tw, &th);
  int flip = f > 0.9; /* near the far edge: left of, or below, the line */
  if (vertical) {
    const double side[2] = {flip ? X0 - 2 - th : X0 + 2,
                            flip ? X0 + 2 : X0 - 2 - th};
    if (label_place(ax, 1, side, th, tw, &a, &b) > 0) {
      plot_legend_add(ax, 0, s, text);
      return;
    }
    int left = a < X0;
    plot_text(cr, ax->t, X0 + (left ? -2 : 2), b, text, fs, s->color,
              left ? PLOT_ANCHOR_SE : PLOT_ANCHOR_NE, M_PI / 2, 0);
    plot_seg_box(ax, a, b, th, tw);
  } else {
    const double side[2] = {flip ? Y0 + 1.5 : Y0 - 1.5 - th,
                            flip ? Y0 - 1.5 - th : Y0 + 1.5};
    if (label_place(ax, 0, side, tw, th, &a, &b) > 0) {
      plot_legend_add(ax, 0, s, text);
      return;
    }
    int below = a > Y0;
    plot_text(cr, ax->t, b + tw, Y0 + (below ? 1.5 : -1.5), text, fs,
              s->color, below ? PLOT_ANCHOR_NE : PLOT_ANCHOR_SE, 0, 0);
    plot_seg_box(ax, b, a, tw, th);
  }
}

/* A reference line beyond the box or on its frame: an arrowhead inside
 * the edge pointing to where it lies (at the top for vertical lines, at
 * the right for horizontal ones). */
static void ref_marker(plot_axes *ax, int vertical, double f,
                       const plot_style *s) {
  cairo_t *cr = ax->cr;
  double a = 4.0, dir = f > 0.5 ? 1 : -1;
  cairo_save(cr);
  plot_set_color(cr, s->color);
  if (vertical) {
    double X = f > 0.5 ? ax->px + ax->pw - 1 : ax->px + 1, Y = ax->py + a + 1;
    cairo_move_to(cr, X, Y);
    cairo_line_to(cr, X - dir * a * 1.5, Y - a);
    cairo_line_to(cr, X - dir * a * 1.5, Y + a);
  } else {
    double Y = f > 0.5 ? ax->py + 1 : ax->py + ax->ph - 1;
    double X = ax->px + ax->pw - a - 1;
    cairo_move_to(cr, X, Y);
    cairo_line_to(cr, X - a, Y + dir * a * 1.5);
    cairo_line_to(cr, X + a, Y + dir * a * 1.5);
  }
  cairo_close_path(cr);
  cairo_fill(cr);
  cairo_restore(cr);
}

static int ref_line(plot_axes *ax, int vertical, double v, const plot_style *s,
                    const char *text) {
  if (!ax->laid_out || !s) return PLOT_EINVAL;
  double f = plot_axis_frac(vertical ? &ax->xa : &ax->ya, v);
  if (!isfinite(f)) return PLOT_EINVAL;
  /* a line on the frame (within EDGE pt) hides under it: a marker too */
  double len = vertical ? ax->pw : ax->ph;
  int beyond = f * len < EDGE || (1 - f) * len < EDGE;
  double X0, Y0, X1, Y1;
  if (vertical) {
    X0 = X1 = beyond ? (f > 0.5 ? ax->px + ax->pw - 1 : ax->px + 1)
                     : PX(ax, f);
    Y0 = ax->py;
    Y1 = ax->py + ax->ph;
  } else {
    Y0 = Y1 = beyond ? (f > 0.5 ? ax->py + 1 : ax->py + ax->ph - 1)
                     : PY(ax, f);
    X0 = ax->px;
    X1 = ax->px + ax->pw;
  }
  cairo_t *cr = ax->cr;
  if (beyond) {
    ref_marker(ax, vertical, f, s);
  } else {
    cairo_save(cr);
    clip_box(ax);
    plot_apply_style(cr, ax->t, s);
    cairo_move_to(cr, X0, Y0);
    cairo_line_to(cr, X1, Y1);
    cairo_stroke(cr);
    cairo_restore(cr);
    plot_seg_add(ax, X0, Y0, X1, Y1);
  }
  if (text && *text) /* beside the marker when beyond the box */
    ref_text(ax, vertical, beyond ? (f > 0.5 ? 1 : 0) : f,
             vertical && beyond ? X0 + (f > 0.5 ? -6 : 6) : X0, Y0, s, text);
  plot_legend_add(ax, 0, s, s->label);
  return PLOT_OK;
}

int plot_vline(plot_axes *ax, double x, const plot_style *s,
               const char *text) {
  return ref_line(ax, 1, x, s, text);
}

int plot_hline(plot_axes *ax, double y, const plot_style *s,
               const char *text) {
  return ref_line(ax, 0, y, s, text);
}
