/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The parameter panel: every registry parameter under its group, the
 * selected one's help line (or, while typing, the parsed value or the
 * validation error) below. */
#include "config.h"

#include <curses.h>
#include <stdio.h>
#include <string.h>

#include "colors.h"
#include "draw.h"
#include "config/registry.h"

#define TUI_EDIT_SHOWN 80 /* bytes of the line shown in the value column */

/* The end of the line being typed, from a character boundary: what fits
 * in the value column, the last typed character always in view. */
static const char *edit_tail(const tui_state *st) {
  size_t start = st->len;
  while (start > 0 && st->len - tui_utf8_back(st->buf, start) <= TUI_EDIT_SHOWN)
    start = tui_utf8_back(st->buf, start);
  return st->buf + start;
}

static void param_row(const tui_view *v, int y, int pos) {
  const tui_state *st = v->st;
  const tui_rect *r = &v->lay.params;
  const registry_param *p = registry_at((size_t)st->order[pos]);
  char val[96];
  int sel = pos == st->sel;
  int attr = sel && st->panel == TUI_PANEL_PARAMS ? tui_attr(TUI_ROLE_SELECTED)
             : sel ? (int)A_BOLD : (int)A_NORMAL;
  if (sel && st->mode == TUI_MODE_EDIT)
    snprintf(val, sizeof val, "[%.80s_]", edit_tail(st));
  else
    registry_format(p, registry_get(&st->p, p), val, sizeof val);
  int changed = registry_get(&st->p, p) != registry_get(&st->opened, p);
  /* the symbol column only where the value still fits beside it */
  if (r->w >= 46)
    tui_putf(y, r->x, r->w, attr, "%c%-12.12s %-9.9s%c%s", sel ? '>' : ' ', p->name,
             p->ascii, changed ? '*' : ' ', val);
  else
    tui_putf(y, r->x, r->w, attr, "%c%-12.12s%c%s", sel ? '>' : ' ', p->name,
             changed ? '*' : ' ', val);
  if (sel) { /* the bar spans the panel */
    int used = getcurx(stdscr) - r->x;
    attrset((attr_t)attr);
    for (int x = r->x + used; x < r->x + r->w; x++) mvaddch(y, x, ' ');
    attrset(A_NORMAL);
  }
}

/* Text over the lines of r, broken at spaces. */
static void wrap(const tui_rect *r, int attr, const char *text) {
  for (int y = 0; y < r->h && *text; y++) {
    int n = (int)strlen(text);
    if (n > r->w) {
      n = r->w;
      while (n > r->w / 2 && text[n] != ' ') n--;
    }
    tui_putf(r->y + y, r->x, r->w, attr, "%.*s", n, text);
    text += n;
    while (*text == ' ') text++;
  }
}

static void help_line(const tui_view *v) {
  const tui_state *st = v->st;
  const tui_rect *r = &v->lay.help;
  const registry_param *p = registry_at((size_t)tui_state_param(st));
  if (!p) return;
  if (st->mode == TUI_MODE_EDIT) {
    char err[TUI_MSG_LEN], val[96];
    double x;
    if (st->edit_err[0])
      tui_put(r->y, r->x, r->w, tui_attr(TUI_ROLE_ERROR), st->edit_err);
    else if (st->len && registry_parse(p, st->buf, &x, err, sizeof err) == 0) {
      registry_format(p, x, val, sizeof val);
      tui_putf(r->y, r->x, r->w, A_NORMAL, "= %s (Enter sets, Esc cancels)", val);
    } else if (st->len)
      tui_put(r->y, r->x, r->w, tui_attr(TUI_ROLE_STALE), err);
    else
      tui_putf(r->y, r->x, r->w, A_NORMAL, "type a value for %s [%s]", p->name,
               p->unit[0] ? p->unit : "1");
    return;
  }
  char text[512];
  snprintf(text, sizeof text, "%s [%s]: %s", p->ascii, p->unit[0] ? p->unit : "1", p->help);
  wrap(r, tui_attr(TUI_ROLE_STALE), text);
}

void tui_draw_params(const tui_view *v) {
  const tui_state *st = v->st;
  const tui_rect *r = &v->lay.params;
  int line = 0, y = r->y;
  for (int pos = 0; pos < st->nparams; pos++) {
    const registry_param *p = registry_at((size_t)st->order[pos]);
    int header = pos == 0 ||
                 strcmp(p->group, registry_at((size_t)st->order[pos - 1])->group) != 0;
    if (header) {
      if (line >= st->pscroll && y < r->y + r->h)
        tui_put(y++, r->x, r->w, tui_attr(TUI_ROLE_HEADER), p->group);
      line++;
    }
    if (line >= st->pscroll && y < r->y + r->h) param_row(v, y++, pos);
    line++;
  }
  help_line(v);
}
