/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The requests a key leaves for the application (state.h): save, load,
 * presets, the batch report, themes, quit.  Failures go to the status
 * line; the mission being edited is kept. */
#include "config.h"

#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "app.h"

/* Another file than the mission's own that exists is saved into only
 * after a y: mission_save updates a mission file in place (its comments
 * and layout stay, the values become ours) and writes anything else
 * afresh. */
static int ask_overwrite(tui_state *st) {
  if (st->confirmed || strcmp(st->req_path, st->path) == 0 ||
      access(st->req_path, F_OK) != 0)
    return 0;
  char what[TUI_MSG_LEN];
  snprintf(what, sizeof what, "%.120s exists: save into it (a mission file keeps its comments)? (y/n)",
           st->req_path);
  tui_state_confirm(st, TUI_REQ_SAVE, what);
  return 1;
}

static void save(tui_app *a) {
  tui_state *st = a->st;
  char err[512];
  mission m = a->m;
  if (ask_overwrite(st)) return;
  st->confirmed = 0;
  m.p = st->p;
  if (mission_save(st->req_path, &m, err, sizeof err) != 0)
    tui_state_message(st, 1, "save failed: %s", err);
  else
    tui_state_saved(st, st->req_path);
}

/* A loaded mission's `formations` list shows those rows and hides the
 * others; the formations themselves stay the ones compiled at start. */
static int listed(const mission *m, const char *id) {
  for (int k = 0; k < m->nformations; k++)
    if (strcmp(id, m->formations[k]) == 0) return 1;
  return 0;
}

static void show_listed(tui_app *a, const mission *m) {
  int n = a->nforms < RESULTS_MAX_FORMATIONS ? a->nforms : RESULTS_MAX_FORMATIONS;
  int any = 0;
  for (int i = 0; i < n; i++) any |= listed(m, a->forms[i].def.id);
  if (!any) return; /* none of ours: hiding every row would help nobody */
  for (int i = 0; i < n; i++) a->st->hidden[i] = !listed(m, a->forms[i].def.id);
  /* the spectrum and budget show the selected row: never a hidden one */
  if (a->st->hidden[a->st->frow]) tui_state_move_formation(a->st, 1);
}

/* A formation of the file's list exists: built in, or one of ours (a
 * --formation-file one). */
static int known_formation(const char *id, const void *ctx) {
  const tui_app *a = ctx;
  for (int i = 0; i < a->nforms; i++)
    if (strcmp(a->forms[i].def.id, id) == 0) return 1;
  return formation_builtin_find(id) != NULL;
}

int tui_app_load_mission(tui_app *a, const char *path, mission *m, char *err,
                         size_t errlen) {
  mission_defaults(m);
  return mission_load_known(path, m, known_formation, a, err, errlen);
}

static void load(tui_app *a) {
  tui_state *st = a->st;
  char err[512];
  static mission m; /* kept off the stack */
  if (tui_app_load_mission(a, st->req_path, &m, err, sizeof err) != 0) {
    tui_state_message(st, 1, "mission kept: %s", err);
    return;
  }
  tui_state_loaded(st, &m.p, st->req_path, st->req_path);
  show_listed(a, &m);
}

static void preset(tui_app *a) {
  tui_state *st = a->st;
  char err[512];
  static mission m;
  if (st->req_index < 0 || st->req_index >= a->npresets) return;
  const char *name = a->preset_names[st->req_index];
  mission_defaults(&m);
  if (mission_load_preset(name, &m, err, sizeof err) != 0) {
    tui_state_message(st, 1, "mission kept: %s", err);
    return;
  }
  char what[128];
  snprintf(what, sizeof what, "preset %s", name);
  tui_state_loaded(st, &m.p, "", what);
}

static void batch(tui_app *a) {
  char err[512];
  mission m = a->m;
  m.p = a->st->p;
  if (tui_batch_start(&a->batch, &m, err, sizeof err) != 0)
    tui_state_message(a->st, 1, "%s", err);
  else
    tui_state_message(a->st, 0, "batch report of the mission started: %s/", a->batch.dir);
}

static void theme_next(tui_app *a) {
  if (a->themes.n < 2) {
    tui_state_message(a->st, 1, "no other theme installed");
    return;
  }
  a->themes.current = (a->themes.current + 1) % a->themes.n;
  const char *name = a->themes.names[a->themes.current];
  tui_state_message(a->st, 0, "theme %s", name);
  tui_app_colors(a, name);
}

int tui_app_request(tui_app *a) {
  tui_request r = a->st->request;
  a->st->request = TUI_REQ_NONE;
  switch (r) {
  case TUI_REQ_SAVE: save(a); break;
  case TUI_REQ_LOAD: load(a); break;
  case TUI_REQ_PRESET: preset(a); break;
  case TUI_REQ_BATCH: batch(a); break;
  case TUI_REQ_THEME: theme_next(a); break;
  case TUI_REQ_SOLVE: tui_app_solve(a); break;
  case TUI_REQ_BASELINE: tui_app_baseline(a); break;
  case TUI_REQ_QUIT: return 1;
  case TUI_REQ_NONE: break;
  }
  return 0;
}
