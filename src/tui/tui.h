/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The interactive terminal view (issue 4): what the command line hands
 * it and the benchmark of its input path. */
#ifndef GEOREPORT_TUI_H
#define GEOREPORT_TUI_H
#include <stdio.h>

#include "model/engine.h"
#include "config/mission.h"

/* The degree of the field panel's quick-look errors (issue 11). */
#define TUI_FIELD_DEGREE 60

typedef struct {
  mission m;                     /* the mission to open                */
  const engine_formation *forms; /* compiled; NULL, 0: every built-in  */
  int nforms;
  const char *path;              /* its file (title, save default)     */
  const char *theme;             /* --theme NAME or FILE, or NULL      */
  int no_color;                  /* --no-color                         */
  const double *love;            /* k'_l, l = 0..TUI_FIELD_DEGREE, or
                                    NULL: the field panel says so      */
} tui_config;

/* 0 when the terminal (TERM, terminfo) can show the view; otherwise -1
 * and why not in why ("TERM is not set", "terminal 'dumb' cannot move
 * the cursor").  Starts nothing: the caller decides what to do instead. */
int tui_terminal_check(char *why, size_t len);

/* Runs the view on the terminal until the user quits.  Returns the exit
 * status: 0, 1 on a failure, 128 + signal after SIGINT or SIGTERM. */
int tui_run(const tui_config *cfg);

/* Headless benchmark: nkeys steps of a0 through the state machine, the
 * results cache and a full draw into a curses screen on /dev/null.
 * Prints keystroke-to-recomputed latencies (median, p95, ms) to out;
 * returns 0 or 1 if curses could not start. */
int tui_bench(const tui_config *cfg, int nkeys, FILE *out);

#endif
