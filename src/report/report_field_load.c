/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Settings of field panels (issue 10) and of sweeps and maps of field
 * quantities (issue 11): the `field` group, which holds the settings of
 * `georeport --field` (its table, field_settings.h) under their option
 * names without the dashes, checked by the same table and constraints
 * with file, line and setting; `cumulative` and `field_degree`. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "report_internal.h"
#include "config/field_settings.h"
#include "model/sweep.h"

static const char *const fq_names[REPORT_FIELD_COUNT] = {"rms", "geoid",
                                                         "ewh"};

const char *report_field_quantity_name(int q) {
  return q >= 0 && q < REPORT_FIELD_COUNT ? fq_names[q] : NULL;
}

/* A key of the group: its option without the dashes, '-' as '_'
 * ("--ewh-threshold": ewh_threshold). */
static void key_of(const field_setting *t, char *key, size_t len) {
  snprintf(key, len, "%s", t->option + 2);
  for (char *p = key; *p; p++)
    if (*p == '-') *p = '_';
}

/* One setting by its row of --field's table: numbers as numbers (or
 * text), the noise and the method as text ("formation" or "own": the
 * formation's noise), then the table's check of the text. */
static int read_setting(rl_ctx *c, const config_setting_t *g,
                        const field_setting *t, field_config *fc) {
  char key[32], text[64], why[256];
  key_of(t, key, sizeof key);
  const config_setting_t *m = config_setting_get_member(g, key);
  if (!m) return 0;
  if (config_setting_type(m) == CONFIG_TYPE_STRING) {
    if (rl_string(c, g, key, text, sizeof text)) return 2;
    if (t->kind == FIELD_SET_NOISE &&
        (strcmp(text, "formation") == 0 || strcmp(text, "own") == 0)) {
      fc->s.white_asd = 0.0;
      return 0;
    }
  } else {
    double v;
    if (cfg_get_number(c->d, m, key, &v, c->err, c->errlen)) return 2;
    cfg_format_exact(v, text, sizeof text);
  }
  if (field_setting_parse(t, text, fc, why, sizeof why))
    return cfg_fail(c->d, m, key, c->err, c->errlen, "%s%s", why,
                    t->kind == FIELD_SET_NOISE ? " (or \"formation\")" : "");
  return 0;
}

/* Every setting of --field's table, then their constraints, blamed on
 * the setting's line. */
static int read_group(rl_ctx *c, const config_setting_t *g, report_field *f) {
  const char *keys[FIELD_SETTINGS_MAX + 1];
  char names[FIELD_SETTINGS_MAX][32];
  size_t n = field_setting_count();
  for (size_t i = 0; i < n; i++) {
    key_of(field_setting_at(i), names[i], sizeof names[i]);
    keys[i] = names[i];
  }
  keys[n] = NULL;
  field_config fc;
  fc.s = f->s;
  fc.threshold = f->threshold;
  fc.method = f->method;
  int rc = cfg_check_members(c->d, g, "field", keys, c->err, c->errlen);
  for (size_t i = 0; !rc && i < n; i++)
    rc = read_setting(c, g, field_setting_at(i), &fc);
  if (rc) return rc;
  const field_setting *which;
  char why[256], key[32];
  if (field_settings_check(&fc, &which, why, sizeof why)) {
    key_of(which, key, sizeof key);
    const config_setting_t *m = config_setting_get_member(g, key);
    return cfg_fail(c->d, m ? m : g, key, c->err, c->errlen, "%s", why);
  }
  f->s = fc.s;
  f->threshold = fc.threshold;
  f->method = fc.method;
  return 0;
}

/* Whether the panel computes a field quantity (sweeps and maps: the
 * quick-look method, issue 11). */
static int uses_field(const report_panel *pn, int q) {
  if (pn->quantity == q || (q < 0 && sweep_quantity_is_field(pn->quantity)))
    return 1;
  for (int i = 0; i < pn->ncurves; i++) {
    int cq = pn->curves[i].quantity;
    if (cq == q || (q < 0 && sweep_quantity_is_field(cq))) return 1;
  }
  return 0;
}

/* Rows and computed lines have no field group: their field quantities
 * are refused. */
static int no_field_marks(rl_ctx *c, const config_setting_t *g,
                          const report_panel *pn) {
  int bad = 0;
  for (int i = 0; i < pn->nrows; i++) bad |= sweep_quantity_is_field(pn->rows[i].quantity);
  for (int i = 0; i < pn->nvlines; i++) bad |= sweep_quantity_is_field(pn->vlines[i].quantity);
  if (!bad) return 0;
  return cfg_fail(c->d, g, "quantity", c->err, c->errlen,
                  "field quantities are curves of sweep and map panels "
                  "(or field panels), not table rows or reference lines");
}

static int misplaced(rl_ctx *c, const config_setting_t *g, const char *key,
                     const char *why) {
  const config_setting_t *s = config_setting_get_member(g, key);
  if (!s) return 0;
  return cfg_fail(c->d, s, key, c->err, c->errlen, "%s", why);
}

/* A field panel: the group and the per-degree or cumulative curve. */
static int read_field_panel(rl_ctx *c, const config_setting_t *g,
                            const config_setting_t *s, report_panel *pn) {
  report_field *f = &pn->field;
  int rc = misplaced(c, g, "field_degree",
                     "a field panel draws every degree: field_degree is for "
                     "sweeps and maps");
  if (!rc) rc = rl_bool(c, g, "cumulative", &f->cumulative);
  if (!rc && f->cumulative && pn->quantity == REPORT_FIELD_RMS)
    return cfg_fail(c->d, config_setting_get_member(g, "cumulative"),
                    "cumulative", c->err, c->errlen,
                    "the cumulative error is that of the geoid or the EWH: "
                    "set quantity = \"geoid\" or \"ewh\"");
  return rc || !s ? rc : read_group(c, s, f);
}

/* A sweep or map of field quantities: the quick-look method only, the
 * degree of field_rms and field_ewh, cumulative for field_ewh. */
static int read_field_sweep(rl_ctx *c, const config_setting_t *g,
                            const config_setting_t *s, report_panel *pn) {
  report_field *f = &pn->field;
  f->method = REPORT_FIELD_QUICK;
  int rc = s ? read_group(c, s, f) : 0;
  if (!rc && f->method != REPORT_FIELD_QUICK)
    return cfg_fail(c->d, config_setting_get_member(s, "method"), "method",
                    c->err, c->errlen,
                    "sweeps and maps of field quantities use the quick-look "
                    "method (a numerical run per point would take minutes)");
  if (!rc) rc = rl_int(c, g, "field_degree", FIELD_MIN_DEGREE, f->s.degree,
                       &f->degree_at);
  if (!rc) rc = rl_bool(c, g, "cumulative", &f->cumulative);
  if (!rc && f->cumulative && !uses_field(pn, QUANTITY_FIELD_EWH))
    return cfg_fail(c->d, config_setting_get_member(g, "cumulative"),
                    "cumulative", c->err, c->errlen,
                    "the cumulative error is that of field_ewh");
  return rc;
}

int rl_field(rl_ctx *c, const config_setting_t *g, report_panel *pn) {
  const config_setting_t *s = config_setting_get_member(g, "field");
  report_field *f = &pn->field;
  field_config fc;
  field_config_default(&fc);
  f->s = fc.s;
  f->threshold = fc.threshold;
  f->method = fc.method;
  f->line = s ? (int)config_setting_source_line(s) : pn->line;
  if (s && !config_setting_is_group(s))
    return cfg_fail(c->d, s, "field", c->err, c->errlen,
                    "expected a group { degree = 30; days = 3; ... }");
  int rc = no_field_marks(c, g, pn);
  if (rc) return rc;
  if (pn->type == REPORT_FIELD) return read_field_panel(c, g, s, pn);
  if ((pn->type == REPORT_SWEEP || pn->type == REPORT_MAP) && uses_field(pn, -1))
    return read_field_sweep(c, g, s, pn);
  static const char *const keys[] = {"field", "cumulative", "field_degree"};
  for (int i = 0; i < 3; i++)
    if ((rc = misplaced(c, g, keys[i],
                        "only field panels and sweeps or maps of a field "
                        "quantity compute the field error")))
      return rc;
  return 0;
}
