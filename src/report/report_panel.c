/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* One panel of a report figure: its type-specific settings, validated
 * against the registry, the quantities and the built-in formations. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "report_internal.h"
#include "plot/schematic.h"
#include "model/sweep.h"
#include "plot/theme.h"

static const char *const panel_keys[] = {
    "type",      "tag",    "title",  "set",    "x",          "y",
    "z",         "f",      "quantity", "formation", "ref",    "freq",
    "lmin",      "lmax",   "curves", "vlines", "hatch",      "noises",
    "shade",     "ng_reference", "legend", "contours", "kind", "rows",
    "conventions", "simulation", "y2", "field", "cumulative", "field_degree", NULL};
static const char *const curve_keys[] = {"label", "formation", "ref",
                                         "quantity", "set", "color",
                                         "style", "tdi_rescale", "axis", NULL};
static const char *const vline_keys[] = {"at",       "label",     "style",
                                         "color",    "quantity",  "formation",
                                         "set",      "design",    NULL};
static const char *const hatch_keys[] = {"from", "to", "label", NULL};
static const char *const row_keys[] = {"label", "paper", "paper_value",
                                       "note", "share", "formation", "ref",
                                       "quantity", "freq", "set", "unit",
                                       NULL};

static const char *const legend_names[] = {"auto", "ne", "nw", "se", "sw",
                                           "n", "s", "outside", "none"};

/* A list of groups, each checked against keys; calls fn for each. */
typedef int (*elem_fn)(rl_ctx *c, const config_setting_t *e, int i,
                       void *ctx);
static int each_group(rl_ctx *c, const config_setting_t *g, const char *name,
                      const char *const *keys, int max, int *count,
                      elem_fn fn, void *ctx) {
  const config_setting_t *s = config_setting_get_member(g, name);
  if (!s) return 0;
  if (config_setting_type(s) != CONFIG_TYPE_LIST)
    return cfg_fail(c->d, s, name, c->err, c->errlen,
                    "expected a list ( { ... }, ... ), got %s",
                    cfg_type_name(config_setting_type(s)));
  int n = config_setting_length(s);
  if (n > max)
    return cfg_fail(c->d, s, name, c->err, c->errlen, "at most %d entries",
                    max);
  for (int i = 0; i < n; i++) {
    const config_setting_t *e = config_setting_get_elem(s, (unsigned)i);
    char what[64];
    snprintf(what, sizeof what, "%s[%d]", name, i);
    if (!config_setting_is_group(e))
      return cfg_fail(c->d, e, what, c->err, c->errlen,
                      "expected a group { ... }");
    int rc = cfg_check_members(c->d, e, what, keys, c->err, c->errlen);
    if (!rc) rc = fn(c, e, i, ctx);
    if (rc) return rc;
  }
  *count = n;
  return 0;
}

/* axis = "left" (default) or "right": which y axis a curve is drawn
 * against; only the panels with x-y curves have a right one. */
static int read_side(rl_ctx *c, const config_setting_t *e,
                     const report_panel *pn, report_curve *cv) {
  char side[16] = "";
  if (rl_string(c, e, "axis", side, sizeof side)) return 2;
  if (!side[0] || strcmp(side, "left") == 0) return 0;
  const config_setting_t *s = config_setting_get_member(e, "axis");
  if (strcmp(side, "right") != 0)
    return cfg_fail(c->d, s, "axis", c->err, c->errlen,
                    "'%s': expected \"left\" or \"right\"", side);
  if (pn->type != REPORT_SWEEP && pn->type != REPORT_FREQUENCY &&
      pn->type != REPORT_SIM3D)
    return cfg_fail(c->d, s, "axis", c->err, c->errlen,
                    "only sweep, frequency and sim3d panels have a right axis");
  cv->right = 1;
  return 0;
}

static int read_curve(rl_ctx *c, const config_setting_t *e, int i,
                      void *ctx) {
  report_panel *pn = ctx;
  report_curve *cv = &pn->curves[i];
  cv->quantity = -1;
  cv->color = -1;
  cv->role = -1;
  cv->dash = -1;
  cv->line = config_setting_source_line(e);
  int rc = rl_string(c, e, "label", cv->label, sizeof cv->label);
  if (!rc) rc = rl_formation(c, e, "formation", cv->formation);
  if (!rc) rc = rl_formation(c, e, "ref", cv->ref);
  if (!rc && pn->type != REPORT_TABLE)
    rc = rl_quantity(c, e, "quantity", rl_quantity_kind(pn->type),
                     &cv->quantity);
  if (!rc && pn->type == REPORT_FIELD && cv->quantity >= 0)
    return cfg_fail(c->d, config_setting_get_member(e, "quantity"),
                    "quantity", c->err, c->errlen,
                    "a field panel's curves share its quantity (one y axis)");
  if (!rc) rc = rl_sets(c, e, "set", &cv->set);
  if (!rc) rc = rl_line_color(c, e, "color", &cv->color, &cv->role);
  if (!rc) rc = rl_dash(c, e, "style", &cv->dash);
  if (!rc) rc = rl_bool(c, e, "tdi_rescale", &cv->tdi_rescale);
  if (!rc) rc = read_side(c, e, pn, cv);
  return rc;
}

static int read_vline(rl_ctx *c, const config_setting_t *e, int i,
                      void *ctx) {
  report_panel *pn = ctx;
  report_vline *v = &pn->vlines[i];
  v->at = (double)NAN;
  v->quantity = -1;
  v->line = config_setting_source_line(e);
  int rc = rl_value(c, e, "at", pn->x.unit_si, &v->at);
  /* a line at a 1D-model result: a sweep quantity in the x axis's unit */
  if (!rc) rc = rl_quantity(c, e, "quantity", 0, &v->quantity);
  if (!rc) rc = rl_formation(c, e, "formation", v->formation);
  if (!rc) rc = rl_sets(c, e, "set", &v->set);
  if (!rc && v->quantity >= 0) {
    if (isfinite(v->at) || !v->formation[0])
      return cfg_fail(c->d, e, "quantity", c->err, c->errlen,
                      "a computed line needs quantity and formation, not at");
    if (strcmp(sweep_quantity_unit(v->quantity), pn->x.unit_si) != 0)
      return cfg_fail(c->d, e, "quantity", c->err, c->errlen,
                      "'%s' is in '%s', the x axis in '%s'",
                      sweep_quantity_name(v->quantity),
                      sweep_quantity_unit(v->quantity), pn->x.unit_si);
    v->at = 0.0; /* computed; marks the line as given */
  }
  int design = 0;
  if (!rc) rc = rl_bool(c, e, "design", &design);
  if (!rc && design) {
    if (v->quantity >= 0 || isfinite(v->at) || !pn->x.param)
      return cfg_fail(c->d, e, "design", c->err, c->errlen,
                      "design = true needs a parameter on the x axis, "
                      "and no at or quantity");
    v->quantity = REPORT_VLINE_DESIGN;
    v->at = 0.0; /* computed */
  }
  if (!rc) rc = rl_string(c, e, "label", v->label, sizeof v->label);
  v->dash = -1; /* none given: the slot's or role's own dash */
  if (!rc) rc = rl_dash(c, e, "style", &v->dash);
  v->color = -1;
  v->role = THEME_ROLE_REFERENCE;
  if (!rc) rc = rl_line_color(c, e, "color", &v->color, &v->role);
  if (!rc && !isfinite(v->at))
    return cfg_fail(c->d, e, "at", c->err, c->errlen, "missing: at = value");
  if (!rc && v->quantity < 0 && pn->x.log && !(v->at > 0)) {
    char what[32];
    snprintf(what, sizeof what, "vlines[%d].at", i);
    return cfg_fail(c->d, config_setting_get_member(e, "at"), what, c->err,
                    c->errlen, "%g: the x axis is logarithmic, need at > 0",
                    v->at);
  }
  if (v->quantity >= 0) v->at = (double)NAN;
  return rc;
}

static int read_hatch(rl_ctx *c, const config_setting_t *e, int i,
                      void *ctx) {
  report_panel *pn = ctx;
  report_hatch *h = &pn->hatch[i];
  h->from = h->to = (double)NAN;
  int rc = rl_value(c, e, "from", pn->x.unit_si, &h->from);
  if (!rc) rc = rl_value(c, e, "to", pn->x.unit_si, &h->to);
  if (!rc) rc = rl_string(c, e, "label", h->label, sizeof h->label);
  const char *bad = !rc && pn->x.log && h->from <= 0 ? "from"
                    : !rc && pn->x.log && h->to <= 0 ? "to"
                    : !rc && h->from >= h->to        ? "to"
                                                     : NULL;
  if (!bad) return rc;
  char what[32];
  snprintf(what, sizeof what, "hatch[%d].%s", i, bad);
  if (h->from >= h->to)
    return cfg_fail(c->d, config_setting_get_member(e, bad), what, c->err,
                    c->errlen, "need from < to, not %g .. %g", h->from, h->to);
  return cfg_fail(c->d, config_setting_get_member(e, bad), what, c->err,
                  c->errlen, "the x axis is logarithmic, need %s > 0", bad);
}

/* freq: a frequency > 0, or 0 (absent) for v0 / 2 L12 at each point. */
static int read_freq(rl_ctx *c, const config_setting_t *g, double *out) {
  int rc = rl_value(c, g, "freq", "Hz", out);
  if (!rc && *out < 0)
    return cfg_fail(c->d, config_setting_get_member(g, "freq"), "freq",
                    c->err, c->errlen,
                    "%g: need a frequency > 0 (or 0: v0 / 2 L12)", *out);
  return rc;
}

/* share = "AN" | "LPN" | "QN" | "NG": a noise's share of the SNR loss,
 * in %. */
static int read_share(rl_ctx *c, const config_setting_t *e, report_row *r) {
  static const char *const kinds[NOISE_COUNT] = {"AN", "LPN", "QN", "NG"};
  char word[8] = "";
  r->share = -1;
  if (rl_string(c, e, "share", word, sizeof word)) return 2;
  if (!word[0]) return 0;
  for (int k = 0; k < NOISE_COUNT; k++)
    if (strcmp(word, kinds[k]) == 0) {
      r->share = k;
      snprintf(r->unit, sizeof r->unit, "%%");
      r->factor = 0.01;
      return 0;
    }
  return cfg_fail(c->d, e, "share", c->err, c->errlen,
                  "'%s' is not a noise (AN, LPN, QN or NG)", word);
}

static int read_row(rl_ctx *c, const config_setting_t *e, int i, void *ctx) {
  report_panel *pn = ctx;
  report_row *r = &pn->rows[i];
  r->quantity = -1;
  r->factor = 1.0;
  r->line = config_setting_source_line(e);
  int rc = rl_string(c, e, "label", r->label, sizeof r->label);
  if (!rc) rc = rl_string(c, e, "paper", r->paper, sizeof r->paper);
  if (!rc)
    rc = rl_string(c, e, "paper_value", r->paper_value,
                   sizeof r->paper_value);
  if (!rc) rc = rl_string(c, e, "note", r->note, sizeof r->note);
  if (!rc) rc = read_share(c, e, r);
  if (!rc) rc = rl_formation(c, e, "formation", r->formation);
  if (!rc) rc = rl_formation(c, e, "ref", r->ref);
  if (!rc) rc = rl_quantity(c, e, "quantity", 0, &r->quantity);
  if (!rc) rc = read_freq(c, e, &r->freq);
  if (!rc) rc = rl_sets(c, e, "set", &r->set);
  if (!rc) rc = rl_string(c, e, "unit", r->unit, sizeof r->unit);
  if (rc) return rc;
  if (r->share >= 0 && r->quantity < 0) r->quantity = QUANTITY_SNR;
  if (r->quantity < 0 || !r->formation[0])
    return cfg_fail(c->d, e, "quantity", c->err, c->errlen,
                    "a row needs quantity and formation");
  if (r->paper_value[0] && report_paper_digits(r->paper_value) < 1)
    return cfg_fail(c->d, e, "paper_value", c->err, c->errlen,
                    "'%s' is not a positive number (e.g. \"3e11\")",
                    r->paper_value);
  if (r->unit[0] && r->share < 0) {
    r->factor = report_unit_factor(sweep_quantity_unit(r->quantity), r->unit);
    if (!isfinite(r->factor) || r->factor <= 0)
      return cfg_fail(c->d, e, "unit", c->err, c->errlen,
                      "'%s' is not a unit of '%s'", r->unit,
                      sweep_quantity_unit(r->quantity));
  }
  return 0;
}

static int read_legend(rl_ctx *c, const config_setting_t *g,
                       report_panel *pn) {
  char word[16] = "";
  if (rl_string(c, g, "legend", word, sizeof word)) return 2;
  if (!word[0]) return 0;
  for (int i = 0; i < (int)(sizeof legend_names / sizeof *legend_names); i++)
    if (strcmp(word, legend_names[i]) == 0) {
      pn->legend = i;
      return 0;
    }
  return cfg_fail(c->d, config_setting_get_member(g, "legend"), "legend",
                  c->err, c->errlen,
                  "expected auto, ne, nw, se, sw, n, s, outside or none");
}

static int read_noises(rl_ctx *c, const config_setting_t *g,
                       report_panel *pn) {
  char word[16] = "";
  if (rl_string(c, g, "noises", word, sizeof word)) return 2;
  if (!word[0] || strcmp(word, "total") == 0) return 0;
  if (strcmp(word, "each") == 0) {
    pn->noises = REPORT_NOISE_EACH;
    return 0;
  }
  return cfg_fail(c->d, config_setting_get_member(g, "noises"), "noises",
                  c->err, c->errlen, "expected \"each\" or \"total\"");
}

/* Every curve must end up with a formation (and a reference where the
 * quantity compares two). */
static int needs_ref(int type, int q) {
  if (type == REPORT_FREQUENCY) return q == REPORT_FQ_SNR_RATIO;
  return q == QUANTITY_TDI_GAIN || q == QUANTITY_TDI_GAIN_OPT ||
         q == QUANTITY_TDI_GAIN_ND || q == QUANTITY_SNR_RATIO ||
         q == QUANTITY_EQUIV_A0;
}

int rl_default_curve(rl_ctx *c, const config_setting_t *g,
                     report_panel *pn) {
  if (pn->ncurves == 0) {
    if (!pn->formation[0])
      return cfg_fail(c->d, g, "curves", c->err, c->errlen,
                      "missing: curves = ( { ... } ) or formation");
    pn->ncurves = 1;
    pn->curves[0].quantity = pn->curves[0].color = pn->curves[0].dash = -1;
    pn->curves[0].role = -1;
    pn->curves[0].line = pn->line;
  }
  return 0;
}

/* The right axis, once the curves are known: its SI unit is that of the
 * first right curve's quantity. */
static int read_right_axis(rl_ctx *c, const config_setting_t *g,
                           report_panel *pn) {
  const report_curve *first = NULL;
  for (int i = 0; i < pn->ncurves && !first; i++)
    if (pn->curves[i].right) first = &pn->curves[i];
  const config_setting_t *s = config_setting_get_member(g, "y2");
  if (!first) {
    if (!s) return 0;
    return cfg_fail(c->d, s, "y2", c->err, c->errlen,
                    "no curve is drawn against it: set axis = \"right\" on one");
  }
  pn->has_y2 = 1;
  int q = report_curve_quantity(pn, first);
  if (pn->type == REPORT_SWEEP && q >= 0)
    snprintf(pn->y2.unit_si, sizeof pn->y2.unit_si, "%s", sweep_quantity_unit(q));
  return rl_axis(c, g, "y2", RL_AXIS_SHOWN, &pn->y2);
}

static int check_curves(rl_ctx *c, const config_setting_t *g,
                        report_panel *pn) {
  if (pn->type == REPORT_TABLE || pn->type == REPORT_SCHEMATIC) return 0;
  if (pn->type == REPORT_SIM3D) return rl_sim3d_curves(c, g, pn);
  if (pn->type == REPORT_MAP) {
    if (pn->quantity < 0 || !pn->formation[0])
      return cfg_fail(c->d, g, "quantity", c->err, c->errlen,
                      "a map needs quantity and formation");
    return 0;
  }
  if (rl_default_curve(c, g, pn)) return 2;
  for (int i = 0; i < pn->ncurves; i++) {
    const report_curve *cv = &pn->curves[i];
    int q = report_curve_quantity(pn, cv);
    if (!report_curve_formation(pn, cv)[0] ||
        (pn->type != REPORT_SPECTRUM && q < 0))
      return cfg_fail(c->d, g, "curves", c->err, c->errlen,
                      "curve %d has no %s", i,
                      q < 0 && pn->type != REPORT_SPECTRUM ? "quantity"
                                                           : "formation");
    if (pn->type != REPORT_SPECTRUM && needs_ref(pn->type, q) &&
        !report_curve_ref(pn, cv)[0])
      return cfg_fail(c->d, g, "ref", c->err, c->errlen,
                      "curve %d compares two formations: set ref", i);
  }
  return 0;
}

/* refine (adding points about the optima) is for the swept separation
 * of sim3d panels, whose points are dear; elsewhere it is refused. */
static int check_refine(rl_ctx *c, const config_setting_t *g,
                        const report_panel *pn) {
  static const char *const axes[] = {"x", "y", "z", "f", "y2"};
  for (size_t i = 0; i < sizeof axes / sizeof axes[0]; i++) {
    const config_setting_t *a = config_setting_get_member(g, axes[i]);
    const config_setting_t *m =
        a && config_setting_is_group(a) ? config_setting_get_member(a, "refine")
                                        : NULL;
    if (m && (pn->type != REPORT_SIM3D || i != 0))
      return cfg_fail(c->d, m, "refine", c->err, c->errlen,
                      "only the x axis of a sweep with a simulation is "
                      "refined");
  }
  return 0;
}

static int read_axes_of_type(rl_ctx *c, const config_setting_t *g,
                             report_panel *pn);

static int read_axes(rl_ctx *c, const config_setting_t *g, report_panel *pn) {
  int rc = check_refine(c, g, pn);
  return rc ? rc : read_axes_of_type(c, g, pn);
}

static int read_axes_of_type(rl_ctx *c, const config_setting_t *g,
                             report_panel *pn) {
  int t = pn->type;
  const char *qunit = "";
  if (t == REPORT_SWEEP || t == REPORT_MAP)
    qunit = pn->quantity >= 0 ? sweep_quantity_unit(pn->quantity) : "";
  if (t == REPORT_SIM3D) return rl_sim3d_axes(c, g, pn);
  if (t == REPORT_FIELD) {
    /* the degree (shown range), the error on a log axis */
    if (pn->quantity < 0) pn->quantity = REPORT_FIELD_RMS;
    snprintf(pn->y.unit_si, sizeof pn->y.unit_si, "%s",
             pn->quantity == REPORT_FIELD_RMS ? "" : "m");
    pn->y.log = 1;
    int rc = rl_axis(c, g, "x", RL_AXIS_SHOWN, &pn->x);
    return rc ? rc : rl_axis(c, g, "y", RL_AXIS_SHOWN, &pn->y);
  }
  if (t == REPORT_SPECTRUM || t == REPORT_FREQUENCY) {
    snprintf(pn->x.unit_si, sizeof pn->x.unit_si, "Hz");
    pn->x.from = 1e-5;
    pn->x.to = 1.0;
    pn->x.points = 400;
    pn->x.log = 1;
    int rc = rl_axis(c, g, "f", RL_AXIS_FREQUENCY, &pn->x);
    if (!rc) rc = rl_axis(c, g, "x", RL_AXIS_FREQUENCY, &pn->x);
    if (rc) return rc;
    if (t == REPORT_SPECTRUM)
      snprintf(pn->y.unit_si, sizeof pn->y.unit_si, "m s^-2 Hz^-1/2");
    pn->y.log = t == REPORT_SPECTRUM;
    return rl_axis(c, g, "y", RL_AXIS_SHOWN, &pn->y);
  }
  pn->x.points = 50;
  pn->y.points = 25;
  if (t == REPORT_MAP) pn->x.points = 25;
  int rc = rl_axis(c, g, "x",
                   t == REPORT_SWEEP || t == REPORT_MAP ? RL_AXIS_SWEPT
                                                        : RL_AXIS_SHOWN,
                   &pn->x);
  if (t == REPORT_MAP) {
    snprintf(pn->z.unit_si, sizeof pn->z.unit_si, "%s", qunit);
    if (!rc) rc = rl_axis(c, g, "y", RL_AXIS_SWEPT, &pn->y);
    if (!rc) rc = rl_axis(c, g, "z", RL_AXIS_SHOWN, &pn->z);
  } else {
    snprintf(pn->y.unit_si, sizeof pn->y.unit_si, "%s", qunit);
    if (!rc) rc = rl_axis(c, g, "y", RL_AXIS_SHOWN, &pn->y);
  }
  return rc;
}

static int read_schematic(rl_ctx *c, const config_setting_t *g,
                          report_panel *pn) {
  int rc = rl_string(c, g, "kind", pn->kind, sizeof pn->kind);
  if (rc) return rc;
  if (!schematic_kind_valid(pn->kind)) {
    char known[512] = "";
    for (int i = 0; i < schematic_kind_count(); i++) {
      size_t n = strlen(known);
      snprintf(known + n, sizeof known - n, "%s%s", i ? ", " : "",
               schematic_kind_name(i));
    }
    const config_setting_t *s = config_setting_get_member(g, "kind");
    return cfg_fail(c->d, s ? s : g, "kind", c->err, c->errlen,
                    "unknown schematic '%s' (known: %s)", pn->kind, known);
  }
  if (strcmp(pn->kind, "formation") == 0 && !pn->formation[0])
    return cfg_fail(c->d, g, "formation", c->err, c->errlen,
                    "a formation schematic needs formation = \"ID\"");
  return 0;
}

int rl_panel(rl_ctx *c, const config_setting_t *g, int type,
             const char *const *extra, report_panel *pn) {
  pn->type = type;
  pn->quantity = -1;
  pn->line = config_setting_source_line(g);
  const char *keys[48];
  size_t k = 0;
  for (size_t i = 0; panel_keys[i]; i++) keys[k++] = panel_keys[i];
  for (size_t i = 0; extra && extra[i] && k < 47; i++) keys[k++] = extra[i];
  keys[k] = NULL;
  int rc = cfg_check_members(c->d, g, NULL, keys, c->err, c->errlen);
  if (!rc) rc = rl_string(c, g, "tag", pn->tag, sizeof pn->tag);
  if (!rc) rc = rl_string(c, g, "title", pn->title, sizeof pn->title);
  if (!rc) rc = rl_sets(c, g, "set", &pn->set);
  if (!rc) rc = rl_quantity(c, g, "quantity", rl_quantity_kind(type),
                            &pn->quantity);
  if (!rc) rc = rl_formation(c, g, "formation", pn->formation);
  if (!rc) rc = rl_formation(c, g, "ref", pn->ref);
  if (!rc) rc = read_freq(c, g, &pn->freq);
  if (!rc) rc = rl_value(c, g, "lmin", "m", &pn->lmin);
  if (!rc) rc = rl_value(c, g, "lmax", "m", &pn->lmax);
  if (!rc && (pn->lmin < 0 || pn->lmax < 0 ||
              (pn->lmax > 0 && pn->lmax <= pn->lmin)))
    return cfg_fail(c->d, g, "lmax", c->err, c->errlen,
                    "need 0 <= lmin < lmax");
  if (!rc) rc = read_axes(c, g, pn);
  if (!rc) rc = each_group(c, g, type == REPORT_TABLE ? "conventions" : "curves",
                           curve_keys, REPORT_MAX_CURVES, &pn->ncurves,
                           read_curve, pn);
  if (!rc) rc = each_group(c, g, "vlines", vline_keys, REPORT_MAX_MARKS,
                           &pn->nvlines, read_vline, pn);
  if (!rc) rc = each_group(c, g, "hatch", hatch_keys, REPORT_MAX_MARKS,
                           &pn->nhatch, read_hatch, pn);
  if (!rc) rc = each_group(c, g, "rows", row_keys, REPORT_MAX_ROWS,
                           &pn->nrows, read_row, pn);
  if (!rc) rc = read_noises(c, g, pn);
  if (!rc) rc = rl_bool(c, g, "shade", &pn->shade);
  if (!rc) rc = rl_bool(c, g, "ng_reference", &pn->ng_reference);
  if (!rc) rc = read_legend(c, g, pn);
  if (!rc) rc = rl_int(c, g, "contours", 0, 40, &pn->contours);
  if (!rc && type == REPORT_SCHEMATIC) rc = read_schematic(c, g, pn);
  if (!rc) rc = rl_sim3d(c, g, pn);
  if (!rc) rc = rl_field(c, g, pn);
  if (!rc) rc = check_curves(c, g, pn);
  if (!rc) rc = read_right_axis(c, g, pn);
  return rc;
}
