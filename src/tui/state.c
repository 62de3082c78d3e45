/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The parameter side of the UI state: order, selection, stepping, typed
 * values, undo/redo, reset and baseline (see state.h).  The key dispatch
 * lives in state_keys.c. */
#include "config.h"

#include "state.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

#include "config/cfgdoc.h"
#include "config/registry.h"

void tui_state_message(tui_state *st, int error, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(st->status, sizeof st->status, fmt, ap);
  va_end(ap);
  st->status_error = error;
  st->status_seq++;
}

void tui_state_confirm(tui_state *st, tui_request req, const char *what) {
  st->mode = TUI_MODE_CONFIRM;
  st->confirm_req = req;
  snprintf(st->confirm_what, sizeof st->confirm_what, "%s", what);
}

int tui_params_equal(const georeport_params *a, const georeport_params *b) {
  for (size_t i = 0; i < registry_count(); i++) {
    const registry_param *r = registry_at(i);
    if (registry_get(a, r) != registry_get(b, r)) return 0;
  }
  return 1;
}

/* Grouped display order: groups in the order the registry first names
 * them, parameters in registry order within a group. */
static void build_order(tui_state *st) {
  size_t n = registry_count();
  st->nparams = 0;
  for (size_t i = 0; i < n; i++) {
    const char *g = registry_at(i)->group;
    int seen = 0;
    for (size_t j = 0; j < i && !seen; j++)
      seen = strcmp(registry_at(j)->group, g) == 0;
    if (seen) continue;
    for (size_t j = i; j < n && st->nparams < TUI_MAX_PARAMS; j++)
      if (strcmp(registry_at(j)->group, g) == 0) st->order[st->nparams++] = (int)j;
  }
}

void tui_state_init(tui_state *st, const georeport_params *p, int nforms,
                    const char *path) {
  memset(st, 0, sizeof *st);
  st->p = st->opened = st->saved = *p;
  st->nforms = nforms < RESULTS_MAX_FORMATIONS ? nforms : RESULTS_MAX_FORMATIONS;
  snprintf(st->path, sizeof st->path, "%s", path ? path : "");
  build_order(st);
  tui_state_message(st, 0, "F1 or ? for help; Enter types a value");
}

int tui_registry_index(const void *r) {
  for (size_t i = 0; i < registry_count(); i++)
    if ((const void *)registry_at(i) == r) return (int)i;
  return -1;
}

int tui_state_param(const tui_state *st) {
  return st->nparams ? st->order[st->sel] : -1;
}

static void changed(tui_state *st) {
  st->param_gen++;
  st->dirty = !tui_params_equal(&st->p, &st->saved);
}

static void push_undo(tui_state *st) {
  if (st->nundo == TUI_UNDO_MAX) {
    memmove(&st->undo[0], &st->undo[1], (TUI_UNDO_MAX - 1) * sizeof st->undo[0]);
    st->nundo--;
  }
  st->undo[st->nundo++] = st->p;
  st->nredo = 0;
}

/* registry_set, then the constraints between parameters (the MDM band)
 * as for mission files and --set. */
static int set_checked(georeport_params *p, const registry_param *r, double v,
                       char *err, size_t errlen) {
  const char *names[REGISTRY_MAX_INVOLVED + 1];
  if (registry_set(p, r, v, err, errlen) != 0) return -1;
  return registry_check(p, names, err, errlen);
}

/* Every change of p goes through here: validated by the registry, one
 * undo step, and a no-op when the value does not change. */
int tui_state_set_value(tui_state *st, int reg_index, double v) {
  const registry_param *r = registry_at((size_t)reg_index);
  char err[TUI_MSG_LEN], val[64];
  georeport_params next = st->p;
  if (!r) return 0;
  if (set_checked(&next, r, v, err, sizeof err) != 0) {
    tui_state_message(st, 1, "%s: %s", r->name, err);
    return 0;
  }
  registry_format(r, registry_get(&next, r), val, sizeof val);
  if (tui_params_equal(&next, &st->p)) {
    tui_state_message(st, 0, "%s = %s (unchanged)", r->name, val);
    return 0;
  }
  push_undo(st);
  st->p = next;
  changed(st);
  tui_state_message(st, 0, "%s = %s", r->name, val);
  return 1;
}

/* log10 snapped to quarter decades, so that four steps up from 1e-12 land
 * on 1e-11 exactly rather than on 9.999999e-12. */
static double log_step(double v, double decades) {
  double e = log10(v) + decades;
  double q = round(e * 4.0) / 4.0;
  if (fabs(e - q) < 1e-9) e = q;
  return pow(10.0, e);
}

/* The decimals of a linear step (0.025: 3, 1e-14: 14), -1 when it is no
 * short decimal (pi/180: its decimals would round it). */
static int step_decimals(double step) {
  char buf[64];
  int lead = (int)floor(log10(fabs(step))); /* 0.025: -2 */
  for (int d = lead < 0 ? -lead : 0; d <= 17 && d + lead < 6; d++) {
    cfg_snprintf(buf, sizeof buf, "%.*f", d, step);
    if (cfg_strtod(buf, NULL) == step) return d;
  }
  return -1;
}

/* A stepped value without float noise (0.025000000000000005 saved as
 * 0.025): linear steps to the step's decimals, log steps to 15
 * significant digits, through the "C"-locale printer and reader. */
static double clean(double v, int decimals) {
  char buf[64];
  if (decimals >= 0)
    cfg_snprintf(buf, sizeof buf, "%.*f", decimals, v);
  else
    cfg_snprintf(buf, sizeof buf, "%.15g", v);
  return cfg_strtod(buf, NULL);
}

static double step_real(const registry_param *r, double v, int dir, int decade) {
  if (r->step == STEP_LINEAR) {
    double next = v + dir * (decade ? 10.0 : 1.0) * r->lin_step;
    int d = step_decimals(r->lin_step);
    return d >= 0 ? clean(next, d) : next;
  }
  if (v <= 0.0) /* only a zero_ok parameter is 0: start from its default */
    return dir > 0 ? (r->def > 0.0 ? r->def : r->min) : 0.0;
  double next = clean(log_step(v, dir * (decade ? 1.0 : 0.25)), -1);
  if (next < r->min && r->zero_ok) return 0.0;
  return next;
}

int tui_state_step(tui_state *st, int dir, int decade) {
  int idx = tui_state_param(st);
  const registry_param *r = registry_at((size_t)idx);
  if (!r) return 0;
  double v = registry_get(&st->p, r), next;
  if (r->kind == PARAM_CHOICE) {
    int n = (int)r->max + 1;
    next = (double)((((int)v + dir) % n + n) % n);
  } else {
    next = step_real(r, v, dir, decade);
    /* Stop at the edge of the range rather than refuse the step. */
    if (next > r->max) next = r->max;
    if (next < r->min && !(r->zero_ok && next == 0.0)) next = r->min;
    if (next == v) {
      tui_state_message(st, 1, "%s is at the %s end of its range", r->name,
                        dir > 0 ? "upper" : "lower");
      return 0;
    }
  }
  return tui_state_set_value(st, idx, next);
}

int tui_state_set_text(tui_state *st, const char *text) {
  int idx = tui_state_param(st);
  const registry_param *r = registry_at((size_t)idx);
  double v;
  if (!r) return 0;
  st->edit_err[0] = '\0';
  if (registry_parse(r, text, &v, st->edit_err, sizeof st->edit_err) != 0)
    return -1;
  /* Validate on a copy so that a bad value leaves the inline error and
   * keeps the editor open. */
  georeport_params probe = st->p;
  if (set_checked(&probe, r, v, st->edit_err, sizeof st->edit_err) != 0)
    return -1;
  return tui_state_set_value(st, idx, v);
}

/* Undo and redo are the same move between the two stacks. */
static void travel(tui_state *st, georeport_params *from, int *nfrom,
                   georeport_params *to, int *nto, const char *what) {
  if (!*nfrom) {
    tui_state_message(st, 1, "nothing to %s", what);
    return;
  }
  to[(*nto)++] = st->p;
  st->p = from[--*nfrom];
  changed(st);
  tui_state_message(st, 0, "%s done (%d more)", what, *nfrom);
}

void tui_state_undo(tui_state *st) {
  travel(st, st->undo, &st->nundo, st->redo, &st->nredo, "undo");
}

void tui_state_redo(tui_state *st) {
  travel(st, st->redo, &st->nredo, st->undo, &st->nundo, "redo");
}

void tui_state_reset_param(tui_state *st) {
  int idx = tui_state_param(st);
  const registry_param *r = registry_at((size_t)idx);
  if (r) tui_state_set_value(st, idx, registry_get(&st->opened, r));
}

void tui_state_reset_all(tui_state *st) {
  if (tui_params_equal(&st->p, &st->opened)) {
    tui_state_message(st, 0, "the mission is as opened");
    return;
  }
  push_undo(st);
  st->p = st->opened;
  changed(st);
  tui_state_message(st, 0, "mission reset (u undoes)");
}

void tui_state_toggle_baseline(tui_state *st, const results_set *r) {
  if (st->baseline_on) {
    st->baseline_on = TUI_BASELINE_NONE;
    tui_state_message(st, 0, "baseline cleared");
  } else if (r) {
    st->baseline = *r;
    st->baseline_on = TUI_BASELINE_PINNED;
    st->baseline_row = -1;
    snprintf(st->baseline_name, sizeof st->baseline_name, "pinned");
    tui_state_message(st, 0, "baseline pinned: MDM/pinned is each MDM over "
                             "its value when pinned");
  } else {
    tui_state_message(st, 1, "no results to pin yet");
  }
}

void tui_state_baseline_mission(tui_state *st, const results_set *r,
                                const char *name, int row) {
  st->baseline = *r;
  st->baseline_on = TUI_BASELINE_MISSION;
  st->baseline_row = row >= 0 && row < r->n ? row : -1;
  snprintf(st->baseline_name, sizeof st->baseline_name, "%s", name);
  if (st->baseline_row >= 0)
    tui_state_message(st, 0, "baseline %s: MDM/%s is each MDM over that one "
                      "(%.3g kg)", name, name, r->f[row].mdm);
  else
    tui_state_message(st, 0, "baseline %s: MDM/%s is each MDM over the same "
                      "formation's MDM in %s", name, name, name);
}

void tui_state_baseline_formation(tui_state *st, int row, const char *id) {
  st->baseline_on = TUI_BASELINE_FORMATION;
  st->baseline_row = row;
  snprintf(st->baseline_name, sizeof st->baseline_name, "%s", id);
  tui_state_message(st, 0, "baseline %s: MDM/%s is each MDM over the MDM "
                    "of %s, same mission", id, id, id);
}

double tui_baseline_mdm(const tui_state *st, const results_set *r, int i) {
  if (i < 0 || i >= r->n) return (double)NAN;
  if (st->baseline_on == TUI_BASELINE_FORMATION)
    return st->baseline_row < r->n ? r->f[st->baseline_row].mdm : (double)NAN;
  if (st->baseline_on == TUI_BASELINE_NONE) return (double)NAN;
  if (st->baseline_on == TUI_BASELINE_MISSION && st->baseline_row >= 0) {
    const results_formation *b = &st->baseline.f[st->baseline_row];
    return b->status == 0 ? b->mdm : (double)NAN;
  }
  for (int k = 0; k < st->baseline.n; k++)
    if (strcmp(st->baseline.f[k].id, r->f[i].id) == 0)
      return st->baseline.f[k].status == 0 ? st->baseline.f[k].mdm : (double)NAN;
  return (double)NAN;
}

double tui_ratio(double cur, double base) {
  if (!(isfinite(cur) && isfinite(base) && cur > 0.0 && base > 0.0))
    return (double)NAN;
  return cur / base;
}

/* Exact name, then case-insensitive, then the only prefix match. */
int tui_state_find(tui_state *st, const char *name) {
  int hit = -1, prefix = -1, nprefix = 0;
  size_t len = strlen(name);
  for (int i = 0; i < st->nparams && hit < 0; i++)
    if (strcmp(registry_at((size_t)st->order[i])->name, name) == 0) hit = i;
  for (int i = 0; i < st->nparams && hit < 0; i++)
    if (strcasecmp(registry_at((size_t)st->order[i])->name, name) == 0) hit = i;
  for (int i = 0; i < st->nparams && hit < 0 && len; i++)
    if (strncasecmp(registry_at((size_t)st->order[i])->name, name, len) == 0) {
      prefix = i;
      nprefix++;
    }
  if (hit < 0 && nprefix == 1) hit = prefix;
  if (hit < 0) {
    const char *s = registry_suggest(name);
    tui_state_message(st, 1, "no parameter '%s'%s%s%s", name,
                      s ? " (did you mean " : "", s ? s : "", s ? "?)" : "");
    return -1;
  }
  st->sel = hit;
  st->panel = TUI_PANEL_PARAMS;
  tui_state_message(st, 0, "%s", registry_at((size_t)st->order[hit])->help);
  return 0;
}

void tui_state_move_formation(tui_state *st, int dir) {
  for (int k = 1; k <= st->nforms; k++) {
    int row = ((st->frow + dir * k) % st->nforms + st->nforms) % st->nforms;
    if (!st->hidden[row]) {
      st->frow = row;
      return;
    }
  }
}

int tui_state_param_line(const tui_state *st, int i) {
  int line = 0;
  for (int j = 0; j <= i && j < st->nparams; j++) {
    const char *g = registry_at((size_t)st->order[j])->group;
    if (j == 0 || strcmp(g, registry_at((size_t)st->order[j - 1])->group) != 0)
      line++; /* the group's header */
    if (j < i) line++;
  }
  return line;
}

int tui_state_line_param(const tui_state *st, int line) {
  for (int i = 0; i < st->nparams; i++)
    if (tui_state_param_line(st, i) == line) return i;
  return -1;
}

void tui_state_fit(tui_state *st, int rows) {
  if (rows < 1) rows = 1;
  int line = tui_state_param_line(st, st->sel);
  /* Show the group header above the first parameter of a group. */
  int top = st->sel == 0 ? 0 : line - 1;
  if (top < st->pscroll) st->pscroll = top < 0 ? 0 : top;
  if (line >= st->pscroll + rows) st->pscroll = line - rows + 1;
  if (st->sel == 0) st->pscroll = 0;
}

void tui_state_click_param(tui_state *st, int pos) {
  if (pos < 0 || pos >= st->nparams) return;
  st->sel = pos;
  st->panel = TUI_PANEL_PARAMS;
  tui_state_message(st, 0, "%s", registry_at((size_t)st->order[pos])->help);
}

void tui_state_click_formation(tui_state *st, int row) {
  if (row < 0 || row >= st->nforms || st->hidden[row]) return;
  st->frow = row;
  st->panel = TUI_PANEL_RESULTS;
}

void tui_state_loaded(tui_state *st, const georeport_params *p,
                      const char *path, const char *what) {
  push_undo(st); /* a load is undoable like any other change */
  st->p = st->opened = st->saved = *p;
  if (path) snprintf(st->path, sizeof st->path, "%s", path);
  snprintf(st->origin, sizeof st->origin, "%s", what);
  changed(st);
  tui_state_message(st, 0, "loaded %s", what);
}

void tui_state_saved(tui_state *st, const char *path) {
  st->saved = st->p;
  snprintf(st->path, sizeof st->path, "%s", path);
  st->dirty = 0;
  tui_state_message(st, 0, "saved %s", path);
}
