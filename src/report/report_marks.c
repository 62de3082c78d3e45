/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Reference lines at a 1D-model result (report_vline.quantity >= 0),
 * e.g. the quantum-noise-limited optimal separation of the 1D model drawn
 * over the 3D simulation's curves: one sweep_point under the panel's and
 * the line's overrides, stored as a one-value column so that the CSV
 * carries it too.  A design line: the mission's value of the x
 * parameter, under the same overrides. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "report_internal.h"
#include "config/registry.h"
#include "model/sweep.h"

static int one_mark(const report *r, const report_figure *f,
                    const report_panel *pn, int i,
                    const georeport_params *base, report_formations *fs,
                    report_panel_data *d, char *err, size_t errlen) {
  const report_vline *v = &pn->vlines[i];
  georeport_params p;
  char why[300], name[2 * REPORT_STR];
  int rc = report_curve_params(r, f, pn, NULL, base, &p, err, errlen);
  if (!rc) rc = report_apply_sets(r, &v->set, &p, err, errlen);
  if (rc) return rc;
  if (v->quantity == REPORT_VLINE_DESIGN) {
    report_column *c = report_data_add(d, REPORT_COL_MARK, i, 0,
                                       "design point", pn->x.unit_si, 1);
    if (!c)
      return report_fail(r, v->line, REPORT_EFAIL, err, errlen,
                         "out of memory");
    c->v[0] = registry_get(&p, pn->x.param);
    return 0;
  }
  sweep_spec s;
  memset(&s, 0, sizeof s);
  s.quantity = v->quantity;
  s.freq = pn->freq;
  s.lmin = pn->lmin;
  s.lmax = pn->lmax;
  s.f = report_formations_get(fs, v->formation, why, sizeof why);
  if (!s.f)
    return report_fail(r, v->line, REPORT_EFAIL, err, errlen, "%s", why);
  snprintf(name, sizeof name, "%s %s (1D model)%s%s",
           sweep_quantity_name(v->quantity), v->formation,
           v->label[0] ? ": " : "", v->label);
  report_column *c = report_data_add(d, REPORT_COL_MARK, i, 0, name,
                                     sweep_quantity_unit(v->quantity), 1);
  if (!c)
    return report_fail(r, v->line, REPORT_EFAIL, err, errlen,
                       "out of memory");
  /* NaN (no line drawn) where the model has no value */
  if (sweep_point(&s, &p, &c->v[0])) c->v[0] = (double)NAN;
  return 0;
}

int report_compute_marks(const report *r, const report_figure *f,
                         const report_panel *pn, const georeport_params *base,
                         report_formations *fs, report_panel_data *d,
                         char *err, size_t errlen) {
  for (int i = 0; i < pn->nvlines; i++) {
    if (pn->vlines[i].quantity < 0) continue;
    int rc = one_mark(r, f, pn, i, base, fs, d, err, errlen);
    if (rc) return rc;
  }
  return 0;
}
