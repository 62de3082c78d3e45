/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Field panels: the degree error of each curve on a log axis against
 * the degree, Kaula's rule as the static signal reference, and the
 * resolution (the degree where the cumulative EWH error reaches the
 * threshold) in each curve's legend entry. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "report_internal.h"

static const char *ylabel_of(const report_panel *pn) {
  static const char *const per[REPORT_FIELD_COUNT] = {
      "Degree RMS of the coefficients", "Geoid degree error",
      "EWH degree error"};
  static const char *const cum[REPORT_FIELD_COUNT] = {
      "Degree RMS of the coefficients", "Cumulative geoid error",
      "Cumulative EWH error"};
  return (pn->field.cumulative ? cum : per)[pn->quantity];
}

static double resolution_of(const report_panel_data *d, int ci) {
  for (int k = 0; k < d->ncols; k++)
    if (d->col[k].role == REPORT_COL_MARK && d->col[k].curve == ci)
      return d->col[k].v[0];
  return (double)NAN;
}

/* "α<sup>O</sup><sub>2</sub>: 310 km": the symbol and its resolution at
 * the panel's threshold, short enough for legend columns (the caption
 * names the threshold). */
static void legend_of(const report_draw_ctx *c, const report_panel *pn,
                      const report_panel_data *d, int ci, char *out,
                      size_t len) {
  const report_curve *cv = &pn->curves[ci];
  char sym[REPORT_STR], num[64];
  if (cv->label[0])
    snprintf(sym, sizeof sym, "%s", cv->label);
  else
    report_formation_markup(c->r, report_curve_formation(pn, cv), sym,
                            sizeof sym);
  double res = resolution_of(d, ci), top = d->col[0].v[d->col[0].n - 1];
  /* not reached by the top degree: finer than its half wavelength */
  report_format_value(isfinite(res) ? res : FIELD_HALF_WAVELENGTH_KM / top,
                      num, sizeof num);
  snprintf(out, len, "%s: %s%s km", sym, isfinite(res) ? "" : "&lt; ", num);
}

static int draw_curves(plot_axes *ax, const report_draw_ctx *c,
                       const report_panel *pn, const report_panel_data *d,
                       const double *x) {
  for (int k = 1; k < d->ncols; k++) {
    const report_column *col = &d->col[k];
    if (col->role != REPORT_COL_Y) continue;
    char label[2 * REPORT_STR];
    plot_style s;
    if (col->kind == REPORT_KIND_KAULA) {
      /* dash-dot: apart from the curves' solid and dashed lines in
       * every theme, even where an ink is shared (print) */
      s = report_line_style(ax->t, -1, THEME_ROLE_REFERENCE, 3,
                            "Kaula's rule (signal)");
    } else {
      const report_curve *cv = &pn->curves[col->curve];
      int slot = cv->color >= 0 || cv->role >= 0 ? cv->color : col->curve;
      legend_of(c, pn, d, col->curve, label, sizeof label);
      s = report_line_style(ax->t, slot, cv->role, cv->dash, label);
    }
    double *y = report_scaled(col, pn->y.factor);
    if (!y) return REPORT_EFAIL;
    plot_line(ax, x, y, col->n, &s);
    free(y);
  }
  return 0;
}

/* The resolution's definition, where the reader looks for it: a title
 * over the legend's entries would need the plot layer; the threshold
 * line on a cumulative EWH axis says it in the data's own place. */
static void threshold_line(plot_axes *ax, const report_panel *pn) {
  if (pn->quantity != REPORT_FIELD_EWH || !pn->field.cumulative) return;
  char label[64], num[32];
  report_format_value(pn->field.threshold * 100, num, sizeof num);
  snprintf(label, sizeof label, "%s cm EWH", num);
  /* dashed: Kaula's rule takes the role dash-dot; dotted was the print
   * theme's slot 3 (alpha_T6,DM), which the line's legend entry, when
   * no place beside it is free, then could not be told from */
  plot_style s = report_line_style(ax->t, -1, THEME_ROLE_REFERENCE, 1, NULL);
  plot_hline(ax, pn->field.threshold / pn->y.factor, &s, label);
}

int report_draw_field(const report_draw_ctx *c, const report_panel *pn,
                      const report_panel_data *d, double x, double y, double w,
                      double h, char *err, size_t errlen) {
  plot_axes ax;
  report_axes_init(&ax, c, pn, x, y, w, h);
  report_setup_axis(&ax.xa, &pn->x, "Degree <i>l</i>", "");
  report_setup_axis(&ax.ya, &pn->y, ylabel_of(pn), pn->y.unit_si);
  double lo, hi;
  report_data_range(d, REPORT_COL_Y, pn->y.factor, 1, &lo, &hi);
  if (pn->quantity == REPORT_FIELD_EWH && pn->field.cumulative)
    lo = fmin(lo, pn->field.threshold / pn->y.factor / 1.5);
  report_axis_range(&ax.ya, &pn->y, lo, hi);
  /* the degrees computed (fewer when thinned) */
  report_axis_range(&ax.xa, &pn->x, 2, d->col[0].v[d->col[0].n - 1]);
  if (report_axes_layout(&ax, c, pn, err, errlen)) return REPORT_EFAIL;
  double *xs = report_scaled(&d->col[0], pn->x.factor);
  int rc = xs ? draw_curves(&ax, c, pn, d, xs) : REPORT_EFAIL;
  free(xs);
  if (!rc) threshold_line(&ax, pn);
  report_axes_finish(&ax, c);
  return rc;
}
