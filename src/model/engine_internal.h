/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Shared between the two halves of the formation engine. */
#ifndef GEOREPORT_ENGINE_INTERNAL_H
#define GEOREPORT_ENGINE_INTERNAL_H
#include "model/engine.h"

/* At most one source per laser, per measurement and kind, per satellite. */
#define ENGINE_MAX_SOURCES \
  (2 * FORMATION_MAX_SATS + 3 * FORMATION_MAX_MEAS + 1)

/* meas_ng values besides a program index. */
#define ENGINE_NG_NONE (-1)
#define ENGINE_NG_ARM (-2)

/* The stationary drag is removed by every combination built for it; where
 * it is not, it enters at the level NGfreqspec gives for 200 km. */
#define GR_NG_STAT_DISTANCE 200.0e3

/* Spectral shape of a source (engine_source.shape). */
enum {
  ENGINE_SHAPE_LASER,     /* spectra_laser_raw                     */
  ENGINE_SHAPE_QN,        /* spectra_qn(level = delta_QN)          */
  ENGINE_SHAPE_AN_LINK,   /* level * spectra_an                    */
  ENGINE_SHAPE_AN_SAT,    /* spectra_an_single                     */
  ENGINE_SHAPE_NG_STAT,   /* stationary drag, NGfreqspec at 200 km */
  ENGINE_SHAPE_NG_RES,    /* spectra_ng(level = distance)          */
  ENGINE_SHAPES
};

/* Expression symbols: every registry parameter, then these. */
enum {
  SYM_C, SYM_T12, SYM_T23, SYM_T13, SYM_S12, SYM_S23, SYM_S13,
  SYM_D1, SYM_D2, SYM_D3, SYM_DERIVED_COUNT
};

int engine_symbol_index(const char *name, void *ctx);
/* Fills the symbol table; light, transit and drift scale the T, S and D
 * symbols (0 removes a part, 2 doubles the light times). */
void engine_symbol_values(const georeport_params *p, double light,
                          double transit, double drift, double *out);
int engine_symbol_count(void);

/* The order engine_bind sorted each term list in, kept by a caller that
 * binds one formation many times (a search over L): when the previous
 * order still sorts the new delays (checked term by term, ties by
 * position as the stable sort leaves them) the bind reuses it instead of
 * sorting again.  Zero-initialise; engine_sort_order_free releases it. */
typedef struct {
  int *idx; /* per list: its length, then its order */
  int n, cap;
} engine_sort_order;

int engine_bind_ordered(const engine_formation *f, const georeport_params *p,
                        engine_sort_order *order, engine_bound *out);
void engine_sort_order_free(engine_sort_order *order);

#endif
