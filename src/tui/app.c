/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Set-up of the application (app.h): formations, cache, presets, and
 * the parts of the event handling that do not need a terminal. */
#include "config.h"

#include "app.h"

#include <curses.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "config/registry.h"
#include "keys.h"

static int compile_builtins(tui_app *a, char *err, size_t errlen) {
  int n = formation_builtin_count();
  char msg[256];
  a->owned = calloc((size_t)n, sizeof *a->owned);
  if (!a->owned) {
    snprintf(err, errlen, "out of memory");
    return -1;
  }
  for (int i = 0; i < n; i++)
    if (engine_compile(formation_builtin(i), &a->owned[i], msg, sizeof msg) != 0) {
      snprintf(err, errlen, "formation %s: %s", formation_builtin(i)->id, msg);
      for (int j = 0; j < i; j++) engine_formation_free(&a->owned[j]);
      free(a->owned);
      a->owned = NULL;
      return -1;
    }
  a->forms = a->owned;
  a->nforms = n;
  return 0;
}

int tui_app_init(tui_app *a, const tui_config *cfg, int threaded, char *err,
                 size_t errlen) {
  memset(a, 0, sizeof *a);
  a->m = cfg->m;
  if (cfg->forms && cfg->nforms) {
    a->forms = cfg->forms;
    a->nforms = cfg->nforms;
  } else if (compile_builtins(a, err, errlen) != 0) {
    return -1;
  }
  if (a->nforms > RESULTS_MAX_FORMATIONS) a->nforms = RESULTS_MAX_FORMATIONS;
  a->st = malloc(sizeof *a->st);
  if (!a->st) {
    snprintf(err, errlen, "out of memory");
    tui_app_free(a);
    return -1;
  }
  tui_state_init(a->st, &cfg->m.p, a->nforms, cfg->path);
  tui_cache_init(&a->cache, a->forms, a->nforms, threaded);
  /* the field worker wakes the loop through the cache's pipe */
  tui_field_init(&a->field, a->forms, a->nforms, cfg->love, threaded,
                 a->cache.started ? a->cache.pipe_fd[1] : -1);
  tui_batch_init(&a->batch);
  size_t np = mission_preset_count();
  for (size_t i = 0; i < np && a->npresets < TUI_MAX_PRESETS; i++) {
    a->preset_names[a->npresets] = mission_preset_name(i);
    a->preset_help[a->npresets++] = mission_preset_help(i);
  }
  a->spec_gen = TUI_NO_GEN;
  a->spec_row = -1;
  tui_cache_update(&a->cache, &a->st->p, a->st->param_gen, tui_now());
  return 0;
}

void tui_app_free(tui_app *a) {
  tui_batch_stop(&a->batch);
  tui_field_free(&a->field);
  tui_cache_free(&a->cache);
  if (a->owned) {
    for (int i = 0; i < a->nforms; i++) engine_formation_free(&a->owned[i]);
    free(a->owned);
  }
  free(a->st);
  memset(a, 0, sizeof *a);
}

static int spectrum_points(const tui_layout *lay, int utf8) {
  int w = lay->spectrum.w - 6;
  return w < 2 ? 2 : w * (utf8 ? 2 : 1);
}

void tui_app_refresh(tui_app *a, const tui_layout *lay) {
  tui_state *st = a->st;
  if (st->param_gen != a->cache.gen)
    tui_cache_update(&a->cache, &st->p, st->param_gen, tui_now());
  int npts = spectrum_points(lay, a->utf8 && !a->mono);
  if (a->spec_gen != st->param_gen || a->spec_row != st->frow || a->spec_npts != npts) {
    if (a->spec_row != st->frow) a->ylo = a->yhi = 0; /* another plot */
    tui_cache_spectrum(&a->cache, st->frow, npts);
    if (tui_plot_hold(&a->cache.spec, &a->ylo, &a->yhi) != 0) a->ylo = a->yhi = 0;
    a->spec_gen = st->param_gen;
    a->spec_row = st->frow;
    a->spec_npts = npts;
  }
  tui_state_fit(st, lay->params.h);
  if (a->status_seq != st->status_seq) { /* a new message: its clock */
    a->status_seq = st->status_seq;
    a->status_t = tui_now();
  }
  if (a->field.gen != st->param_gen || a->field_row != st->frow) {
    tui_field_request(&a->field, &st->p, st->param_gen, st->frow);
    a->field_row = st->frow;
  }
  /* the rows the table shows before those scrolled away or hidden */
  int rows[RESULTS_MAX_FORMATIONS], n = tui_visible_rows(st, rows);
  int first = tui_table_first(st, lay->table.h - 1), shown = n - first;
  if (shown > lay->table.h - 1) shown = lay->table.h - 1;
  tui_field_order(&a->field, rows + first, shown < 0 ? 0 : shown);
  tui_field_collect(&a->field);
}

static void click(tui_app *a, const tui_layout *lay, const MEVENT *ev) {
  tui_state *st = a->st;
  int up = (ev->bstate & BUTTON4_PRESSED) != 0;
#ifdef BUTTON5_PRESSED
  int down = (ev->bstate & BUTTON5_PRESSED) != 0;
#else
  int down = 0;
#endif
  if (up || down) {
    tui_state_step(st, up ? 1 : -1, 0);
    return;
  }
  if (tui_rect_has(&lay->params, ev->y, ev->x)) {
    int pos = tui_state_line_param(st, ev->y - lay->params.y + st->pscroll);
    tui_state_click_param(st, pos);
  } else if (tui_rect_has(&lay->table, ev->y, ev->x)) {
    int rows[RESULTS_MAX_FORMATIONS];
    int n = tui_visible_rows(st, rows);
    int k = ev->y - lay->table.y - 1 + tui_table_first(st, lay->table.h - 1);
    if (k >= 0 && k < n) tui_state_click_formation(st, rows[k]);
  }
}

void tui_app_key(tui_app *a, int key, const tui_layout *lay) {
  tui_inputs in = {&a->cache.shown, tui_cache_fresh(&a->cache), a->npresets};
  if (key == KEY_MOUSE) {
    MEVENT ev;
    if (getmouse(&ev) == OK && a->st->mode == TUI_MODE_NORMAL && !lay->too_small)
      click(a, lay, &ev);
    return;
  }
  if (key == KEY_RESIZE) return;
  /* behind the "too small" message nothing can be seen: only quit */
  if (lay && lay->too_small && a->st->mode == TUI_MODE_NORMAL &&
      tui_keys_action(key) != TUI_ACT_QUIT)
    return;
  int before = a->st->baseline_on;
  tui_state_key(a->st, key, &in);
  if (a->st->baseline_on != before) tui_app_field_baseline(a, &a->st->p); /* b */
}

void tui_app_field_baseline(tui_app *a, const georeport_params *bp) {
  const tui_state *st = a->st;
  int kind = TUI_FIELD_BASE_NONE;
  switch (st->baseline_on) {
  case TUI_BASELINE_PINNED:
  case TUI_BASELINE_MISSION: kind = TUI_FIELD_BASE_PARAMS; break;
  case TUI_BASELINE_FORMATION: kind = TUI_FIELD_BASE_FORMATION; break;
  default: break;
  }
  tui_field_baseline(&a->field, kind, bp, st->baseline_row, st->baseline_name);
}

void tui_app_view(const tui_app *a, tui_view *v, int rows, int cols) {
  int vis[RESULTS_MAX_FORMATIONS];
  memset(v, 0, sizeof *v);
  v->st = a->st;
  v->c = &a->cache;
  v->field = &a->field;
  tui_layout_compute(&v->lay, rows, cols, tui_visible_rows(a->st, vis));
  v->utf8 = a->utf8;
  v->now = tui_now();
  v->theme = a->themes.n ? a->themes.names[a->themes.current] : "builtin";
  v->activity = a->activity[0] ? a->activity : NULL;
  v->presets = a->preset_names;
  v->preset_help = a->preset_help;
  v->npresets = a->npresets;
  v->ylo = a->ylo;
  v->yhi = a->yhi;
  v->status_expired = a->status_seq == a->st->status_seq &&
                      v->now - a->status_t > TUI_STATUS_S;
}

void tui_app_colors(tui_app *a, const char *theme_name) {
  tui_palette pal;
  char err[300];
  if (tui_theme_palette(theme_name, &pal, err, sizeof err) != 0)
    tui_state_message(a->st, 1, "theme: %s (built-in colours)", err);
  tui_colors_apply(&pal, a->mono);
}
