/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* tui_bench (tui/tui.h): the input path measured without a
 * terminal.  Each keystroke goes through the state machine, the quick
 * recomputation, the spectrum and a full frame into a curses screen on
 * /dev/null; then the worker's optima are awaited for the second figure. */
#include "config.h"

#include <curses.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app.h"

#define BENCH_ROWS 40
#define BENCH_COLS 120
#define BENCH_FIELD_KEYS 20 /* each waits for every formation's quick look */

static int cmp(const void *x, const void *y) {
  double a = *(const double *)x, b = *(const double *)y;
  return (a > b) - (a < b);
}

static void stats(FILE *out, const char *what, double *ms, int n) {
  qsort(ms, (size_t)n, sizeof *ms, cmp);
  int p95 = (int)(0.95 * (n - 1) + 0.5);
  fprintf(out, "tui: %-44s median %6.2f ms  p95 %6.2f ms  max %6.2f ms\n", what,
          ms[n / 2], ms[p95], ms[n - 1]);
}

static void draw_frame(tui_app *a) {
  tui_view v;
  tui_app_view(a, &v, BENCH_ROWS, BENCH_COLS);
  tui_app_refresh(a, &v.lay);
  tui_draw(&v);
  wnoutrefresh(stdscr);
  doupdate();
}

/* The field panel shown (issue 11): keystroke to the numbers and a frame,
 * to the selected formation's quick-look curves drawn, and to every
 * formation's resolution; each key starts with every worker idle. */
static void bench_field(tui_app *a, int nkeys, FILE *out) {
  double *ms[4];
  for (int k = 0; k < 4; k++) ms[k] = calloc((size_t)nkeys, sizeof(double));
  a->st->field_view = 1;
  draw_frame(a);
  for (int i = 0; i < nkeys && ms[0] && ms[1] && ms[2] && ms[3]; i++) {
    tui_field_wait(&a->field, -1, 60.0);
    tui_cache_wait_full(&a->cache, 10.0, tui_now);
    double t0 = tui_now();
    tui_app_key(a, i % 2 ? KEY_LEFT : KEY_RIGHT, NULL);
    draw_frame(a);
    ms[0][i] = 1e3 * (tui_now() - t0);
    tui_field_wait(&a->field, a->st->frow, 60.0);
    draw_frame(a);
    ms[1][i] = 1e3 * (tui_now() - t0);
    ms[3][i] = a->field.shown[a->st->frow].cpu_ms;
    tui_field_wait(&a->field, -1, 60.0);
    draw_frame(a);
    ms[2][i] = 1e3 * (tui_now() - t0);
  }
  if (ms[0] && ms[1] && ms[2] && ms[3]) {
    stats(out, "field panel: keystroke -> numbers, frame:", ms[0], nkeys);
    stats(out, "field panel: keystroke -> its curves drawn:", ms[1], nkeys);
    stats(out, "field panel: keystroke -> every resolution:", ms[2], nkeys);
    stats(out, "field panel: its quick look, CPU of one core:", ms[3], nkeys);
  }
  for (int k = 0; k < 4; k++) free(ms[k]);
  a->st->field_view = 0;
}

int tui_bench(const tui_config *cfg, int nkeys, FILE *out) {
  static tui_app app;
  char err[512];
  FILE *devnull_out = fopen("/dev/null", "w"), *devnull_in = fopen("/dev/null", "r");
  SCREEN *scr = devnull_out && devnull_in ? newterm("xterm-256color", devnull_out, devnull_in)
                                          : NULL;
  if (!scr) {
    fprintf(stderr, "georeport: tui bench: cannot start curses\n");
    if (devnull_out) fclose(devnull_out);
    if (devnull_in) fclose(devnull_in);
    return 1;
  }
  resize_term(BENCH_ROWS, BENCH_COLS);
  if (nkeys < 2) nkeys = 2;
  double *quick = calloc((size_t)nkeys, sizeof *quick);
  double *full = calloc((size_t)nkeys, sizeof *full);
  int status = 1;
  if (quick && full && tui_app_init(&app, cfg, 1, err, sizeof err) == 0) {
    app.utf8 = 1;
    tui_app_colors(&app, NULL);
    tui_state_find(app.st, "a0");
    draw_frame(&app);
    tui_cache_wait_full(&app.cache, 10.0, tui_now);
    for (int i = 0; i < nkeys; i++) {
      double t0 = tui_now();
      tui_app_key(&app, i % 2 ? KEY_LEFT : KEY_RIGHT, NULL);
      draw_frame(&app);
      quick[i] = 1e3 * (tui_now() - t0);
      tui_cache_wait_full(&app.cache, 10.0, tui_now);
      draw_frame(&app);
      full[i] = 1e3 * (tui_now() - t0);
    }
    stats(out, "keystroke -> MDM, SNR, spectrum, frame:", quick, nkeys);
    stats(out, "keystroke -> optima and requirements too:", full, nkeys);
    bench_field(&app, nkeys < BENCH_FIELD_KEYS ? nkeys : BENCH_FIELD_KEYS, out);
    tui_app_free(&app);
    status = 0;
  } else {
    fprintf(stderr, "georeport: tui bench: %s\n", quick && full ? err : "out of memory");
  }
  free(quick);
  free(full);
  endwin();
  delscreen(scr);
  fclose(devnull_out);
  fclose(devnull_in);
  return status;
}
