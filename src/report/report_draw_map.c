/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Map panels: a quantity over two parameters as a heat map with a colour
 * bar and labelled contour lines. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "report_internal.h"
#include "model/sweep.h"

/* Rounds v to two significant digits, for levels that label well. */
static double two_digits(double v) {
  if (!(fabs(v) > 0)) return v;
  double e = pow(10.0, floor(log10(fabs(v))) - 1);
  return round(v / e) * e;
}

size_t report_map_levels(int lg, int want, const double *z, size_t n,
                         double *levels) {
  double lo = (double)INFINITY, hi = -(double)INFINITY;
  for (size_t i = 0; i < n; i++)
    if (isfinite(z[i]) && (!lg || z[i] > 0)) {
      lo = fmin(lo, z[i]);
      hi = fmax(hi, z[i]);
    }
  if (want > REPORT_MAP_MAX_LEVELS) want = REPORT_MAP_MAX_LEVELS;
  if (!isfinite(lo) || hi <= lo || want <= 0) return 0;
  /* every requested level, evenly spaced inside the data (in log z on a
   * log scale: a fixed 1-2-5 ladder gave 3 of 6 over three decades) */
  double a = lg ? log10(lo) : lo, b = lg ? log10(hi) : hi;
  size_t m = 0;
  for (int k = 0; k < want; k++) {
    double t = a + (b - a) * (k + 1) / (want + 1);
    double v = two_digits(lg ? pow(10.0, t) : t);
    if (!(v > lo && v < hi) || (m && v <= levels[m - 1]))
      v = lg ? pow(10.0, t) : t; /* rounding left the range: keep exact */
    levels[m++] = v;
  }
  return m;
}

typedef struct {
  double *x, *y, *z;
} map_arrays;

static int arrays(const report_panel *pn, const report_panel_data *d,
                  map_arrays *a) {
  size_t nx = d->nx, ny = d->ny, n = nx * ny;
  a->x = malloc(nx * sizeof *a->x);
  a->y = malloc(ny * sizeof *a->y);
  a->z = malloc(n * sizeof *a->z);
  if (!a->x || !a->y || !a->z || d->ncols < 3) return REPORT_EFAIL;
  for (size_t i = 0; i < nx; i++) a->x[i] = d->col[0].v[i] / pn->x.factor;
  for (size_t j = 0; j < ny; j++)
    a->y[j] = d->col[1].v[j * nx] / pn->y.factor;
  for (size_t i = 0; i < n; i++) a->z[i] = d->col[2].v[i] / pn->z.factor;
  return 0;
}

static int draw_data(const report_draw_ctx *c, const report_panel *pn,
                     plot_axes *ax, const report_panel_data *d,
                     const map_arrays *a, char *why, size_t wlen) {
  char unit[PLOT_LABEL_LEN];
  int q = pn->quantity;
  plot_grid g = {d->nx, d->ny, a->x, a->y, a->z, pn->x.log, pn->y.log, pn->z.log};
  report_unit_markup(pn->z.unit[0] ? pn->z.unit : sweep_quantity_unit(q), unit,
                     sizeof unit);
  plot_heatmap_opts o = {pn->z.log,
                         isfinite(pn->z.lo) ? pn->z.lo / pn->z.factor
                                            : (double)NAN,
                         isfinite(pn->z.hi) ? pn->z.hi / pn->z.factor
                                            : (double)NAN,
                         pn->z.label[0] ? pn->z.label
                                        : report_quantity_label(q),
                         unit, NULL};
  if (plot_heatmap(ax, &g, &o, why, wlen)) return REPORT_EFAIL;
  double levels[REPORT_MAP_MAX_LEVELS];
  size_t m = report_map_levels(pn->z.log, pn->contours, a->z, d->nx * d->ny,
                               levels);
  plot_style s = plot_style_palette(c->t, 0, NULL);
  s.color = c->t->foreground;
  s.width = 0.6;
  if (m && plot_contours(ax, &g, levels, m, &s, 1, why, wlen))
    return REPORT_EFAIL;
  return 0;
}

int report_draw_map(const report_draw_ctx *c, const report_panel *pn,
                    const report_panel_data *d, double x, double y, double w,
                    double h, char *err, size_t errlen) {
  plot_axes ax;
  map_arrays a = {NULL, NULL, NULL};
  char why[256] = "out of memory";
  int rc = arrays(pn, d, &a);
  report_axes_init(&ax, c, pn, x, y, w, h);
  report_setup_axis(&ax.xa, &pn->x, pn->x.param->symbol, pn->x.unit_si);
  report_setup_axis(&ax.ya, &pn->y, pn->y.param->symbol, pn->y.unit_si);
  report_axis_range(&ax.xa, &pn->x, pn->x.from / pn->x.factor,
                    pn->x.to / pn->x.factor);
  report_axis_range(&ax.ya, &pn->y, pn->y.from / pn->y.factor,
                    pn->y.to / pn->y.factor);
  ax.colorbar = 1;
  ax.legend_pos = PLOT_LEGEND_NONE;
  ax.grid = 0;
  if (!rc && plot_axes_layout(&ax, why, sizeof why)) rc = REPORT_EFAIL;
  if (!rc) {
    plot_axes_draw(&ax);
    rc = draw_data(c, pn, &ax, d, &a, why, sizeof why);
    plot_axes_finish(&ax);
  }
  free(a.x);
  free(a.y);
  free(a.z);
  if (rc)
    return report_fail(c->r, pn->line, REPORT_EFAIL, err, errlen,
                       "figure %s: %s", c->f->id, why);
  return 0;
}
