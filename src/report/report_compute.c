/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Panels to numbers.  Sweeps and maps build one parameter set per point
 * from the registry and hand them all to sweep_run (all cores); the
 * model computes every value. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "report_internal.h"
#include "model/analysis.h"
#include "model/spectra.h"
#include "model/sweep.h"

/* Swept axis values and the parameter sets along them. */
static int fill_params(const report *r, const report_axis *a,
                       georeport_params *ps, size_t n, size_t stride,
                       char *err, size_t errlen) {
  for (size_t i = 0; i < n; i++) {
    char why[200];
    double v = report_axis_value(a, (int)(i % stride), (int)stride);
    if (registry_set(&ps[i], a->param, v, why, sizeof why))
      return report_fail(r, a->line, REPORT_EINVAL, err, errlen, "%s: %s",
                         a->param->name, why);
  }
  return 0;
}

static void curve_name(const report *r, const report_panel *pn,
                       const report_curve *c, int q, char *out, size_t len) {
  char sym[REPORT_STR];
  if (c->label[0]) {
    snprintf(out, len, "%s", c->label);
    return;
  }
  report_formation_markup(r, report_curve_formation(pn, c), sym, sizeof sym);
  snprintf(out, len, "%s %s", sweep_quantity_name(q), sym);
}

static int spec_of(const report *r, const report_panel *pn,
                   const report_curve *c, report_formations *fs,
                   sweep_spec *s, char *err, size_t errlen) {
  char why[300];
  memset(s, 0, sizeof *s);
  s->quantity = report_curve_quantity(pn, c);
  s->freq = pn->freq;
  s->lmin = pn->lmin;
  s->lmax = pn->lmax;
  s->f = report_formations_get(fs, report_curve_formation(pn, c), why,
                               sizeof why);
  const char *ref = report_curve_ref(pn, c);
  if (s->f && ref[0]) s->ref = report_formations_get(fs, ref, why, sizeof why);
  if (!s->f || (ref[0] && !s->ref))
    return report_fail(r, c ? c->line : pn->line, REPORT_EFAIL, err, errlen,
                       "%s", why);
  return 0;
}

static int sweep_curve(const report *r, const report_figure *f,
                       const report_panel *pn, int ci, size_t n,
                       const georeport_params *base, report_formations *fs,
                       report_panel_data *d, char *err, size_t errlen) {
  const report_curve *c = &pn->curves[ci];
  sweep_spec spec;
  georeport_params p0;
  char name[2 * REPORT_STR];
  double *love = NULL;
  int rc = report_curve_params(r, f, pn, c, base, &p0, err, errlen);
  if (!rc) rc = spec_of(r, pn, c, fs, &spec, err, errlen);
  if (!rc) rc = report_field_spec(r, pn, &spec, &love, err, errlen);
  if (rc) return rc;
  curve_name(r, pn, c, spec.quantity, name, sizeof name);
  report_column *col = report_data_add(d, REPORT_COL_Y, ci, 0, name,
                                       sweep_quantity_unit(spec.quantity), n);
  georeport_params *ps = malloc(n * sizeof *ps);
  if (!col || !ps) {
    free(ps);
    free(love);
    return report_fail(r, c->line, REPORT_EFAIL, err, errlen, "out of memory");
  }
  for (size_t i = 0; i < n; i++) ps[i] = p0;
  rc = fill_params(r, &pn->x, ps, n, n, err, errlen);
  void *pctx;
  report_progress_fn pf = report_formations_progress(fs, &pctx);
  if (!rc) {
    int st = sweep_run(&spec, ps, n, 0, col->v, pf, pctx);
    if (!d->status) d->status = st; /* the NaN points: named by the caller */
  }
  free(ps);
  free(love);
  return rc;
}

static int axis_column(report_panel_data *d, const report_axis *a, int role,
                       size_t n, size_t stride, size_t repeat) {
  const char *name = a->param ? a->param->ascii : "f";
  report_column *c =
      report_data_add(d, role, -1, 0, name, a->unit_si, n);
  if (!c) return REPORT_EFAIL;
  for (size_t i = 0; i < n; i++)
    c->v[i] = report_axis_value(a, (int)((i / repeat) % stride), (int)stride);
  return 0;
}

/* A curve of a sweep or frequency panel into a new column of d. */
typedef int (*curve_fn)(const report *r, const report_figure *f,
                        const report_panel *pn, int ci, size_t n,
                        const georeport_params *base, report_formations *fs,
                        report_panel_data *d, char *err, size_t errlen);

/* The x column, then one column per curve. */
static int compute_curves(const report *r, const report_figure *f,
                          const report_panel *pn, const georeport_params *base,
                          report_formations *fs, double scale, curve_fn fn,
                          report_panel_data *d, char *err, size_t errlen) {
  size_t n = (size_t)report_axis_points(&pn->x, scale);
  if (axis_column(d, &pn->x, REPORT_COL_X, n, n, 1))
    return report_fail(r, pn->line, REPORT_EFAIL, err, errlen,
                       "out of memory");
  for (int ci = 0; ci < pn->ncurves; ci++) {
    int rc = fn(r, f, pn, ci, n, base, fs, d, err, errlen);
    if (rc) return rc;
  }
  return 0;
}

static int compute_map(const report *r, const report_figure *f,
                       const report_panel *pn, const georeport_params *base,
                       report_formations *fs, double scale,
                       report_panel_data *d, char *err, size_t errlen) {
  size_t nx = (size_t)report_axis_points(&pn->x, scale);
  size_t ny = (size_t)report_axis_points(&pn->y, scale), n = nx * ny;
  sweep_spec spec;
  georeport_params p0;
  double *love = NULL;
  int rc = report_curve_params(r, f, pn, NULL, base, &p0, err, errlen);
  if (!rc) rc = spec_of(r, pn, NULL, fs, &spec, err, errlen);
  if (!rc) rc = report_field_spec(r, pn, &spec, &love, err, errlen);
  if (rc) return rc;
  d->nx = nx;
  d->ny = ny;
  georeport_params *ps = malloc(n * sizeof *ps);
  report_column *z = NULL;
  if (ps && !axis_column(d, &pn->x, REPORT_COL_MAP_X, n, nx, 1) &&
      !axis_column(d, &pn->y, REPORT_COL_MAP_Y, n, ny, nx))
    z = report_data_add(d, REPORT_COL_MAP_Z, -1, 0,
                        sweep_quantity_name(spec.quantity),
                        sweep_quantity_unit(spec.quantity), n);
  if (!z) {
    free(ps);
    free(love);
    return report_fail(r, pn->line, REPORT_EFAIL, err, errlen,
                       "out of memory");
  }
  for (size_t i = 0; i < n; i++) ps[i] = p0;
  rc = fill_params(r, &pn->x, ps, n, nx, err, errlen);
  /* row j: y value j of ny */
  for (size_t j = 0; !rc && j < ny; j++)
    for (size_t i = 0; i < nx; i++) {
      char why[200];
      double v = report_axis_value(&pn->y, (int)j, (int)ny);
      if (registry_set(&ps[j * nx + i], pn->y.param, v, why, sizeof why))
        rc = report_fail(r, pn->y.line, REPORT_EINVAL, err, errlen, "%s: %s",
                         pn->y.param->name, why);
    }
  void *pctx;
  report_progress_fn pf = report_formations_progress(fs, &pctx);
  if (!rc) d->status = sweep_run(&spec, ps, n, 0, z->v, pf, pctx);
  free(ps);
  free(love);
  return rc;
}

/* A frequency panel: one value per frequency, each from the model. */
static double fq_value(int q, const engine_formation *fm,
                       const engine_formation *ref, const engine_bound *b,
                       const georeport_params *p, double freq) {
  double v = (double)NAN;
  switch (q) {
    case REPORT_FQ_SNR_RATIO:
      if (analysis_snr_ratio(fm, ref, p, freq, &v)) v = (double)NAN;
      return v;
    case REPORT_FQ_SIGNAL_TRANSFER:
      return engine_signal_transfer(b, freq);
    default:
      return spectra_tdi_noise_factor(freq, p->L12, p);
  }
}

static int frequency_curve(const report *r, const report_figure *f,
                           const report_panel *pn, int ci, size_t n,
                           const georeport_params *base,
                           report_formations *fs, report_panel_data *d,
                           char *err, size_t errlen) {
  const report_curve *c = &pn->curves[ci];
  georeport_params p;
  engine_bound b;
  char why[300], name[REPORT_STR];
  int q = report_curve_quantity(pn, c);
  int rc = report_curve_params(r, f, pn, c, base, &p, err, errlen);
  if (rc) return rc;
  const engine_formation *fm =
      report_formations_get(fs, report_curve_formation(pn, c), why, sizeof why);
  const char *refid = report_curve_ref(pn, c);
  const engine_formation *ref =
      refid[0] ? report_formations_get(fs, refid, why, sizeof why) : NULL;
  if (!fm || (refid[0] && !ref))
    return report_fail(r, c->line, REPORT_EFAIL, err, errlen, "%s", why);
  if (c->label[0])
    snprintf(name, sizeof name, "%s", c->label);
  else
    snprintf(name, sizeof name, "%s", report_fq_label(q));
  report_column *col = report_data_add(d, REPORT_COL_Y, ci, 0, name, "", n);
  if (!col || engine_bind(fm, &p, &b))
    return report_fail(r, c->line, REPORT_EFAIL, err, errlen,
                       "cannot evaluate %s", fm->def.id);
  for (size_t i = 0; i < n; i++)
    col->v[i] = fq_value(q, fm, ref, &b, &p,
                         report_axis_value(&pn->x, (int)i, (int)n));
  engine_bound_free(&b);
  return 0;
}

int report_compute(const report *r, const report_figure *f,
                   const georeport_params *base, report_formations *fs,
                   double scale, report_figure_data *out, char *err,
                   size_t errlen) {
  return report_compute_scaled(r, f, base, fs, scale, 1.0, out, err, errlen);
}

int report_compute_scaled(const report *r, const report_figure *f,
                          const georeport_params *base, report_formations *fs,
                          double scale, double sim_scale,
                          report_figure_data *out, char *err, size_t errlen) {
  memset(out, 0, sizeof *out);
  int rc = 0;
  report_sim3d_cache *cache = NULL; /* the figure's simulation sweeps */
  for (int i = 0; i < f->npanels && !rc; i++) {
    const report_panel *pn = &f->panels[i];
    report_panel_data *d = &out->p[out->npanels++];
    d->panel = i;
    switch (pn->type) {
      case REPORT_SWEEP:
        rc = compute_curves(r, f, pn, base, fs, scale, sweep_curve, d, err,
                            errlen);
        break;
      case REPORT_MAP:
        rc = compute_map(r, f, pn, base, fs, scale, d, err, errlen);
        break;
      case REPORT_FREQUENCY:
        rc = compute_curves(r, f, pn, base, fs, scale, frequency_curve, d,
                            err, errlen);
        break;
      case REPORT_SPECTRUM:
        rc = report_compute_spectrum(r, f, pn, base, fs,
                                     report_axis_points(&pn->x, scale), d,
                                     err, errlen);
        break;
      case REPORT_TABLE:
        rc = report_compute_table(r, f, pn, base, fs, d, err, errlen);
        break;
      case REPORT_SIM3D:
        rc = report_compute_sim3d(r, f, pn, base, fs, scale, sim_scale,
                                  &cache, d, err, errlen);
        break;
      case REPORT_FIELD:
        rc = report_compute_field(r, f, pn, base, fs, scale, d, err, errlen);
        break;
      default:
        break; /* schematics need no numbers */
    }
    if (!rc && (pn->type == REPORT_SWEEP || pn->type == REPORT_SIM3D))
      rc = report_compute_marks(r, f, pn, base, fs, d, err, errlen);
    report_note_failures(d, out);
  }
  report_sim3d_cache_free(cache);
  if (rc) report_figure_data_free(out);
  return rc;
}
