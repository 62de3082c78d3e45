/* Settings of sim3d panels: the simulation (coefficient, degree, arc,
 * step, realisations, seed), the swept separation and curves that the 3D
 * simulation can fly.  Checked here, like every other setting, so that a
 * bad value is reported with file, line and setting before any orbit is
 * integrated. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "report_internal.h"

static const char *const sim_keys[] = {
    "coefficient",     "degree",     "arc",
    "step",            "realisations", "seed",
    "estimate_states", "linearised", "accelerometer_noise",
    "laser_noise",     NULL};
static const char *const s3_names[REPORT_S3_COUNT] = {
    "precision", "noise_precision", "formal_precision", "mse_reduction"};

const char *report_sim3d_quantity_name(int q) {
  return q >= 0 && q < REPORT_S3_COUNT ? s3_names[q] : NULL;
}

/* Defaults: the one-day arc of `--sim3d` is ~1 s per separation and
 * satellite pair; a report chooses its own (see reports/paper.cfg). */
static void sim_defaults(report_sim3d *s) {
  snprintf(s->coefficient, sizeof s->coefficient, "C55");
  s->degree = 10;
  s->arc = 86400.0;
  s->step = 5.0;
  s->realisations = 10;
  s->seed = 1.0;
}

static int read_sim(rl_ctx *c, const config_setting_t *g, report_sim3d *s) {
  sim3d_coef k;
  int rc = cfg_check_members(c->d, g, "simulation", sim_keys, c->err,
                             c->errlen);
  if (!rc) rc = rl_string(c, g, "coefficient", s->coefficient,
                          sizeof s->coefficient);
  if (!rc && sim3d_coef_parse(s->coefficient, &k))
    return cfg_fail(c->d, config_setting_get_member(g, "coefficient"),
                    "coefficient", c->err, c->errlen,
                    "'%s': expected Cnm or Snm (one digit each, n >= 2) or "
                    "C:n:m",
                    s->coefficient);
  if (!rc) rc = rl_int(c, g, "degree", 2, SIM3D_MAX_DEGREE, &s->degree);
  if (!rc && k.n > s->degree)
    return cfg_fail(c->d, g, "degree", c->err, c->errlen,
                    "the coefficient's degree %d is above the field degree %d",
                    k.n, s->degree);
  if (!rc) rc = rl_value(c, g, "arc", "s", &s->arc);
  if (!rc) rc = rl_value(c, g, "step", "s", &s->step);
  if (!rc && !(s->step > 0 && s->step <= 600))
    return cfg_fail(c->d, config_setting_get_member(g, "step"), "step",
                    c->err, c->errlen, "expected 0 < step <= 600 s");
  if (!rc && !(s->arc >= 10 * s->step && s->arc <= 30 * 86400.0))
    return cfg_fail(c->d, config_setting_get_member(g, "arc"), "arc", c->err,
                    c->errlen, "expected 10 steps <= arc <= 30 days");
  if (!rc) rc = rl_int(c, g, "realisations", 1, 100000, &s->realisations);
  if (!rc) rc = rl_bool(c, g, "estimate_states", &s->estimate_states);
  if (!rc) rc = rl_bool(c, g, "linearised", &s->linearised);
  if (!rc) rc = rl_bool(c, g, "accelerometer_noise", &s->accel_noise);
  if (!rc) rc = rl_bool(c, g, "laser_noise", &s->laser_noise);
  const config_setting_t *seed = config_setting_get_member(g, "seed");
  if (!rc && seed) {
    rc = cfg_get_number(c->d, seed, "seed", &s->seed, c->err, c->errlen);
    if (!rc && !(s->seed >= 0 && s->seed <= 4294967295.0 &&
                 s->seed == floor(s->seed)))
      return cfg_fail(c->d, seed, "seed", c->err, c->errlen,
                      "expected an integer from 0 to 4294967295");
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
  sim_defaults(&pn->sim);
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
    if (pn->sim.linearised &&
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
  }
  return 0;
}

int report_sim3d_config(const report *r, const report_panel *pn,
                        const report_curve *cv, double sim_scale,
                        sim3d_config *out) {
  const formation_def *d = report_formation_find(r, report_curve_formation(pn, cv));
  sim3d_config_default(out);
  if (!d || sim3d_coef_parse(pn->sim.coefficient, &out->coef)) return -1;
  out->degree = pn->sim.degree;
  out->step = pn->sim.step;
  out->arc = pn->sim.arc;
  /* a shorter arc for quick tests, never below 10 samples */
  if (sim_scale > 0 && sim_scale < 1)
    out->arc = fmax(floor(pn->sim.arc * sim_scale), 10.0 * pn->sim.step);
  out->realisations = pn->sim.realisations;
  out->seed = (unsigned long)pn->sim.seed;
  out->states = pn->sim.estimate_states;
  out->linearised = pn->sim.linearised;
  out->accel_noise = pn->sim.accel_noise;
  out->laser_noise = pn->sim.laser_noise;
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
