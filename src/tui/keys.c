/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The key table (see keys.h).  Adding a key here adds it to the handler,
 * the help screen and the man page at once. */
#include "config.h"

#include "keys.h"

#include <curses.h>
#include <string.h>

#define CTRL(c) ((c) & 0x1f)

static const tui_key table[] = {
    {TUI_ACT_UP, {KEY_UP, 'k'}, "Up, k",
     "select the previous parameter (or formation in the results panel)"},
    {TUI_ACT_DOWN, {KEY_DOWN, 'j'}, "Down, j",
     "select the next parameter (or formation in the results panel)"},
    {TUI_ACT_PAGE_UP, {KEY_PPAGE}, "PgUp", "move the selection a page up"},
    {TUI_ACT_PAGE_DOWN, {KEY_NPAGE}, "PgDn", "move the selection a page down"},
    {TUI_ACT_FIRST, {KEY_HOME, 'g'}, "Home, g",
     "select the first parameter (or formation in the results panel)"},
    {TUI_ACT_LAST, {KEY_END, 'G'}, "End, G",
     "select the last parameter (or formation in the results panel)"},
    {TUI_ACT_STEP_UP, {KEY_RIGHT, '+', '='}, "Right, +",
     "step the parameter up (log: a quarter decade; linear: its step; "
     "choices: the next one)"},
    {TUI_ACT_STEP_DOWN, {KEY_LEFT, '-'}, "Left, -", "step the parameter down"},
    {TUI_ACT_DECADE_UP, {KEY_SRIGHT, '>'}, "Shift-Right, >",
     "step up by a decade (linear: ten steps)"},
    {TUI_ACT_DECADE_DOWN, {KEY_SLEFT, '<'}, "Shift-Left, <",
     "step down by a decade (linear: ten steps)"},
    {TUI_ACT_EDIT, {'\n', '\r', KEY_ENTER}, "Enter",
     "type a value, with a unit if wanted (200 km, 25mW, 7 dB, 1e-12, "
     "0.3 Gt); Esc cancels (parameter panel only)"},
    {TUI_ACT_FIND, {'/'}, "/", "jump to a parameter by name"},
    {TUI_ACT_RESET_PARAM, {'r'}, "r",
     "reset the parameter to its value in the mission as opened"},
    {TUI_ACT_RESET_ALL, {'R'}, "R", "reset the whole mission as opened"},
    {TUI_ACT_UNDO, {'u'}, "u", "undo the last change"},
    {TUI_ACT_REDO, {CTRL('r')}, "Ctrl-R", "redo"},
    {TUI_ACT_PANEL, {'\t', KEY_BTAB}, "Tab",
     "move between the parameters and the results panel"},
    {TUI_ACT_FORMATION, {'f'}, "f",
     "show the next formation in the spectrum and the noise budget"},
    {TUI_ACT_HIDE_ROW, {'x'}, "x", "hide the selected formation's row"},
    {TUI_ACT_SHOW_ROWS, {'X'}, "X", "show every formation's row again"},
    {TUI_ACT_BASELINE, {'b'}, "b",
     "pin the results as a baseline: each MDM is shown next to MDM/pinned, "
     "its ratio to the pinned value; again: no baseline"},
    {TUI_ACT_BASELINE_OTHER, {'B'}, "B",
     "compare against another mission (a preset name or a mission file: "
     "MDM/grace-fo; grace-fo:O2 divides every row by O2 there) or a "
     "formation of this one (T3 against O2: MDM/O2)"},
    {TUI_ACT_OPTIMUM, {'o'}, "o",
     "set the separation L to the selected formation's optimum (warns "
     "when it lies on an edge of the search, marked < or >)"},
    {TUI_ACT_SOLVE, {'s'}, "s",
     "solve: set a parameter so that a result reaches a value; type "
     "PARAM: RESULT=VALUE, e.g. P0: qn_share(O2)=0.5, L: mdm_kg(T3)=0.3 Gt "
     "or a0: field_resolution_km(O2)=1500 (the field panel's quick look) "
     "(names as --print --json; the range is the registry's)"},
    {TUI_ACT_MASS_KG, {'K'}, "K",
     "masses in kg instead of t, kt, Mt, Gt (typed values take both: 0.3 Gt)"},
    {TUI_ACT_FIELD_VIEW, {'v'}, "v",
     "switch the plot between the spectrum and the field panel (quick-look "
     "degree errors to degree 60, where the quick look is checked against "
     "--field, of the selected formation, its baseline of b or B and "
     "Kaula's rule)"},
    {TUI_ACT_FIELD_QUANTITY, {'c'}, "c",
     "cycle the field panel's quantity: rms, geoid, EWH; per degree, "
     "cumulative"},
    {TUI_ACT_HELP, {KEY_F(1), '?'}, "F1, ?", "this help"},
    {TUI_ACT_SAVE, {KEY_F(2), 'w'}, "F2, w",
     "save the mission (asks for a file name; atomic write)"},
    {TUI_ACT_LOAD, {KEY_F(3), 'l'}, "F3, l",
     "load a mission file (on an error the current mission is kept)"},
    {TUI_ACT_PRESETS, {KEY_F(4), 'p'}, "F4, p", "pick a preset mission"},
    {TUI_ACT_BATCH, {KEY_F(5), 'm'}, "F5, m",
     "render the mission design report (reports/mission.cfg) in the background"},
    {TUI_ACT_THEME, {KEY_F(7), 't'}, "F7, t", "next colour theme"},
    {TUI_ACT_QUIT, {KEY_F(10), 'q'}, "F10, q",
     "quit (asks when there are unsaved changes)"},
    {TUI_ACT_MOUSE, {KEY_MOUSE}, "mouse",
     "click selects a parameter or formation; the wheel steps the "
     "parameter"},
};

static const tui_symbol symbols[] = {
    {"*", "after a parameter: its value differs from the mission as opened"},
    {"~", "after a number: it is being recomputed (the old value, dimmed)"},
    {"> <", "after Lopt: the optimum lies on the upper (lower) edge of the "
            "search, 10 m to 10000 km, so the MDM may fall further beyond; "
            "before a row: the selection"},
    {"x0.5", "in the MDM/NAME column: the row's MDM divided by the baseline's "
             "(b pinned, B a preset, file or formation; the header names it)"},
    {"=", "on the spectrum's frequency axis, the band: where the signal ASD "
          "lies above the total noise ASD, i.e. where the mass is seen"},
    {"an lpn qn ng", "accelerometer noise, laser phase noise, quantum (shot) "
                     "noise, non-gravitational noise: curves, budget and the "
                     "dominant noise column"},
    {"budget", "each noise's share of the SNR loss; QN-limited means the qn "
               "share is at least 50 % (doc/model.md)"},
    {"eq:req1/2", "the requirement line: the laser x_T (x_c) and accelerometer "
                  "a0 at which that noise alone equals quantum noise; a target "
                  "per noise, not the QN-limited criterion"},
    {"y axis", "ASD of acceleration difference [m s^-2 Hz^-1/2], log scale"},
};

int tui_symbols_count(void) { return (int)(sizeof symbols / sizeof symbols[0]); }

const tui_symbol *tui_symbols_at(int i) {
  return i >= 0 && i < tui_symbols_count() ? &symbols[i] : NULL;
}

int tui_keys_count(void) { return (int)(sizeof table / sizeof table[0]); }

const tui_key *tui_keys_at(int i) {
  return i >= 0 && i < tui_keys_count() ? &table[i] : NULL;
}

int tui_keys_action(int key) {
  for (int i = 0; i < tui_keys_count(); i++)
    for (int k = 0; k < TUI_KEYS_PER_ACTION && table[i].keys[k]; k++)
      if (table[i].keys[k] == key) return table[i].action;
  return TUI_ACT_NONE;
}

/* roff: a hyphen must be \- to stay a hyphen in every output device. */
static void roff_text(FILE *out, const char *s) {
  for (; *s; s++) {
    if (*s == '-' || *s == '\\') fputc('\\', out);
    fputc(*s, out);
  }
}

static void man_entry(FILE *out, const char *names, const char *help) {
  fputs(".TP\n.B ", out);
  roff_text(out, names);
  fputc('\n', out);
  roff_text(out, help);
  fputc('\n', out);
}

void tui_keys_man(FILE *out) {
  for (int i = 0; i < tui_keys_count(); i++)
    man_entry(out, table[i].names, table[i].help);
  fputs(".PP\nThe symbols on the screen:\n", out);
  for (int i = 0; i < tui_symbols_count(); i++)
    man_entry(out, symbols[i].names, symbols[i].help);
}
