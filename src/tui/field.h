/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The field results of the interactive view (issue 11): the quick-look
 * degree errors (field_quick_run) of every formation at the UI's
 * parameters, computed by a worker thread of their own that always works
 * on the newest parameters, the selected formation first, remembers what
 * it computed (field_memo.h) and wakes the loop through the results
 * cache's pipe.  Also the baseline's curves (every kind of the table's
 * baseline: parameters pinned by b, another mission, another formation)
 * and Kaula's rule.  Drawing code only reads a tui_field. */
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
  double cpu_ms;             /* the worker's CPU time it took (a result
                                remembered: the time to find it)        */
} tui_field_curves;

struct tui_field_memo;

/* What the baseline curve of a row is. */
typedef enum {
  TUI_FIELD_BASE_NONE = 0,
  TUI_FIELD_BASE_PARAMS,     /* at other parameters (b, B mission)       */
  TUI_FIELD_BASE_FORMATION   /* another formation at the current ones    */
} tui_field_base_kind;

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
  int order[RESULTS_MAX_FORMATIONS]; /* rows as the worker takes them  */
  int norder;
  int base_kind;             /* tui_field_base_kind                      */
  int base_row;              /* the formation every row is compared with,
                                -1: each row with itself                */
  char base_name[64];        /* the legend's name of the baseline       */
  georeport_params base_p;   /* PARAMS: the baseline's parameters       */
  unsigned long base_gen;    /* generation of base_p (its own count)    */
  tui_field_curves base_shown[RESULTS_MAX_FORMATIONS]; /* at base_p     */
  /* shared with the worker, under lock */
  pthread_t thread;
  int started;
  pthread_mutex_t lock;
  pthread_cond_t wake;
  int stop;
  georeport_params want;
  unsigned long want_gen;
  int want_first;            /* the selected row: computed first        */
  int want_order[RESULTS_MAX_FORMATIONS]; /* then these, in this order */
  int want_norder;
  tui_field_curves done[RESULTS_MAX_FORMATIONS];
  georeport_params bwant;    /* the baseline's parameters, rows bwant_row */
  unsigned long bwant_gen;   /* TUI_NO_GEN: none                        */
  int bwant_row;
  tui_field_curves bdone[RESULTS_MAX_FORMATIONS];
  int wake_fd;               /* the loop's pipe (write end), or -1      */
  struct tui_field_memo *memo; /* the worker's (field_memo.h)           */
  struct field_quick_ws *ws; /* the worker's quick-look workspace       */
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
/* The order of the rows after the selected one: those on screen first
 * (rows in the table's order, n of them); the rest after them. */
void tui_field_order(tui_field *fd, const int *rows, int n);
/* Takes what the worker finished; returns 1 if shown changed. */
int tui_field_collect(tui_field *fd);
/* The curves of the newest parameters are in: formation row's, or
 * (row < 0) every formation's and the baseline's. */
int tui_field_fresh(const tui_field *fd, int row);
/* The baseline curves: none (kind NONE), formation row at the
 * parameters bp (PARAMS: pinned by b, another mission; row -1: each row
 * the same formation), or formation row at the current parameters
 * (FORMATION, bp unused).  name labels the curve.  Asks the worker for
 * what it lacks; the same baseline again changes nothing. */
void tui_field_baseline(tui_field *fd, int kind, const georeport_params *bp, int row,
                        const char *name);
/* Row's baseline curves, NULL without a baseline. */
const tui_field_curves *tui_field_baseline_of(const tui_field *fd, int row);
/* Waits until tui_field_fresh(fd, row) (benchmarks, tests); 0 or -1 on
 * timeout. */
int tui_field_wait(tui_field *fd, int row, double timeout_s);

/* The panel's quantities: name, symbol of the axis, unit. */
const char *tui_field_quantity_name(int q);
const char *tui_field_quantity_axis(int q);
const char *tui_field_quantity_unit(int q);

#endif
