/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Curves against a swept parameter or the frequency (sweep and frequency
 * panels), with reference lines and hatched infeasible regions. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "report_internal.h"
#include "model/sweep.h"

void report_data_range(const report_panel_data *d, int role, double factor,
                       int log_scale, double *lo, double *hi) {
  report_side_range(d, NULL, -1, role, factor, log_scale, lo, hi);
}

void report_side_range(const report_panel_data *d, const report_panel *pn,
                       int right, int role, double factor, int log_scale,
                       double *lo, double *hi) {
  *lo = (double)INFINITY;
  *hi = -(double)INFINITY;
  for (int k = 0; k < d->ncols; k++) {
    const report_column *c = &d->col[k];
    if (c->role != role || !c->v) continue;
    if (pn && right >= 0 && pn->curves[c->curve].right != right) continue;
    for (size_t i = 0; i < c->n; i++) {
      double v = c->v[i] / factor;
      if (!isfinite(v) || (log_scale && v <= 0)) continue;
      if (v < *lo) *lo = v;
      if (v > *hi) *hi = v;
    }
  }
  if (!isfinite(*lo)) {
    *lo = log_scale ? 0.1 : 0.0;
    *hi = log_scale ? 10.0 : 1.0;
  } else if (log_scale) {
    *lo /= 1.5;
    *hi *= 1.5;
  } else {
    double m = 0.05 * (*hi - *lo);
    *lo -= m;
    *hi += m;
  }
}

void report_axis_range(plot_axis *pa, const report_axis *a, double lo,
                       double hi) {
  pa->min = isfinite(a->lo) ? a->lo / a->factor : lo;
  pa->max = isfinite(a->hi) ? a->hi / a->factor : hi;
}

double *report_scaled(const report_column *c, double factor) {
  double *v = malloc((c->n ? c->n : 1) * sizeof *v);
  for (size_t i = 0; v && i < c->n; i++) v[i] = c->v[i] / factor;
  return v;
}

/* Where line i stands [SI]: its `at`, or its computed column in d. */
static double vline_at(const report_panel *pn, const report_panel_data *d,
                       int i) {
  if (pn->vlines[i].quantity < 0) return pn->vlines[i].at;
  for (int k = 0; d && k < d->ncols; k++)
    if (d->col[k].role == REPORT_COL_MARK && d->col[k].curve == i)
      return d->col[k].v[0];
  return (double)NAN;
}

/* A line's style is its dash, not a variant of its slot's: "dotted"
 * marks a curve's optimum in the curve's colour, dotted in every theme
 * (print gives slots 2 and 3 dotted, which a variant turned solid). */
plot_style report_vline_style(const theme *t, const report_vline *v) {
  plot_style s = report_line_style(t, v->color, v->role, 0, NULL);
  if (v->dash >= 0) s.dash = v->dash;
  return s;
}

void report_draw_marks(plot_axes *ax, const report_panel *pn,
                       const report_panel_data *d, int lines) {
  for (int i = 0; !lines && i < pn->nhatch; i++) {
    const report_hatch *h = &pn->hatch[i];
    plot_hatch_region(ax, h->from / pn->x.factor, h->to / pn->x.factor,
                      (double)NAN, (double)NAN, h->label[0] ? h->label : NULL);
  }
  for (int i = 0; lines && i < pn->nvlines; i++) {
    const report_vline *v = &pn->vlines[i];
    double at = vline_at(pn, d, i);
    if (!isfinite(at)) continue; /* the model found no value: no line */
    plot_style s = report_vline_style(ax->t, v);
    plot_vline(ax, at / pn->x.factor, &s, v->label[0] ? v->label : NULL);
  }
}

static void default_label(const report_panel *pn, int q, char *out,
                          size_t len) {
  if (pn->type == REPORT_SIM3D)
    snprintf(out, len, "%s", report_sim3d_quantity_label(q));
  else if (pn->type == REPORT_FREQUENCY)
    snprintf(out, len, "%s", report_fq_label(q));
  else
    snprintf(out, len, "%s", report_quantity_label(q));
}

static int draw_curves(plot_axes *ax, const report *r, const report_panel *pn,
                       const report_panel_data *d, const double *x) {
  for (int k = 0; k < d->ncols; k++) {
    const report_column *c = &d->col[k];
    if (c->role != REPORT_COL_Y) continue;
    const report_curve *cv = &pn->curves[c->curve];
    char label[REPORT_STR];
    if (cv->label[0])
      snprintf(label, sizeof label, "%s", cv->label);
    else
      report_formation_markup(r, report_curve_formation(pn, cv), label,
                              sizeof label);
    int slot = cv->color >= 0 || cv->role >= 0 ? cv->color : c->curve;
    plot_style s = report_line_style(
        ax->t, slot, cv->role, cv->dash,
        pn->ncurves > 1 || cv->label[0] ? label : NULL);
    s.right = cv->right;
    double *y = report_scaled(c, cv->right ? pn->y2.factor : pn->y.factor);
    if (!y) return REPORT_EFAIL;
    /* Monte-Carlo values: a line through the points with their spread */
    if (!report_draw_spread(ax, pn, d, k, x, y, &s)) plot_line(ax, x, y, c->n, &s);
    free(y);
  }
  return 0;
}

/* The right axis: the first right curve's quantity names it. */
static void right_axis(plot_axes *ax, const report_panel *pn,
                       const report_panel_data *d) {
  int q = -1;
  for (int i = 0; i < pn->ncurves && q < 0; i++)
    if (pn->curves[i].right) q = report_curve_quantity(pn, &pn->curves[i]);
  char label[REPORT_STR];
  default_label(pn, q, label, sizeof label);
  ax->y2_on = 1;
  report_setup_axis(&ax->y2a, &pn->y2, label,
                    pn->type == REPORT_SWEEP ? sweep_quantity_unit(q) : "");
  double lo, hi;
  report_side_range(d, pn, 1, REPORT_COL_Y, pn->y2.factor, pn->y2.log, &lo, &hi);
  report_axis_range(&ax->y2a, &pn->y2, lo, hi);
}

int report_draw_xy(const report_draw_ctx *c, const report_panel *pn,
                   const report_panel_data *d, double x, double y, double w,
                   double h, char *err, size_t errlen) {
  plot_axes ax;
  char ylabel[REPORT_STR];
  const char *xname = pn->x.param ? pn->x.param->symbol : "Frequency";
  int q = report_curve_quantity(pn, &pn->curves[0]);
  report_axes_init(&ax, c, pn, x, y, w, h);
  default_label(pn, q, ylabel, sizeof ylabel);
  report_setup_axis(&ax.xa, &pn->x, xname, pn->x.unit_si);
  report_setup_axis(&ax.ya, &pn->y, ylabel,
                    pn->type == REPORT_FREQUENCY || pn->type == REPORT_SIM3D
                        ? ""
                        : sweep_quantity_unit(q));
  double lo, hi;
  report_side_range(d, pn, pn->has_y2 ? 0 : -1, REPORT_COL_Y, pn->y.factor,
                    pn->y.log, &lo, &hi);
  report_axis_range(&ax.ya, &pn->y, lo, hi);
  if (pn->has_y2) right_axis(&ax, pn, d);
  ax.xa.min = pn->x.from / pn->x.factor;
  ax.xa.max = pn->x.to / pn->x.factor;
  report_axis_range(&ax.xa, &pn->x, ax.xa.min, ax.xa.max);
  if (report_axes_layout(&ax, c, pn, err, errlen)) return REPORT_EFAIL;
  report_draw_marks(&ax, pn, d, 0);
  double *xs = report_scaled(&d->col[0], pn->x.factor);
  int rc = xs ? draw_curves(&ax, c->r, pn, d, xs) : REPORT_EFAIL;
  free(xs);
  report_draw_marks(&ax, pn, d, 1);
  report_axes_finish(&ax, c);
  return rc;
}
