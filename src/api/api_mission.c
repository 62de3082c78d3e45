/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Mission handles: creation, loading, parameters by name, errors. */
#include "config.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "api_internal.h"
#include "config/registry.h"

int api_fail(georeport_mission *m, int status, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(m->err, sizeof m->err, fmt, ap);
  va_end(ap);
  return status;
}

void api_begin(georeport_mission *m) { m->err[0] = '\0'; }

int api_status(int gsl_status) {
  switch (gsl_status) {
  case GSL_SUCCESS: return GEOREPORT_OK;
  case GSL_ENOMEM: return GEOREPORT_ENOMEM;
  case GSL_EINVAL: case GSL_EDOM: return GEOREPORT_EINVAL;
  default: return GEOREPORT_EFAILED;
  }
}

const char *georeport_strerror(int status) {
  static const char *const text[] = {
      "success", "bad input", "not found", "the computation failed",
      "out of memory", "out of range"};
  if (status < 0 || (size_t)status >= sizeof text / sizeof *text)
    return "unknown status";
  return text[status];
}

const char *georeport_version(void) { return PACKAGE_VERSION; }

georeport_mission *georeport_mission_new(void) {
  georeport_mission *m = calloc(1, sizeof *m);
  if (m) mission_defaults(&m->m);
  return m;
}

georeport_mission *georeport_mission_copy(const georeport_mission *m) {
  georeport_mission *c = malloc(sizeof *c);
  if (!c) return NULL;
  *c = *m;
  c->results = NULL;  /* a copy has not been evaluated yet */
  c->err[0] = '\0';
  return c;
}

void georeport_mission_free(georeport_mission *m) {
  if (!m) return;
  free(m->results);
  free(m);
}

const char *georeport_last_error(const georeport_mission *m) { return m->err; }

/* The mission loaders write "FILE:LINE: setting: problem" into err. */
static int loaded(georeport_mission *m, int rc, const mission *fresh) {
  if (rc != 0) return GEOREPORT_EINVAL;
  m->m = *fresh;
  return GEOREPORT_OK;
}

int georeport_load_preset(georeport_mission *m, const char *name) {
  api_begin(m);
  mission fresh = m->m;
  int rc = mission_load_preset(name, &fresh, m->err, sizeof m->err);
  if (rc && strstr(m->err, "unknown preset")) return GEOREPORT_ENOTFOUND;
  return loaded(m, rc, &fresh);
}

int georeport_load_file(georeport_mission *m, const char *path) {
  api_begin(m);
  mission fresh = m->m;
  formation_catalog known = {m->user, m->nuser};
  return loaded(m, mission_load_known(path, &fresh, mission_catalog_knows,
                                      &known, m->err, sizeof m->err),
                &fresh);
}

int georeport_load_string(georeport_mission *m, const char *text,
                          const char *label) {
  api_begin(m);
  mission fresh = m->m;
  return loaded(m, mission_load_string(text, label ? label : "string", &fresh,
                                       m->err, sizeof m->err),
                &fresh);
}

int georeport_load_formation_file(georeport_mission *m, const char *path) {
  api_begin(m);
  if (m->nuser >= API_MAX_USER)
    return api_fail(m, GEOREPORT_ERANGE, "%s: more than %d formation files",
                    path, API_MAX_USER);
  formation_catalog known = {m->user, m->nuser};
  if (formation_load_new(path, &known, &m->user[m->nuser], m->err,
                         sizeof m->err) != 0)
    return GEOREPORT_EINVAL;
  m->nuser++;
  return GEOREPORT_OK;
}

int api_param(georeport_mission *m, const char *name, const void **reg) {
  const registry_param *r = name ? registry_find(name) : NULL;
  *reg = r;
  if (r) return GEOREPORT_OK;
  const char *s = name ? registry_suggest(name) : NULL;
  return api_fail(m, GEOREPORT_ENOTFOUND, "unknown parameter '%.64s'%s%s%s",
                  name ? name : "(null)", s ? "; did you mean " : "",
                  s ? s : "", s ? "?" : "");
}

/* Stores v in a copy, checks the constraints between parameters (the
 * band), and only then commits: a refused value changes nothing. */
static int store(georeport_mission *m, const registry_param *r, double v) {
  georeport_params p = m->m.p;
  char why[400];
  if (registry_set(&p, r, v, why, sizeof why) != 0)
    return api_fail(m, GEOREPORT_EINVAL, "%s: %s", r->name, why);
  const char *names[REGISTRY_MAX_INVOLVED + 1];
  if (registry_check(&p, names, why, sizeof why) != 0)
    return api_fail(m, GEOREPORT_EINVAL, "%s: %s", r->name, why);
  m->m.p = p;
  return GEOREPORT_OK;
}

int georeport_set(georeport_mission *m, const char *name, const char *value) {
  api_begin(m);
  const void *reg;
  int st = api_param(m, name, &reg);
  if (st) return st;
  const registry_param *r = reg;
  double v;
  char why[400];
  if (!value || registry_parse(r, value, &v, why, sizeof why) != 0)
    return api_fail(m, GEOREPORT_EINVAL, "%s: %s", r->name,
                    value ? why : "no value");
  return store(m, r, v);
}

int georeport_set_value(georeport_mission *m, const char *name, double value) {
  api_begin(m);
  const void *reg;
  int st = api_param(m, name, &reg);
  if (st) return st;
  return store(m, reg, value);
}

int georeport_get(georeport_mission *m, const char *name, double *value) {
  api_begin(m);
  const void *reg;
  int st = api_param(m, name, &reg);
  if (!st) *value = registry_get(&m->m.p, reg);
  return st;
}

int georeport_format(georeport_mission *m, const char *name, char *buf,
                     size_t len) {
  api_begin(m);
  const void *reg;
  int st = api_param(m, name, &reg);
  if (!st) registry_format(reg, registry_get(&m->m.p, reg), buf, len);
  return st;
}
