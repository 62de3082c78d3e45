/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Drawing: reads a UI state and a results cache, writes stdscr.  Nothing
 * here changes either (the scroll position is fitted by the loop before
 * a frame, tui_state_fit). */
#ifndef GEOREPORT_TUI_DRAW_H
#define GEOREPORT_TUI_DRAW_H
#include "cache.h"
#include "canvas.h"
#include "field.h"
#include "layout.h"
#include "state.h"

#define TUI_HIGHLIGHT_S 1.5 /* how long a changed number stays lit */
#define TUI_STATUS_S 8.0    /* how long a status message stays     */

typedef struct {
  const tui_state *st;
  const tui_cache *c;
  const tui_field *field; /* the field panel's results (issue 11) */
  tui_layout lay;
  int utf8;              /* braille plots                       */
  double now;            /* for the change highlights           */
  const char *theme;     /* name shown in the title             */
  const char *activity;  /* the batch job's line, or NULL       */
  const char *const *presets; /* names and help of the presets */
  const char *const *preset_help;
  int npresets;
  double ylo, yhi;       /* the spectrum's held y range [log10]  */
  int status_expired;    /* the message is older than TUI_STATUS_S */
} tui_view;

/* The y range of the spectrum [log10 decades]: the curves' own range,
 * unless the held one (hi > lo) still contains every curve, so that the
 * axis does not jump on every key (draw_plot.c).  0, or -1: no data. */
int tui_plot_hold(const tui_spectrum *s, double *lo, double *hi);

void tui_draw(const tui_view *v);

/* Panel painters (draw_*.c). */
void tui_draw_params(const tui_view *v);
void tui_draw_results(const tui_view *v);
void tui_draw_headline(const tui_view *v);
void tui_draw_spectrum(const tui_view *v);
void tui_draw_budget(const tui_view *v);
void tui_draw_dialog(const tui_view *v);
/* The field panel in the spectrum's place, and the results table's
 * field columns (draw_field.c): the header at x of line y, the cells of
 * formation row i; as many columns as fit before the table's end (the
 * resolution first), their width returned. */
void tui_draw_field(const tui_view *v);
int tui_draw_field_header(const tui_view *v, int y, int x);
int tui_draw_field_cells(const tui_view *v, int y, int x, int i);
/* The spectrum's painters, shared with the field panel (draw_plot.c):
 * a canvas at (y0, x0), and decade labels 1eN left of a plot of ph rows
 * under r's first line spanning lo..hi decades. */
void tui_plot_paint(const tui_view *v, const tui_canvas *cv, int y0, int x0);
void tui_plot_y_axis(const tui_rect *r, int ph, double lo, double hi);

/* Shared helpers (draw.c). */
void tui_put(int y, int x, int w, int attr, const char *text);
void tui_putf(int y, int x, int w, int attr, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));
void tui_fill(const tui_rect *r);
/* "%.2e" or "-"; with a baseline "x0.123" (ratio). */
void tui_format_value(double v, double base, int ratio, char *buf, size_t len);
int tui_lit(const tui_view *v, int slot);
/* Visible formation rows in display order. */
int tui_visible_rows(const tui_state *st, int *rows);
/* First visible row of a results table that shows `shown` rows: the
 * table scrolls to keep the selected formation in view. */
int tui_table_first(const tui_state *st, int shown);

#endif
