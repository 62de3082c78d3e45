/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Optima a formation has had searched, kept with the compiled formation
 * (engine_formation.optima): a report asks for the same optimum more than
 * once (MDM_sat_height's mdm_opt and l_opt panels sweep the same points),
 * and each search costs a few hundred MDMs. */
#ifndef GEOREPORT_OPTIMUM_CACHE_H
#define GEOREPORT_OPTIMUM_CACHE_H
#include "model/analysis.h"

struct optimum_cache *optimum_cache_new(void); /* NULL: no memory, no cache */
void optimum_cache_free(struct optimum_cache *c);

/* 1 with *o and *status as found when the same search (every parameter
 * bit for bit, the same range) was stored, else 0.  c may be NULL. */
int optimum_cache_find(struct optimum_cache *c, const georeport_params *p,
                       double lo, double hi, analysis_optimum *o, int *status);
/* Stores a search's outcome while there is room (OPTIMUM_CACHE_MAX). */
void optimum_cache_add(struct optimum_cache *c, const georeport_params *p,
                       double lo, double hi, const analysis_optimum *o,
                       int status);

#endif
