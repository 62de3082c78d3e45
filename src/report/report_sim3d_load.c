/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Settings of sim3d panels: the simulation (the report rows of the
 * settings table, sim3d_settings.h), the swept separation and curves
 * that the 3D simulation can fly.  Checked here, like every other setting, so that a
 * bad value is reported with file, line and setting before any orbit is
 * integrated. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "report_internal.h"
#include "config/sim3d_settings.h"

static const char *const s3_names[REPORT_S3_COUNT] = {
    "precision", "noise_precision", "formal_precision", "mse_reduction"};

const char *report_sim3d_quantity_name(int q) {
  return q >= 0 && q < REPORT_S3_COUNT ? s3_names[q] : NULL;
}

/* One setting of the group by its row of the settings table: the
 * libconfig type its kind takes, then the table's check. */
static int read_setting(rl_ctx *c, const config_setting_t *g, const sim3d_setting *t,
                        sim3d_config *out) {
  const config_setting_t *m = config_setting_get_member(g, t->key);
  if (!m) return 0;
  char why[512], text[64];
  double v;
  int rc;
  if (t->kind == SIM3D_SET_BOOL) {
    int b = 0;
    rc = rl_bool(c, g, t->key, &b);
    v = b;
  } else if (t->kind == SIM3D_SET_COEF || t->kind == SIM3D_SET_CHOICE) {
    rc = rl_string(c, g, t->key, text, sizeof text);
    if (!rc && sim3d_setting_parse(t, text, out, why, sizeof why))
      return cfg_fail(c->d, m, t->key, c->err, c->errlen, "%s", why);
    return rc;
  } else if (t->kind == SIM3D_SET_REAL) {
    rc = rl_value(c, g, t->key, t->unit, &v);
  } else {
    rc = cfg_get_number(c->d, m, t->key, &v, c->err, c->errlen);
  }
  if (!rc && sim3d_setting_set(t, v, out, why, sizeof why))
    return cfg_fail(c->d, m, t->key, c->err, c->errlen, "%s", why);
  return rc;
}

/* The settings a report offers (the table's SIM3D_SET_REPORT rows), then
 * their constraints, blamed on the setting's line. */
static int read_sim(rl_ctx *c, const config_setting_t *g, report_sim3d *s) {
  const char *keys[SIM3D_SETTINGS_MAX + 1];
  size_t n = 0;
  for (size_t i = 0; i < sim3d_setting_count(); i++)
    if (sim3d_setting_at(i)->where & SIM3D_SET_REPORT) keys[n++] = sim3d_setting_at(i)->key;
  keys[n] = NULL;
  int rc = cfg_check_members(c->d, g, "simulation", keys, c->err, c->errlen);
  for (size_t i = 0; !rc && i < sim3d_setting_count(); i++)
    if (sim3d_setting_at(i)->where & SIM3D_SET_REPORT)
      rc = read_setting(c, g, sim3d_setting_at(i), &s->c);
  const sim3d_setting *which;
  char why[512];
  if (!rc && sim3d_settings_check(&s->c, &which, why, sizeof why)) {
    const config_setting_t *m = config_setting_get_member(g, which->key);
    return cfg_fail(c->d, m ? m : g, which->key, c->err, c->errlen, "%s", why);
  }
  return rc;
}

int rl_sim3d(rl_ctx *c, const config_setting_t *g, report_panel *pn) {
  const config_setting_t *s = config_setting_get_member(g, "simulation");
  if (pn->type != REPORT_SIM3D) {
    if (!s) return 0;
    return cfg_fail(c->d, s, "simulation", c->err, c->errlen,
                    "only sweep (sim3d) panels run the simulation");
  }
  sim3d_config_default(&pn->sim.c);
  pn->sim.line = pn->line;
  if (!s) return 0;
  pn->sim.line = config_setting_source_line(s);
  if (!config_setting_is_group(s))
    return cfg_fail(c->d, s, "simulation", c->err, c->errlen,
                    "expected a group { arc = ...; step = ...; ... }");
  return read_sim(c, s, &pn->sim);
}

/* sim3d_sweep varies one separation, L12 = L23: the axis names it. */
int rl_sim3d_axes(rl_ctx *c, const config_setting_t *g, report_panel *pn) {
  pn->x.points = 15;
  pn->y.log = 1;
  int rc = rl_axis(c, g, "x", RL_AXIS_SWEPT, &pn->x);
  if (!rc && strcmp(pn->x.param->name, "L") != 0 &&
      strcmp(pn->x.param->name, "L12") != 0)
    return cfg_fail(c->d, config_setting_get_member(g, "x"), "x", c->err,
                    c->errlen,
                    "a sim3d panel sweeps the separation: param = \"L\" "
                    "(both arms), not '%s'",
                    pn->x.param->name);
  if (!rc) rc = rl_axis(c, g, "y", RL_AXIS_SHOWN, &pn->y);
  return rc;
}

/* The simulation flies two satellites on one link, or three with
 * sim3d_observe's TDI combination, TDIcomb measured at the middle
 * satellite: that is T3's combination and no other built-in one (the
 * single-laser variants, the different-mass and six-link combinations
 * differ). */
static int flyable(const formation_def *d) {
  return (d->nsats == 2 && !d->tdi) || strcmp(d->id, "T3") == 0;
}

int rl_sim3d_curves(rl_ctx *c, const config_setting_t *g, report_panel *pn) {
  if (rl_default_curve(c, g, pn)) return 2;
  for (int i = 0; i < pn->ncurves; i++) {
    const report_curve *cv = &pn->curves[i];
    const char *id = report_curve_formation(pn, cv);
    if (!id[0] || report_curve_quantity(pn, cv) < 0)
      return cfg_fail(c->d, g, "curves", c->err, c->errlen,
                      "curve %d has no %s", i,
                      id[0] ? "quantity" : "formation");
    if (pn->sim.c.linearised &&
        report_curve_quantity(pn, cv) == REPORT_S3_PRECISION)
      return cfg_fail(c->d, g, "curves", c->err, c->errlen,
                      "curve %d: precision (1/E with the numerical floor) "
                      "needs the noise-free fit; a linearised simulation has "
                      "noise_precision and formal_precision",
                      i);
    if (!flyable(report_formation_find(c->r, id)))
      return cfg_fail(c->d, g, "curves", c->err, c->errlen,
                      "curve %d: the 3D simulation flies 2 satellites on one "
                      "link (O2, S2) or 3 with TDI (T3), not %s",
                      i, id);
    /* the curve's satellites count in the fitted parameters */
    sim3d_config k;
    const sim3d_setting *which;
    char why[512];
    if (report_sim3d_config(c->r, pn, cv, 0, &k) == 0 &&
        sim3d_settings_check(&k, &which, why, sizeof why))
      return cfg_fail(c->d, g, "curves", c->err, c->errlen, "curve %d (%s): %s: %s", i,
                      id, which->key, why);
  }
  return 0;
}

int report_sim3d_config(const report *r, const report_panel *pn,
                        const report_curve *cv, double sim_scale,
                        sim3d_config *out) {
  const formation_def *d = report_formation_find(r, report_curve_formation(pn, cv));
  if (!d) return -1;
  *out = pn->sim.c;
  /* a shorter arc for quick tests, never below 10 samples */
  if (sim_scale > 0 && sim_scale < 1)
    out->arc = fmax(floor(pn->sim.c.arc * sim_scale), 10.0 * pn->sim.c.step);
  out->squeezed = d->squeezed;
  if (d->tdi) {
    out->nsat = 3;
    out->obs = SIM3D_OBS_TDI;
  }
  return 0;
}

const char *report_sim3d_quantity_label(int q) {
  switch (q) {
    case REPORT_S3_PRECISION: return "Precision 1/E";
    case REPORT_S3_NOISE_PRECISION: return "Precision (noise part)";
    case REPORT_S3_FORMAL_PRECISION: return "Formal precision";
    case REPORT_S3_MSE_REDUCTION: return "MSE reduction from squeezing";
    default: return "";
  }
}
