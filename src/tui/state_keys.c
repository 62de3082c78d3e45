/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Key events to state transitions: one function per mode, the main view
 * dispatched through the key table (keys.h). */
#include "config.h"

#include <curses.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "config/registry.h"
#include "keys.h"
#include "state.h"

#define KEY_ESC 27
#define PAGE 10

static int is_enter(int key) {
  return key == '\n' || key == '\r' || key == KEY_ENTER;
}

static void open_line(tui_state *st, tui_mode mode, const char *text) {
  st->mode = mode;
  snprintf(st->buf, sizeof st->buf, "%s", text);
  st->len = strlen(st->buf);
  st->edit_err[0] = '\0';
}

size_t tui_utf8_back(const char *s, size_t i) {
  while (i > 0 && ((unsigned char)s[--i] & 0xC0) == 0x80) continue;
  return i;
}

/* The UTF-8 bytes of a printable code point in out; 0 for what a line
 * must not hold (controls, surrogates, beyond U+10FFFF). */
static size_t utf8_encode(long cp, char out[4]) {
  if (cp < 0x20 || cp == 0x7F || (cp >= 0x80 && cp < 0xA0) ||
      (cp >= 0xD800 && cp < 0xE000) || cp > 0x10FFFF)
    return 0;
  if (cp < 0x80) {
    out[0] = (char)cp;
    return 1;
  }
  size_t n = cp < 0x800 ? 2 : cp < 0x10000 ? 3 : 4;
  static const unsigned char lead[5] = {0, 0, 0xC0, 0xE0, 0xF0};
  for (size_t k = n - 1; k > 0; k--, cp >>= 6) out[k] = (char)(0x80 | (cp & 0x3F));
  out[0] = (char)(lead[n] | cp);
  return n;
}

/* The code point a key types, or -1 for a key that types nothing. */
static long key_text(int key) {
  if (key & TUI_KEY_TEXT) return key & ~TUI_KEY_TEXT;
  return key >= 32 && key < 127 ? key : -1;
}

static void line_type(tui_state *st, long cp) {
  char u[4];
  size_t n = cp < 0 ? 0 : utf8_encode(cp, u);
  if (!n || st->len + n >= sizeof st->buf) return;
  memcpy(st->buf + st->len, u, n);
  st->len += n;
  st->buf[st->len] = '\0';
}

/* The line editor shared by EDIT, FIND, SAVE and LOAD: returns 1 when
 * Enter commits the line, -1 when Esc cancels it, 0 otherwise. */
static int line_key(tui_state *st, int key) {
  if (is_enter(key)) return 1;
  if (key == KEY_ESC) return -1;
  if (key == KEY_BACKSPACE || key == 127 || key == 8) {
    st->len = tui_utf8_back(st->buf, st->len); /* a whole character */
    st->buf[st->len] = '\0';
  } else if (key == 21) { /* Ctrl-U */
    st->len = 0;
    st->buf[0] = '\0';
  } else {
    line_type(st, key_text(key));
  }
  st->edit_err[0] = '\0';
  return 0;
}

static void edit_key(tui_state *st, int key) {
  int r = line_key(st, key);
  if (r < 0) {
    st->mode = TUI_MODE_NORMAL;
    tui_state_message(st, 0, "edit cancelled");
    return;
  }
  if (r == 0) return;
  if (tui_state_set_text(st, st->buf) < 0) return; /* stays open, st->edit_err */
  st->mode = TUI_MODE_NORMAL;
}

static void find_key(tui_state *st, int key) {
  int r = line_key(st, key);
  if (r != 0) st->mode = TUI_MODE_NORMAL;
  if (r > 0) tui_state_find(st, st->buf);
}

/* A request that would drop unsaved changes asks first. */
static void unless_dirty(tui_state *st, tui_request req, const char *what) {
  if (st->dirty)
    tui_state_confirm(st, req, what);
  else
    st->request = req;
}

static void file_key(tui_state *st, int key) {
  int r = line_key(st, key);
  if (r < 0) {
    tui_state_message(st, 0, "%s cancelled",
                      st->mode == TUI_MODE_SAVE ? "save" : "load");
    st->mode = TUI_MODE_NORMAL;
  } else if (r > 0 && st->len == 0) {
    st->edit_err[0] = '\0';
    snprintf(st->edit_err, sizeof st->edit_err, "a file name, please");
  } else if (r > 0) {
    snprintf(st->req_path, sizeof st->req_path, "%s", st->buf);
    int save = st->mode == TUI_MODE_SAVE;
    st->mode = TUI_MODE_NORMAL;
    st->confirmed = 0; /* the application asks before overwriting */
    if (save)
      st->request = TUI_REQ_SAVE;
    else
      unless_dirty(st, TUI_REQ_LOAD, "Unsaved changes: load the file anyway? (y/n)");
  }
}

/* The solve and baseline lines stay open after Enter: the application
 * does the request and closes the line, or leaves it open with the
 * problem in edit_err. */
static void request_line_key(tui_state *st, int key) {
  int solve = st->mode == TUI_MODE_SOLVE;
  int r = line_key(st, key);
  if (r < 0) {
    st->mode = TUI_MODE_NORMAL;
    tui_state_message(st, 0, "%s cancelled", solve ? "solve" : "baseline");
  } else if (r > 0) {
    st->request = solve ? TUI_REQ_SOLVE : TUI_REQ_BASELINE;
  }
}

/* "P0: mdm_kg(O2)=": the selected parameter and formation to start from. */
static void open_solve(tui_state *st, const tui_inputs *in) {
  char text[TUI_BUF_LEN];
  const results_set *r = in ? in->results : NULL;
  const char *form = r && st->frow < r->n ? r->f[st->frow].id : "O2";
  snprintf(text, sizeof text, "%s: mdm_kg(%s)=",
           registry_at((size_t)tui_state_param(st))->name, form);
  open_line(st, TUI_MODE_SOLVE, text);
}

static void presets_key(tui_state *st, int key, const tui_inputs *in) {
  int n = in ? in->npresets : 0;
  if (key == KEY_UP || key == 'k') st->pick = st->pick > 0 ? st->pick - 1 : 0;
  else if (key == KEY_DOWN || key == 'j')
    st->pick = st->pick + 1 < n ? st->pick + 1 : st->pick;
  else if (key == KEY_ESC || key == 'q' || key == KEY_F(4))
    st->mode = TUI_MODE_NORMAL;
  else if (is_enter(key) && st->pick < n) {
    st->req_index = st->pick;
    st->mode = TUI_MODE_NORMAL;
    unless_dirty(st, TUI_REQ_PRESET, "Unsaved changes: load the preset anyway? (y/n)");
  }
}

static void help_key(tui_state *st, int key) {
  if (key == KEY_DOWN || key == 'j') st->pick++;
  else if (key == KEY_UP || key == 'k') st->pick = st->pick ? st->pick - 1 : 0;
  else if (key == KEY_NPAGE) st->pick += PAGE;
  else if (key == KEY_PPAGE) st->pick = st->pick > PAGE ? st->pick - PAGE : 0;
  else if (key != KEY_RESIZE && key != KEY_MOUSE) st->mode = TUI_MODE_NORMAL;
  /* the dialog stops at its last page; this only bounds the count */
  int most = 4 * (tui_keys_count() + tui_symbols_count());
  if (st->pick >= most) st->pick = most - 1;
}

static void confirm_key(tui_state *st, int key) {
  if (key == KEY_RESIZE || key == KEY_MOUSE) return;
  st->mode = TUI_MODE_NORMAL;
  if (key == 'y' || key == 'Y') {
    st->request = st->confirm_req;
    st->confirmed = 1;
  } else {
    tui_state_message(st, 0, "cancelled: nothing changed");
  }
}


static void move_selection(tui_state *st, int delta) {
  if (st->panel == TUI_PANEL_RESULTS) {
    int dir = delta > 0 ? 1 : -1;
    for (int i = 0; i < (delta > 0 ? delta : -delta); i++)
      tui_state_move_formation(st, dir);
    return;
  }
  int s = st->sel + delta;
  if (s < 0) s = 0;
  if (s >= st->nparams) s = st->nparams - 1;
  st->sel = s;
  tui_state_message(st, 0, "%s", registry_at((size_t)tui_state_param(st))->help);
}

/* Home/End, g/G: to the first or last row of the focused panel. */
static void move_to_end(tui_state *st, int last) {
  if (st->panel == TUI_PANEL_RESULTS) { /* rows wrap: find the end */
    for (int k = 0; k < st->nforms; k++) {
      int row = last ? st->nforms - 1 - k : k;
      if (!st->hidden[row]) {
        st->frow = row;
        return;
      }
    }
    return;
  }
  move_selection(st, last ? st->nparams : -st->nparams);
}

/* Enter edits the parameter panel's value, never from the results. */
static void edit_value(tui_state *st) {
  if (st->panel == TUI_PANEL_RESULTS) {
    tui_state_message(st, 1, "Enter types a parameter's value: Tab to the "
                             "parameter panel first");
    return;
  }
  open_line(st, TUI_MODE_EDIT, "");
}

static void hide_row(tui_state *st) {
  int visible = 0;
  for (int i = 0; i < st->nforms; i++) visible += !st->hidden[i];
  if (visible <= 1) {
    tui_state_message(st, 1, "the last row stays");
    return;
  }
  st->hidden[st->frow] = 1;
  tui_state_move_formation(st, 1);
  tui_state_message(st, 0, "row hidden; X shows every row");
}

static void optimum(tui_state *st, const tui_inputs *in) {
  const registry_param *L = registry_find("L");
  const results_set *r = in ? in->results : NULL;
  if (!L || !r || st->frow >= r->n) {
    tui_state_message(st, 1, "no results yet");
    return;
  }
  const results_formation *f = &r->f[st->frow];
  if (!in->optimum_fresh) {
    tui_state_message(st, 1, "the optimum of %s is still being computed", f->id);
    return;
  }
  if (!isfinite(f->optimum.L)) {
    tui_state_message(st, 1, "%s has no optimal separation", f->id);
    return;
  }
  tui_state_set_value(st, tui_registry_index(L), f->optimum.L);
  if (f->optimum.at_bound) { /* the search stopped there, not the MDM */
    char lo[32], hi[32];
    registry_format(L, ANALYSIS_L_MIN, lo, sizeof lo);
    registry_format(L, ANALYSIS_L_MAX, hi, sizeof hi);
    tui_state_message(st, 1,
                      "L = optimum of %s on the %s edge of the search (%s to %s): "
                      "the MDM may fall further beyond it",
                      f->id, f->optimum.at_bound < 0 ? "lower" : "upper", lo, hi);
  }
}

static void quit(tui_state *st) {
  unless_dirty(st, TUI_REQ_QUIT, "Unsaved changes: quit anyway? (y/n)");
}

/* The main view: the key table decides what a key means. */
static void normal_key(tui_state *st, int key, const tui_inputs *in) {
  switch (tui_keys_action(key)) {
  case TUI_ACT_UP: move_selection(st, -1); return;
  case TUI_ACT_DOWN: move_selection(st, 1); return;
  case TUI_ACT_PAGE_UP: move_selection(st, -PAGE); return;
  case TUI_ACT_PAGE_DOWN: move_selection(st, PAGE); return;
  case TUI_ACT_STEP_UP: tui_state_step(st, 1, 0); return;
  case TUI_ACT_STEP_DOWN: tui_state_step(st, -1, 0); return;
  case TUI_ACT_DECADE_UP: tui_state_step(st, 1, 1); return;
  case TUI_ACT_DECADE_DOWN: tui_state_step(st, -1, 1); return;
  case TUI_ACT_FIRST: move_to_end(st, 0); return;
  case TUI_ACT_LAST: move_to_end(st, 1); return;
  case TUI_ACT_EDIT: edit_value(st); return;
  case TUI_ACT_FIND: open_line(st, TUI_MODE_FIND, ""); return;
  case TUI_ACT_RESET_PARAM: tui_state_reset_param(st); return;
  case TUI_ACT_RESET_ALL: tui_state_reset_all(st); return;
  case TUI_ACT_UNDO: tui_state_undo(st); return;
  case TUI_ACT_REDO: tui_state_redo(st); return;
  case TUI_ACT_PANEL:
    st->panel = (tui_panel)((st->panel + 1) % TUI_PANEL_COUNT);
    return;
  case TUI_ACT_FORMATION: tui_state_move_formation(st, 1); return;
  case TUI_ACT_HIDE_ROW: hide_row(st); return;
  case TUI_ACT_SHOW_ROWS: memset(st->hidden, 0, sizeof st->hidden); return;
  case TUI_ACT_BASELINE:
    tui_state_toggle_baseline(st, in ? in->results : NULL);
    return;
  case TUI_ACT_BASELINE_OTHER: open_line(st, TUI_MODE_BASELINE, ""); return;
  case TUI_ACT_OPTIMUM: optimum(st, in); return;
  case TUI_ACT_SOLVE: open_solve(st, in); return;
  case TUI_ACT_MASS_KG:
    st->mass_kg = !st->mass_kg;
    tui_state_message(st, 0, "masses in %s", st->mass_kg ? "kg" : "t, kt, Mt, Gt");
    return;
  case TUI_ACT_FIELD_VIEW: tui_state_field_view(st); return;
  case TUI_ACT_FIELD_QUANTITY: tui_state_field_cycle(st); return;
  case TUI_ACT_HELP: st->mode = TUI_MODE_HELP; st->pick = 0; return;
  case TUI_ACT_SAVE:
    open_line(st, TUI_MODE_SAVE, st->path[0] ? st->path : "mission.cfg");
    return;
  case TUI_ACT_LOAD: open_line(st, TUI_MODE_LOAD, ""); return;
  case TUI_ACT_PRESETS: st->mode = TUI_MODE_PRESETS; st->pick = 0; return;
  case TUI_ACT_BATCH: st->request = TUI_REQ_BATCH; return;
  case TUI_ACT_THEME: st->request = TUI_REQ_THEME; return;
  case TUI_ACT_QUIT: quit(st); return;
  default: return; /* mouse and resize: the application loop's */
  }
}

int tui_state_key(tui_state *st, int key, const tui_inputs *in) {
  unsigned long gen = st->param_gen;
  switch (st->mode) {
  case TUI_MODE_NORMAL: normal_key(st, key, in); break;
  case TUI_MODE_EDIT: edit_key(st, key); break;
  case TUI_MODE_FIND: find_key(st, key); break;
  case TUI_MODE_SAVE:
  case TUI_MODE_LOAD: file_key(st, key); break;
  case TUI_MODE_PRESETS: presets_key(st, key, in); break;
  case TUI_MODE_HELP: help_key(st, key); break;
  case TUI_MODE_CONFIRM: confirm_key(st, key); break;
  case TUI_MODE_SOLVE:
  case TUI_MODE_BASELINE: request_line_key(st, key); break;
  }
  return gen != st->param_gen;
}
