/* Points with error bars: a Monte-Carlo estimate and its spread. */
#include <math.h>

#include "plot_internal.h"

/* Page point of (x, y) on the left axis; 0 when it is not drawable (NaN,
 * non-positive on a log axis). */
static int page_of(const plot_axes *ax, double x, double y, double *X,
                   double *Y) {
  double fx = plot_axis_frac(&ax->xa, x), fy = plot_axis_frac(&ax->ya, y);
  if (!isfinite(fx) || !isfinite(fy)) return 0;
  *X = ax->px + fx * ax->pw;
  *Y = ax->py + ax->ph - fy * ax->ph;
  return 1;
}

int plot_errorbars(plot_axes *ax, const double *x, const double *y,
                   const double *lo, const double *hi, size_t n,
                   const plot_style *s) {
  if (!ax->laid_out || !x || !y || !lo || !hi || !s) return PLOT_EINVAL;
  cairo_t *cr = ax->cr;
  double cap = 2.2, r = 1.8;
  cairo_save(cr);
  cairo_rectangle(cr, ax->px, ax->py, ax->pw, ax->ph);
  cairo_clip(cr);
  plot_style bar = *s;
  bar.dash = PLOT_DASH_SOLID;
  plot_apply_style(cr, ax->t, &bar);
  for (size_t i = 0; i < n; i++) {
    double X, Y, X0, Y0, X1, Y1;
    if (!page_of(ax, x[i], y[i], &X, &Y)) continue;
    /* a bar end that is not drawable (lo <= 0 on a log axis) runs to the
     * edge of the box */
    if (!page_of(ax, x[i], lo[i], &X0, &Y0)) Y0 = ax->py + ax->ph;
    if (!page_of(ax, x[i], hi[i], &X1, &Y1)) Y1 = ax->py;
    cairo_move_to(cr, X, Y0);
    cairo_line_to(cr, X, Y1);
    cairo_move_to(cr, X - cap, Y0);
    cairo_line_to(cr, X + cap, Y0);
    cairo_move_to(cr, X - cap, Y1);
    cairo_line_to(cr, X + cap, Y1);
    cairo_stroke(cr);
    cairo_arc(cr, X, Y, r, 0, 2 * M_PI);
    cairo_fill(cr);
    plot_occ_segment(ax, X, Y0, X, Y1, 1);
  }
  cairo_restore(cr);
  plot_legend_add(ax, 0, s, s->label);
  return PLOT_OK;
}
