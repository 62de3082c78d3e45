/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The results cache: what the model computed for the UI state's
 * parameters.  The cheap parts (MDM, SNR, noise budget, headline figures,
 * the spectrum of the shown formation) are computed on the input path;
 * the optima and QN requirements by a worker thread that always works on
 * the newest parameters and wakes the loop through a pipe.  Drawing code
 * only reads a cache. */
#ifndef GEOREPORT_TUI_CACHE_H
#define GEOREPORT_TUI_CACHE_H
#include <pthread.h>

#include "model/engine.h"
#include "model/results.h"

#define TUI_SPEC_MAX 1024
#define TUI_CURVES (2 + NOISE_COUNT) /* signal, noises, total */

/* Samples of one formation's spectrum: signal |a| and noise ASDs. */
typedef struct {
  int n;
  char id[FORMATION_ID_LEN];
  double fmin, fmax;
  double f[TUI_SPEC_MAX];
  double v[TUI_CURVES][TUI_SPEC_MAX]; /* 0 signal, 1.. noise kinds, last total */
  int status;
} tui_spectrum;

/* No generation yet (the UI's generations start at 0). */
#define TUI_NO_GEN ((unsigned long)-1)

/* Highlight slots: per row MDM, SNR, optimum L, MDM at optimum, and the
 * headline figures after the rows. */
#define TUI_HL_ROW 4
#define TUI_HL_HEAD 6
#define TUI_HL_SLOTS (RESULTS_MAX_FORMATIONS * TUI_HL_ROW + TUI_HL_HEAD)

typedef struct {
  /* set at init, read-only afterwards */
  const engine_formation *forms;
  int nforms;
  /* owned by the loop's thread */
  georeport_params p;
  unsigned long gen;          /* generation of p                         */
  results_set quick;          /* of p, without optima and requirements   */
  int quick_status;
  results_set shown;          /* quick + the newest full parts           */
  unsigned long full_gen;     /* generation the full parts in shown are of */
  tui_spectrum spec;
  double hl_value[TUI_HL_SLOTS];
  double hl_time[TUI_HL_SLOTS];
  double quick_ms, full_ms;   /* time of the last computations           */
  /* shared with the worker, under lock */
  pthread_t thread;
  int started;
  pthread_mutex_t lock;
  pthread_cond_t wake;
  int stop;
  georeport_params want;      /* parameters the worker should do         */
  unsigned long want_gen;
  results_set want_rows;      /* quick of want, when want_rows_ok        */
  int want_rows_ok;
  results_set done;           /* the worker's newest result              */
  results_memo *memo;         /* the worker's, from search to search
                                 (NULL: none)                            */
  unsigned long done_gen;
  double done_ms;
  int pipe_fd[2];             /* worker -> loop: "a result is ready"     */
} tui_cache;

/* forms must outlive the cache.  threaded = 0 computes the full parts
 * synchronously (tests). */
int tui_cache_init(tui_cache *c, const engine_formation *forms, int nforms,
                   int threaded);
void tui_cache_free(tui_cache *c);
/* New parameters: the quick parts now, the full ones handed to the worker.
 * now is the clock (s) for the change highlights. */
void tui_cache_update(tui_cache *c, const georeport_params *p,
                      unsigned long gen, double now);
/* The spectrum of formation row with npts points (clamped). */
void tui_cache_spectrum(tui_cache *c, int row, int npts);
/* Takes a finished worker result if there is one; returns 1 if shown
 * changed.  Call when the pipe is readable (or on every loop turn). */
int tui_cache_collect(tui_cache *c, double now);
/* The fd to poll for worker results (-1 without a worker). */
int tui_cache_fd(const tui_cache *c);
/* Waits until the optima of the current generation are in (benchmarks,
 * tests); returns 0 or -1 on timeout. */
int tui_cache_wait_full(tui_cache *c, double timeout_s, double (*clock)(void));
int tui_cache_fresh(const tui_cache *c);
/* The monotonic clock in seconds. */
double tui_now(void);

#endif
