/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Field panels (issue 10): for each curve (a formation under its
 * overrides) the degree errors of `georeport --field` for the panel's
 * `field` settings, and Kaula's rule as the static signal reference.
 * The numbers are the model's (field_run, field_summarise); this file
 * only chooses and names them. */
#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "report_internal.h"
#include "config/love_file.h"
#include "model/sweep.h"

/* Kaula's rule: degree RMS of the normalised coefficients 1e-5 / l^2. */
#define KAULA_SCALE 1e-5

static const char *const fq_units[REPORT_FIELD_COUNT] = {"", "m", "m"};
static const char *const fq_titles[REPORT_FIELD_COUNT] = {"degree RMS",
                                                          "geoid", "EWH"};

/* The curve of r that the panel draws. */
static const double *curve_of(const field_result *r, int q, int cumulative) {
  if (q == REPORT_FIELD_RMS) return r->rms;
  if (q == REPORT_FIELD_GEOID) return cumulative ? r->cumulative_geoid : r->geoid;
  return cumulative ? r->cumulative_ewh : r->ewh;
}

static void curve_title(const report_panel *pn, const char *sym, char *out,
                        size_t len) {
  snprintf(out, len, "%s %s%s", sym, pn->field.cumulative ? "cumulative " : "",
           fq_titles[pn->quantity]);
}

/* Adds one column of n values, the curve of r from degree 2. */
static int add_curve(report_panel_data *d, const report_panel *pn, int ci,
                     int kind, const char *name, const field_result *res) {
  size_t n = (size_t)res->degree - 1;
  report_column *col = report_data_add(d, REPORT_COL_Y, ci, kind, name,
                                       fq_units[pn->quantity], n);
  if (!col) return REPORT_EFAIL;
  memcpy(col->v, curve_of(res, pn->quantity, pn->field.cumulative),
         n * sizeof *col->v);
  return 0;
}

/* Kaula's sigma for every coefficient, summarised as field_summarise
 * summarises formal errors: the same per-degree factors, so that the
 * reference and the curves are in one currency. */
static int kaula(const report_panel *pn, const report_field *fd,
                 const double *love, report_panel_data *d) {
  int N = fd->s.degree;
  field_problem pb;
  field_result res;
  memset(&pb, 0, sizeof pb);
  memset(&res, 0, sizeof res);
  pb.s = fd->s;
  pb.nunknowns = (size_t)(N + 1) * (size_t)(N + 1) - 4;
  pb.pl = malloc(pb.nunknowns * sizeof *pb.pl);
  res.sigma = malloc(pb.nunknowns * sizeof *res.sigma);
  int rc = pb.pl && res.sigma ? 0 : REPORT_EFAIL;
  size_t j = 0;
  for (int l = 2; !rc && l <= N; l++)
    for (int k = 0; k < 2 * l + 1; k++, j++) {
      pb.pl[j] = l;
      res.sigma[j] = KAULA_SCALE / ((double)l * l);
    }
  if (!rc && field_summarise(&pb, love, fd->threshold, &res))
    rc = REPORT_EFAIL;
  if (!rc) rc = add_curve(d, pn, 0, REPORT_KIND_KAULA, "Kaula's rule", &res);
  free(pb.pl);
  field_result_free(&res);
  return rc;
}

typedef struct {
  report_progress_fn fn;
  void *ctx;
} progress_bridge;

static void on_arc(int done, int total, void *ctx) {
  const progress_bridge *b = ctx;
  b->fn((size_t)done, (size_t)total, b->ctx);
}

/* The run's message for a status of field_problem_init or field_run. */
static int run_failed(const report *r, const report_curve *c, const char *id,
                      int degree, int st, const field_result *res, char *err,
                      size_t errlen) {
  if (st == GSL_ESING)
    return report_fail(r, c->line, REPORT_EFAIL, err, errlen,
                       "field error of %s: singular normal matrix (condition "
                       "number %.3g): the arcs do not resolve degree %d; use "
                       "more field.days or a lower field.degree",
                       id, res->condition, degree);
  return report_fail(r, c->line, REPORT_EFAIL, err, errlen,
                     "field error of %s: %s", id,
                     st == GSL_EINVAL ? "a link joins two satellites at the "
                                        "same place on the orbit"
                     : st == GSL_EDOM ? "the noise PSD is not positive at "
                                        "every bin"
                                      : gsl_strerror(st));
}

static int run(const report_field *fd, const field_problem *pb,
               const double *love, report_formations *fs, field_result *res) {
  progress_bridge b;
  b.fn = report_formations_progress(fs, &b.ctx);
  if (fd->method == REPORT_FIELD_QUICK)
    return field_quick_run(pb, love, fd->threshold, res);
  return field_run(pb, love, fd->threshold, b.fn ? on_arc : NULL, &b, res);
}

/* The resolution of curve ci as a one-value column (none when the
 * threshold is not reached by the panel's degree). */
static int add_resolution(report_panel_data *d, int ci, const char *sym,
                          const field_result *res) {
  if (!isfinite(res->resolution_km)) return 0;
  char name[2 * REPORT_STR];
  snprintf(name, sizeof name, "%s resolution", sym);
  report_column *c = report_data_add(d, REPORT_COL_MARK, ci, 0, name, "km", 1);
  if (!c) return REPORT_EFAIL;
  c->v[0] = res->resolution_km;
  return 0;
}

static int one_curve(const report *r, const report_figure *f,
                     const report_panel *pn, const report_field *fd, int ci,
                     const georeport_params *base, report_formations *fs,
                     const double *love, report_panel_data *d, char *err,
                     size_t errlen) {
  const report_curve *c = &pn->curves[ci];
  georeport_params p;
  char why[300], sym[REPORT_STR], name[2 * REPORT_STR];
  int rc = report_curve_params(r, f, pn, c, base, &p, err, errlen);
  if (rc) return rc;
  const char *id = report_curve_formation(pn, c);
  const engine_formation *fm = report_formations_get(fs, id, why, sizeof why);
  if (!fm) return report_fail(r, c->line, REPORT_EFAIL, err, errlen, "%s", why);
  field_problem pb;
  field_result res;
  memset(&res, 0, sizeof res);
  int st = field_problem_init(&pb, fm, &p, &fd->s);
  if (st) return run_failed(r, c, id, fd->s.degree, st, &res, err, errlen);
  st = run(fd, &pb, love, fs, &res);
  field_problem_free(&pb);
  if (c->label[0])
    snprintf(sym, sizeof sym, "%s", c->label);
  else
    report_formation_markup(r, id, sym, sizeof sym);
  curve_title(pn, sym, name, sizeof name);
  if (st)
    rc = run_failed(r, c, id, fd->s.degree, st, &res, err, errlen);
  else if (add_curve(d, pn, ci, 0, name, &res) ||
           add_resolution(d, ci, sym, &res))
    rc = report_fail(r, c->line, REPORT_EFAIL, err, errlen, "out of memory");
  field_result_free(&res);
  return rc;
}

/* Thinning (points_scale < 1, for quick tests) thins the degree axis:
 * the run stops at that share of the degree. */
static report_field thinned(const report_field *in, double scale) {
  report_field out = *in;
  if (scale > 0 && scale < 1)
    out.s.degree = (int)ceil(in->s.degree * scale);
  if (out.s.degree < FIELD_MIN_DEGREE) out.s.degree = FIELD_MIN_DEGREE;
  return out;
}

int report_compute_field(const report *r, const report_figure *f,
                         const report_panel *pn, const georeport_params *base,
                         report_formations *fs, double scale,
                         report_panel_data *d, char *err, size_t errlen) {
  report_field fd = thinned(&pn->field, scale);
  int N = fd.s.degree;
  char why[2048];
  double *love = malloc((size_t)(N + 1) * sizeof *love);
  if (!love) return report_fail(r, pn->line, REPORT_EFAIL, err, errlen,
                                "out of memory");
  int rc = love_file_load(N, love, why, sizeof why)
               ? report_fail(r, pn->line, REPORT_EFAIL, err, errlen, "%s", why)
               : 0;
  report_column *x =
      rc ? NULL : report_data_add(d, REPORT_COL_X, -1, 0, "degree", "", (size_t)N - 1);
  if (!rc && !x)
    rc = report_fail(r, pn->line, REPORT_EFAIL, err, errlen, "out of memory");
  for (int l = 2; x && l <= N; l++) x->v[l - 2] = l;
  for (int ci = 0; !rc && ci < pn->ncurves; ci++)
    rc = one_curve(r, f, pn, &fd, ci, base, fs, love, d, err, errlen);
  if (!rc && kaula(pn, &fd, love, d))
    rc = report_fail(r, pn->line, REPORT_EFAIL, err, errlen, "out of memory");
  free(love);
  return rc;
}

int report_field_spec(const report *r, const report_panel *pn, sweep_spec *s,
                      double **love, char *err, size_t errlen) {
  *love = NULL;
  if (!sweep_quantity_is_field(s->quantity)) return 0;
  const report_field *fd = &pn->field;
  char why[2048];
  *love = malloc((size_t)(fd->s.degree + 1) * sizeof **love);
  if (!*love)
    return report_fail(r, pn->line, REPORT_EFAIL, err, errlen, "out of memory");
  if (love_file_load(fd->s.degree, *love, why, sizeof why)) {
    free(*love);
    *love = NULL;
    return report_fail(r, pn->line, REPORT_EFAIL, err, errlen, "%s", why);
  }
  s->field = &fd->s;
  s->love = *love;
  s->field_threshold = fd->threshold;
  s->field_degree = fd->degree_at;
  s->field_cumulative = fd->cumulative;
  return 0;
}
