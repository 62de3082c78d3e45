/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Spectrum panels: signal and noise ASDs of formations from engine_eval,
 * optionally divided by the TDI noise factor (fig:noise_spec). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "report_internal.h"
#include "model/spectra.h"

static const char *const kind_labels[NOISE_COUNT] = {
    "accelerometer noise", "laser phase noise", "quantum noise",
    "non-gravitational acceleration"};

typedef struct {
  report_column *sig, *tot, *kind[NOISE_COUNT];
} spectrum_cols;

static int add_columns(report_panel_data *d, const report_panel *pn, int ci,
                       const char *sym, spectrum_cols *sc, size_t n) {
  char name[2 * REPORT_STR];
  memset(sc, 0, sizeof *sc);
  snprintf(name, sizeof name, "%s signal", sym);
  sc->sig = report_data_add(d, REPORT_COL_Y, ci, REPORT_KIND_SIGNAL, name,
                            "m s^-2 Hz^-1", n);
  for (int k = 0; pn->noises == REPORT_NOISE_EACH && k < NOISE_COUNT; k++) {
    snprintf(name, sizeof name, "%s %s", sym, kind_labels[k]);
    sc->kind[k] = report_data_add(d, REPORT_COL_Y, ci, k, name,
                                  "m s^-2 Hz^-1/2", n);
    if (!sc->kind[k]) return REPORT_EFAIL;
  }
  snprintf(name, sizeof name, "%s total noise", sym);
  sc->tot = report_data_add(d, REPORT_COL_Y, ci, REPORT_KIND_TOTAL, name,
                            "m s^-2 Hz^-1/2", n);
  return sc->sig && sc->tot ? 0 : REPORT_EFAIL;
}

/* A noise kind that is zero over the whole band is not plotted. */
static void drop_empty(report_panel_data *d, int first) {
  int out = first;
  for (int i = first; i < d->ncols; i++) {
    report_column *c = &d->col[i];
    int any = c->kind < 0;
    for (size_t k = 0; !any && k < c->n; k++) any = c->v[k] > 0;
    if (any) {
      d->col[out++] = *c;
    } else {
      report_panel_data one = {0};
      one.ncols = 1;
      one.col[0] = *c;
      report_panel_data_free(&one);
    }
  }
  d->ncols = out;
}

static int one_formation(const report *r, const report_figure *f,
                         const report_panel *pn, int ci,
                         const georeport_params *base, report_formations *fs,
                         size_t n, const double *freq, report_panel_data *d,
                         char *err, size_t errlen) {
  const report_curve *c = &pn->curves[ci];
  georeport_params p;
  engine_bound b;
  char why[300], sym[REPORT_STR];
  spectrum_cols sc;
  int rc = report_curve_params(r, f, pn, c, base, &p, err, errlen);
  if (rc) return rc;
  const char *id = report_curve_formation(pn, c);
  const engine_formation *fm = report_formations_get(fs, id, why, sizeof why);
  if (!fm) return report_fail(r, c->line, REPORT_EFAIL, err, errlen, "%s", why);
  report_formation_markup(r, id, sym, sizeof sym);
  int first = d->ncols;
  if (add_columns(d, pn, ci, c->label[0] ? c->label : sym, &sc, n) ||
      engine_bind(fm, &p, &b))
    return report_fail(r, c->line, REPORT_EFAIL, err, errlen,
                       "cannot evaluate formation %s", id);
  for (size_t i = 0; i < n; i++) {
    engine_point pt;
    double total = engine_eval(&b, freq[i], &pt);
    double k = c->tdi_rescale ? spectra_tdi_noise_factor(freq[i], p.L12, &p)
                              : 1.0;
    sc.sig->v[i] = pt.signal / k;
    sc.tot->v[i] = sqrt(total) / k;
    for (int q = 0; q < NOISE_COUNT; q++)
      if (sc.kind[q]) sc.kind[q]->v[i] = sqrt(pt.psd[q]) / k;
  }
  engine_bound_free(&b);
  drop_empty(d, first);
  return 0;
}

/* NGfreqspec at the first formation's arm length: the acceleration an
 * accelerometer removes (fig:noise_spec a). */
static int ng_reference(const report *r, const report_figure *f,
                        const report_panel *pn, const georeport_params *base,
                        size_t n, const double *freq, report_panel_data *d,
                        char *err, size_t errlen) {
  georeport_params p;
  int rc = report_curve_params(r, f, pn, &pn->curves[0], base, &p, err, errlen);
  if (rc) return rc;
  report_column *c = report_data_add(d, REPORT_COL_Y, 0, REPORT_KIND_NG_REF,
                                     "non-gravitational acceleration",
                                     "m s^-2 Hz^-1/2", n);
  if (!c) return REPORT_EFAIL;
  for (size_t i = 0; i < n; i++) c->v[i] = spectra_ng(freq[i], p.L12, &p);
  return 0;
}

int report_compute_spectrum(const report *r, const report_figure *f,
                            const report_panel *pn,
                            const georeport_params *base,
                            report_formations *fs, int npoints,
                            report_panel_data *d, char *err, size_t errlen) {
  size_t n = (size_t)npoints;
  report_column *x =
      report_data_add(d, REPORT_COL_X, -1, 0, "f", "Hz", n);
  if (!x) return REPORT_EFAIL;
  for (size_t i = 0; i < n; i++)
    x->v[i] = report_axis_value(&pn->x, (int)i, (int)n);
  for (int ci = 0; ci < pn->ncurves; ci++) {
    int rc = one_formation(r, f, pn, ci, base, fs, n, x->v, d, err, errlen);
    if (rc) return rc;
  }
  if (pn->ng_reference)
    return ng_reference(r, f, pn, base, n, d->col[0].v, d, err, errlen);
  return 0;
}
