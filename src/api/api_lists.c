/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* What there is: parameters, formations, presets, sweep quantities. */
#include "config.h"

#include <stdlib.h>
#include <string.h>

#include "api_internal.h"
#include "config/registry.h"
#include "model/sweep.h"

int georeport_param_count(void) { return (int)registry_count(); }

int georeport_param_at(int i, georeport_param *out) {
  if (i < 0 || i >= georeport_param_count()) return GEOREPORT_ERANGE;
  const registry_param *r = registry_at((size_t)i);
  georeport_param g = {r->name, r->ascii, r->unit, r->group, r->help,
                       r->kind == PARAM_CHOICE, r->offset2 != REGISTRY_NO_OFFSET,
                       r->def, r->min, r->max, r->choices};
  *out = g;
  return GEOREPORT_OK;
}

static int nuser(const georeport_mission *m) { return m ? m->nuser : 0; }

int georeport_formation_count(const georeport_mission *m) {
  return nuser(m) + formation_builtin_count();
}

int georeport_formation_at(const georeport_mission *m, int i,
                           georeport_formation *out) {
  if (i < 0 || i >= georeport_formation_count(m)) return GEOREPORT_ERANGE;
  int user = i < nuser(m);
  const formation_def *d = user ? &m->user[i] : formation_builtin(i - nuser(m));
  georeport_formation g = {d->id,  d->symbol, d->name, d->tdi,
                           d->squeezed, d->nsats, user};
  *out = g;
  return GEOREPORT_OK;
}

int georeport_preset_count(void) { return (int)mission_preset_count(); }

int georeport_preset_at(int i, const char **name, const char **help) {
  if (i < 0 || i >= georeport_preset_count()) return GEOREPORT_ERANGE;
  *name = mission_preset_name((size_t)i);
  if (help) *help = mission_preset_help((size_t)i);
  return GEOREPORT_OK;
}

int georeport_quantity_count(void) { return QUANTITY_COUNT; }

int georeport_quantity_at(int i, const char **name, const char **unit) {
  if (i < 0 || i >= QUANTITY_COUNT) return GEOREPORT_ERANGE;
  *name = sweep_quantity_name(i);
  if (unit) *unit = sweep_quantity_unit(i);
  return GEOREPORT_OK;
}

const char *georeport_noise_name(int kind) { return engine_noise_name(kind); }

/* "O2, S2, T3, ..." with the user formations first. */
static void known_ids(const georeport_mission *m, char *buf, size_t len) {
  size_t used = 0;
  buf[0] = '\0';
  for (int i = 0; i < georeport_formation_count(m) && used < len; i++) {
    georeport_formation f;
    georeport_formation_at(m, i, &f);
    used += strlen(f.id) + 2;
    if (used < len) {
      if (i) strcat(buf, ", ");
      strcat(buf, f.id);
    }
  }
}

int api_compile(georeport_mission *m, const char *id, engine_formation *f) {
  formation_catalog c = {m->user, m->nuser};
  const formation_def *def = id ? formation_catalog_find(&c, id) : NULL;
  if (!def) {
    char known[512];
    known_ids(m, known, sizeof known);
    return api_fail(m, GEOREPORT_ENOTFOUND,
                    "unknown formation '%.40s' (known: %s)",
                    id ? id : "(null)", known);
  }
  char why[512];
  if (engine_compile(def, f, why, sizeof why) != 0)
    return api_fail(m, GEOREPORT_EINVAL, "%s", why);
  return GEOREPORT_OK;
}

int api_compile_new(georeport_mission *m, const char *id,
                    engine_formation **out) {
  *out = calloc(1, sizeof **out);
  if (!*out) return api_fail(m, GEOREPORT_ENOMEM, "out of memory");
  int st = api_compile(m, id, *out);
  if (st) {
    free(*out);
    *out = NULL;
  }
  return st;
}

void api_formation_free(engine_formation *f) {
  if (!f) return;
  engine_formation_free(f);
  free(f);
}
