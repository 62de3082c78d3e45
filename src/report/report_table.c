/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Table panels: headline numbers, each row a quantity of a formation
 * under its overrides, each column a convention (a further override). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "report_internal.h"
#include "model/mdm.h"
#include "model/sweep.h"

static char *dup_text(const char *s) {
  size_t n = strlen(s) + 1;
  char *t = malloc(n);
  if (t) memcpy(t, s, n);
  return t;
}

int report_paper_digits(const char *printed) {
  char *end;
  double v = strtod(printed, &end);
  if (end == printed || *end || !isfinite(v) || !(v > 0)) return 0;
  int n = 0, lead = 1;
  for (const char *q = printed; *q && *q != 'e' && *q != 'E'; q++) {
    if (*q < '0' || *q > '9') continue;
    if (*q != '0') lead = 0;
    if (!lead) n++;
  }
  return n;
}

static int same_number(double a, double b) {
  return fabs(a - b) <= 1e-9 * fabs(b);
}

int report_paper_agrees(const char *printed, double v) {
  int digits = report_paper_digits(printed);
  if (!digits || !isfinite(v) || !(v > 0)) return 0;
  double pv = strtod(printed, NULL);
  double unit = pow(10.0, floor(log10(v)) - (digits - 1));
  return same_number(round(v / unit) * unit, pv) ||
         same_number(floor(v / unit) * unit, pv);
}

/* "✓" or "✗ ×0.54" (georeport / paper) for each value column, joined by
 * " / "; "" when the row quotes no number. */
static char *agreement_text(const report_panel_data *d, const report_row *row,
                            size_t i) {
  char buf[REPORT_STR] = "";
  size_t len = 0;
  if (row->paper_value[0])
    for (int k = 0; k < d->ncols; k++) {
      if (d->col[k].role != REPORT_COL_Y) continue;
      double v = d->col[k].v[i] / row->factor;
      double ratio = v / strtod(row->paper_value, NULL);
      int n = report_paper_agrees(row->paper_value, v)
                  ? snprintf(buf + len, sizeof buf - len, "%s\u2713",
                             len ? " / " : "")
                  : snprintf(buf + len, sizeof buf - len,
                             "%s\u2717 \u00d7%.2g", len ? " / " : "", ratio);
      if (n > 0 && (size_t)n < sizeof buf - len) len += (size_t)n;
    }
  return dup_text(buf);
}

/* The agreement column, after the value columns it compares. */
static int agreement_column(report_panel_data *d, const report_panel *pn) {
  size_t n = (size_t)pn->nrows;
  report_column *a = report_data_add(d, REPORT_COL_TEXT, -1, 0, "agreement",
                                     "", n);
  if (!a) return REPORT_EFAIL;
  for (size_t i = 0; i < n; i++)
    if (!(a->text[i] = agreement_text(d, &pn->rows[i], i)))
      return REPORT_EFAIL;
  return 0;
}

static int text_columns(report_panel_data *d, const report_panel *pn) {
  size_t n = (size_t)pn->nrows;
  report_column *label = report_data_add(d, REPORT_COL_TEXT, -1, 0, "case",
                                         "", n);
  report_column *paper = report_data_add(d, REPORT_COL_TEXT, -1, 0, "paper",
                                         "", n);
  report_column *unit = report_data_add(d, REPORT_COL_TEXT, -1, 0, "unit",
                                        "", n);
  if (!label || !paper || !unit) return REPORT_EFAIL;
  for (size_t i = 0; i < n; i++) {
    char plain[REPORT_STR];
    report_markup_plain(pn->rows[i].label, plain, sizeof plain);
    label->text[i] = dup_text(plain);
    report_markup_plain(pn->rows[i].paper, plain, sizeof plain);
    paper->text[i] = dup_text(plain);
    unit->text[i] = dup_text(pn->rows[i].share >= 0
                                 ? "1"
                                 : sweep_quantity_unit(pn->rows[i].quantity));
    if (!label->text[i] || !paper->text[i] || !unit->text[i])
      return REPORT_EFAIL;
  }
  return 0;
}

/* A noise's share of the SNR loss of f for p (mdm_noise_budget). */
static int noise_share(const engine_formation *f, const georeport_params *p,
                       int kind, double *out) {
  engine_bound b;
  double share[NOISE_COUNT];
  int st = engine_bind(f, p, &b);
  if (st) return st;
  st = mdm_noise_budget(&b, share);
  engine_bound_free(&b);
  *out = st ? (double)NAN : share[kind];
  return st;
}

static int one_value(const report *r, const report_figure *f,
                     const report_panel *pn, const report_curve *conv,
                     const report_row *row, const georeport_params *base,
                     report_formations *fs, double *out, int *status,
                     char *err, size_t errlen) {
  georeport_params p;
  char why[300];
  int rc = report_curve_params(r, f, pn, NULL, base, &p, err, errlen);
  if (!rc) rc = report_apply_sets(r, &row->set, &p, err, errlen);
  if (!rc && conv) rc = report_apply_sets(r, &conv->set, &p, err, errlen);
  if (rc) return rc;
  sweep_spec s;
  memset(&s, 0, sizeof s);
  s.quantity = row->quantity;
  s.freq = row->freq;
  s.f = report_formations_get(fs, row->formation, why, sizeof why);
  if (s.f && row->ref[0])
    s.ref = report_formations_get(fs, row->ref, why, sizeof why);
  if (!s.f || (row->ref[0] && !s.ref))
    return report_fail(r, row->line, REPORT_EFAIL, err, errlen, "%s", why);
  int st = row->share >= 0 ? noise_share(s.f, &p, row->share, out)
                           : sweep_point(&s, &p, out);
  if (st) *out = (double)NAN;
  if (!*status) *status = st;
  return 0;
}

int report_compute_table(const report *r, const report_figure *f,
                         const report_panel *pn, const georeport_params *base,
                         report_formations *fs, report_panel_data *d,
                         char *err, size_t errlen) {
  int ncols = pn->ncurves ? pn->ncurves : 1;
  if (text_columns(d, pn))
    return report_fail(r, pn->line, REPORT_EFAIL, err, errlen,
                       "out of memory");
  for (int k = 0; k < ncols; k++) {
    const report_curve *conv = pn->ncurves ? &pn->curves[k] : NULL;
    report_column *c = report_data_add(
        d, REPORT_COL_Y, k, 0,
        conv && conv->label[0] ? conv->label : "georeport", "",
        (size_t)pn->nrows);
    if (!c)
      return report_fail(r, pn->line, REPORT_EFAIL, err, errlen,
                         "out of memory");
    for (int i = 0; i < pn->nrows; i++) {
      int rc = one_value(r, f, pn, conv, &pn->rows[i], base, fs, &c->v[i],
                         &d->status, err, errlen);
      if (rc) return rc;
    }
  }
  if (agreement_column(d, pn))
    return report_fail(r, pn->line, REPORT_EFAIL, err, errlen,
                       "out of memory");
  return 0;
}
