/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* A figure's panels laid out in a grid of cells, each drawn by its type;
 * schematics go straight to schematic_draw. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "report_internal.h"
#include "plot/schematic.h"

#define CELL_W 400.0
#define CELL_H 290.0
#define ASPECT (CELL_H / CELL_W) /* a plot panel's height / width */
#define TABLE_ROW_H 24.0

static const cairo_user_data_key_t fit_key; /* report_legend_fit */
/* At a print width, panels narrower than this stack instead: a two-panel
 * figure in one column of a paper becomes two rows. */
#define MIN_PANEL_W 200.0
/* Text sizes at print size [pt]: axis labels, and the band all text of a
 * figure keeps (ticks and legends at the bottom, titles at the top). */
#define PRINT_LABEL_PT 8.0
#define PRINT_MIN_PT 7.0
#define PRINT_MAX_PT 9.0

static int columns_of(const report_figure *f) {
  int n = f->npanels <= 3 ? f->npanels : f->npanels == 4 ? 2 : 3;
  if (f->columns > 0) n = f->columns < f->npanels ? f->columns : f->npanels;
  int fit = f->width > 0 ? (int)(f->width / MIN_PANEL_W) : n;
  return n < fit ? n : fit > 1 ? fit : 1;
}

static const report_panel_data *data_of(const report_figure_data *d, int i) {
  for (int k = 0; d && k < d->npanels; k++)
    if (d->p[k].panel == i) return &d->p[k];
  return NULL;
}

/* With c's data and theme a table has its measured height (its rows
 * follow their text); without, an estimate of one line a row. */
static double cell_height(const report_draw_ctx *c, int i, double cw) {
  const report_panel *pn = &c->f->panels[i];
  const report_panel_data *d = c->d && c->t ? data_of(c->d, i) : NULL;
  if (pn->type == REPORT_TABLE && d) {
    theme pt = c->f->width > 0 ? report_print_theme(c->t) : *c->t;
    report_draw_ctx pc = *c;
    pc.t = &pt;
    return report_table_height(&pc, pn, d, cw);
  }
  if (pn->type == REPORT_TABLE) return 70.0 + TABLE_ROW_H * pn->nrows;
  if (pn->type == REPORT_SCHEMATIC) {
    double a = schematic_kind_aspect(pn->kind);
    double h = a > 0 ? cw / a : cw * ASPECT;
    return h < 120 ? 120 : h > 2 * CELL_H ? 2 * CELL_H : h;
  }
  return cw * ASPECT;
}

void report_figure_size(const report_figure *f, double *w, double *h) {
  report_draw_ctx c = {NULL, f, NULL, NULL, NULL, NULL};
  report_figure_size_of(&c, w, h);
}

void report_figure_size_of(const report_draw_ctx *c, double *w, double *h) {
  const report_figure *f = c->f;
  int cols = columns_of(f), rows = (f->npanels + cols - 1) / cols;
  double cw = f->width > 0 ? f->width / cols : CELL_W;
  if (!(f->width > 0) && f->npanels == 1 && f->panels[0].type == REPORT_TABLE)
    cw = 2 * CELL_W;
  double hmax = 0;
  for (int i = 0; i < f->npanels; i++)
    hmax = fmax(hmax, cell_height(c, i, cw));
  *w = cw * cols;
  *h = hmax * rows;
}

static double clamp(double v, double lo, double hi) {
  return v < lo ? lo : v > hi ? hi : v;
}

theme report_print_theme(const theme *t) {
  theme p = *t;
  double s = PRINT_LABEL_PT / t->font_label;
  p.font_title = clamp(t->font_title * s, PRINT_MIN_PT, PRINT_MAX_PT);
  p.font_label = PRINT_LABEL_PT;
  p.font_tick = clamp(t->font_tick * s, PRINT_MIN_PT, PRINT_MAX_PT);
  p.font_legend = clamp(t->font_legend * s, PRINT_MIN_PT, PRINT_MAX_PT);
  p.font_caption = clamp(t->font_caption * s, PRINT_MIN_PT, PRINT_MAX_PT);
  /* curves about 1 pt, frame and grid thinner in the theme's ratios */
  double ls = clamp(t->line_data * s, 0.75, 1.0) / t->line_data;
  p.line_data *= ls;
  p.line_axis *= ls;
  p.line_grid *= ls;
  return p;
}

void report_setup_axis(plot_axis *pa, const report_axis *a,
                       const char *default_label, const char *si_unit) {
  char unit[PLOT_LABEL_LEN];
  pa->scale = a->log ? PLOT_LOG : PLOT_LINEAR;
  report_unit_markup(a->unit[0] ? a->unit : si_unit, unit, sizeof unit);
  plot_axis_set_label(pa, a->label[0] ? a->label : default_label,
                      unit[0] ? unit : NULL);
}

void report_axes_init(plot_axes *ax, const report_draw_ctx *c,
                      const report_panel *pn, double x, double y, double w,
                      double h) {
  plot_axes_init(ax, c->cr, c->t, x, y, w, h);
  snprintf(ax->title, sizeof ax->title, "%s", pn->title);
  snprintf(ax->panel, sizeof ax->panel, "%s",
           c->f->npanels > 1 ? pn->tag : "");
  ax->legend_pos = pn->legend;
  report_legend_fit *fit = cairo_get_user_data(c->cr, &fit_key);
  if (fit && fit->outside && pn->legend != PLOT_LEGEND_NONE) {
    ax->legend_pos = PLOT_LEGEND_OUTSIDE;
    ax->legend_room_w = fit->w;
    ax->legend_room_h = fit->h;
    ax->legend_room_bw = fit->bw;
    ax->legend_room_bh = fit->bh;
  }
}

void report_axes_finish(plot_axes *ax, const report_draw_ctx *c) {
  plot_axes_finish(ax);
  report_legend_fit *fit = cairo_get_user_data(c->cr, &fit_key);
  if (fit && ax->legend_pos != PLOT_LEGEND_OUTSIDE &&
      ax->legend_at == PLOT_LEGEND_OUTSIDE) {
    fit->full = 1;
    fit->w = ax->legend_w;
    fit->h = ax->legend_h;
    fit->bw = ax->legend_bw;
    fit->bh = ax->legend_bh;
  } else if (fit && fit->outside && ax->legend_pos == PLOT_LEGEND_OUTSIDE &&
             ax->nlegend > 0) {
    /* the legend may have grown in the smaller axes (a reference line's
     * text that found no free place beside it): the room it needs */
    fit->w = fmax(fit->w, ax->legend_w);
    fit->h = fmax(fit->h, ax->legend_h);
    fit->bw = fmax(fit->bw, ax->legend_bw);
    fit->bh = fmax(fit->bh, ax->legend_bh);
  }
}

plot_style report_line_style(const theme *t, int slot, int role, int variant,
                             const char *label) {
  plot_style s = plot_style_palette(t, 0, label);
  int v = variant >= 0 ? variant : 0;
  theme_line l =
      slot >= 0 ? theme_curve_line(t, slot, v) : theme_role_line(t, role, v);
  s.color = l.color;
  s.dash = l.dash;
  return s;
}

int report_axes_layout(plot_axes *ax, const report_draw_ctx *c,
                       const report_panel *pn, char *err, size_t errlen) {
  char why[256];
  if (plot_axes_layout(ax, why, sizeof why))
    return report_fail(c->r, pn->line, REPORT_EFAIL, err, errlen,
                       "figure %s: %s", c->f->id, why);
  plot_axes_draw(ax);
  return 0;
}


static int draw_schematic(const report_draw_ctx *c, const report_panel *pn,
                          double x, double y, double w, double h, char *err,
                          size_t errlen) {
  schematic_args a;
  georeport_params p;
  int rc = report_curve_params(c->r, c->f, pn, NULL, c->base, &p, err, errlen);
  if (rc) return rc;
  memset(&a, 0, sizeof a);
  a.formation = pn->formation[0] ? report_formation_find(c->r, pn->formation) : NULL;
  a.p = &p;
  a.flags = SCHEMATIC_NOISES;
  double top = 0;
  if (pn->tag[0] || pn->title[0]) {
    char head[REPORT_STR + 40];
    snprintf(head, sizeof head, "<b>%s</b> %s", c->f->npanels > 1 ? pn->tag : "",
             pn->title);
    plot_text(c->cr, c->t, x + 6, y + 4, head, c->t->font_label,
              c->t->foreground, PLOT_ANCHOR_NW, 0, w - 12);
    top = c->t->font_label * 1.8;
  }
  rc = schematic_draw(c->cr, c->t, pn->kind, &a, x + 4, y + 4 + top, w - 8,
                      h - 8 - top, err, errlen);
  return rc ? REPORT_EFAIL : 0;
}

static int draw_panel_once(const report_draw_ctx *c, int i, double x,
                           double y, double w, double h, char *err,
                           size_t errlen) {
  const report_panel *pn = &c->f->panels[i];
  const report_panel_data *d = data_of(c->d, i);
  if (pn->type == REPORT_SCHEMATIC)
    return draw_schematic(c, pn, x, y, w, h, err, errlen);
  if (!d)
    return report_fail(c->r, pn->line, REPORT_EFAIL, err, errlen,
                       "panel %d of %s has no data", i, c->f->id);
  switch (pn->type) {
    case REPORT_SPECTRUM:
      return report_draw_spectrum(c, pn, d, x, y, w, h, err, errlen);
    case REPORT_MAP: return report_draw_map(c, pn, d, x, y, w, h, err, errlen);
    case REPORT_TABLE:
      return report_draw_table(c, pn, d, x, y, w, h, err, errlen);
    case REPORT_FIELD:
      return report_draw_field(c, pn, d, x, y, w, h, err, errlen);
    default: return report_draw_xy(c, pn, d, x, y, w, h, err, errlen);
  }
}

/* The panel on a recording surface, telling fit about its legend. */
static int draw_panel_recorded(const report_draw_ctx *c, int i, double x,
                               double y, double w, double h,
                               report_legend_fit *fit, char *err,
                               size_t errlen) {
  report_draw_ctx dc = *c;
  cairo_surface_t *rec =
      cairo_recording_surface_create(CAIRO_CONTENT_COLOR_ALPHA, NULL);
  dc.cr = cairo_create(rec);
  cairo_set_user_data(dc.cr, &fit_key, fit, NULL);
  int rc = draw_panel_once(&dc, i, x, y, w, h, err, errlen);
  cairo_destroy(dc.cr);
  cairo_surface_destroy(rec);
  return rc;
}

/* The panel, first on a recording surface to see whether its legend
 * fits inside; if not, again with the legend outside. */
static int draw_panel(const report_draw_ctx *c, int i, double x, double y,
                      double w, double h, char *err, size_t errlen) {
  report_legend_fit fit = {0, 0, 0, 0, 0, 0};
  int rc = draw_panel_recorded(c, i, x, y, w, h, &fit, err, errlen);
  if (rc) return rc;
  fit.outside = fit.full;
  /* outside: once more, to see whether the legend grows in the axes
   * that its room leaves */
  if (fit.outside)
    rc = draw_panel_recorded(c, i, x, y, w, h, &fit, err, errlen);
  if (rc) return rc;
  cairo_set_user_data(c->cr, &fit_key, &fit, NULL);
  cairo_save(c->cr);
  rc = draw_panel_once(c, i, x, y, w, h, err, errlen);
  if (rc && fit.outside) { /* no room outside: inside, least covered */
    fit.outside = 0;
    rc = draw_panel_once(c, i, x, y, w, h, err, errlen);
  }
  cairo_restore(c->cr);
  cairo_set_user_data(c->cr, &fit_key, NULL, NULL);
  return rc;
}

int report_draw_figure(const report_draw_ctx *c, double x, double y,
                       double w, double h, char *err, size_t errlen) {
  int cols = columns_of(c->f), rows = (c->f->npanels + cols - 1) / cols;
  double cw = w / cols, ch = h / rows;
  /* a figure with a print width is drawn at that size: print text sizes */
  theme pt = c->f->width > 0 ? report_print_theme(c->t) : *c->t;
  report_draw_ctx pc = *c;
  pc.t = &pt;
  for (int i = 0; i < c->f->npanels; i++) {
    double cx = x + cw * (i % cols), cy = y + ch * (i / cols);
    int rc = draw_panel(&pc, i, cx, cy, cw, ch, err, errlen);
    if (rc) return rc;
  }
  return 0;
}
