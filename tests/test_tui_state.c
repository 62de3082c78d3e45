/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The interactive view without a terminal: the state machine driven by
 * key codes (stepping, typed values with units, validation, undo/redo,
 * baseline ratios, reset, requests), the key table and the man page
 * generated from it, the plot canvas and the layout.
 * `test_tui_state --man-keys` prints the man page's key list. */
#include "config.h"

#include <curses.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <locale.h>
#include <string.h>
#include <wchar.h>

#include "../src/tui/canvas.h"
#include "../src/tui/draw.h"
#include "../src/tui/keys.h"
#include "../src/tui/layout.h"
#include "../src/tui/state.h"
#include "config/registry.h"
#include "testutil.h"

#define ESC 27
#define CTRL_R 18

static tui_state st; /* large: the undo stack */

static void fresh(void) {
  georeport_params p;
  registry_defaults(&p);
  tui_state_init(&st, &p, 10, "m.cfg");
}

/* UTF-8 text as the view's get_wch delivers it: ASCII as itself, any
 * other character as one TUI_KEY_CHAR (main sets a UTF-8 LC_CTYPE). */
static void keys(const char *s) {
  mbstate_t ps;
  memset(&ps, 0, sizeof ps);
  size_t left = strlen(s);
  while (left) {
    wchar_t wc;
    size_t n = mbrtowc(&wc, s, left, &ps);
    ck_assert_msg(n > 0 && n <= left, "test text is not UTF-8: %s", s);
    tui_state_key(&st, wc < 0x80 ? (int)wc : TUI_KEY_CHAR(wc), NULL);
    s += n;
    left -= n;
  }
}

static void select_param(const char *name) {
  keys("/");
  keys(name);
  tui_state_key(&st, '\n', NULL);
  ck_assert_int_eq(st.mode, TUI_MODE_NORMAL);
  ck_assert_str_eq(registry_at((size_t)tui_state_param(&st))->name, name);
}

static double value(const char *name) {
  return registry_get(&st.p, registry_find(name));
}

static void type_value(const char *text) {
  tui_state_key(&st, '\n', NULL);
  ck_assert_int_eq(st.mode, TUI_MODE_EDIT);
  keys(text);
  tui_state_key(&st, '\n', NULL);
}

START_TEST(test_order_grouped) {
  fresh();
  ck_assert_int_eq(st.nparams, (int)registry_count());
  /* each group's parameters are contiguous */
  for (int i = 0; i < st.nparams; i++)
    for (int j = i + 2; j < st.nparams; j++) {
      const char *gi = registry_at((size_t)st.order[i])->group;
      if (strcmp(gi, registry_at((size_t)st.order[j])->group) == 0)
        ck_assert_str_eq(registry_at((size_t)st.order[j - 1])->group, gi);
    }
  /* header lines: line of the first parameter is 1 */
  ck_assert_int_eq(tui_state_param_line(&st, 0), 1);
  ck_assert_int_eq(tui_state_line_param(&st, 1), 0);
  ck_assert_int_eq(tui_state_line_param(&st, 0), -1);
}
END_TEST

START_TEST(test_step_log) {
  fresh();
  select_param("a0");
  double a0 = value("a0");
  tui_state_key(&st, KEY_RIGHT, NULL);
  ck_assert_rel(value("a0"), a0 * pow(10.0, 0.25), 1e-12);
  keys("+++");
  ck_assert_msg(value("a0") == a0 * 10.0, "four quarter steps make a decade exactly");
  tui_state_key(&st, KEY_SLEFT, NULL);
  ck_assert_rel(value("a0"), a0, 1e-15);
  keys("<");
  ck_assert_rel(value("a0"), a0 / 10.0, 1e-15);
  keys(">-");
  ck_assert_rel(value("a0"), a0 * pow(10.0, -0.25), 1e-12);
  ck_assert_int_eq(st.dirty, 1);
}
END_TEST

START_TEST(test_step_linear_and_choice) {
  fresh();
  const registry_param *lin = NULL;
  for (size_t i = 0; i < registry_count() && !lin; i++) {
    const registry_param *r = registry_at(i);
    if (r->kind == PARAM_REAL && r->step == STEP_LINEAR) lin = r;
  }
  ck_assert_ptr_nonnull(lin);
  select_param(lin->name);
  double v = value(lin->name);
  tui_state_key(&st, KEY_RIGHT, NULL);
  double up = value(lin->name);
  ck_assert_msg(fabs(up - fmin(v + lin->lin_step, lin->max)) < 1e-12 * (1 + fabs(v)),
                "%s stepped from %g to %g", lin->name, v, up);
  select_param("lpn_model");
  ck_assert_int_eq(st.p.lpn_model, LPN_THERMAL);
  tui_state_key(&st, KEY_RIGHT, NULL);
  ck_assert_int_eq(st.p.lpn_model, LPN_REQUIREMENT);
  keys("++");
  ck_assert_int_eq(st.p.lpn_model, LPN_THERMAL); /* wraps around */
  keys("-");
  ck_assert_int_eq(st.p.lpn_model, LPN_NONE);
}
END_TEST

START_TEST(test_step_at_range_end) {
  fresh();
  select_param("h");
  const registry_param *h = registry_find("h");
  ck_assert_int_eq(tui_state_set_value(&st, tui_registry_index(h), h->max), 1);
  unsigned long gen = st.param_gen;
  tui_state_key(&st, KEY_RIGHT, NULL);
  ck_assert(value("h") == h->max);
  ck_assert_int_eq(st.param_gen, gen);
  ck_assert_int_eq(st.status_error, 1);
  ck_assert_ptr_nonnull(strstr(st.status, "upper"));
}
END_TEST

START_TEST(test_typed_units) {
  fresh();
  select_param("L");
  type_value("100 km");
  ck_assert_rel(st.p.L12, 100e3, 1e-15);
  ck_assert_rel(st.p.L23, 100e3, 1e-15);
  select_param("P0");
  type_value("25mW");
  ck_assert_rel(st.p.P0, 25e-3, 1e-15);
  select_param("squeezing_db");
  type_value("7 dB");
  ck_assert_rel(st.p.squeezing_db, 7.0, 1e-15);
  select_param("a0");
  type_value("1e-13");
  ck_assert_rel(st.p.a0, 1e-13, 1e-15);
  select_param("lpn_model");
  type_value("none");
  ck_assert_int_eq(st.p.lpn_model, LPN_NONE);
  /* backspace and Ctrl-U edit the line */
  select_param("h");
  tui_state_key(&st, '\n', NULL);
  keys("9x");
  tui_state_key(&st, KEY_BACKSPACE, NULL);
  tui_state_key(&st, 21, NULL);
  keys("300 km");
  tui_state_key(&st, '\n', NULL);
  ck_assert_rel(st.p.h, 300e3, 1e-15);
}
END_TEST

/* Issue 9: "5 µm" stored 5 m, the µ's bytes dropped by the editor.  Every
 * spelling of micro the program prints or the unit parser takes. */
START_TEST(test_typed_micro) {
  static const char *const spellings[] = {"5 \u00b5m", "5 \u03bcm", "5 um",
                                          "5um", "5\u00b5m"};
  for (size_t i = 0; i < sizeof spellings / sizeof spellings[0]; i++) {
    fresh();
    select_param("wavelength");
    type_value(spellings[i]);
    ck_assert_msg(st.mode == TUI_MODE_NORMAL, "'%s' refused: %s", spellings[i],
                  st.edit_err);
    ck_assert_msg(fabs(st.p.wavelength / 5e-6 - 1.0) < 1e-15, "'%s' gave %g m",
                  spellings[i], st.p.wavelength);
  }
  /* Backspace takes the whole two-byte character, not half of it. */
  fresh();
  select_param("wavelength");
  tui_state_key(&st, '\n', NULL);
  keys("5 \u00b5");
  ck_assert_uint_eq(st.len, 4);
  tui_state_key(&st, KEY_BACKSPACE, NULL);
  ck_assert_str_eq(st.buf, "5 ");
  /* control characters, C1 ones included, type nothing */
  tui_state_key(&st, TUI_KEY_CHAR(0x85), NULL);
  tui_state_key(&st, 127, NULL); /* DEL: backspace */
  ck_assert_str_eq(st.buf, "5");
  keys(" \u03bcm");
  tui_state_key(&st, '\n', NULL);
  ck_assert_rel(st.p.wavelength, 5e-6, 1e-15);
  /* a full line takes no partial character */
  fresh();
  select_param("h");
  tui_state_key(&st, '\n', NULL);
  for (size_t i = 0; i < TUI_BUF_LEN; i++) keys("\u00b5");
  ck_assert_uint_eq(st.len, TUI_BUF_LEN - 2);
  ck_assert_uint_eq(strlen(st.buf), st.len);
}
END_TEST

/* What the program prints for a value reads back as that value: every
 * parameter's default, minimum and maximum as registry_format (the view
 * and --list-params) writes them, typed into the editor.  Six
 * significant digits are printed: 5e-6 relative is the rounding bound. */
START_TEST(test_printed_values_parse_back) {
  for (size_t i = 0; i < registry_count(); i++) {
    const registry_param *r = registry_at(i);
    const double vals[] = {r->def, r->min, r->max};
    for (size_t k = 0; k < 3; k++) {
      char text[96];
      fresh();
      /* the band's widest setting, so that every fmin is below fmax */
      st.p.fmax = registry_find("fmax")->max;
      registry_format(r, vals[k], text, sizeof text);
      select_param(r->name);
      type_value(text);
      ck_assert_msg(st.mode == TUI_MODE_NORMAL, "%s: '%s' refused: %s", r->name,
                    text, st.edit_err);
      double got = registry_get(&st.p, r);
      ck_assert_msg(got == vals[k] || fabs(got - vals[k]) <= 5e-6 * fabs(vals[k]),
                    "%s: '%s' read back as %.17g, not %.17g", r->name, text, got,
                    vals[k]);
    }
  }
}
END_TEST

START_TEST(test_validation_errors) {
  fresh();
  select_param("a0");
  double a0 = value("a0");
  unsigned long gen = st.param_gen;
  type_value("-1");
  ck_assert_int_eq(st.mode, TUI_MODE_EDIT); /* stays open */
  ck_assert_msg(st.edit_err[0] != '\0', "an inline error");
  ck_assert(value("a0") == a0);
  tui_state_key(&st, ESC, NULL);
  ck_assert_int_eq(st.mode, TUI_MODE_NORMAL);
  select_param("h");
  type_value("5 kg");
  ck_assert_int_eq(st.mode, TUI_MODE_EDIT);
  ck_assert_ptr_nonnull(strstr(st.edit_err, "unit"));
  tui_state_key(&st, ESC, NULL);
  type_value("abc");
  ck_assert_int_eq(st.mode, TUI_MODE_EDIT);
  tui_state_key(&st, ESC, NULL);
  ck_assert_int_eq(st.param_gen, gen);
  ck_assert_int_eq(st.dirty, 0);
  /* unknown name in find */
  keys("/nosuch\n");
  ck_assert_int_eq(st.status_error, 1);
  /* fmin above the band's automatic limit, as --set fmin=1 */
  select_param("fmin");
  type_value("1 Hz");
  ck_assert_int_eq(st.mode, TUI_MODE_EDIT);
  ck_assert_msg(strstr(st.edit_err, "not below the band's upper limit"), "%s",
                st.edit_err);
  tui_state_key(&st, ESC, NULL);
  ck_assert(value("fmin") == 1e-12);
}
END_TEST

START_TEST(test_undo_redo) {
  fresh();
  select_param("a0");
  double a0 = value("a0");
  keys("+");
  double a1 = value("a0");
  keys("+");
  double a2 = value("a0");
  keys("u");
  ck_assert(value("a0") == a1);
  keys("u");
  ck_assert(value("a0") == a0);
  ck_assert_int_eq(st.dirty, 0); /* back to the saved mission */
  keys("u");
  ck_assert_int_eq(st.status_error, 1); /* nothing left */
  tui_state_key(&st, CTRL_R, NULL);
  tui_state_key(&st, CTRL_R, NULL);
  ck_assert(value("a0") == a2);
  keys("u-"); /* a new change drops the redo list */
  ck_assert_int_eq(st.nredo, 0);
  /* a deep history keeps the newest TUI_UNDO_MAX steps */
  for (int i = 0; i < TUI_UNDO_MAX + 10; i++) keys(i % 2 ? "+" : "-");
  ck_assert_int_eq(st.nundo, TUI_UNDO_MAX);
}
END_TEST

START_TEST(test_reset) {
  fresh();
  select_param("a0");
  double a0 = value("a0");
  keys(">");
  select_param("h");
  keys(">");
  keys("r");
  ck_assert(value("h") == st.opened.h);
  ck_assert(value("a0") == a0 * 10);
  keys("R");
  ck_assert(value("a0") == a0);
  ck_assert_int_eq(st.dirty, 0);
  keys("u"); /* the reset is undoable */
  ck_assert(value("a0") == a0 * 10);
}
END_TEST

static results_set fake(double mdm, double L) {
  results_set r;
  memset(&r, 0, sizeof r);
  r.n = 2;
  snprintf(r.f[0].id, sizeof r.f[0].id, "O2");
  snprintf(r.f[1].id, sizeof r.f[1].id, "T3");
  r.f[0].mdm = mdm;
  r.f[1].mdm = mdm / 10;
  r.f[0].optimum.L = L;
  r.f[1].optimum.L = (double)NAN;
  r.tdi_gain = 10.0;
  return r;
}

START_TEST(test_baseline) {
  fresh();
  results_set r = fake(2e10, 1e5);
  tui_inputs in = {&r, 1, 0};
  tui_state_key(&st, 'b', &in);
  ck_assert_int_eq(st.baseline_on, 1);
  ck_assert(st.baseline.f[0].mdm == 2e10);
  ck_assert_rel(tui_ratio(1e10, st.baseline.f[0].mdm), 0.5, 1e-15);
  ck_assert(isnan(tui_ratio(1.0, 0.0)));
  ck_assert(isnan(tui_ratio((double)NAN, 1.0)));
  ck_assert(isnan(tui_ratio(1.0, (double)INFINITY)));
  tui_state_key(&st, 'b', &in);
  ck_assert_int_eq(st.baseline_on, 0);
  tui_state_key(&st, 'b', NULL); /* no results yet */
  ck_assert_int_eq(st.baseline_on, 0);
  ck_assert_int_eq(st.status_error, 1);
}
END_TEST

/* Issue 13: a baseline is another mission (each row against the same
 * formation there) or a formation (each row against that row, live); the
 * ratio column names it; B opens its line and Enter asks the application. */
START_TEST(test_baseline_other) {
  fresh();
  results_set r = fake(2e10, 1e5), other = fake(4e10, 1e5);
  other.f[0].status = 0;
  tui_state_baseline_mission(&st, &other, "grace-fo", -1);
  ck_assert_int_eq(st.baseline_on, TUI_BASELINE_MISSION);
  ck_assert_str_eq(st.baseline_name, "grace-fo");
  ck_assert_rel(tui_baseline_mdm(&st, &r, 1), 4e9, 1e-15); /* T3 there */
  ck_assert_rel(tui_ratio(r.f[1].mdm, tui_baseline_mdm(&st, &r, 1)), 0.5, 1e-15);
  tui_state_baseline_mission(&st, &other, "grace-fo:O2", 0);
  ck_assert_rel(tui_baseline_mdm(&st, &r, 1), 4e10, 1e-15); /* O2 there */
  tui_state_baseline_formation(&st, 0, "O2"); /* T3 against O2 */
  ck_assert_int_eq(st.baseline_on, TUI_BASELINE_FORMATION);
  ck_assert_rel(tui_ratio(r.f[1].mdm, tui_baseline_mdm(&st, &r, 1)), 0.1, 1e-15);
  r.f[0].mdm = 1e10; /* the formation baseline follows the results */
  ck_assert_rel(tui_ratio(r.f[1].mdm, tui_baseline_mdm(&st, &r, 1)), 0.2, 1e-15);
  ck_assert(isnan(tui_baseline_mdm(&st, &r, 5)));
  tui_state_key(&st, 'B', NULL);
  ck_assert_int_eq(st.mode, TUI_MODE_BASELINE);
  keys("grace-fo");
  tui_state_key(&st, '\n', NULL);
  ck_assert_int_eq(st.request, TUI_REQ_BASELINE);
  ck_assert_str_eq(st.buf, "grace-fo");
}
END_TEST

/* Issue 13: s opens the solve line on the selected parameter and
 * formation; Enter leaves the solving to the application. */
START_TEST(test_solve_line) {
  fresh();
  results_set r = fake(2e10, 1e5);
  tui_inputs in = {&r, 1, 0};
  select_param("P0");
  keys("f"); /* T3 */
  tui_state_key(&st, 's', &in);
  ck_assert_int_eq(st.mode, TUI_MODE_SOLVE);
  ck_assert_str_eq(st.buf, "P0: mdm_kg(T3)=");
  keys("0.3 Gt");
  tui_state_key(&st, '\n', &in);
  ck_assert_int_eq(st.request, TUI_REQ_SOLVE);
  ck_assert_str_eq(st.buf, "P0: mdm_kg(T3)=0.3 Gt");
  st.request = TUI_REQ_NONE;
  tui_state_key(&st, ESC, &in);
  ck_assert_int_eq(st.mode, TUI_MODE_NORMAL);
}
END_TEST

/* Issue 13: steps leave no float noise for the saved file: drift1 by 0.1
 * three times is 0.3, not 0.30000000000000004; P0 up and down a quarter
 * decade is 25 mW again, not 0.025000000000000005. */
START_TEST(test_step_no_float_noise) {
  fresh();
  select_param("drift1");
  keys("+++");
  ck_assert(value("drift1") == 0.3);
  keys("-----");
  ck_assert(value("drift1") == -0.2);
  select_param("P0");
  keys("+-");
  ck_assert(value("P0") == 0.025);
  keys("++++");
  ck_assert(value("P0") == 0.25);
}
END_TEST

/* Issue 13: Home/End and g/G go to the first and last row of the focused
 * panel; Enter in the results panel opens no parameter editor. */
START_TEST(test_first_last_and_enter) {
  fresh();
  select_param("P0");
  keys("G");
  ck_assert_int_eq(st.sel, st.nparams - 1);
  tui_state_key(&st, KEY_HOME, NULL);
  ck_assert_int_eq(st.sel, 0);
  tui_state_key(&st, KEY_END, NULL);
  ck_assert_int_eq(st.sel, st.nparams - 1);
  keys("\tG");
  ck_assert_int_eq(st.panel, TUI_PANEL_RESULTS);
  ck_assert_int_eq(st.frow, 9);
  st.hidden[0] = 1;
  keys("g");
  ck_assert_int_eq(st.frow, 1); /* the first visible row */
  unsigned long seq = st.status_seq;
  tui_state_key(&st, '\n', NULL);
  ck_assert_int_eq(st.mode, TUI_MODE_NORMAL);
  ck_assert_int_eq(st.status_error, 1);
  ck_assert(st.status_seq == seq + 1); /* a message the loop times out */
}
END_TEST

/* Issue 13: F4 and F3 ask before they drop unsaved changes; n keeps
 * the mission, y carries the request out. */
START_TEST(test_confirm_drop) {
  fresh();
  tui_inputs in = {NULL, 0, 3};
  tui_state_key(&st, KEY_F(4), &in);
  tui_state_key(&st, '\n', &in); /* clean: at once */
  ck_assert_int_eq(st.request, TUI_REQ_PRESET);
  st.request = TUI_REQ_NONE;
  keys("+");
  ck_assert_int_eq(st.dirty, 1);
  keys("p"); /* the letter of F4 */
  ck_assert_int_eq(st.mode, TUI_MODE_PRESETS);
  tui_state_key(&st, '\n', &in);
  ck_assert_int_eq(st.mode, TUI_MODE_CONFIRM);
  ck_assert_int_eq(st.request, TUI_REQ_NONE);
  keys("n");
  ck_assert_int_eq(st.request, TUI_REQ_NONE);
  ck_assert_int_eq(st.dirty, 1);
  tui_state_key(&st, KEY_F(3), &in);
  keys("other.cfg");
  tui_state_key(&st, '\n', &in);
  ck_assert_int_eq(st.mode, TUI_MODE_CONFIRM);
  keys("y");
  ck_assert_int_eq(st.request, TUI_REQ_LOAD);
  ck_assert_int_eq(st.confirmed, 1);
  ck_assert_str_eq(st.req_path, "other.cfg");
}
END_TEST

/* Issue 13: the spectrum's y range holds while the curves stay inside
 * it and follows them when they leave it. */
static void flat_spectrum(tui_spectrum *s, double lo, double hi) {
  memset(s, 0, sizeof *s);
  s->n = 2;
  s->fmin = 1e-4;
  s->fmax = 1e-1;
  for (int k = 0; k < TUI_CURVES; k++) {
    s->v[k][0] = lo;
    s->v[k][1] = hi;
  }
}

START_TEST(test_plot_range_held) {
  static tui_spectrum s;
  double lo = 0, hi = 0;
  flat_spectrum(&s, 1e-12, 1e-8);
  ck_assert_int_eq(tui_plot_hold(&s, &lo, &hi), 0);
  double lo0 = lo, hi0 = hi;
  ck_assert(lo0 <= -12 && hi0 >= -8);
  flat_spectrum(&s, 1e-11, 3e-10); /* inside: held, not shrunk */
  ck_assert_int_eq(tui_plot_hold(&s, &lo, &hi), 0);
  ck_assert(lo == lo0 && hi == hi0);
  flat_spectrum(&s, 1e-11, 3e-6); /* leaves at the top: follows */
  ck_assert_int_eq(tui_plot_hold(&s, &lo, &hi), 0);
  ck_assert(hi >= log10(3e-6) && lo == -11);
  s.n = 0;
  ck_assert_int_eq(tui_plot_hold(&s, &lo, &hi), -1);
}
END_TEST

START_TEST(test_optimum) {
  fresh();
  results_set r = fake(2e10, 123e3);
  tui_inputs stale = {&r, 0, 0}, ok = {&r, 1, 0};
  tui_state_key(&st, 'o', &stale);
  ck_assert_int_eq(st.status_error, 1);
  tui_state_key(&st, 'o', &ok);
  ck_assert_rel(st.p.L12, 123e3, 1e-15);
  ck_assert_rel(st.p.L23, 123e3, 1e-15);
  ck_assert_int_eq(st.status_error, 0);
  r.f[0].optimum.at_bound = 1; /* issue 13: an edge of the search warns */
  r.f[0].optimum.L = 1e7;
  tui_state_key(&st, 'o', &ok);
  ck_assert_rel(st.p.L12, 1e7, 1e-15);
  ck_assert_int_eq(st.status_error, 1);
  ck_assert_msg(strstr(st.status, "upper edge of the search") != NULL, "%s", st.status);
  keys("f"); /* T3: no optimum */
  ck_assert_int_eq(st.frow, 1);
  tui_state_key(&st, 'o', &ok);
  ck_assert_int_eq(st.status_error, 1);
}
END_TEST

START_TEST(test_rows_and_panels) {
  fresh();
  keys("\t");
  ck_assert_int_eq(st.panel, TUI_PANEL_RESULTS);
  tui_state_key(&st, KEY_DOWN, NULL);
  ck_assert_int_eq(st.frow, 1);
  keys("x");
  ck_assert_int_eq(st.hidden[1], 1);
  ck_assert_int_eq(st.frow, 2);
  tui_state_key(&st, KEY_UP, NULL);
  ck_assert_int_eq(st.frow, 0); /* skips the hidden row */
  keys("X");
  ck_assert_int_eq(st.hidden[1], 0);
  for (int i = 0; i < 20; i++) keys("x");
  int visible = 0;
  for (int i = 0; i < st.nforms; i++) visible += !st.hidden[i];
  ck_assert_int_eq(visible, 1); /* the last row stays */
  keys("\t");
  ck_assert_int_eq(st.panel, TUI_PANEL_PARAMS);
  tui_state_key(&st, KEY_NPAGE, NULL);
  ck_assert_int_eq(st.sel, 10);
  tui_state_fit(&st, 5);
  int line = tui_state_param_line(&st, st.sel);
  ck_assert(line >= st.pscroll && line < st.pscroll + 5);
  tui_state_click_param(&st, 3);
  ck_assert_int_eq(st.sel, 3);
}
END_TEST

START_TEST(test_requests) {
  fresh();
  tui_inputs in = {NULL, 0, 3};
  tui_state_key(&st, KEY_F(2), &in);
  ck_assert_int_eq(st.mode, TUI_MODE_SAVE);
  ck_assert_str_eq(st.buf, "m.cfg");
  tui_state_key(&st, 21, &in);
  keys("out.cfg\n");
  ck_assert_int_eq(st.request, TUI_REQ_SAVE);
  ck_assert_str_eq(st.req_path, "out.cfg");
  st.request = TUI_REQ_NONE;
  tui_state_key(&st, KEY_F(3), &in);
  keys("x.cfg");
  tui_state_key(&st, ESC, &in);
  ck_assert_int_eq(st.request, TUI_REQ_NONE);
  tui_state_key(&st, KEY_F(4), &in);
  tui_state_key(&st, KEY_DOWN, &in);
  tui_state_key(&st, KEY_DOWN, &in);
  tui_state_key(&st, KEY_DOWN, &in);
  tui_state_key(&st, '\n', &in);
  ck_assert_int_eq(st.request, TUI_REQ_PRESET);
  ck_assert_int_eq(st.req_index, 2);
  st.request = TUI_REQ_NONE;
  tui_state_key(&st, KEY_F(5), &in);
  ck_assert_int_eq(st.request, TUI_REQ_BATCH);
  st.request = TUI_REQ_NONE;
  tui_state_key(&st, KEY_F(7), &in);
  ck_assert_int_eq(st.request, TUI_REQ_THEME);
  st.request = TUI_REQ_NONE;
  tui_state_key(&st, '?', &in);
  ck_assert_int_eq(st.mode, TUI_MODE_HELP);
  tui_state_key(&st, ESC, &in);
  ck_assert_int_eq(st.mode, TUI_MODE_NORMAL);
  /* quit: at once when clean, asks when dirty */
  keys("q");
  ck_assert_int_eq(st.request, TUI_REQ_QUIT);
  st.request = TUI_REQ_NONE;
  keys("+");
  tui_state_key(&st, KEY_F(10), &in);
  ck_assert_int_eq(st.mode, TUI_MODE_CONFIRM);
  keys("n");
  ck_assert_int_eq(st.request, TUI_REQ_NONE);
  keys("qy");
  ck_assert_int_eq(st.request, TUI_REQ_QUIT);
  /* after a save the mission is clean */
  tui_state_saved(&st, "out.cfg");
  ck_assert_int_eq(st.dirty, 0);
  ck_assert_str_eq(st.path, "out.cfg");
}
END_TEST

START_TEST(test_key_table) {
  int seen[TUI_ACT_COUNT] = {0};
  for (int i = 0; i < tui_keys_count(); i++) {
    const tui_key *k = tui_keys_at(i);
    ck_assert(k->action > TUI_ACT_NONE && k->action < TUI_ACT_COUNT);
    seen[k->action]++;
    ck_assert(k->names[0] && k->help[0] && k->keys[0]);
    for (int j = 0; j < TUI_KEYS_PER_ACTION && k->keys[j]; j++)
      ck_assert_msg(tui_keys_action(k->keys[j]) == k->action,
                    "key %d of '%s' is bound twice", k->keys[j], k->names);
  }
  for (int a = TUI_ACT_NONE + 1; a < TUI_ACT_COUNT; a++)
    ck_assert_msg(seen[a] == 1, "action %d has %d table entries", a, seen[a]);
  ck_assert_ptr_null(tui_keys_at(tui_keys_count()));
  ck_assert_int_eq(tui_keys_action('Z'), TUI_ACT_NONE);
}
END_TEST

/* The man page's key list is the generated one, byte for byte. */
START_TEST(test_man_page_keys) {
  char path[1024], *want = NULL, *page;
  size_t wlen = 0;
  snprintf(path, sizeof path, "%s/doc/georeport.1", testutil_srcdir());
  FILE *f = fopen(path, "r");
  ck_assert_msg(f != NULL, "cannot open %s", path);
  page = calloc(1, 1 << 17);
  size_t n = fread(page, 1, (1 << 17) - 1, f);
  fclose(f);
  page[n] = '\0';
  FILE *m = open_memstream(&want, &wlen);
  tui_keys_man(m);
  fclose(m);
  const char *begin = strstr(page, ".\\\" BEGIN KEYS\n");
  const char *end = strstr(page, ".\\\" END KEYS\n");
  ck_assert_msg(begin && end && end > begin, "KEYS markers missing in %s", path);
  begin += strlen(".\\\" BEGIN KEYS\n");
  ck_assert_msg((size_t)(end - begin) == wlen && memcmp(begin, want, wlen) == 0,
                "doc/georeport.1 is out of date: paste the output of "
                "'tests/test_tui_state --man-keys' between the KEYS markers");
  free(want);
  free(page);
}
END_TEST

START_TEST(test_canvas) {
  static tui_canvas c;
  tui_canvas_init(&c, 10, 5, 1);
  ck_assert_int_eq(tui_canvas_dots_x(&c), 20);
  ck_assert_int_eq(tui_canvas_dots_y(&c), 20);
  tui_canvas_dot(&c, 0, 0, 2);
  tui_canvas_dot(&c, 1, 3, 2);
  ck_assert_int_eq(c.dots[0][0], 0x01 | 0x80);
  ck_assert_uint_eq(tui_canvas_braille(c.dots[0][0]), 0x2881u);
  ck_assert_int_eq(c.curve[0][0], 2);
  tui_canvas_dot(&c, 100, 100, 1); /* clipped */
  tui_canvas_line(&c, 0, 19, 19, 19, 3);
  for (int x = 0; x < 10; x++) ck_assert_int_eq(c.dots[4][x], 0x40 | 0x80);
  tui_canvas_init(&c, 4, 2, 0);
  tui_canvas_line(&c, 0, 0, 3, 1, 0);
  ck_assert(c.dots[0][0] && c.dots[1][3]);
}
END_TEST

START_TEST(test_layout) {
  tui_layout l;
  tui_layout_compute(&l, 23, 80, 10);
  ck_assert_int_eq(l.too_small, 1);
  tui_layout_compute(&l, 24, 79, 10);
  ck_assert_int_eq(l.too_small, 1);
  int sizes[][2] = {{24, 80}, {40, 120}, {60, 200}, {30, 100}};
  for (size_t i = 0; i < sizeof sizes / sizeof sizes[0]; i++) {
    tui_layout_compute(&l, sizes[i][0], sizes[i][1], 10);
    ck_assert_int_eq(l.too_small, 0);
    const tui_rect *all[] = {&l.table, &l.params, &l.help, &l.spectrum, &l.budget,
                             &l.headline};
    for (size_t k = 0; k < sizeof all / sizeof all[0]; k++) {
      ck_assert(all[k]->y >= 1 && all[k]->y + all[k]->h <= l.rows - 2);
      ck_assert(all[k]->x >= 0 && all[k]->x + all[k]->w <= l.cols);
    }
    ck_assert(l.table.w >= TUI_TABLE_W);
    ck_assert(l.params.h >= 3 && l.spectrum.h >= 5);
    ck_assert(l.params.x + l.params.w <= l.spectrum.x);
  }
}
END_TEST

static Suite *suite(void) {
  Suite *s = suite_create("tui_state");
  TCase *tc = tcase_create("core");
  tcase_add_test(tc, test_order_grouped);
  tcase_add_test(tc, test_step_log);
  tcase_add_test(tc, test_step_linear_and_choice);
  tcase_add_test(tc, test_step_at_range_end);
  tcase_add_test(tc, test_typed_units);
  tcase_add_test(tc, test_typed_micro);
  tcase_add_test(tc, test_printed_values_parse_back);
  tcase_add_test(tc, test_validation_errors);
  tcase_add_test(tc, test_undo_redo);
  tcase_add_test(tc, test_reset);
  tcase_add_test(tc, test_baseline);
  tcase_add_test(tc, test_baseline_other);
  tcase_add_test(tc, test_step_no_float_noise);
  tcase_add_test(tc, test_first_last_and_enter);
  tcase_add_test(tc, test_confirm_drop);
  tcase_add_test(tc, test_plot_range_held);
  tcase_add_test(tc, test_solve_line);
  tcase_add_test(tc, test_optimum);
  tcase_add_test(tc, test_rows_and_panels);
  tcase_add_test(tc, test_requests);
  tcase_add_test(tc, test_key_table);
  tcase_add_test(tc, test_man_page_keys);
  tcase_add_test(tc, test_canvas);
  tcase_add_test(tc, test_layout);
  suite_add_tcase(s, tc);
  return s;
}

int main(int argc, char **argv) {
  if (argc > 1 && strcmp(argv[1], "--man-keys") == 0) {
    tui_keys_man(stdout);
    return 0;
  }
  /* the view's own LC_CTYPE: keys() decodes UTF-8 as get_wch does */
  if (!setlocale(LC_CTYPE, "C.UTF-8")) {
    fputs("no C.UTF-8 locale: skipped\n", stderr);
    return 77;
  }
  return testutil_run(suite());
}
