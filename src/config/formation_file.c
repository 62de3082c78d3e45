/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* User formations from libconfig files (format: formations/README.md).
 * Checks structure, references (ids, kinds, counts) and each expression,
 * so that every error names its file and line. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "config_internal.h"
#include "model/engine.h"
#include "model/formation.h"
#include "config/mission.h"

#define FORMATION_FORMAT_VERSION 1

static const char *const top_keys[] = {
    "version", "id", "symbol", "name", "tdi", "squeezed", "satellites",
    "measurements", "combination", NULL};
static const char *const sat_keys[] = {"id",    "position", "mass", "offset",
                                       "laser", "accelerometer", NULL};
static const char *const meas_keys[] = {"id",   "kind",        "at",
                                        "from", "ng_residual", "terms",
                                        NULL};
static const char *const term_keys[] = {"coef", "meas", "delay", NULL};
static const char *const kinds[] = {"round-trip", "one-way", "derived", NULL};

typedef struct {
  const cfg_doc *d;
  char *err;
  size_t errlen;
} loader;

/* "what.key" names a setting in messages; an overlong one ends in "...". */
static void join(char *buf, size_t len, const char *what, const char *key) {
  int n = snprintf(buf, len, "%s%s%s", what ? what : "", what ? "." : "", key);
  if (n < 0 || (size_t)n >= len) strcpy(buf + len - 4, "...");
}

/* A string member; absent gives "" unless required. */
static int get_text(const loader *L, const config_setting_t *g,
                    const char *what, const char *key, int required,
                    char *dst, size_t len) {
  char label[96];
  join(label, sizeof label, what, key);
  const config_setting_t *s = config_setting_get_member(g, key);
  dst[0] = '\0';
  if (!s && required)
    return cfg_fail(L->d, g, label, L->err, L->errlen, "missing (required)");
  if (!s) return 0;
  int rc = cfg_get_string(L->d, s, label, dst, len, L->err, L->errlen);
  if (!rc && required && !dst[0])
    return cfg_fail(L->d, s, label, L->err, L->errlen, "empty");
  return rc;
}

/* A number member kept exactly as text; 1e999 (inf to libconfig) is
 * refused here, not read back as the symbol "inf". */
static int number_text(const loader *L, const config_setting_t *s,
                       const char *label, char *dst, size_t len) {
  double v;
  int rc = cfg_get_number(L->d, s, label, &v, L->err, L->errlen);
  if (!rc && !isfinite(v))
    return cfg_fail(L->d, s, label, L->err, L->errlen,
                    "not a finite number (too large for a double)");
  if (!rc) cfg_format_exact(v, dst, len);
  return rc;
}

/* An expression member: text, or a number kept exactly as text.  It is
 * checked here, where its line is known, as the engine will compile it
 * (symbols, a finite constant part). */
static int get_expr(const loader *L, const config_setting_t *g,
                    const char *what, const char *key, char *dst,
                    size_t len) {
  const config_setting_t *s = config_setting_get_member(g, key);
  int type = s ? config_setting_type(s) : CONFIG_TYPE_STRING;
  char label[96];
  join(label, sizeof label, what, key);
  int rc = type == CONFIG_TYPE_INT || type == CONFIG_TYPE_INT64 ||
                   type == CONFIG_TYPE_FLOAT
               ? number_text(L, s, label, dst, len)
               : get_text(L, g, what, key, 0, dst, len);
  char why[256];
  if (rc || engine_expr_check(dst, why, sizeof why) == 0) return rc;
  return cfg_fail(L->d, s, label, L->err, L->errlen, "%s", why);
}

static int get_flag(const loader *L, const config_setting_t *g,
                    const char *what, const char *key, int *out) {
  const config_setting_t *s = config_setting_get_member(g, key);
  *out = 0;
  if (!s) return 0;
  int type = config_setting_type(s);
  if (type == CONFIG_TYPE_BOOL) {
    *out = config_setting_get_bool(s);
    return 0;
  }
  char label[96];
  join(label, sizeof label, what, key);
  return cfg_fail(L->d, s, label, L->err, L->errlen,
                  "wrong type: expected true or false, got %s",
                  cfg_type_name(type));
}

/* A list (or array) of groups with min..max elements. */
static int get_groups(const loader *L, const config_setting_t *g,
                      const char *what, const char *key, int min, int max,
                      const config_setting_t **out, int *n) {
  char label[96];
  join(label, sizeof label, what, key);
  *out = config_setting_get_member(g, key);
  *n = 0;
  if (!*out && min == 0) return 0;
  if (!*out)
    return cfg_fail(L->d, g, label, L->err, L->errlen, "missing (required)");
  int type = config_setting_type(*out);
  if (type != CONFIG_TYPE_LIST)
    return cfg_fail(L->d, *out, label, L->err, L->errlen,
                    "wrong type: expected a list ( {...}, ... ), got %s",
                    cfg_type_name(type));
  *n = config_setting_length(*out);
  if (*n < min || *n > max)
    return cfg_fail(L->d, *out, label, L->err, L->errlen,
                    "%d entries; expected %d to %d", *n, min, max);
  for (int i = 0; i < *n; i++) {
    const config_setting_t *e = config_setting_get_elem(*out, (unsigned)i);
    if (config_setting_type(e) != CONFIG_TYPE_GROUP)
      return cfg_fail(L->d, e, label, L->err, L->errlen,
                      "entry %d: wrong type: expected a group {...}, got %s",
                      i + 1, cfg_type_name(config_setting_type(e)));
  }
  return 0;
}

static int sat_index(const formation_def *f, const char *id) {
  for (int i = 0; i < f->nsats; i++)
    if (strcmp(f->sats[i].id, id) == 0) return i;
  return -1;
}

static int meas_index(const formation_def *f, int upto, const char *id) {
  for (int i = 0; i < upto; i++)
    if (strcmp(f->meas[i].id, id) == 0) return i;
  return -1;
}

static int load_sat(const loader *L, const config_setting_t *g,
                    const char *what, formation_def *f) {
  formation_satellite *s = &f->sats[f->nsats];
  int rc = cfg_check_members(L->d, g, what, sat_keys, L->err, L->errlen);
  if (!rc) rc = get_text(L, g, what, "id", 1, s->id, sizeof s->id);
  if (!rc && sat_index(f, s->id) >= 0)
    rc = cfg_fail(L->d, g, what, L->err, L->errlen,
                  "satellite id '%s' is used twice", s->id);
  if (!rc) rc = get_expr(L, g, what, "position", s->position,
                         sizeof s->position);
  if (!rc) rc = get_expr(L, g, what, "mass", s->mass, sizeof s->mass);
  if (!rc) rc = get_expr(L, g, what, "offset", s->offset, sizeof s->offset);
  if (!rc) rc = get_text(L, g, what, "laser", 0, s->laser, sizeof s->laser);
  if (!rc) rc = get_flag(L, g, what, "accelerometer", &s->accelerometer);
  return rc;
}

/* One term; its measurement must be among the first `upto` (a derived
 * measurement may only use earlier ones, so there are no cycles). */
static int load_term(const loader *L, const config_setting_t *g,
                     const char *what, const formation_def *f, int upto,
                     int derived, formation_term *t) {
  int rc = cfg_check_members(L->d, g, what, term_keys, L->err, L->errlen);
  if (!rc) rc = get_expr(L, g, what, "coef", t->coef, sizeof t->coef);
  if (!rc) rc = get_text(L, g, what, "meas", 1, t->meas, sizeof t->meas);
  if (!rc) rc = get_expr(L, g, what, "delay", t->delay, sizeof t->delay);
  if (rc || meas_index(f, upto, t->meas) >= 0) return rc;
  char label[96];
  join(label, sizeof label, what, "meas");
  return cfg_fail(L->d, config_setting_get_member(g, "meas"), label, L->err,
                  L->errlen, "unknown measurement '%s'%s", t->meas,
                  derived ? " (only earlier measurements may be used)" : "");
}

/* Terms of a derived measurement (derived = 1: only the first upto
 * measurements exist yet) or of the output combination. */
static int load_terms(const loader *L, const config_setting_t *g,
                      const char *what, const char *key, int max,
                      const formation_def *f, int upto, int derived,
                      formation_term *terms, int *nterms) {
  const config_setting_t *list;
  int rc = get_groups(L, g, what, key, 1, max, &list, nterms);
  for (int i = 0; !rc && i < *nterms; i++) {
    char label[96];
    snprintf(label, sizeof label, "%s%s%s[%d]", what ? what : "",
             what ? "." : "", key, i + 1);
    rc = load_term(L, config_setting_get_elem(list, (unsigned)i), label, f,
                   upto, derived, &terms[i]);
  }
  return rc;
}

static int parse_kind(const loader *L, const config_setting_t *g,
                      const char *what, int *kind) {
  char text[24];
  int rc = get_text(L, g, what, "kind", 1, text, sizeof text);
  for (int k = 0; !rc && kinds[k]; k++)
    if (strcmp(text, kinds[k]) == 0) {
      *kind = k;
      return 0;
    }
  if (rc) return rc;
  char label[96];
  join(label, sizeof label, what, "kind");
  return cfg_fail(L->d, config_setting_get_member(g, "kind"), label, L->err,
                  L->errlen,
                  "unknown kind '%s' (round-trip, one-way or derived)", text);
}

/* at and from of a raw measurement name two different satellites. */
static int check_link(const loader *L, const config_setting_t *g,
                      const char *what, const formation_def *f,
                      const formation_measurement *m) {
  static const char *const keys[2] = {"at", "from"};
  const char *ends[2] = {m->at, m->from};
  char label[96];
  for (int i = 0; i < 2; i++) {
    join(label, sizeof label, what, keys[i]);
    const config_setting_t *s = config_setting_get_member(g, keys[i]);
    if (sat_index(f, ends[i]) < 0)
      return cfg_fail(L->d, s, label, L->err, L->errlen,
                      "unknown satellite '%s'", ends[i]);
    if (i == 1 && strcmp(m->at, m->from) == 0)
      return cfg_fail(L->d, s, label, L->err, L->errlen,
                      "a link from satellite '%s' to itself", m->at);
  }
  return 0;
}

static int load_meas(const loader *L, const config_setting_t *g,
                     const char *what, formation_def *f) {
  formation_measurement *m = &f->meas[f->nmeas];
  int raw;
  int rc = cfg_check_members(L->d, g, what, meas_keys, L->err, L->errlen);
  if (!rc) rc = get_text(L, g, what, "id", 1, m->id, sizeof m->id);
  if (!rc && meas_index(f, f->nmeas, m->id) >= 0)
    rc = cfg_fail(L->d, g, what, L->err, L->errlen,
                  "measurement id '%s' is used twice", m->id);
  if (!rc) rc = parse_kind(L, g, what, &m->kind);
  raw = m->kind != MEAS_DERIVED;
  if (!rc) rc = get_text(L, g, what, "at", raw, m->at, sizeof m->at);
  if (!rc) rc = get_text(L, g, what, "from", raw, m->from, sizeof m->from);
  if (!rc && raw) rc = check_link(L, g, what, f, m);
  if (!rc)
    rc = get_expr(L, g, what, "ng_residual", m->ng_residual,
                  sizeof m->ng_residual);
  if (!rc && raw && config_setting_get_member(g, "terms"))
    rc = cfg_fail(L->d, config_setting_get_member(g, "terms"), what, L->err,
                  L->errlen, "terms are only for kind = \"derived\"");
  if (!rc && !raw)
    rc = load_terms(L, g, what, "terms", FORMATION_MAX_SUBTERMS, f,
                    f->nmeas, 1, m->terms, &m->nterms);
  return rc;
}

/* Runs load(one element) over a list of groups, counting into *count. */
static int load_list(const loader *L, const config_setting_t *root,
                     const char *key, int max, formation_def *f, int *count,
                     int (*load)(const loader *, const config_setting_t *,
                                 const char *, formation_def *)) {
  const config_setting_t *list;
  int n;
  int rc = get_groups(L, root, NULL, key, 1, max, &list, &n);
  for (int i = 0; !rc && i < n; i++) {
    char label[48];
    snprintf(label, sizeof label, "%s[%d]", key, i + 1);
    rc = load(L, config_setting_get_elem(list, (unsigned)i), label, f);
    if (!rc) (*count)++;
  }
  return rc;
}

static int load_header(const loader *L, const config_setting_t *root,
                       formation_def *f) {
  int rc = get_text(L, root, NULL, "id", 1, f->id, sizeof f->id);
  if (!rc) rc = get_text(L, root, NULL, "symbol", 0, f->symbol,
                         sizeof f->symbol);
  if (!rc && !f->symbol[0]) strcpy(f->symbol, f->id);
  if (!rc) rc = get_text(L, root, NULL, "name", 0, f->name, sizeof f->name);
  if (!rc) rc = get_flag(L, root, NULL, "tdi", &f->tdi);
  if (!rc) rc = get_flag(L, root, NULL, "squeezed", &f->squeezed);
  return rc;
}

static int load_formation(const loader *L, formation_def *f) {
  const config_setting_t *root = config_root_setting(&L->d->cfg);
  int rc = cfg_check_top(L->d, top_keys, FORMATION_FORMAT_VERSION, L->err,
                         L->errlen);
  if (!rc) rc = load_header(L, root, f);
  if (!rc)
    rc = load_list(L, root, "satellites", FORMATION_MAX_SATS, f, &f->nsats,
                   load_sat);
  if (!rc)
    rc = load_list(L, root, "measurements", FORMATION_MAX_MEAS, f, &f->nmeas,
                   load_meas);
  if (!rc)
    rc = load_terms(L, root, NULL, "combination", FORMATION_MAX_TERMS, f,
                    f->nmeas, 0, f->terms, &f->nterms);
  return rc;
}

int formation_load(const char *path, formation_def *out, char *err,
                   size_t errlen) {
  /* ~70 kB: kept off the stack, and out is only written on success. */
  formation_def *f = calloc(1, sizeof *f);
  if (!f) {
    snprintf(err, errlen, "%s: out of memory", path);
    return 2;
  }
  cfg_doc d;
  int rc = cfg_doc_open_file(&d, path, err, errlen);
  loader L = {&d, err, errlen};
  if (!rc) rc = load_formation(&L, f);
  if (!rc) *out = *f;
  cfg_doc_close(&d);
  free(f);
  return rc;
}

int formation_load_new(const char *path, const formation_catalog *known,
                       formation_def *out, char *err, size_t errlen) {
  if (formation_load(path, out, err, errlen)) return 2;
  if (!formation_catalog_find(known, out->id)) return 0;
  snprintf(err, errlen, "%s: formation '%s' is already defined%s", path,
           out->id, formation_builtin_find(out->id) ? " (built in)" : "");
  return 2;
}
