/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Typed, optional settings of a report file, each checked where it is
 * read so that the message names the file, the line and the setting. */
#include <math.h>
#include <string.h>

#include "report_internal.h"
#include "model/sweep.h"

static const config_setting_t *member(const config_setting_t *g,
                                      const char *name) {
  return g ? config_setting_get_member(g, name) : NULL;
}

int rl_string(rl_ctx *c, const config_setting_t *g, const char *name,
              char *out, size_t len) {
  const config_setting_t *s = member(g, name);
  if (!s) return 0;
  return cfg_get_string(c->d, s, name, out, len, c->err, c->errlen);
}

int rl_bool(rl_ctx *c, const config_setting_t *g, const char *name,
            int *out) {
  const config_setting_t *s = member(g, name);
  if (!s) return 0;
  if (config_setting_type(s) != CONFIG_TYPE_BOOL)
    return cfg_fail(c->d, s, name, c->err, c->errlen,
                    "wrong type: expected true or false, got %s",
                    cfg_type_name(config_setting_type(s)));
  *out = config_setting_get_bool(s);
  return 0;
}

int rl_int(rl_ctx *c, const config_setting_t *g, const char *name, int lo,
           int hi, int *out) {
  const config_setting_t *s = member(g, name);
  if (!s) return 0;
  double v;
  if (cfg_get_number(c->d, s, name, &v, c->err, c->errlen)) return 2;
  if (v != floor(v) || v < lo || v > hi)
    return cfg_fail(c->d, s, name, c->err, c->errlen,
                    "expected an integer from %d to %d", lo, hi);
  *out = (int)v;
  return 0;
}

/* Lengths of the print widths, in points. */
static const struct {
  const char *unit;
  double pt;
} width_units[] = {{"in", 72.0}, {"mm", 72.0 / 25.4}, {"cm", 72.0 / 2.54},
                   {"pt", 1.0}};

static int parse_width(const char *text, double *out) {
  if (strcmp(text, "single-column") == 0) {
    *out = REPORT_SINGLE_COLUMN;
    return 0;
  }
  if (strcmp(text, "double-column") == 0) {
    *out = REPORT_DOUBLE_COLUMN;
    return 0;
  }
  char *end;
  double v = cfg_strtod(text, &end);
  while (*end == ' ') end++;
  for (size_t i = 0; end != text && i < sizeof width_units / sizeof *width_units;
       i++)
    if (strcmp(end, width_units[i].unit) == 0) {
      *out = v * width_units[i].pt;
      return isfinite(*out) && *out >= 72.0 && *out <= 1440.0 ? 0 : 2;
    }
  return 2;
}

int rl_width(rl_ctx *c, const config_setting_t *g, const char *name,
             double *out) {
  const config_setting_t *s = member(g, name);
  if (!s) return 0;
  if (config_setting_type(s) == CONFIG_TYPE_STRING &&
      parse_width(config_setting_get_string(s), out) == 0)
    return 0;
  return cfg_fail(c->d, s, name, c->err, c->errlen,
                  "expected \"single-column\" (3.39 in), \"double-column\" "
                  "(7.0 in) or a length from 1 to 20 in (\"3.5 in\", "
                  "\"86 mm\", \"8.6 cm\", \"250 pt\")");
}

int rl_value(rl_ctx *c, const config_setting_t *g, const char *name,
             const char *si, double *out) {
  const config_setting_t *s = member(g, name);
  if (!s) return 0;
  if (config_setting_type(s) != CONFIG_TYPE_STRING) {
    if (cfg_get_number(c->d, s, name, out, c->err, c->errlen)) return 2;
    if (!isfinite(*out)) /* libconfig reads 1e999 as inf */
      return cfg_fail(c->d, s, name, c->err, c->errlen,
                      "not a finite number (%g)", *out);
    return 0;
  }
  char why[200];
  if (report_parse_value(si, config_setting_get_string(s), out, why,
                         sizeof why))
    return cfg_fail(c->d, s, name, c->err, c->errlen, "%s", why);
  return 0;
}

/* Each override is checked against the defaults now, so that a bad name
 * or value is reported with its line before anything is computed. */
int rl_sets(rl_ctx *c, const config_setting_t *g, const char *name,
            report_sets *out) {
  const config_setting_t *s = member(g, name);
  if (!s) return 0;
  int type = config_setting_type(s);
  if (type != CONFIG_TYPE_ARRAY && type != CONFIG_TYPE_LIST)
    return cfg_fail(c->d, s, name, c->err, c->errlen,
                    "expected a list of \"name=value\" strings, got %s",
                    cfg_type_name(type));
  int n = config_setting_length(s);
  if (n > REPORT_MAX_SETS)
    return cfg_fail(c->d, s, name, c->err, c->errlen,
                    "at most %d overrides", REPORT_MAX_SETS);
  for (int i = 0; i < n; i++) {
    const config_setting_t *e = config_setting_get_elem(s, (unsigned)i);
    if (cfg_get_string(c->d, e, name, out->s[i], REPORT_SET_LEN, c->err,
                       c->errlen))
      return 2;
    georeport_params p;
    char why[256];
    registry_defaults(&p);
    if (report_apply_set(&p, out->s[i], why, sizeof why))
      return cfg_fail(c->d, e, name, c->err, c->errlen, "%s", why);
    out->line[i] = config_setting_source_line(e);
  }
  out->n = n;
  return 0;
}

int rl_formation(rl_ctx *c, const config_setting_t *g, const char *name,
                 char *out) {
  const config_setting_t *s = member(g, name);
  if (!s) return 0;
  char id[FORMATION_ID_LEN];
  if (cfg_get_string(c->d, s, name, id, sizeof id, c->err, c->errlen))
    return 2;
  if (!report_formation_find(c->r, id)) {
    char known[1024] = "";
    for (int i = 0; c->r && i < c->r->nuser; i++) {
      size_t n = strlen(known);
      snprintf(known + n, sizeof known - n, "%s, ", c->r->user[i].id);
    }
    for (int i = 0; i < formation_builtin_count(); i++) {
      size_t n = strlen(known);
      snprintf(known + n, sizeof known - n, "%s%s", i ? ", " : "",
               formation_builtin(i)->id);
    }
    return cfg_fail(c->d, s, name, c->err, c->errlen,
                    "unknown formation '%s' (known: %s)", id, known);
  }
  strcpy(out, id);
  return 0;
}

static int unknown_name(rl_ctx *c, const config_setting_t *s,
                        const char *name, const char *word,
                        const char *(*list)(int), int count) {
  cfg_suggestion sg;
  char known[640] = "";
  cfg_suggest_init(&sg);
  for (int i = 0; i < count; i++) {
    size_t n = strlen(known);
    cfg_suggest_try(&sg, word, list(i));
    snprintf(known + n, sizeof known - n, "%s%s", i ? ", " : "", list(i));
  }
  const char *best = cfg_suggest_result(&sg, word);
  if (best)
    return cfg_fail(c->d, s, name, c->err, c->errlen,
                    "unknown '%s'; did you mean '%s'?", word, best);
  return cfg_fail(c->d, s, name, c->err, c->errlen, "unknown '%s' (known: %s)",
                  word, known);
}

int rl_quantity_kind(int type) {
  return type == REPORT_FREQUENCY ? RL_Q_FREQUENCY
         : type == REPORT_SIM3D   ? RL_Q_SIM3D
         : type == REPORT_FIELD   ? RL_Q_FIELD
                                  : RL_Q_SWEEP;
}

static int find_in(const char *q, const char *(*list)(int), int count) {
  for (int i = 0; i < count; i++)
    if (strcmp(q, list(i)) == 0) return i;
  return -1;
}

int rl_quantity(rl_ctx *c, const config_setting_t *g, const char *name,
                int kind, int *out) {
  const config_setting_t *s = member(g, name);
  if (!s) return 0;
  char q[64];
  if (cfg_get_string(c->d, s, name, q, sizeof q, c->err, c->errlen)) return 2;
  const char *(*list)(int) = kind == RL_Q_FREQUENCY ? report_fq_name
                             : kind == RL_Q_SIM3D   ? report_sim3d_quantity_name
                             : kind == RL_Q_FIELD   ? report_field_quantity_name
                                                    : sweep_quantity_name;
  int count = kind == RL_Q_FREQUENCY ? REPORT_FQ_COUNT
              : kind == RL_Q_SIM3D   ? REPORT_S3_COUNT
              : kind == RL_Q_FIELD   ? REPORT_FIELD_COUNT
                                     : QUANTITY_COUNT;
  int v = kind == RL_Q_SWEEP ? sweep_quantity_find(q) : find_in(q, list, count);
  if (v < 0) return unknown_name(c, s, name, q, list, count);
  *out = v;
  return 0;
}

static const char *const dash_names[] = {"solid", "dashed", "dotted",
                                         "dashdot"};
static const char *dash_name(int i) { return dash_names[i]; }

int rl_dash(rl_ctx *c, const config_setting_t *g, const char *name,
            int *out) {
  const config_setting_t *s = member(g, name);
  if (!s) return 0;
  char word[32];
  if (cfg_get_string(c->d, s, name, word, sizeof word, c->err, c->errlen))
    return 2;
  for (int i = 0; i < 4; i++)
    if (strcmp(word, dash_names[i]) == 0) {
      *out = i;
      return 0;
    }
  return unknown_name(c, s, name, word, dash_name, 4);
}

int rl_line_color(rl_ctx *c, const config_setting_t *g, const char *name,
                  int *slot, int *role) {
  const config_setting_t *s = member(g, name);
  if (!s) return 0;
  if (config_setting_type(s) != CONFIG_TYPE_STRING)
    return rl_int(c, g, name, 0, THEME_MAX_PALETTE - 1, slot);
  char word[32];
  if (cfg_get_string(c->d, s, name, word, sizeof word, c->err, c->errlen))
    return 2;
  *role = theme_role_parse(word);
  if (*role >= 0) return 0;
  theme_color col;
  if (theme_color_parse(word, &col) == THEME_OK)
    return cfg_fail(c->d, s, name, c->err, c->errlen,
                    "'%s' is a literal colour, which cannot follow the theme: "
                    "name a palette slot (0 to %d) or a theme role",
                    word, THEME_MAX_PALETTE - 1);
  return unknown_name(c, s, name, word, theme_role_name, THEME_ROLE_COUNT);
}
