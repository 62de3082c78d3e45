/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The application: a UI state, a results cache over the compiled
 * formations, the theme, the batch job; app.c sets it up and restores
 * the terminal, loop.c runs the events. */
#ifndef GEOREPORT_TUI_APP_H
#define GEOREPORT_TUI_APP_H
#include "batch.h"
#include "cache.h"
#include "draw.h"
#include "field.h"
#include "tui/tui.h"
#include "state.h"
#include "themes.h"

#define TUI_MAX_PRESETS 32

typedef struct {
  tui_state *st;
  tui_cache cache;
  tui_field field;              /* the field panel's results (issue 11) */
  engine_formation *owned;      /* built-ins compiled here, or NULL */
  const engine_formation *forms;
  int nforms;
  mission m;                    /* formations list kept for saving  */
  tui_theme_list themes;
  int utf8, mono;
  tui_batch batch;
  char activity[300];
  const char *preset_names[TUI_MAX_PRESETS];
  const char *preset_help[TUI_MAX_PRESETS];
  int npresets;
  /* what the cache's spectrum was computed for */
  unsigned long spec_gen;
  int spec_row, spec_npts;
  double ylo, yhi;              /* the spectrum's held y range      */
  unsigned long status_seq;     /* the message timed from status_t  */
  char saved_theme[64];         /* settings.c: the theme last chosen */
  char baseline_text[TUI_BUF_LEN]; /* the baseline as typed after B  */
  double status_t;
  int field_row;                /* the row the field worker does first */
} tui_app;

/* Everything but the terminal; threaded = 0 for tests and no worker. */
int tui_app_init(tui_app *a, const tui_config *cfg, int threaded, char *err,
                 size_t errlen);
void tui_app_free(tui_app *a);
/* After a key: recompute what changed, for the current layout. */
void tui_app_refresh(tui_app *a, const tui_layout *lay);
/* Carries out st->request; returns 1 to quit. */
int tui_app_request(tui_app *a);
/* One key or mouse event through the state machine. */
void tui_app_key(tui_app *a, int key, const tui_layout *lay);
void tui_app_view(const tui_app *a, tui_view *v, int rows, int cols);
/* solve.c: solves the "PARAM: RESULT=VALUE" of the solve line and sets
 * PARAM, or keeps the line open with the problem. */
void tui_app_solve(tui_app *a);
/* baseline.c: makes st->buf (a formation id, a preset, a mission file)
 * the baseline, or keeps the line open with the problem. */
void tui_app_baseline(tui_app *a);
/* The field panel's baseline follows the table's (every kind of
 * tui_baseline_kind): bp, the parameters of a pinned or mission
 * baseline.  After every change of st's baseline. */
void tui_app_field_baseline(tui_app *a, const georeport_params *bp);
/* requests.c: a mission file whose formations must be known ones. */
int tui_app_load_mission(tui_app *a, const char *path, mission *m, char *err,
                         size_t errlen);
/* settings.c: $XDG_CONFIG_HOME/georeport (or ~/.config/georeport);
 * the persisted settings read into a (tui_settings_baseline applies the
 * baseline once results exist) and written atomically on quit. */
void tui_settings_load(tui_app *a);
void tui_settings_baseline(tui_app *a);
int tui_settings_save(const tui_app *a, char *err, size_t errlen);
/* Applies the current theme's colours (after initscr). */
void tui_app_colors(tui_app *a, const char *theme_name);

#endif
