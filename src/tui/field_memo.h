/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The field worker's memory of quick looks (field.c): per formation the
 * last TUI_FIELD_MEMO results, keyed on the quick look's whole input,
 * the field problem (orbit, the satellites' lags, links and combination,
 * the noise PSD of every bin; the settings and Love numbers are the
 * view's, fixed).  A key that changes no input of a formation's quick
 * look (M, disc_radius, fmin, mass_ratio for a formation without
 * different masses, ...) then costs that formation its problem only, and
 * parameters seen before (undo, back and forth, the pinned baseline) not
 * even that.  Owned by one thread. */
#ifndef GEOREPORT_TUI_FIELD_MEMO_H
#define GEOREPORT_TUI_FIELD_MEMO_H
#include "field.h"

#define TUI_FIELD_MEMO 16 /* results kept per formation */

typedef struct {
  unsigned long used;    /* least recently used goes first; 0: empty */
  georeport_params p;    /* the parameters last asked for            */
  field_problem key;     /* psd owned (NULL: found by p alone);
                            pl, pm, ps not kept                      */
  tui_field_curves c;
} tui_field_memo_entry;

typedef struct tui_field_memo {
  tui_field_memo_entry e[RESULTS_MAX_FORMATIONS][TUI_FIELD_MEMO];
  unsigned long clock;
} tui_field_memo;

/* The curves of formation row at parameters p, or NULL. */
const tui_field_curves *tui_field_memo_params(tui_field_memo *m, int row,
                                              const georeport_params *p);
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
