/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The UI state of the interactive view and the pure functions that update
 * it from key events.  Nothing here touches the terminal or the model's
 * expensive parts: a key event turns one state into the next, and what
 * needs I/O (save, load, presets, batch, themes, quit) is left as a
 * request for the application loop to carry out.  That is what lets
 * tests/test_tui_state.c drive every key without a terminal. */
#ifndef GEOREPORT_TUI_STATE_H
#define GEOREPORT_TUI_STATE_H
#include <stddef.h>

#include "model/params.h"
#include "model/results.h"

#define TUI_UNDO_MAX 128
#define TUI_BUF_LEN 256
#define TUI_MSG_LEN 256
#define TUI_MAX_PARAMS 64

typedef enum {
  TUI_MODE_NORMAL = 0,
  TUI_MODE_EDIT,          /* typing a parameter's value              */
  TUI_MODE_FIND,          /* typing a parameter's name (/)           */
  TUI_MODE_SAVE,          /* typing the file name to save to (F2)    */
  TUI_MODE_LOAD,          /* typing the file name to load (F3)       */
  TUI_MODE_PRESETS,       /* picking a preset (F4)                   */
  TUI_MODE_HELP,          /* the key table (F1, ?)                   */
  TUI_MODE_CONFIRM,       /* y/n before confirm_req (quit, a preset or
                             file over unsaved changes, overwriting) */
  TUI_MODE_SOLVE,         /* typing PARAM: RESULT=VALUE (s)          */
  TUI_MODE_BASELINE       /* typing a preset, file or formation (B)  */
} tui_mode;

typedef enum { TUI_PANEL_PARAMS = 0, TUI_PANEL_RESULTS = 1, TUI_PANEL_COUNT } tui_panel;

/* Work the application loop must do after a key. */
typedef enum {
  TUI_REQ_NONE = 0,
  TUI_REQ_SAVE,     /* save to st->path                 */
  TUI_REQ_LOAD,     /* load st->path                    */
  TUI_REQ_PRESET,   /* load preset st->req_index        */
  TUI_REQ_BATCH,    /* render the batch report          */
  TUI_REQ_THEME,    /* next theme                       */
  TUI_REQ_SOLVE,    /* solve st->buf (solve.c)          */
  TUI_REQ_BASELINE, /* baseline st->buf (baseline.c)    */
  TUI_REQ_QUIT
} tui_request;

/* What a key needs to know about the world besides the state: the
 * latest results (for o and b) and how many presets there are. */
typedef struct {
  const results_set *results;   /* NULL: none yet                    */
  int optimum_fresh;            /* optima belong to the current p    */
  int npresets;
} tui_inputs;

typedef struct {
  tui_mode mode;
  tui_panel panel;
  georeport_params p;           /* the mission being edited           */
  georeport_params opened;      /* as opened: target of r and R       */
  int dirty;                    /* differs from the saved mission     */
  /* parameters in display order (grouped), indices into the registry */
  int order[TUI_MAX_PARAMS];
  int nparams;
  int sel;                      /* position in order                  */
  int pscroll;                  /* first parameter row shown          */
  /* formations: selected row (also the one the spectrum shows) */
  int nforms;
  int frow;
  int hidden[RESULTS_MAX_FORMATIONS];
  /* line editor of EDIT, FIND, SAVE and LOAD */
  char buf[TUI_BUF_LEN];
  size_t len;
  char edit_err[TUI_MSG_LEN];   /* inline validation error of EDIT    */
  /* undo and redo: snapshots of p */
  georeport_params undo[TUI_UNDO_MAX];
  int nundo;
  georeport_params redo[TUI_UNDO_MAX];
  int nredo;
  /* baseline: results pinned by b, or another mission's (B PRESET or
   * B FILE), or a formation of the current results (B ID); the table
   * shows each MDM next to its ratio to the baseline's */
  int baseline_on;              /* a tui_baseline_kind, 0: none       */
  results_set baseline;         /* PINNED, MISSION: the results       */
  char baseline_name[64];       /* "pinned", "grace-fo", "O2", a file */
  int baseline_row;             /* FORMATION: its row in the results;
                                   MISSION: that row of the baseline
                                   ("grace-fo:O2"), -1: each row's own */
  int mass_kg;                  /* K: masses in kg, not t .. Gt       */
  /* dialogs */
  int pick;                     /* PRESETS: highlighted entry; HELP: scroll */
  char path[TUI_BUF_LEN];       /* mission file: save default, title  */
  char origin[TUI_BUF_LEN];     /* "preset NAME" when there is no file */
  char req_path[TUI_BUF_LEN];   /* the file of a SAVE or LOAD request */
  georeport_params saved;       /* as last opened or saved: dirty test */
  /* the status line */
  char status[TUI_MSG_LEN];
  int status_error;
  unsigned long status_seq;     /* bumped by every message: the loop
                                   times it out (TUI_STATUS_S)        */
  /* for the application loop */
  tui_request request;
  int req_index;
  /* CONFIRM: the request y carries out, and the question */
  tui_request confirm_req;
  int confirmed;                /* the request was confirmed (y)      */
  char confirm_what[TUI_MSG_LEN];
  unsigned long param_gen;      /* bumped on every change of p        */
  /* the field panel in place of the spectrum (issue 11, state_field.c) */
  int field_view;
  int field_q;                  /* quantity: tui_field_quantity_*     */
} tui_state;

/* A typed character outside ASCII: its code point with this bit set, so
 * that it never reads as a curses key code (KEY_MIN..KEY_MAX overlap the
 * code points U+0101..U+01FF).  ASCII characters are passed as they are. */
#define TUI_KEY_TEXT 0x40000000
#define TUI_KEY_CHAR(cp) (TUI_KEY_TEXT | (int)(cp))

typedef enum {
  TUI_BASELINE_NONE = 0,
  TUI_BASELINE_PINNED,          /* b: the results as they were        */
  TUI_BASELINE_MISSION,         /* B preset or file                   */
  TUI_BASELINE_FORMATION        /* B formation id                     */
} tui_baseline_kind;

/* st is large (undo stack): keep it static or on the heap. */
void tui_state_init(tui_state *st, const georeport_params *p, int nforms,
                    const char *path);
/* One key (a curses key code or character).  Returns 1 when p changed. */
int tui_state_key(tui_state *st, int key, const tui_inputs *in);

/* Pure helpers, exported for the tests and the drawing code. */
int tui_state_param(const tui_state *st);       /* registry index of sel */
int tui_state_step(tui_state *st, int dir, int decade);
int tui_state_set_text(tui_state *st, const char *text);
int tui_state_set_value(tui_state *st, int reg_index, double v);
void tui_state_undo(tui_state *st);
void tui_state_redo(tui_state *st);
void tui_state_reset_param(tui_state *st);
void tui_state_reset_all(tui_state *st);
void tui_state_toggle_baseline(tui_state *st, const results_set *r);
int tui_state_find(tui_state *st, const char *name);
/* The next visible formation row after (dir > 0) or before frow. */
void tui_state_move_formation(tui_state *st, int dir);
/* Keeps sel visible in a panel of rows lines (group headers included). */
void tui_state_fit(tui_state *st, int rows);
/* Line of parameter position i in the grouped list (headers counted). */
int tui_state_param_line(const tui_state *st, int i);
int tui_state_line_param(const tui_state *st, int line);

/* After the application loop did a request. */
void tui_state_loaded(tui_state *st, const georeport_params *p,
                      const char *path, const char *what);
void tui_state_saved(tui_state *st, const char *path);
void tui_state_message(tui_state *st, int error, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
/* Asks "what (y/n)" before doing req; y sets st->confirmed. */
void tui_state_confirm(tui_state *st, tui_request req, const char *what);

/* Mouse: a click on parameter position pos or formation row. */
void tui_state_click_param(tui_state *st, int pos);
void tui_state_click_formation(tui_state *st, int row);
/* Same values for every registry parameter. */
int tui_params_equal(const georeport_params *a, const georeport_params *b);

/* The line editor's buffer is UTF-8 whatever the locale (the unit parser
 * reads "µm" as UTF-8).  Start of the character that ends at byte i. */
size_t tui_utf8_back(const char *s, size_t i);

/* The field panel (state_field.c): v toggles it with the spectrum, c
 * cycles its quantity (rms, geoid, EWH; per degree, cumulative). */
void tui_state_field_view(tui_state *st);
void tui_state_field_cycle(tui_state *st);

/* Registry index of r (-1 if not in the registry). */
int tui_registry_index(const void *r);

/* cur / base, NaN when either is not a positive finite number. */
double tui_ratio(double cur, double base);
/* The baseline's MDM for row i of r (the same formation in a pinned or
 * mission baseline, the baseline formation's row of r), NaN if none. */
double tui_baseline_mdm(const tui_state *st, const results_set *r, int i);
/* Sets a baseline: another mission's results under a name, or a row. */
void tui_state_baseline_mission(tui_state *st, const results_set *r,
                                const char *name, int row);
void tui_state_baseline_formation(tui_state *st, int row, const char *id);

#endif
