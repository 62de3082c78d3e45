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

#define ROW_H 24.0
#define MAX_TCOLS 8

static void cell(const report_draw_ctx *c, double x, double y, double w,
                 const char *markup, int bold) {
  char buf[REPORT_STR * 2];
  snprintf(buf, sizeof buf, bold ? "<b>%s</b>" : "%s", markup);
  plot_text(c->cr, c->t, x + 4, y + ROW_H / 2, buf, c->t->font_label,
            c->t->foreground, PLOT_ANCHOR_W, 0, w - 8);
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
static void agreement_cell(const report_draw_ctx *c, double x, double y,
                           double w, const char *marks, const char *note) {
  char buf[REPORT_STR * 3];
  snprintf(buf, sizeof buf, "%s%s<small>%s</small>", marks,
           marks[0] && note[0] ? "  " : "", note);
  plot_text(c->cr, c->t, x + 4, y + ROW_H / 2, buf, c->t->font_label,
            c->t->foreground, PLOT_ANCHOR_W, 0, w - 8);
}

int report_draw_table(const report_draw_ctx *c, const report_panel *pn,
                      const report_panel_data *d, double x, double y,
                      double w, double h, char *err, size_t errlen) {
  (void)err;
  (void)errlen;
  (void)h;
  const report_column *vals[MAX_TCOLS];
  int nv = 0;
  for (int k = 0; k < d->ncols && nv < MAX_TCOLS; k++)
    if (d->col[k].role == REPORT_COL_Y) vals[nv++] = &d->col[k];
  double x0 = x + 8, tw = w - 16, top = y + 8;
  if (pn->title[0]) {
    plot_text(c->cr, c->t, x0, top, pn->title, c->t->font_title,
              c->t->foreground, PLOT_ANCHOR_NW, 0, tw);
    top += c->t->font_title * 2;
  }
  /* the paper's column only when a row quotes the paper */
  int quoted = 0;
  for (int i = 0; i < pn->nrows; i++) quoted |= pn->rows[i].paper[0] != '\0';
  const report_column *agree = text_column(d, "agreement");
  int compared = 0;
  for (int i = 0; i < pn->nrows; i++)
    compared |= pn->rows[i].paper_value[0] || pn->rows[i].note[0];
  if (!compared) agree = NULL;
  double wcase = tw * (agree ? 0.34 : 0.42), wpaper = quoted ? tw * 0.13 : 0;
  double wagree = agree ? tw * 0.27 : 0.0;
  double wval = (tw - wcase - wpaper - wagree) / (nv ? nv : 1);
  double xagree = x0 + wcase + wpaper + nv * wval;
  cell(c, x0, top, wcase, "Case", 1);
  if (quoted) cell(c, x0 + wcase, top, wpaper, "Paper", 1);
  for (int k = 0; k < nv; k++) {
    const report_curve *cv = pn->ncurves ? &pn->curves[vals[k]->curve] : NULL;
    char head[REPORT_STR + 16];
    snprintf(head, sizeof head, "georeport%s%s", cv && cv->label[0] ? ", " : "",
             cv ? cv->label : "");
    cell(c, x0 + wcase + wpaper + k * wval, top, wval, head, 1);
  }
  if (agree) cell(c, xagree, top, wagree, "Agreement", 1);
  rule(c, x0, top + ROW_H, tw, 0.8);
  for (int i = 0; i < pn->nrows; i++) {
    double ry = top + ROW_H * (i + 1);
    cell(c, x0, ry, wcase, pn->rows[i].label, 0);
    if (quoted) cell(c, x0 + wcase, ry, wpaper, pn->rows[i].paper, 0);
    for (int k = 0; k < nv; k++) {
      char text[128];
      value_text(&pn->rows[i], vals[k]->v[i], text, sizeof text);
      cell(c, x0 + wcase + wpaper + k * wval, ry, wval, text, 0);
    }
    if (agree)
      agreement_cell(c, xagree, ry, wagree,
                     agree->text[i] ? agree->text[i] : "", pn->rows[i].note);
    rule(c, x0, ry + ROW_H, tw, 0.3);
  }
  return 0;
}
