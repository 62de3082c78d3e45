/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The field panel (issue 11): the quick-look degree errors of the
 * selected formation, of its baseline (the table's: pinned, another
 * mission, another formation) and Kaula's rule, log y over the degree l,
 * in the spectrum's place; and the results table's columns of the MDM
 * as equivalent water height and the resolution.  Reads a tui_field (field.h); computes nothing. */
#include "config.h"

#include <curses.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "colors.h"
#include "draw.h"

#define YLAB_W 6       /* "1e-12 ", as the spectrum's */
#define MAX_DECADES 14
#define NCURVES 3      /* the formation, its baseline, Kaula's rule */

/* Curve colours: the spectrum's signal (bold in mono), total and an. */
static const int curve_colour[NCURVES] = {0, TUI_CURVES - 1, 1};

typedef struct {
  const tui_field_curves *c[NCURVES];
  const char *name[NCURVES];
} curve_set;

static int usable(const tui_field_curves *c) {
  return c && c->status == GSL_SUCCESS;
}

/* The decades the drawn curves span, at most MAX_DECADES below the top. */
static int y_range(const curve_set *cs, int q, double *lo, double *hi) {
  double mn = (double)INFINITY, mx = -(double)INFINITY;
  for (int k = 0; k < NCURVES; k++)
    for (int i = 0; usable(cs->c[k]) && i < TUI_FIELD_NL; i++) {
      double y = cs->c[k]->v[q][i];
      if (!(y > 0.0 && isfinite(y))) continue;
      mn = fmin(mn, log10(y));
      mx = fmax(mx, log10(y));
    }
  if (!(mx >= mn)) return -1;
  *hi = ceil(mx + 1e-9);
  *lo = floor(mn);
  if (*hi - *lo < 2) *lo = *hi - 2;
  if (*hi - *lo > MAX_DECADES) *lo = *hi - MAX_DECADES;
  return 0;
}

static void plot(tui_canvas *cv, const curve_set *cs, int q, double lo, double hi) {
  int dx = tui_canvas_dots_x(cv), dy = tui_canvas_dots_y(cv);
  for (int k = NCURVES - 1; k >= 0; k--) { /* the formation on top */
    int have = 0, px = 0, py = 0;
    for (int i = 0; usable(cs->c[k]) && i < TUI_FIELD_NL; i++) {
      double y = cs->c[k]->v[q][i];
      if (!(y > 0.0 && isfinite(y))) {
        have = 0;
        continue;
      }
      int x = (int)lround((double)i / (TUI_FIELD_NL - 1) * (dx - 1));
      double yy = (hi - log10(y)) / (hi - lo) * (dy - 1);
      int iy = (int)lround(yy > dy ? dy : yy);
      if (have) tui_canvas_line(cv, px, py, x, iy, curve_colour[k]);
      else tui_canvas_dot(cv, x, iy, curve_colour[k]);
      px = x;
      py = iy;
      have = 1;
    }
  }
}

/* The degrees along the bottom: '+' every ten, labelled where they fit. */
static void x_axis(const tui_rect *r, int pw) {
  int y = r->y + r->h - 2, x0 = r->x + YLAB_W, last = -10;
  mvhline(y, x0, '-', pw);
  for (int l = 10; l <= TUI_FIELD_DEGREE; l += 10) {
    int x = (int)lround((double)(l - 2) / (TUI_FIELD_NL - 1) * (pw - 1));
    mvaddch(y, x0 + x, '+');
    char lab[8];
    int n = snprintf(lab, sizeof lab, "%d", l), lx = x - n / 2;
    if (lx > last + 1 && lx + n <= pw) {
      tui_put(y + 1, x0 + lx, n, A_NORMAL, lab);
      last = lx + n;
    }
  }
  tui_put(y + 1, r->x, YLAB_W, A_NORMAL, "l");
}

/* The legend's items: "-O2 " (braille, in the curve's colour) or
 * "*=O2 " (markers); "(b: baseline)" while there is none.  Drawn at (y, x)
 * when draw; returns the width. */
static int legend(const tui_view *v, const curve_set *cs, int y, int x, int draw) {
  const tui_rect *r = &v->lay.spectrum;
  int braille = v->utf8 && !tui_colors_mono(), w = 0, q = v->st->field_q;
  for (int k = 0; k < NCURVES; k++) {
    if (!usable(cs->c[k])) continue;
    char item[96], ratio[40] = "";
    /* the baseline's entry: the formation's value over its at degree N */
    if (k == 1 && usable(cs->c[0])) {
      tui_format_value(cs->c[0]->v[q][TUI_FIELD_NL - 1], cs->c[1]->v[q][TUI_FIELD_NL - 1], 1,
                       ratio, sizeof ratio - 4);
      snprintf(ratio + strlen(ratio), 4, "@%d", TUI_FIELD_DEGREE);
    }
    int n = braille ? snprintf(item, sizeof item, "-%s%s%s ", cs->name[k], ratio[0] ? " " : "",
                               ratio)
                    : snprintf(item, sizeof item, "%c=%s%s%s ",
                               tui_curve_marker(curve_colour[k]), cs->name[k],
                               ratio[0] ? " " : "", ratio);
    int attr = tui_colors_mono() ? (int)A_NORMAL : tui_attr(TUI_ROLE_CURVE + curve_colour[k]);
    if (draw && x + w < r->x + r->w) tui_put(y, x + w, r->x + r->w - x - w, attr, item);
    w += n;
  }
  if (!cs->c[1] && draw && x + w < r->x + r->w)
    tui_put(y, x + w, r->x + r->w - x - w, tui_attr(TUI_ROLE_STALE), "(b: baseline)");
  return w + (cs->c[1] ? 0 : 13);
}

/* "Field T3  EWH_l [m]" and the stale mark, then the legend beside it,
 * or on the next line when it would be cut there.  Returns the lines
 * taken. */
static int header(const tui_view *v, const curve_set *cs, const char *id, int stale) {
  const tui_rect *r = &v->lay.spectrum;
  int q = v->st->field_q;
  char title[96];
  int n = snprintf(title, sizeof title, "Field %s  %s [%s]%s ", id,
                   tui_field_quantity_axis(q), tui_field_quantity_unit(q),
                   stale ? "~" : "");
  tui_put(r->y, r->x, r->w, tui_attr(TUI_ROLE_HEADER), title);
  int below = n + legend(v, cs, 0, 0, 0) > r->w;
  legend(v, cs, r->y + below, below ? r->x + YLAB_W : r->x + n, 1);
  return 1 + below;
}

/* Why there is no curve: one line under the header. */
static int no_curve(const tui_view *v, const tui_field_curves *c, const char *id) {
  const tui_rect *r = &v->lay.spectrum;
  if (!v->field->have_love)
    tui_put(r->y + 1, r->x, r->w, tui_attr(TUI_ROLE_ERROR),
            "no Love numbers (data/love_numbers.txt): no field errors");
  else if (c->status == TUI_FIELD_PENDING)
    tui_putf(r->y + 1, r->x, r->w, tui_attr(TUI_ROLE_STALE),
             "computing the quick-look errors of %s ...", id);
  else if (c->status != GSL_SUCCESS)
    tui_putf(r->y + 1, r->x, r->w, tui_attr(TUI_ROLE_ERROR), "%s: quick-look failed: %s",
             id, gsl_strerror(c->status));
  else
    return 0;
  return 1;
}

void tui_draw_field(const tui_view *v) {
  static tui_canvas cv; /* 160 kB: off the stack */
  tui_rect r0 = v->lay.spectrum, *r = &r0;
  const tui_field *fd = v->field;
  int row = v->st->frow, q = v->st->field_q, pw = r->w - YLAB_W, ph = r->h - 4;
  if (pw < 4 || ph < 2 || row < 0 || row >= fd->nforms) return;
  const char *id = fd->forms[row].def.id;
  const tui_field_curves *cur = &fd->shown[row];
  curve_set cs = {{cur, tui_field_baseline_of(fd, row), &fd->kaula},
                  {id, fd->base_name, "Kaula"}};
  double lo, hi;
  int lines = header(v, &cs, id, cur->gen != fd->gen);
  if (no_curve(v, cur, id) || y_range(&cs, q, &lo, &hi) != 0) return;
  /* the plot under the header's lines: r is the panel less the first */
  r->y += lines - 1;
  r->h -= lines - 1;
  ph = r->h - 3;
  tui_canvas_init(&cv, pw, ph, v->utf8 && !tui_colors_mono());
  plot(&cv, &cs, q, lo, hi);
  tui_plot_paint(v, &cv, r->y + 1, r->x + YLAB_W);
  tui_plot_y_axis(r, ph, lo, hi);
  x_axis(r, pw);
}

/* The field columns that fit in w: EWH and the resolution, or (a
 * narrow table with a baseline column) the resolution alone. */
#define EWH_W 9
#define RES_W 6 /* "10000~" */
#define RES_MIN 5 /* "10000": the stale mark may be cut, not the number */
static int field_columns(int w) { return w >= EWH_W + RES_W ? 2 : w >= RES_MIN ? 1 : 0; }

int tui_draw_field_header(const tui_view *v, int y, int x) {
  int w = v->lay.table.x + v->lay.table.w - x, n = field_columns(w);
  if (n) tui_putf(y, x, w, tui_attr(TUI_ROLE_HEADER), "%-*s%s", n == 2 ? EWH_W : 0,
                  n == 2 ? "EWH [m]" : "", "res");
  return n == 2 ? EWH_W + RES_W : n ? RES_W : 0;
}

/* The resolution: stale ('~') until the newest parameters' arrives;
 * "<333" when the cumulative EWH stays below the threshold up to degree
 * N (finer than 20000 km / N).  Absolute values: the MDM/baseline column
 * holds the comparison (a baseline may be another mission). */
static void resolution(const tui_field_curves *c, char *buf, size_t len) {
  if (c->status == TUI_FIELD_PENDING)
    snprintf(buf, len, "...");
  else if (c->status != GSL_SUCCESS)
    snprintf(buf, len, "failed");
  else if (isnan(c->resolution_km))
    snprintf(buf, len, "<%.0f", FIELD_HALF_WAVELENGTH_KM / TUI_FIELD_DEGREE);
  else
    snprintf(buf, len, "%.0f", c->resolution_km);
}

int tui_draw_field_cells(const tui_view *v, int y, int x, int i) {
  const results_formation *f = &v->c->shown.f[i];
  const tui_field_curves *c = &v->field->shown[i];
  int w = v->lay.table.x + v->lay.table.w - x, n = field_columns(w);
  char ewh[32], res[32];
  tui_format_value(f->mdm_ewh, 0, 0, ewh, sizeof ewh);
  resolution(c, res, sizeof res);
  int stale = c->gen != v->field->gen && c->status != TUI_FIELD_PENDING;
  if (n == 2) tui_put(y, x, EWH_W, A_NORMAL, ewh);
  if (n == 2) x += EWH_W;
  if (n)
    tui_putf(y, x, w < RES_W ? w : RES_W, stale ? tui_attr(TUI_ROLE_STALE) : (int)A_NORMAL,
             "%s%s", res, stale ? "~" : "");
  return n == 2 ? EWH_W + RES_W : n ? RES_W : 0;
}
