/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The field worker's memory of quick looks (field.c): per formation the
 * last TUI_FIELD_MEMO results, keyed on the parameters its problem reads
 * (field_inputs: not M, G, disc_radius, fmin, fmax), bit for bit, and
 * on the quick look's whole input, the field problem (orbit, the
 * satellites' lags, links and combination, the noise PSD of every bin;
 * the settings and Love numbers are the view's, fixed).  A key on a
 * parameter no problem reads (M) then costs nothing, one that changes
 * parameters but not a formation's problem (mass_ratio for a formation
 * without different masses, ...) its problem only, and parameters seen
 * before (undo, back and forth, the pinned baseline) not even that.
 * Problems are built from each formation's noise per kind
 * (field_noise, the last TUI_FIELD_NOISES), so that a key on a noise
 * constant (a0, xT, xc) re-sums the PSD instead of evaluating the engine
 * at every bin.  Owned by one thread. */
#ifndef GEOREPORT_TUI_FIELD_MEMO_H
#define GEOREPORT_TUI_FIELD_MEMO_H
#include "field.h"

#define TUI_FIELD_MEMO 16  /* results kept per formation          */
#define TUI_FIELD_NOISES 2 /* noise per kind kept per formation: the
                              current parameters' and the baseline's */

typedef struct {
  unsigned long used;    /* least recently used goes first; 0: empty */
  georeport_params p;    /* the parameters last asked for            */
  field_problem key;     /* psd owned (NULL: found by p alone);
                            pl, pm, ps not kept                      */
  tui_field_curves c;
} tui_field_memo_entry;

typedef struct {
  unsigned long used;    /* 0: empty */
  field_noise nz;
} tui_field_memo_noise;

typedef struct tui_field_memo {
  tui_field_memo_entry e[RESULTS_MAX_FORMATIONS][TUI_FIELD_MEMO];
  tui_field_memo_noise noise[RESULTS_MAX_FORMATIONS][TUI_FIELD_NOISES];
  field_inputs in[RESULTS_MAX_FORMATIONS];
  int have_in[RESULTS_MAX_FORMATIONS];
  unsigned long clock;
} tui_field_memo;

/* The curves of formation row (f) at parameters p, or NULL. */
const tui_field_curves *tui_field_memo_params(tui_field_memo *m, int row,
                                              const engine_formation *f,
                                              const georeport_params *p);
/* Formation row's (f) problem at p with settings s, its PSD from the
 * noise per kind remembered (or evaluated and remembered).  Statuses as
 * field_problem_init. */
int tui_field_memo_build(tui_field_memo *m, int row, const engine_formation *f,
                         const georeport_params *p, const field_settings *s,
                         field_problem *pb);
/* The curves of formation row for problem pb (asked for at p), or NULL. */
const tui_field_curves *tui_field_memo_problem(tui_field_memo *m, int row,
                                               const field_problem *pb,
                                               const georeport_params *p);
/* Keeps c for pb at p in place of row's least recently used result; takes
 * pb's psd (NULL afterwards). */
void tui_field_memo_store(tui_field_memo *m, int row, field_problem *pb,
                          const georeport_params *p, const tui_field_curves *c);
void tui_field_memo_free(tui_field_memo *m);

#endif
