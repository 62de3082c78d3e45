/* Legend entries and their placement where the data is sparsest. */
#include <math.h>
#include <string.h>

#include "plot_internal.h"

#define SAMPLE_W 20.0
#define PAD 4.0
#define INSET 5.0

static int cell(double v, double lo, double len, int n) {
  int i = (int)floor((v - lo) / len * n);
  return i;
}

void plot_occ_point(plot_axes *ax, double px, double py, unsigned w) {
  if (!isfinite(px) || !isfinite(py)) return;
  int i = cell(px, ax->px, ax->pw, PLOT_OCC_NX);
  int j = cell(py, ax->py, ax->ph, PLOT_OCC_NY);
  if (i < 0 || j < 0 || i >= PLOT_OCC_NX || j >= PLOT_OCC_NY) return;
  unsigned v = ax->occ[j][i] + w;
  ax->occ[j][i] = (unsigned short)(v > 60000 ? 60000 : v);
}

void plot_occ_segment(plot_axes *ax, double x0, double y0, double x1,
                      double y1, unsigned w) {
  if (!isfinite(x0) || !isfinite(y0) || !isfinite(x1) || !isfinite(y1))
    return;
  double cw = ax->pw / PLOT_OCC_NX, ch = ax->ph / PLOT_OCC_NY;
  double d = fmax(fabs(x1 - x0) / cw, fabs(y1 - y0) / ch);
  int n = (int)ceil(d * 2);
  if (n > 4000) n = 4000;
  for (int k = 0; k <= n; k++) {
    double f = n ? (double)k / n : 0;
    plot_occ_point(ax, x0 + f * (x1 - x0), y0 + f * (y1 - y0), w);
  }
}

void plot_occ_path(plot_axes *ax, unsigned w) {
  for (int j = 0; j < PLOT_OCC_NY; j++)
    for (int i = 0; i < PLOT_OCC_NX; i++) {
      double cx = ax->px + ax->pw * (i + 0.5) / PLOT_OCC_NX;
      double cy = ax->py + ax->ph * (j + 0.5) / PLOT_OCC_NY;
      if (cairo_in_fill(ax->cr, cx, cy)) plot_occ_point(ax, cx, cy, w);
    }
}

void plot_legend_add(plot_axes *ax, int kind, const plot_style *s,
                     const char *label) {
  if (!label || !*label || ax->nlegend >= PLOT_MAX_LEGEND) return;
  plot_legend_entry *e = &ax->legend[ax->nlegend++];
  e->kind = kind;
  e->style = *s;
  e->style.label = NULL;
  snprintf(e->text, sizeof e->text, "%s", label);
}

static void legend_size(plot_axes *ax, double *w, double *h, double *row) {
  double tw = 0, rh = ax->t->font_legend * 1.3;
  for (int i = 0; i < ax->nlegend; i++) {
    double a, b;
    plot_text_size(ax->cr, ax->t, ax->legend[i].text, ax->t->font_legend, 0,
                   &a, &b);
    if (a > tw) tw = a;
    if (b > rh) rh = b;
  }
  *row = rh;
  *w = PAD + SAMPLE_W + PAD + tw + PAD;
  *h = PAD + rh * ax->nlegend + PAD * 0.5;
}

/* Sum of the occupancy under a page rectangle. */
static double covered(const plot_axes *ax, double x, double y, double w,
                      double h) {
  double s = 0;
  for (int j = 0; j < PLOT_OCC_NY; j++)
    for (int i = 0; i < PLOT_OCC_NX; i++) {
      double cx0 = ax->px + ax->pw * i / PLOT_OCC_NX;
      double cy0 = ax->py + ax->ph * j / PLOT_OCC_NY;
      double cx1 = cx0 + ax->pw / PLOT_OCC_NX, cy1 = cy0 + ax->ph / PLOT_OCC_NY;
      double ox = fmin(cx1, x + w) - fmax(cx0, x);
      double oy = fmin(cy1, y + h) - fmax(cy0, y);
      if (ox > 0 && oy > 0) s += ax->occ[j][i] * (ox * oy) /
                                 ((cx1 - cx0) * (cy1 - cy0));
    }
  return s;
}

static void place(const plot_axes *ax, int pos, double w, double h, double *x,
                  double *y) {
  double l = ax->px + INSET, r = ax->px + ax->pw - INSET - w;
  double t = ax->py + INSET, b = ax->py + ax->ph - INSET - h;
  double c = ax->px + (ax->pw - w) / 2;
  switch (pos) {
    case PLOT_LEGEND_NW: *x = l; *y = t; break;
    case PLOT_LEGEND_SE: *x = r; *y = b; break;
    case PLOT_LEGEND_SW: *x = l; *y = b; break;
    case PLOT_LEGEND_N: *x = c; *y = t; break;
    case PLOT_LEGEND_S: *x = c; *y = b; break;
    case PLOT_LEGEND_W: *x = l; *y = ax->py + (ax->ph - h) / 2; break;
    case PLOT_LEGEND_E: *x = r; *y = ax->py + (ax->ph - h) / 2; break;
    case PLOT_LEGEND_OUTSIDE:
      *x = ax->px + ax->pw + 8 + (ax->colorbar ? plot_colorbar_width(ax) : 0);
      *y = ax->py;
      break;
    default: *x = r; *y = t; break; /* NE */
  }
}

void plot_legend_draw(plot_axes *ax) {
  if (ax->nlegend == 0 || ax->legend_pos == PLOT_LEGEND_NONE) return;
  double w, h, row;
  legend_size(ax, &w, &h, &row);
  int pos = ax->legend_pos;
  double x, y;
  place(ax, PLOT_LEGEND_NE, w, h, &x, &y);
  if (pos == PLOT_LEGEND_AUTO) {
    /* the corners and edge middles first; then a grid of inner spots,
     * which must beat them clearly (a floating legend looks odd) */
    static const int cands[] = {PLOT_LEGEND_NE, PLOT_LEGEND_NW,
                                PLOT_LEGEND_SW, PLOT_LEGEND_SE,
                                PLOT_LEGEND_N,  PLOT_LEGEND_S,
                                PLOT_LEGEND_E,  PLOT_LEGEND_W};
    double best = HUGE_VAL;
    for (int i = 0; i < 8; i++) {
      double cx, cy;
      place(ax, cands[i], w, h, &cx, &cy);
      /* a small bias keeps the conventional corners first on ties */
      double s = covered(ax, cx, cy, w, h) + i * 0.01;
      if (s < best) {
        best = s;
        x = cx;
        y = cy;
      }
    }
    double x0 = ax->px + INSET, y0 = ax->py + INSET;
    double xr = ax->pw - 2 * INSET - w, yr = ax->ph - 2 * INSET - h;
    for (int j = 1; j < 8 && best > 0.5; j++)
      for (int i = 1; i < 8; i++) {
        double cx = x0 + xr * i / 8.0, cy = y0 + yr * j / 8.0;
        double s = covered(ax, cx, cy, w, h) + 3.0;
        if (s < best) {
          best = s;
          x = cx;
          y = cy;
        }
      }
  } else {
    place(ax, pos, w, h, &x, &y);
  }
  cairo_t *cr = ax->cr;
  const theme *t = ax->t;
  cairo_save(cr);
  theme_color bg = t->background;
  bg.a = 0.88;
  plot_set_color(cr, bg);
  cairo_rectangle(cr, x, y, w, h);
  cairo_fill_preserve(cr);
  cairo_set_dash(cr, NULL, 0, 0);
  theme_color fr = t->axis;
  fr.a = 0.5;
  plot_set_color(cr, fr);
  cairo_set_line_width(cr, 0.5);
  cairo_stroke(cr);
  for (int i = 0; i < ax->nlegend; i++) {
    const plot_legend_entry *e = &ax->legend[i];
    double cy = y + PAD * 0.75 + row * (i + 0.5);
    double sx = x + PAD;
    if (e->kind == 0) {
      plot_apply_style(cr, t, &e->style);
      cairo_move_to(cr, sx, cy);
      cairo_line_to(cr, sx + SAMPLE_W, cy);
      cairo_stroke(cr);
    } else if (e->kind == 1) {
      plot_set_color(cr, e->style.color);
      cairo_rectangle(cr, sx, cy - row * 0.3, SAMPLE_W, row * 0.6);
      cairo_fill(cr);
    } else {
      plot_hatch_fill(cr, sx, cy - row * 0.3, SAMPLE_W, row * 0.6,
                      e->style.color, 3.0, 0.6);
      cairo_set_dash(cr, NULL, 0, 0);
      plot_set_color(cr, e->style.color);
      cairo_set_line_width(cr, 0.5);
      cairo_rectangle(cr, sx, cy - row * 0.3, SAMPLE_W, row * 0.6);
      cairo_stroke(cr);
    }
    plot_text(cr, t, sx + SAMPLE_W + PAD, cy, e->text, t->font_legend,
              t->foreground, PLOT_ANCHOR_W, 0, 0);
  }
  cairo_restore(cr);
}
