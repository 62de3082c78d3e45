/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Loading mission files: every value is validated through the registry
 * and every error names file, line and setting.  A failed load leaves the
 * mission untouched (values are applied to a copy first). */
#include <stdio.h>
#include <string.h>

#include "config_internal.h"
#include "config/mission.h"
#include "config/registry.h"

static const char *const top_settings[] = {"version", "mission", "formations",
                                           NULL};

void mission_defaults(mission *m) {
  memset(m, 0, sizeof *m);
  registry_defaults(&m->p);
}

static int unknown_param(const cfg_doc *d, const config_setting_t *s,
                         const char *name, char *err, size_t errlen) {
  const char *best = registry_suggest(name);
  if (best)
    return cfg_fail(d, s, name, err, errlen,
                    "unknown parameter; did you mean '%s'?", best);
  return cfg_fail(d, s, name, err, errlen,
                  "unknown parameter (georeport --list-params lists them)");
}

static int choice_value(const cfg_doc *d, const config_setting_t *s,
                        const registry_param *r, double *v, char *err,
                        size_t errlen) {
  char why[256];
  if (config_setting_type(s) != CONFIG_TYPE_STRING) {
    cfg_choice_list(r, why, sizeof why);
    return cfg_fail(d, s, r->name, err, errlen,
                    "wrong type: expected a string (one of: %s), got %s", why,
                    cfg_type_name(config_setting_type(s)));
  }
  if (registry_parse(r, config_setting_get_string(s), v, why, sizeof why))
    return cfg_fail(d, s, r->name, err, errlen, "%s", why);
  return 0;
}

/* A number in SI units, or a string with a unit ("200 km", "25 mW"),
 * read by registry_parse as --set and report files read it. */
static int real_value(const cfg_doc *d, const config_setting_t *s,
                      const registry_param *r, double *v, char *err,
                      size_t errlen) {
  char why[256];
  if (config_setting_type(s) != CONFIG_TYPE_STRING)
    return cfg_get_number(d, s, r->name, v, err, errlen);
  if (registry_parse(r, config_setting_get_string(s), v, why, sizeof why))
    return cfg_fail(d, s, r->name, err, errlen, "%s", why);
  return 0;
}

static int load_param(const cfg_doc *d, const config_setting_t *s,
                      georeport_params *p, char *err, size_t errlen) {
  const char *name = config_setting_name(s);
  const registry_param *r = registry_find(name);
  if (!r) return unknown_param(d, s, name, err, errlen);
  double v;
  int rc = r->kind == PARAM_CHOICE
               ? choice_value(d, s, r, &v, err, errlen)
               : real_value(d, s, r, &v, err, errlen);
  if (rc) return rc;
  char why[256];
  if (registry_set(p, r, v, why, sizeof why))
    return cfg_fail(d, s, name, err, errlen, "%s", why);
  return 0;
}

static int load_params(const cfg_doc *d, georeport_params *p, char *err,
                       size_t errlen) {
  const config_setting_t *g = config_lookup(&d->cfg, "mission");
  if (!g) return 0;
  if (config_setting_type(g) != CONFIG_TYPE_GROUP)
    return cfg_fail(d, g, "mission", err, errlen,
                    "wrong type: expected a group { name = value; ... }, "
                    "got %s",
                    cfg_type_name(config_setting_type(g)));
  int n = config_setting_length(g);
  for (int i = 0; i < n; i++) {
    int rc = load_param(d, config_setting_get_elem(g, (unsigned)i), p, err,
                        errlen);
    if (rc) return rc;
  }
  return 0;
}

/* Of the settings of group g named in names, the last in the file. */
static const config_setting_t *last_involved(const config_setting_t *g,
                                             const char *const *names) {
  const config_setting_t *best = NULL;
  int n = g ? config_setting_length(g) : 0;
  for (int i = 0; i < n; i++) {
    const config_setting_t *s = config_setting_get_elem(g, (unsigned)i);
    if (registry_involves(names, config_setting_name(s)) &&
        (!best ||
         config_setting_source_line(s) >= config_setting_source_line(best)))
      best = s;
  }
  return best;
}

/* The file must leave the mission consistent (registry_check) where it
 * sets a parameter of the constraint; a conflict among values from
 * before the file is not this file's to report. */
static int check_params(const cfg_doc *d, const georeport_params *p,
                        char *err, size_t errlen) {
  const char *names[REGISTRY_MAX_INVOLVED + 1];
  char why[256];
  if (registry_check(p, names, why, sizeof why) == 0) return 0;
  const config_setting_t *s =
      last_involved(config_lookup(&d->cfg, "mission"), names);
  if (!s) return 0;
  return cfg_fail(d, s, config_setting_name(s), err, errlen, "%s", why);
}

/* Which ids exist (built-in or loaded from a formation file) is for the
 * caller to say; without known(), ids are checked for form only. */
typedef struct {
  mission_formation_known known;
  const void *ctx;
} id_check;

int mission_catalog_knows(const char *id, const void *catalog) {
  return formation_catalog_find(catalog, id) != NULL;
}

static int unknown_formation(const cfg_doc *d, const config_setting_t *s,
                             const char *what, const char *id, char *err,
                             size_t errlen) {
  cfg_suggestion sg;
  cfg_suggest_init(&sg);
  char list[320] = "";
  for (int i = 0; i < formation_builtin_count(); i++) {
    const char *b = formation_builtin(i)->id;
    cfg_suggest_try(&sg, id, b);
    size_t n = strlen(list);
    snprintf(list + n, sizeof list - n, "%s%s", i ? ", " : "", b);
  }
  const char *best = cfg_suggest_result(&sg, id);
  if (best)
    return cfg_fail(d, s, what, err, errlen,
                    "unknown formation '%s'; did you mean '%s'?", id, best);
  return cfg_fail(d, s, what, err, errlen,
                  "unknown formation '%s' (built in: %s)", id, list);
}

static int load_formation_id(const cfg_doc *d, const config_setting_t *s,
                             int i, const id_check *ids, mission *m,
                             char *err, size_t errlen) {
  char what[32];
  snprintf(what, sizeof what, "formations[%d]", i + 1);
  char *id = m->formations[i];
  int rc = cfg_get_string(d, s, what, id, FORMATION_ID_LEN, err, errlen);
  if (rc) return rc;
  if (!id[0]) return cfg_fail(d, s, what, err, errlen, "empty formation id");
  for (int j = 0; j < i; j++)
    if (strcmp(m->formations[j], id) == 0)
      return cfg_fail(d, s, what, err, errlen, "'%s' is listed twice", id);
  if (ids->known && !ids->known(id, ids->ctx))
    return unknown_formation(d, s, what, id, err, errlen);
  return 0;
}

static int load_formations(const cfg_doc *d, const id_check *ids, mission *m,
                           char *err, size_t errlen) {
  const config_setting_t *l = config_lookup(&d->cfg, "formations");
  if (!l) return 0;
  int type = config_setting_type(l);
  if (type != CONFIG_TYPE_LIST && type != CONFIG_TYPE_ARRAY)
    return cfg_fail(d, l, "formations", err, errlen,
                    "wrong type: expected a list such as (\"O2\", \"T3\"), "
                    "got %s",
                    cfg_type_name(type));
  int n = config_setting_length(l);
  if (n > MISSION_MAX_FORMATIONS)
    return cfg_fail(d, l, "formations", err, errlen,
                    "%d formations listed, at most %d", n,
                    MISSION_MAX_FORMATIONS);
  for (int i = 0; i < n; i++) {
    int rc = load_formation_id(d, config_setting_get_elem(l, (unsigned)i), i,
                               ids, m, err, errlen);
    if (rc) return rc;
  }
  m->nformations = n;
  return 0;
}

static int load_doc(const cfg_doc *d, const id_check *ids, mission *m,
                    char *err, size_t errlen) {
  mission next = *m;
  int rc = cfg_check_top(d, top_settings, MISSION_FORMAT_VERSION, err, errlen);
  if (!rc) rc = load_params(d, &next.p, err, errlen);
  if (!rc) rc = check_params(d, &next.p, err, errlen);
  if (!rc) rc = load_formations(d, ids, &next, err, errlen);
  if (!rc) *m = next;
  return rc;
}

int mission_load_known(const char *path, mission *m,
                       mission_formation_known known, const void *ctx,
                       char *err, size_t errlen) {
  id_check ids = {known, ctx};
  cfg_doc d;
  int rc = cfg_doc_open_file(&d, path, err, errlen);
  if (!rc) rc = load_doc(&d, &ids, m, err, errlen);
  cfg_doc_close(&d);
  return rc;
}

int mission_load(const char *path, mission *m, char *err, size_t errlen) {
  return mission_load_known(path, m, NULL, NULL, err, errlen);
}

int mission_load_string(const char *text, const char *name, mission *m,
                        char *err, size_t errlen) {
  id_check ids = {NULL, NULL};
  cfg_doc d;
  int rc = cfg_doc_open_string(&d, text, name ? name : "<string>", err,
                               errlen);
  if (!rc) rc = load_doc(&d, &ids, m, err, errlen);
  cfg_doc_close(&d);
  return rc;
}
