/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Table panels: case, the paper's value, georeport's value under each
 * convention column, and their agreement (marks computed with the data,
 * report_table.c) with the row's note. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "report_internal.h"
#include "model/sweep.h"

/* A row is as high as its tallest cell (wrapped to the column) plus
 * PAD above and below, and at least MIN_ROW_H: a two-line case or value
 * sat on the rule under a fixed 24 pt row. */
#define MIN_ROW_H 24.0
#define PAD 5.0
#define BOTTOM 8.0 /* margin under the last rule */
#define MAX_TCOLS 8

/* Where everything goes: columns, then each row's top and height. */
typedef struct {
  const report_column *vals[MAX_TCOLS];
  const report_column *agree;
  int nv, quoted;
  double x0, tw, top, wcase, wpaper, wagree, wval, xagree;
  double head_h, row_y[REPORT_MAX_ROWS], row_h[REPORT_MAX_ROWS];
} table_layout;

static void bold_markup(const char *markup, int bold, char *out, size_t len) {
  snprintf(out, len, bold ? "<b>%s</b>" : "%s", markup);
}

static void cell(const report_draw_ctx *c, double x, double y, double w,
                 double h, const char *markup, int bold) {
  char buf[REPORT_STR * 3 + 8];
  bold_markup(markup, bold, buf, sizeof buf);
  plot_text(c->cr, c->t, x + 4, y + h / 2, buf, c->t->font_label,
            c->t->foreground, PLOT_ANCHOR_W, 0, w - 8);
}

/* The height of markup wrapped in a cell w wide. */
static double cell_h(const report_draw_ctx *c, double w, const char *markup,
                     int bold) {
  char buf[REPORT_STR * 3 + 8];
  double tw, th;
  bold_markup(markup, bold, buf, sizeof buf);
  plot_text_size(c->cr, c->t, buf, c->t->font_label, w - 8, &tw, &th);
  return th;
}
static void rule(const report_draw_ctx *c, double x, double y, double w,
                 double width) {
  cairo_set_line_width(c->cr, width);
  plot_set_color(c->cr, c->t->axis);
  cairo_move_to(c->cr, x, y);
  cairo_line_to(c->cr, x + w, y);
  cairo_stroke(c->cr);
}

static void value_text(const report_row *row, double v, char *out,
                       size_t len) {
  char num[64], unit[64];
  if (!isfinite(v)) {
    snprintf(out, len, "(failed)");
    return;
  }
  report_format_value(v / row->factor, num, sizeof num);
  report_unit_markup(row->unit[0] ? row->unit
                                  : sweep_quantity_unit(row->quantity),
                     unit, sizeof unit);
  snprintf(out, len, "%s%s%s", num, unit[0] ? " " : "", unit);
}

static const report_column *text_column(const report_panel_data *d,
                                        const char *name) {
  for (int k = 0; k < d->ncols; k++)
    if (d->col[k].role == REPORT_COL_TEXT && strcmp(d->col[k].name, name) == 0)
      return &d->col[k];
  return NULL;
}

/* The marks, then the note, smaller. */
static void agreement_text(const char *marks, const char *note, char *out,
                           size_t len) {
  snprintf(out, len, "%s%s<small>%s</small>", marks,
           marks[0] && note[0] ? "  " : "", note);
}

static void head_text(const report_panel *pn, const report_column *col,
                      char *out, size_t len) {
  const report_curve *cv = pn->ncurves ? &pn->curves[col->curve] : NULL;
  snprintf(out, len, "georeport%s%s", cv && cv->label[0] ? ", " : "",
           cv ? cv->label : "");
}

static const char *agree_of(const table_layout *L, int i) {
  return L->agree && L->agree->text[i] ? L->agree->text[i] : "";
}

/* Row i's height: its tallest cell, padded (i = -1: the header). */
static double row_height(const report_draw_ctx *c, const report_panel *pn,
                         const table_layout *L, int i) {
  char text[REPORT_STR * 3];
  double h = 0;
  if (i < 0) {
    h = cell_h(c, L->wcase, "Case", 1);
    for (int k = 0; k < L->nv; k++) {
      head_text(pn, L->vals[k], text, sizeof text);
      h = fmax(h, cell_h(c, L->wval, text, 1));
    }
    if (L->agree) h = fmax(h, cell_h(c, L->wagree, "Agreement", 1));
    return fmax(MIN_ROW_H, h + 2 * PAD);
  }
  const report_row *row = &pn->rows[i];
  h = cell_h(c, L->wcase, row->label, 0);
  if (L->quoted) h = fmax(h, cell_h(c, L->wpaper, row->paper, 0));
  for (int k = 0; k < L->nv; k++) {
    value_text(row, L->vals[k]->v[i], text, sizeof text);
    h = fmax(h, cell_h(c, L->wval, text, 0));
  }
  if (L->agree) {
    agreement_text(agree_of(L, i), row->note, text, sizeof text);
    h = fmax(h, cell_h(c, L->wagree, text, 0));
  }
  return fmax(MIN_ROW_H, h + 2 * PAD);
}

/* h: the height to fit in, 0 for the natural height. */
static void layout(const report_draw_ctx *c, const report_panel *pn,
                   const report_panel_data *d, double x, double y, double w,
                   double h, table_layout *L) {
  memset(L, 0, sizeof *L);
  for (int k = 0; k < d->ncols && L->nv < MAX_TCOLS; k++)
    if (d->col[k].role == REPORT_COL_Y) L->vals[L->nv++] = &d->col[k];
  L->x0 = x + 8;
  L->tw = w - 16;
  L->top = y + 8;
  if (pn->title[0]) L->top += c->t->font_title * 2;
  /* the paper's column only when a row quotes the paper */
  for (int i = 0; i < pn->nrows; i++) L->quoted |= pn->rows[i].paper[0] != '\0';
  L->agree = text_column(d, "agreement");
  int compared = 0;
  for (int i = 0; i < pn->nrows; i++)
    compared |= pn->rows[i].paper_value[0] || pn->rows[i].note[0];
  if (!compared) L->agree = NULL;
  L->wcase = L->tw * (L->agree ? 0.34 : 0.42);
  L->wpaper = L->quoted ? L->tw * 0.13 : 0;
  L->wagree = L->agree ? L->tw * 0.27 : 0.0;
  L->wval = (L->tw - L->wcase - L->wpaper - L->wagree) / (L->nv ? L->nv : 1);
  L->xagree = L->x0 + L->wcase + L->wpaper + L->nv * L->wval;
  L->head_h = row_height(c, pn, L, -1);
  double sum = 0, bottom = y + h - BOTTOM;
  for (int i = 0; i < pn->nrows && i < REPORT_MAX_ROWS; i++)
    sum += L->row_h[i] = row_height(c, pn, L, i);
  /* hinted (PNG) metrics are taller than the unhinted ones that sized
   * the figure: the padding gives way, so the last rule stays inside */
  double over = h > 0 ? L->top + L->head_h + sum - bottom : 0;
  double cut = over > 0 && pn->nrows ? over / pn->nrows : 0;
  double ry = L->top + L->head_h;
  for (int i = 0; i < pn->nrows && i < REPORT_MAX_ROWS; i++) {
    L->row_y[i] = ry;
    L->row_h[i] -= fmin(cut, 2 * PAD - 2);
    ry += L->row_h[i];
  }
}

double report_table_height(const report_draw_ctx *c, const report_panel *pn,
                           const report_panel_data *d, double w) {
  /* measured on a scratch context (the size comes before the surface),
   * with the vector surfaces' unhinted metrics */
  cairo_surface_t *s =
      cairo_recording_surface_create(CAIRO_CONTENT_COLOR_ALPHA, NULL);
  cairo_t *cr = cairo_create(s);
  cairo_font_options_t *fo = cairo_font_options_create();
  cairo_font_options_set_hint_metrics(fo, CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_hint_style(fo, CAIRO_HINT_STYLE_NONE);
  cairo_set_font_options(cr, fo);
  cairo_font_options_destroy(fo);
  report_draw_ctx mc = *c;
  mc.cr = cr;
  table_layout L;
  layout(&mc, pn, d, 0, 0, w, 0, &L);
  double h = L.top + L.head_h;
  for (int i = 0; i < pn->nrows; i++) h += L.row_h[i];
  cairo_destroy(cr);
  cairo_surface_destroy(s);
  return h + BOTTOM;
}

int report_draw_table(const report_draw_ctx *c, const report_panel *pn,
                      const report_panel_data *d, double x, double y,
                      double w, double h, char *err, size_t errlen) {
  (void)err;
  (void)errlen;
  table_layout L;
  layout(c, pn, d, x, y, w, h, &L);
  if (pn->title[0])
    plot_text(c->cr, c->t, L.x0, y + 8, pn->title, c->t->font_title,
              c->t->foreground, PLOT_ANCHOR_NW, 0, L.tw);
  double xv = L.x0 + L.wcase + L.wpaper, hh = L.head_h;
  cell(c, L.x0, L.top, L.wcase, hh, "Case", 1);
  if (L.quoted) cell(c, L.x0 + L.wcase, L.top, L.wpaper, hh, "Paper", 1);
  for (int k = 0; k < L.nv; k++) {
    char head[REPORT_STR + 16];
    head_text(pn, L.vals[k], head, sizeof head);
    cell(c, xv + k * L.wval, L.top, L.wval, hh, head, 1);
  }
  if (L.agree) cell(c, L.xagree, L.top, L.wagree, hh, "Agreement", 1);
  rule(c, L.x0, L.top + hh, L.tw, 0.8);
  for (int i = 0; i < pn->nrows; i++) {
    double ry = L.row_y[i], rh = L.row_h[i];
    char text[REPORT_STR * 3];
    cell(c, L.x0, ry, L.wcase, rh, pn->rows[i].label, 0);
    if (L.quoted) cell(c, L.x0 + L.wcase, ry, L.wpaper, rh, pn->rows[i].paper, 0);
    for (int k = 0; k < L.nv; k++) {
      value_text(&pn->rows[i], L.vals[k]->v[i], text, sizeof text);
      cell(c, xv + k * L.wval, ry, L.wval, rh, text, 0);
    }
    if (L.agree) {
      agreement_text(agree_of(&L, i), pn->rows[i].note, text, sizeof text);
      cell(c, L.xagree, ry, L.wagree, rh, text, 0);
    }
    rule(c, L.x0, ry + rh, L.tw, 0.3);
  }
  return 0;
}
