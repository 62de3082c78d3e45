/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The names formation expressions may use: every registry parameter plus
 * the light, transit and drift times derived from them. */
#include <string.h>

#include "engine_internal.h"
#include "model/constants.h"
#include "config/registry.h"

static const char *const derived_names[SYM_DERIVED_COUNT] = {
    "c", "T12", "T23", "T13", "S12", "S23", "S13", "D1", "D2", "D3"};

int engine_symbol_count(void) {
  return (int)registry_count() + SYM_DERIVED_COUNT;
}

int engine_symbol_index(const char *name, void *ctx) {
  (void)ctx;
  int nreg = (int)registry_count();
  for (int i = 0; i < SYM_DERIVED_COUNT; i++)
    if (strcmp(name, derived_names[i]) == 0) return nreg + i;
  for (int i = 0; i < nreg; i++) {
    const registry_param *r = registry_at((size_t)i);
    if (r->kind == PARAM_REAL && strcmp(r->name, name) == 0) return i;
  }
  return -1;
}

void engine_symbol_values(const georeport_params *p, double light,
                          double transit, double drift, double *out) {
  int nreg = (int)registry_count();
  for (int i = 0; i < nreg; i++)
    out[i] = registry_get(p, registry_at((size_t)i));
  double *d = out + nreg;
  double vd = p->drift_delay == DRIFT_DELAY_C ? GR_C_LIGHT : p->v0;
  d[SYM_C] = GR_C_LIGHT;
  d[SYM_T12] = light * p->L12 / GR_C_LIGHT;
  d[SYM_T23] = light * p->L23 / GR_C_LIGHT;
  d[SYM_T13] = light * (p->L12 + p->L23) / GR_C_LIGHT;
  d[SYM_S12] = transit * p->L12 / p->v0;
  d[SYM_S23] = transit * p->L23 / p->v0;
  d[SYM_S13] = transit * (p->L12 + p->L23) / p->v0;
  d[SYM_D1] = drift * p->drift1 / vd;
  d[SYM_D2] = drift * p->drift2 / vd;
  d[SYM_D3] = drift * p->drift3 / vd;
}
