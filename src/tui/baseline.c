/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The B request (issue 13): what the results are compared with.  A
 * formation id of the table compares every row with that row of the
 * current results ("T3 against O2"); a preset name or a mission file
 * compares every row with the same formation in that mission, computed
 * here once over the view's formations; "grace-fo:O2" compares every row
 * with O2 in that mission. */
#include "config.h"

#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "app.h"

static int form_row(const tui_app *a, const char *id) {
  for (int i = 0; i < a->nforms && i < RESULTS_MAX_FORMATIONS; i++)
    if (strcmp(a->forms[i].def.id, id) == 0) return i;
  return -1;
}

static int preset_index(const tui_app *a, const char *name) {
  for (int i = 0; i < a->npresets; i++)
    if (strcmp(a->preset_names[i], name) == 0) return i;
  return -1;
}

/* The mission named by text: a preset first, then a file. */
static int other_mission(tui_app *a, const char *text, mission *m, char *err,
                         size_t errlen) {
  if (preset_index(a, text) >= 0) {
    mission_defaults(m);
    return mission_load_preset(text, m, err, errlen);
  }
  return tui_app_load_mission(a, text, m, err, errlen);
}

static void keep_open(tui_state *st, const char *why) {
  size_t n = strlen(why);
  if (n >= sizeof st->edit_err) n = sizeof st->edit_err - 1; /* cut */
  memcpy(st->edit_err, why, n);
  st->edit_err[n] = '\0';
  st->mode = TUI_MODE_BASELINE;
}

void tui_app_baseline(tui_app *a) {
  tui_state *st = a->st;
  static mission m;        /* kept off the stack */
  static results_set r;
  char text[TUI_BUF_LEN], err[512];
  snprintf(text, sizeof text, "%s", st->buf);
  snprintf(a->baseline_text, sizeof a->baseline_text, "%s", text); /* kept */
  st->mode = TUI_MODE_NORMAL;
  if (!text[0]) {
    keep_open(st, "a preset, a mission file or a formation id, please");
    return;
  }
  int row = form_row(a, text);
  if (row >= 0) {
    tui_state_baseline_formation(st, row, text);
    tui_app_field_baseline(a, NULL);
    return;
  }
  char *colon = strrchr(text, ':'); /* MISSION:ID */
  if (colon && (row = form_row(a, colon + 1)) >= 0) {
    *colon = '\0';
  } else if (colon) {
    keep_open(st, "after ':' a formation id of the table, please");
    return;
  }
  if (other_mission(a, text, &m, err, sizeof err) != 0) {
    keep_open(st, err);
    return;
  }
  int rc = results_compute(&m.p, a->forms, a->nforms, RESULTS_ALL, &r);
  if (rc) {
    snprintf(err, sizeof err, "computing %s failed: %s", text, gsl_strerror(rc));
    keep_open(st, err);
    return;
  }
  if (row >= 0) *colon = ':'; /* the name shows what is divided by what */
  const char *slash = strrchr(text, '/');
  tui_state_baseline_mission(st, &r, slash ? slash + 1 : text, row);
  tui_app_field_baseline(a, &m.p);
}
