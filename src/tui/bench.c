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
#include <time.h>

#include "app.h"
#include "model/cpu_clock.h"

#define BENCH_ROWS 40
#define BENCH_COLS 120
#define BENCH_FIELD_KEYS 12 /* per way of stepping; each waits for every quick look */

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

/* The loop's CPU time [ms]: what a keystroke costs on one core however
 * busy the machine is (the workers' own is in their results). */
static double loop_cpu_ms(void) { return 1e3 * cpu_clock_thread(); }

/* The field panel's budget (issue 11): CPU of one core from the key to
 * the numbers (the loop: state, the quick results, a frame), to the
 * selected formation's curves drawn (+ its quick look on the field
 * worker + a frame) and to every formation's resolution (+ every quick
 * look + the frame that shows the last; results that arrive apart get a
 * frame each, not counted); and of the last, the field worker's share
 * (its quick looks, remembered or not). */
#define FIELD_NUMBERS_MS 10.0
#define FIELD_PANEL_MS 30.0

/* limit 0: a figure without a target. */
static void target(FILE *out, const char *label, const char *what, double *ms, int n,
                   double limit) {
  qsort(ms, (size_t)n, sizeof *ms, cmp);
  int p95 = (int)(0.95 * (n - 1) + 0.5);
  fprintf(out, "tui: field panel, %-31s %-20s median %6.2f  p95 %6.2f  max %6.2f ms", label,
          what, ms[n / 2], ms[p95], ms[n - 1]);
  if (limit > 0.0)
    fprintf(out, "  (target %2.0f ms: %s)", limit, ms[n / 2] <= limit ? "met" : "NOT met");
  fputc('\n', out);
}

/* One way of stepping: nkeys keys on parameter name, each from idle
 * workers; dir > 0 steps up every time (new values: no result can be
 * remembered), dir == 0 back and forth. */
static void bench_field_keys(tui_app *a, const char *name, int dir, int nkeys,
                             const char *label, FILE *out) {
  double *ms[4];
  for (int k = 0; k < 4; k++) ms[k] = calloc((size_t)nkeys, sizeof(double));
  tui_state_find(a->st, name);
  for (int i = 0; i < nkeys && ms[0] && ms[1] && ms[2] && ms[3]; i++) {
    tui_field_wait(&a->field, -1, 60.0);
    tui_cache_wait_full(&a->cache, 10.0, tui_now);
    double c0 = loop_cpu_ms();
    tui_app_key(a, dir > 0 || i % 2 == 0 ? KEY_RIGHT : KEY_LEFT, NULL);
    draw_frame(a);
    double keyed = loop_cpu_ms() - c0;
    tui_field_wait(&a->field, a->st->frow, 60.0);
    c0 = loop_cpu_ms();
    draw_frame(a);
    double drawn = loop_cpu_ms() - c0;
    tui_field_wait(&a->field, -1, 60.0);
    c0 = loop_cpu_ms();
    draw_frame(a);
    double all = 0.0;
    for (int r = 0; r < a->field.nforms; r++) all += a->field.shown[r].cpu_ms;
    ms[0][i] = keyed;
    ms[1][i] = keyed + a->field.shown[a->st->frow].cpu_ms + drawn;
    ms[2][i] = keyed + all + (loop_cpu_ms() - c0);
    ms[3][i] = all;
  }
  if (ms[0] && ms[1] && ms[2] && ms[3]) {
    target(out, label, "key -> numbers:", ms[0], nkeys, FIELD_NUMBERS_MS);
    target(out, label, "key -> its curves:", ms[1], nkeys, FIELD_PANEL_MS);
    target(out, label, "key -> every res:", ms[2], nkeys, FIELD_NUMBERS_MS);
    /* of which the field worker's: every quick look, remembered or not */
    target(out, label, "of it, the worker:", ms[3], nkeys, 0.0);
  }
  for (int k = 0; k < 4; k++) free(ms[k]);
}

static void bench_field(tui_app *a, int nkeys, FILE *out) {
  a->st->field_view = 1;
  draw_frame(a);
  fprintf(out, "tui: field panel (%d formations, degree %d): CPU of one core, the loop's "
               "thread and the field worker's\n",
          a->field.nforms, TUI_FIELD_DEGREE);
  bench_field_keys(a, "a0", 1, nkeys, "a0 up (every quick look new)", out);
  bench_field_keys(a, "a0", 0, nkeys, "a0 back and forth (remembered)", out);
  bench_field_keys(a, "M", 1, nkeys, "M up (read by no quick look)", out);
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
