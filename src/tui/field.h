/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The field results of the interactive view (issue 11): the quick-look
 * degree errors (field_quick_run) of every formation at the UI's
 * parameters, computed by a worker thread of their own that always works
 * on the newest parameters, the selected formation first, and wakes the
 * loop through the results cache's pipe.  Also the pinned baseline's
 * curves and Kaula's rule.  Drawing code only reads a tui_field. */
#ifndef GEOREPORT_TUI_FIELD_H
#define GEOREPORT_TUI_FIELD_H
#include <pthread.h>

#include "model/engine.h"
#include "field/field.h"
#include "model/results.h"
#include "tui/tui.h"

#define TUI_FIELD_NL (TUI_FIELD_DEGREE - 1) /* degrees 2..N */

/* What the panel shows: a kind, per degree or cumulative. */
typedef enum { TUI_FK_RMS = 0, TUI_FK_GEOID, TUI_FK_EWH, TUI_FK_COUNT } tui_field_kind;
#define TUI_FQ_COUNT (2 * TUI_FK_COUNT) /* quantity q = 2 kind + cumulative */

/* Not computed yet (a status no GSL call returns). */
#define TUI_FIELD_PENDING (-1000)

/* One formation's curves, index l - 2. */
typedef struct {
  unsigned long gen;         /* of the parameters they belong to        */
  int status;                /* GSL status, or TUI_FIELD_PENDING        */
  double resolution_km;      /* NAN: the threshold is not reached by N  */
  double v[TUI_FQ_COUNT][TUI_FIELD_NL];
  double cpu_ms;             /* the worker's CPU time it took           */
} tui_field_curves;

typedef struct {
  /* set at init, read-only afterwards */
  const engine_formation *forms;
  int nforms;
  field_settings s;
  double threshold;          /* of the resolution: cumulative EWH [m]   */
  double love[TUI_FIELD_DEGREE + 1];
  int have_love;
  tui_field_curves kaula;    /* Kaula's rule, 1e-5 / l^2                */
  /* owned by the loop's thread */
  unsigned long gen;         /* newest parameters asked for             */
  tui_field_curves shown[RESULTS_MAX_FORMATIONS];
  int baseline_on;
  unsigned long baseline_gen; /* the curves to pin when they arrive     */
  tui_field_curves baseline[RESULTS_MAX_FORMATIONS];
  /* shared with the worker, under lock */
  pthread_t thread;
  int started;
  pthread_mutex_t lock;
  pthread_cond_t wake;
  int stop;
  georeport_params want;
  unsigned long want_gen;
  int want_first;            /* the selected row: computed first        */
  tui_field_curves done[RESULTS_MAX_FORMATIONS];
  int wake_fd;               /* the loop's pipe (write end), or -1      */
} tui_field;

/* love: k'_l for l = 0..TUI_FIELD_DEGREE, or NULL (the curves then fail
 * with GSL_EFAILED and say why).  threaded = 0 computes synchronously
 * (tests); wake_fd is written one byte per finished formation. */
int tui_field_init(tui_field *fd, const engine_formation *forms, int nforms,
                   const double *love, int threaded, int wake_fd);
void tui_field_free(tui_field *fd);
/* New parameters (generation gen) or a new selected row. */
void tui_field_request(tui_field *fd, const georeport_params *p, unsigned long gen,
                       int first);
/* Takes what the worker finished; returns 1 if shown changed. */
int tui_field_collect(tui_field *fd);
/* The curves of the newest parameters are in: formation row's, or
 * (row < 0) every formation's. */
int tui_field_fresh(const tui_field *fd, int row);
/* Pins (on) the curves of generation gen as the baseline, or unpins. */
void tui_field_pin(tui_field *fd, int on, unsigned long gen);
/* Waits until tui_field_fresh(fd, row) (benchmarks, tests); 0 or -1 on
 * timeout. */
int tui_field_wait(tui_field *fd, int row, double timeout_s);

/* The panel's quantities: name, symbol of the axis, unit. */
const char *tui_field_quantity_name(int q);
const char *tui_field_quantity_axis(int q);
const char *tui_field_quantity_unit(int q);

#endif
