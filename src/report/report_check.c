/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* What the figures will compute, checked before anything is computed or
 * written: every mission a figure computes (its figure, panel, curve,
 * row, convention and reference-line overrides over the base) keeps the
 * registry's constraints between parameters (registry_check) at both
 * ends of each swept parameter, and every schematic lays out.  A report
 * that breaks one is refused with the line to blame (REPORT_EINVAL). */
#include <stdio.h>
#include <string.h>

#include "report_internal.h"
#include "plot/schematic.h"

/* One computed mission: overrides in the order applied, then the swept
 * axes over them; line: what to blame when no override is involved. */
typedef struct {
  const report_sets *set[4];
  int nset;
  const report_axis *axis[2];
  const char *axis_name[2];
  int naxis;
  int line;
} chain;

/* Constraints are monotonic in each parameter (registry_check), so the
 * ends of a sweep stand for all its points. */
static double axis_end(const report_axis *a, int to) {
  return to ? a->to : a->from;
}

static int blame(const report *r, const chain *ch, int corner,
                 const char *const *names, const char *why, char *err,
                 size_t errlen) {
  for (int k = ch->naxis - 1; k >= 0; k--) {
    const report_axis *a = ch->axis[k];
    if (!registry_involves(names, a->param->name)) continue;
    char v[48];
    int to = (corner >> k) & 1;
    registry_format(a->param, axis_end(a, to), v, sizeof v);
    return report_fail(r, a->line, REPORT_EINVAL, err, errlen,
                       "%s.%s: %s swept to %s: %s", ch->axis_name[k],
                       to ? "to" : "from", a->param->name, v, why);
  }
  for (int k = ch->nset - 1; k >= 0; k--)
    for (int i = ch->set[k]->n - 1; i >= 0; i--)
      if (registry_assignment_involves(names, ch->set[k]->s[i]))
        return report_fail(r, ch->set[k]->line[i], REPORT_EINVAL, err,
                           errlen, "set %s: %s", ch->set[k]->s[i], why);
  return report_fail(r, ch->line, REPORT_EINVAL, err, errlen, "%s", why);
}

static int check_chain(const report *r, const georeport_params *base,
                       const chain *ch, char *err, size_t errlen) {
  georeport_params p = *base;
  for (int k = 0; k < ch->nset; k++) {
    int rc = report_apply_sets(r, ch->set[k], &p, err, errlen);
    if (rc) return rc;
  }
  for (int corner = 0; corner < 1 << ch->naxis; corner++) {
    georeport_params q = p;
    const char *names[REGISTRY_MAX_INVOLVED + 1];
    char why[256];
    for (int k = 0; k < ch->naxis; k++) {
      const report_axis *a = ch->axis[k];
      /* in the parameter's range: checked when the axis was read */
      if (registry_set(&q, a->param, axis_end(a, (corner >> k) & 1), why,
                       sizeof why))
        return report_fail(r, a->line, REPORT_EINVAL, err, errlen, "%s: %s",
                           ch->axis_name[k], why);
    }
    if (registry_check(&q, names, why, sizeof why))
      return blame(r, ch, corner, names, why, err, errlen);
  }
  return 0;
}

static chain with(chain ch, const report_sets *s, int line) {
  ch.set[ch.nset++] = s;
  ch.line = line;
  return ch;
}

static int check_schematic(const report *r, const report_figure *f,
                           const report_panel *pn,
                           const georeport_params *base, char *err,
                           size_t errlen) {
  georeport_params p;
  char why[512];
  int rc = report_curve_params(r, f, pn, NULL, base, &p, err, errlen);
  if (rc) return rc;
  schematic_args a = {NULL, &p, SCHEMATIC_NOISES};
  if (pn->formation[0]) a.formation = report_formation_find(r, pn->formation);
  if (schematic_check(pn->kind, &a, why, sizeof why))
    return report_fail(r, pn->line, REPORT_EINVAL, err, errlen,
                       "%s: figure %s: %s",
                       pn->formation[0] ? "formation" : "kind", f->id, why);
  return 0;
}

/* The missions report_compute builds for the panel (report_compute.c,
 * report_table.c, report_marks.c). */
static int check_panel(const report *r, const report_figure *f,
                       const report_panel *pn, const georeport_params *base,
                       char *err, size_t errlen) {
  if (pn->type == REPORT_SCHEMATIC)
    return check_schematic(r, f, pn, base, err, errlen);
  chain ch = {{&f->set, &pn->set}, 2, {NULL, NULL}, {NULL, NULL}, 0,
              pn->line};
  chain fixed = ch; /* tables and reference lines sweep nothing */
  if (pn->x.param) {
    ch.axis[ch.naxis] = &pn->x;
    ch.axis_name[ch.naxis++] = "x";
  }
  if (pn->type == REPORT_MAP && pn->y.param) {
    ch.axis[ch.naxis] = &pn->y;
    ch.axis_name[ch.naxis++] = "y";
  }
  int rc = 0;
  if (pn->type == REPORT_TABLE) {
    for (int i = 0; !rc && i < pn->nrows; i++) {
      chain row = with(fixed, &pn->rows[i].set, pn->rows[i].line);
      if (!pn->ncurves) rc = check_chain(r, base, &row, err, errlen);
      for (int k = 0; !rc && k < pn->ncurves; k++) {
        chain conv = with(row, &pn->curves[k].set, pn->rows[i].line);
        rc = check_chain(r, base, &conv, err, errlen);
      }
    }
    return rc;
  }
  if (!pn->ncurves) rc = check_chain(r, base, &ch, err, errlen); /* maps */
  for (int k = 0; !rc && k < pn->ncurves; k++) {
    chain c = with(ch, &pn->curves[k].set, pn->curves[k].line);
    rc = check_chain(r, base, &c, err, errlen);
  }
  for (int k = 0; !rc && k < pn->nvlines; k++)
    if (pn->vlines[k].quantity >= 0) {
      chain v = with(fixed, &pn->vlines[k].set, pn->vlines[k].line);
      rc = check_chain(r, base, &v, err, errlen);
    }
  return rc;
}

int report_check_figure(const report *r, const report_figure *f,
                        const georeport_params *base, char *err,
                        size_t errlen) {
  for (int i = 0; i < f->npanels; i++) {
    int rc = check_panel(r, f, &f->panels[i], base, err, errlen);
    if (rc) return rc;
  }
  return 0;
}

int report_check_own(const report *r, char *err, size_t errlen) {
  georeport_params p;
  registry_defaults(&p);
  chain ch = {{&r->mission}, 1, {NULL, NULL}, {NULL, NULL}, 0, 0};
  int rc = check_chain(r, &p, &ch, err, errlen);
  if (!rc) rc = report_apply_sets(r, &r->mission, &p, err, errlen);
  for (int i = 0; !rc && i < r->nfig; i++)
    rc = report_check_figure(r, &r->fig[i], &p, err, errlen);
  return rc;
}
