/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The solve dialog's request (issue 13): "PARAM: RESULT=VALUE" through
 * the model's solve_run on the formations of the view, then PARAM is set
 * like a typed value (undo brings the old one back).  A problem keeps
 * the line open with the reason, as the value editor does.  The field
 * resolution is the field panel's: its quick-look mission, Love numbers
 * and threshold. */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "app.h"
#include "config/cfgdoc.h"
#include "model/solve.h"

/* Splits "PARAM: GOAL" in place; the goal, or NULL without a colon. */
static char *split_param(char *text) {
  char *colon = strchr(text, ':');
  if (!colon) return NULL;
  *colon = '\0';
  char *end = colon;
  while (end > text && end[-1] == ' ') *--end = '\0';
  while (*text == ' ') memmove(text, text + 1, strlen(text));
  return colon + 1;
}

/* The line stays open with the problem under it. */
static void keep_open(tui_state *st, const char *why, const char *what) {
  snprintf(st->edit_err, sizeof st->edit_err, "%s%s", why, what);
  st->mode = TUI_MODE_SOLVE;
}

static const engine_formation *find_form(const tui_app *a, const char *id) {
  for (int i = 0; i < a->nforms; i++)
    if (strcmp(a->forms[i].def.id, id) == 0) return &a->forms[i];
  return NULL;
}

/* What the registry range gives, when no value reaches the target; an
 * end where the field resolution is undefined is finer than the panel's
 * degree resolves. */
static void unreachable(tui_state *st, const tui_field *fd, const registry_param *r,
                        const solve_result_name *rn, double target,
                        const solve_outcome *so) {
  char lo[48], hi[48], label[64], least[24];
  registry_format(r, so->lo, lo, sizeof lo);
  registry_format(r, so->hi, hi, sizeof hi);
  solve_result_label(rn, label, sizeof label);
  if (rn->q->field && (isnan(so->at_lo) || isnan(so->at_hi)))
    snprintf(least, sizeof least, "< %.0f", FIELD_HALF_WAVELENGTH_KM / fd->s.degree);
  else
    snprintf(least, sizeof least, "%.4g", so->min);
  cfg_snprintf(st->edit_err, sizeof st->edit_err, /* cut to the line */
               "no %s from %s to %s gives %s = %.4g; the range gives %s to %.4g",
               r->name, lo, hi, label, target, least, so->max);
  st->mode = TUI_MODE_SOLVE;
}

static void run(tui_app *a, const registry_param *r, const solve_result_name *rn,
                double target) {
  tui_state *st = a->st;
  const engine_formation *forms = a->forms;
  int n = a->nforms;
  char label[64];
  solve_result_label(rn, label, sizeof label);
  if (rn->q->per_formation) {
    forms = find_form(a, rn->form);
    n = 1;
    if (!forms) {
      keep_open(st, "not a formation of the table: ", rn->form);
      return;
    }
  }
  const tui_field *fd = &a->field;
  solve_field field = {fd->s, fd->love, fd->threshold};
  if (rn->q->field && !fd->have_love) {
    keep_open(st, "the field resolution needs the Love numbers: ",
              "data/love_numbers.txt could not be read");
    return;
  }
  solve_outcome so;
  int rc = solve_run(rn, target, r, &st->p, forms, n, &field, &so);
  if (rc == GSL_EDOM) {
    unreachable(st, fd, r, rn, target, &so);
  } else if (rc) {
    keep_open(st, "the search failed: ", gsl_strerror(rc));
  } else {
    st->mode = TUI_MODE_NORMAL;
    if (tui_state_set_value(st, tui_registry_index(r), so.value)) {
      size_t n0 = strlen(st->status);
      snprintf(st->status + n0, sizeof st->status - n0, ": %s = %.6g (solved)",
               label, so.achieved);
    }
  }
}

void tui_app_solve(tui_app *a) {
  tui_state *st = a->st;
  char text[TUI_BUF_LEN], err[TUI_MSG_LEN];
  snprintf(text, sizeof text, "%s", st->buf);
  char *goal = split_param(text);
  st->mode = TUI_MODE_SOLVE;
  if (!goal) {
    keep_open(st, "expected PARAM: RESULT=VALUE, e.g. P0: qn_share(O2)=0.5", "");
    return;
  }
  const registry_param *r = registry_find(text);
  if (!r) {
    const char *s = registry_suggest(text);
    snprintf(err, sizeof err, "unknown parameter '%.40s'%s%s%s", text,
             s ? "; did you mean " : "", s ? s : "", s ? "?" : "");
    keep_open(st, err, "");
    return;
  }
  if (r->kind != PARAM_REAL) {
    keep_open(st, r->name, " is a choice, not a number to solve for");
    return;
  }
  solve_result_name rn;
  double target;
  if (solve_parse_goal(goal, &rn, &target, err, sizeof err)) {
    keep_open(st, err, "");
    return;
  }
  run(a, r, &rn, target);
}
