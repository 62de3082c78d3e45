/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Axes: ranges, layout of the data box, ticks, grid, labels, transforms. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "plot_internal.h"

#define TICK_MAJOR 4.0
#define TICK_MINOR 2.2
#define GAP 3.0

double plot_axis_frac(const plot_axis *a, double v) {
  if (!isfinite(v)) return (double)NAN;
  if (a->scale == PLOT_LOG) {
    if (!(v > 0) || !(a->min > 0) || !(a->max > 0)) return (double)NAN;
    double l0 = log10(a->min), l1 = log10(a->max);
    if (l1 == l0) return 0.5;
    return (log10(v) - l0) / (l1 - l0);
  }
  if (a->max == a->min) return 0.5;
  return (v - a->min) / (a->max - a->min);
}

double plot_axis_value(const plot_axis *a, double frac) {
  if (a->scale == PLOT_LOG) {
    double l0 = log10(a->min), l1 = log10(a->max);
    return pow(10.0, l0 + frac * (l1 - l0));
  }
  return a->min + frac * (a->max - a->min);
}

void plot_axis_set_label(plot_axis *a, const char *label_markup,
                         const char *unit_markup) {
  snprintf(a->label, sizeof a->label, "%s", label_markup ? label_markup : "");
  snprintf(a->unit, sizeof a->unit, "%s", unit_markup ? unit_markup : "");
}

void plot_axes_init(plot_axes *ax, cairo_t *cr, const theme *t, double x,
                    double y, double w, double h) {
  memset(ax, 0, sizeof *ax);
  ax->cr = cr;
  ax->t = t;
  ax->x = x;
  ax->y = y;
  ax->w = w;
  ax->h = h;
  ax->xa.max = 1;
  ax->ya.max = 1;
  ax->y2a.max = 1;
  ax->legend_pos = PLOT_LEGEND_AUTO;
  ax->grid = 1;
}

double plot_x_to_page(const plot_axes *ax, double x) {
  return ax->px + plot_axis_frac(&ax->xa, x) * ax->pw;
}
double plot_y_to_page(const plot_axes *ax, double y) {
  return ax->py + ax->ph - plot_axis_frac(&ax->ya, y) * ax->ph;
}
double plot_y2_to_page(const plot_axes *ax, double y) {
  return ax->py + ax->ph - plot_axis_frac(&ax->y2a, y) * ax->ph;
}
double plot_page_to_x(const plot_axes *ax, double px) {
  return plot_axis_value(&ax->xa, (px - ax->px) / ax->pw);
}
double plot_page_to_y(const plot_axes *ax, double py) {
  return plot_axis_value(&ax->ya, (ax->py + ax->ph - py) / ax->ph);
}

static int check_axis(plot_axis *a, const char *which, char *err,
                      size_t errlen) {
  if (!isfinite(a->min) || !isfinite(a->max)) {
    plot_seterr(err, errlen, "%s axis: range %g .. %g is not finite", which,
                a->min, a->max);
    return PLOT_EINVAL;
  }
  if (a->scale == PLOT_LOG && (!(a->min > 0) || !(a->max > 0))) {
    plot_seterr(err, errlen,
                "%s axis: a log scale needs a positive range, not %g .. %g",
                which, a->min, a->max);
    return PLOT_EINVAL;
  }
  if (a->min == a->max) { /* widen as the tick generators do */
    if (a->scale == PLOT_LOG) {
      a->min /= sqrt(10.0);
      a->max *= sqrt(10.0);
    } else {
      double d = a->min != 0 ? fabs(a->min) / 10 : 1.0;
      a->min -= d;
      a->max += d;
    }
  }
  return PLOT_OK;
}

/* Page length per labelled tick that an automatic count aims at [pt]:
 * 6 labels on a 400 x 290 pt panel, fewer on a small print panel. */
#define X_PER_TICK 53.0
#define Y_PER_TICK 34.0

/* Ticks for an axis of about len pt. */
static void axis_ticks(const plot_axis *a, double len, double per,
                       plot_ticks *t) {
  int target = a->target_ticks > 0 ? a->target_ticks : (int)(len / per + 0.5);
  if (a->scale == PLOT_LOG) {
    plot_ticks_log(a->min, a->max, target, t);
    plot_ticks_thin_log(t, a->min, a->max, len);
  } else
    plot_ticks_linear(a->min, a->max, target, t);
}

/* A common power of ten for the labels of a linear axis whose values are
 * all large or all tiny: the labels are relabelled v / 10^e. */
static int common_exponent(const plot_axis *a, plot_ticks *t) {
  if (a->scale == PLOT_LOG) return 0;
  double m = fmax(fabs(a->min), fabs(a->max));
  if (!(m > 0) || (m < 1e5 && m >= 1e-3)) return 0;
  int e = (int)floor(log10(m) + 1e-9);
  double sc = pow(10.0, e);
  for (int i = 0; i < t->n; i++)
    if (t->t[i].major)
      plot_format_tick(t->t[i].value / sc, t->step / sc, 0, t->t[i].label,
                       sizeof t->t[i].label);
  return e;
}

/* Widest and tallest major tick label. */
static void tick_extent(const plot_axes *ax, const plot_ticks *tk, double *w,
                        double *h) {
  *w = *h = 0;
  for (int i = 0; i < tk->n; i++) {
    if (!tk->t[i].major || !tk->t[i].label[0]) continue;
    double tw, th;
    plot_text_size(ax->cr, ax->t, tk->t[i].label, ax->t->font_tick, 0, &tw, &th);
    if (tw > *w) *w = tw;
    if (th > *h) *h = th;
  }
}

static void axis_title(const plot_axis *a, int e, char *buf, size_t len) {
  char unit[PLOT_LABEL_LEN + 32];
  if (e && a->unit[0])
    snprintf(unit, sizeof unit, "10<sup>%d</sup> %s", e, a->unit);
  else if (e)
    snprintf(unit, sizeof unit, "\xc3\x97" "10<sup>%d</sup>", e);
  else
    snprintf(unit, sizeof unit, "%s", a->unit);
  if (unit[0] && a->label[0])
    snprintf(buf, len, "%s [%s]", a->label, unit);
  else if (unit[0])
    snprintf(buf, len, "[%s]", unit);
  else
    snprintf(buf, len, "%s", a->label);
}

/* A vertical axis title, broken before its unit when one line would be
 * longer than the panel is high. */
static void y_title(const plot_axes *ax, const plot_axis *a, int e, char *buf,
                    size_t len) {
  double w;
  axis_title(a, e, buf, len);
  plot_text_size(ax->cr, ax->t, buf, ax->t->font_label, 0, &w, NULL);
  if (!(w > 0.6 * ax->h)) return;
  /* before the unit, else at the space nearest the middle */
  char *cut = strstr(buf, " [");
  long mid = (long)strlen(buf) / 2;
  for (char *p = buf; !strstr(buf, " [") && *p; p++)
    if (*p == ' ' && (!cut || labs(p - buf - mid) < labs(cut - buf - mid)))
      cut = p;
  if (cut) *cut = '\n';
}

int plot_axes_layout(plot_axes *ax, char *err, size_t errlen) {
  if (!ax->cr || !ax->t) {
    plot_seterr(err, errlen, "plot axes without a cairo context or theme");
    return PLOT_EINVAL;
  }
  int st = check_axis(&ax->xa, "x", err, errlen);
  if (st) return st;
  st = check_axis(&ax->ya, "y", err, errlen);
  if (st) return st;
  const theme *t = ax->t;
  axis_ticks(&ax->xa, ax->w * 0.8, X_PER_TICK, &ax->xt);
  axis_ticks(&ax->ya, ax->h * 0.7, Y_PER_TICK, &ax->yt);
  ax->xexp = common_exponent(&ax->xa, &ax->xt);
  ax->yexp = common_exponent(&ax->ya, &ax->yt);
  double ytw = 0, xth = 0, h;
  for (int i = 0; i < ax->yt.n; i++) {
    if (!ax->yt.t[i].major || !ax->yt.t[i].label[0]) continue;
    double w;
    plot_text_size(ax->cr, t, ax->yt.t[i].label, t->font_tick, 0, &w, &h);
    if (w > ytw) ytw = w;
  }
  for (int i = 0; i < ax->xt.n; i++) {
    if (!ax->xt.t[i].major || !ax->xt.t[i].label[0]) continue;
    plot_text_size(ax->cr, t, ax->xt.t[i].label, t->font_tick, 0, NULL, &h);
    if (h > xth) xth = h;
  }
  char lab[3 * PLOT_LABEL_LEN];
  double xlh = 0, ylh = 0, th = 0;
  axis_title(&ax->xa, ax->xexp, lab, sizeof lab);
  if (lab[0]) plot_text_size(ax->cr, t, lab, t->font_label, 0, NULL, &xlh);
  y_title(ax, &ax->ya, ax->yexp, lab, sizeof lab);
  if (lab[0]) plot_text_size(ax->cr, t, lab, t->font_label, 0, NULL, &ylh);
  if (ax->title[0] || ax->panel[0]) {
    double h1 = 0, h2 = 0;
    if (ax->title[0])
      plot_text_size(ax->cr, t, ax->title, t->font_title, 0, NULL, &h1);
    if (ax->panel[0])
      plot_text_size(ax->cr, t, ax->panel, t->font_title, 0, NULL, &h2);
    th = fmax(h1, h2) + GAP;
  }
  double left = 4 + (ax->ya.hide ? 0 : ytw + GAP + 1) +
                (ylh > 0 ? ylh + GAP : 0);
  double bottom = 4 + (ax->xa.hide ? 0 : xth + GAP) + (xlh > 0 ? xlh + GAP : 0);
  double top = th + t->font_tick * 0.6 + 2;
  double right = t->font_tick * 1.6 + 2; /* room for the last x label */
  if (ax->y2_on) {
    st = check_axis(&ax->y2a, "right y", err, errlen);
    if (st) return st;
    axis_ticks(&ax->y2a, ax->h * 0.7, Y_PER_TICK, &ax->y2t);
    ax->y2exp = common_exponent(&ax->y2a, &ax->y2t);
    double w2, h2, lh2 = 0;
    tick_extent(ax, &ax->y2t, &w2, &h2);
    y_title(ax, &ax->y2a, ax->y2exp, lab, sizeof lab);
    if (lab[0]) plot_text_size(ax->cr, t, lab, t->font_label, 0, NULL, &lh2);
    right = fmax(right, 4 + w2 + GAP + 1 + (lh2 > 0 ? lh2 + GAP : 0));
  }
  if (ax->colorbar) right += plot_colorbar_width(ax);
  if (ax->legend_pos == PLOT_LEGEND_OUTSIDE) {
    /* the room asked for: right of the box, or below it when that
     * keeps a larger share of the box */
    double rw = ax->legend_room_w > 0 ? ax->legend_room_w + 8 + GAP
                                      : ax->w * 0.28;
    /* below, the legend takes as many columns as fit (plot_legend.c) */
    double rh = ax->legend_room_bh + GAP + 1;
    double pw0 = ax->w - left - right, ph0 = ax->h - top - bottom;
    ax->legend_below = ax->legend_room_bh > 0 && rh / ph0 < rw / pw0;
    if (ax->legend_below) bottom += rh;
    else right += rw;
  }
  ax->px = ax->x + left;
  ax->py = ax->y + top;
  ax->pw = ax->w - left - right;
  ax->ph = ax->h - top - bottom;
  if (ax->pw < 20 || ax->ph < 20) {
    plot_seterr(err, errlen, "plot area %gx%g pt is too small for its labels",
                ax->w, ax->h);
    return PLOT_EINVAL;
  }
  ax->laid_out = 1;
  return PLOT_OK;
}

/* Whether a tick lies inside the axis range (up to rounding). */
static int in_axis(const plot_axis *a, double v) {
  double f = plot_axis_frac(a, v);
  return f >= -1e-6 && f <= 1 + 1e-6;
}

/* The right axis's tick labels and title, read from top to bottom. */
static void draw_right_labels(plot_axes *ax) {
  cairo_t *cr = ax->cr;
  const theme *t = ax->t;
  double w2 = 0, h2 = 0;
  tick_extent(ax, &ax->y2t, &w2, &h2);
  for (int i = 0; i < ax->y2t.n && !ax->y2a.hide; i++) {
    const plot_tick *k = &ax->y2t.t[i];
    if (!k->label[0] || !in_axis(&ax->y2a, k->value)) continue;
    plot_text(cr, t, ax->px + ax->pw + GAP + 1, plot_y2_to_page(ax, k->value),
              k->label, t->font_tick, t->foreground, PLOT_ANCHOR_W, 0, 0);
  }
  char lab[3 * PLOT_LABEL_LEN];
  y_title(ax, &ax->y2a, ax->y2exp, lab, sizeof lab);
  if (lab[0])
    plot_text(cr, t, ax->px + ax->pw + GAP + 1 + w2 + GAP, ax->py + ax->ph / 2,
              lab, t->font_label, t->foreground, PLOT_ANCHOR_S, -M_PI / 2, 0);
}

void plot_axes_draw(plot_axes *ax) {
  if (!ax->laid_out) return;
  cairo_t *cr = ax->cr;
  const theme *t = ax->t;
  cairo_save(cr);
  cairo_set_dash(cr, NULL, 0, 0);
  /* the box background (the page background is the caller's) */
  plot_set_color(cr, t->background);
  cairo_rectangle(cr, ax->px, ax->py, ax->pw, ax->ph);
  cairo_fill(cr);
  if (ax->grid && t->line_grid > 0) {
    plot_set_color(cr, t->grid);
    cairo_set_line_width(cr, t->line_grid);
    for (int i = 0; i < ax->xt.n; i++) {
      if (!ax->xt.t[i].major || !in_axis(&ax->xa, ax->xt.t[i].value)) continue;
      double X = plot_x_to_page(ax, ax->xt.t[i].value);
      cairo_move_to(cr, X, ax->py);
      cairo_line_to(cr, X, ax->py + ax->ph);
    }
    for (int i = 0; i < ax->yt.n; i++) {
      if (!ax->yt.t[i].major || !in_axis(&ax->ya, ax->yt.t[i].value)) continue;
      double Y = plot_y_to_page(ax, ax->yt.t[i].value);
      cairo_move_to(cr, ax->px, Y);
      cairo_line_to(cr, ax->px + ax->pw, Y);
    }
    cairo_stroke(cr);
  }
  /* tick labels and axis titles */
  if (!ax->xa.hide)
    for (int i = 0; i < ax->xt.n; i++) {
      const plot_tick *k = &ax->xt.t[i];
      if (!k->label[0] || !in_axis(&ax->xa, k->value)) continue;
      plot_text(cr, t, plot_x_to_page(ax, k->value), ax->py + ax->ph + GAP,
                k->label, t->font_tick, t->foreground, PLOT_ANCHOR_N, 0, 0);
    }
  double ytw = 0;
  if (!ax->ya.hide)
    for (int i = 0; i < ax->yt.n; i++) {
      const plot_tick *k = &ax->yt.t[i];
      if (!k->label[0] || !in_axis(&ax->ya, k->value)) continue;
      double w;
      plot_text_size(cr, t, k->label, t->font_tick, 0, &w, NULL);
      if (w > ytw) ytw = w;
      plot_text(cr, t, ax->px - GAP - 1, plot_y_to_page(ax, k->value),
                k->label, t->font_tick, t->foreground, PLOT_ANCHOR_E, 0, 0);
    }
  char lab[3 * PLOT_LABEL_LEN];
  axis_title(&ax->xa, ax->xexp, lab, sizeof lab);
  if (lab[0]) {
    double xth = 0;
    for (int i = 0; i < ax->xt.n && !ax->xa.hide; i++)
      if (ax->xt.t[i].label[0]) {
        double h;
        plot_text_size(cr, t, ax->xt.t[i].label, t->font_tick, 0, NULL, &h);
        if (h > xth) xth = h;
      }
    plot_text(cr, t, ax->px + ax->pw / 2,
              ax->py + ax->ph + GAP + xth + (ax->xa.hide ? 0 : GAP), lab,
              t->font_label, t->foreground, PLOT_ANCHOR_N, 0, 0);
  }
  y_title(ax, &ax->ya, ax->yexp, lab, sizeof lab);
  if (lab[0]) {
    /* centred on the box, or hanging from its top when longer than the
     * box is high: clear of the title and panel tag above */
    double lw;
    plot_text_size(cr, t, lab, t->font_label, 0, &lw, NULL);
    plot_text(cr, t, ax->px - GAP - 1 - ytw - GAP,
              ax->py + fmax(ax->ph, lw) / 2, lab, t->font_label,
              t->foreground, PLOT_ANCHOR_S, M_PI / 2, 0);
  }
  if (ax->y2_on) draw_right_labels(ax);
  cairo_restore(cr);
}

static void draw_ticks(plot_axes *ax) {
  cairo_t *cr = ax->cr;
  for (int i = 0; i < ax->xt.n; i++) {
    const plot_tick *k = &ax->xt.t[i];
    if (!in_axis(&ax->xa, k->value) || ax->xa.hide) continue;
    double X = plot_x_to_page(ax, k->value);
    double L = k->major ? TICK_MAJOR : TICK_MINOR;
    cairo_move_to(cr, X, ax->py + ax->ph);
    cairo_line_to(cr, X, ax->py + ax->ph - L);
    cairo_move_to(cr, X, ax->py);
    cairo_line_to(cr, X, ax->py + L);
  }
  for (int i = 0; i < ax->yt.n; i++) {
    const plot_tick *k = &ax->yt.t[i];
    if (!in_axis(&ax->ya, k->value) || ax->ya.hide) continue;
    double Y = plot_y_to_page(ax, k->value);
    double L = k->major ? TICK_MAJOR : TICK_MINOR;
    cairo_move_to(cr, ax->px, Y);
    cairo_line_to(cr, ax->px + L, Y);
    if (ax->y2_on) continue; /* the right edge carries the right axis */
    cairo_move_to(cr, ax->px + ax->pw, Y);
    cairo_line_to(cr, ax->px + ax->pw - L, Y);
  }
  for (int i = 0; ax->y2_on && i < ax->y2t.n; i++) {
    const plot_tick *k = &ax->y2t.t[i];
    if (!in_axis(&ax->y2a, k->value) || ax->y2a.hide) continue;
    double Y = plot_y2_to_page(ax, k->value);
    double L = k->major ? TICK_MAJOR : TICK_MINOR;
    cairo_move_to(cr, ax->px + ax->pw, Y);
    cairo_line_to(cr, ax->px + ax->pw - L, Y);
  }
  cairo_stroke(cr);
}

void plot_axes_finish(plot_axes *ax) {
  if (!ax->laid_out) return;
  cairo_t *cr = ax->cr;
  const theme *t = ax->t;
  cairo_save(cr);
  cairo_set_dash(cr, NULL, 0, 0);
  plot_set_color(cr, t->axis);
  cairo_set_line_width(cr, t->line_axis * 0.8);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  draw_ticks(ax);
  cairo_set_line_width(cr, t->line_axis);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
  cairo_rectangle(cr, ax->px, ax->py, ax->pw, ax->ph);
  cairo_stroke(cr);
  cairo_restore(cr);
  if (ax->cb_set) plot_colorbar_draw(ax);
  plot_legend_draw(ax);
  plot_record_axes(ax); /* with the legend's place */
  double ty = ax->py - GAP;
  if (ax->title[0])
    plot_text(cr, t, ax->px + ax->pw / 2, ty, ax->title, t->font_title,
              t->foreground, PLOT_ANCHOR_S, 0, 0);
  if (ax->panel[0]) {
    char b[64];
    snprintf(b, sizeof b, "<b>%s</b>", ax->panel);
    plot_text(cr, t, ax->x + 2, ty, b, t->font_title, t->foreground,
              PLOT_ANCHOR_SW, 0, 0);
  }
}

int plot_text_data(plot_axes *ax, double x, double y, const char *markup,
                   int anchor) {
  if (!ax->laid_out) return PLOT_EINVAL;
  double X = plot_x_to_page(ax, x), Y = plot_y_to_page(ax, y);
  if (!isfinite(X) || !isfinite(Y)) return PLOT_EINVAL;
  return plot_text(ax->cr, ax->t, X, Y, markup, ax->t->font_legend,
                   ax->t->foreground, anchor, 0, 0);
}
