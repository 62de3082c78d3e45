/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The live spectrum of the shown formation (log-log, braille or ASCII,
 * colour per curve, decade ticks, legend, signal-above-noise band) and
 * its noise budget bars. */
#include "config.h"

#include <curses.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <wchar.h>

#include "canvas.h"
#include "colors.h"
#include "draw.h"

#define YLAB_W 6       /* "1e-12 " */
#define MAX_DECADES 14 /* below that the plot would be a flat line */

static const char *const curve_name[TUI_CURVES] = {"signal", "an", "lpn",
                                                   "qn",     "ng", "total"};

/* The colour travels as setcchar's pair argument: the A_COLOR bits of
 * attr alone are replaced by that pair (0 drew every curve uncoloured). */
static void put_wide(int y, int x, unsigned code, int attr) {
  wchar_t wc[2] = {(wchar_t)code, L'\0'};
  cchar_t cc;
  setcchar(&cc, wc, (attr_t)attr & ~A_COLOR, (short)PAIR_NUMBER(attr), NULL);
  mvadd_wch(y, x, &cc);
}

/* The decades the curves span (mn, mx: their log10 extremes), at most
 * MAX_DECADES below the top. */
static int y_extent(const tui_spectrum *s, int *drawn, double *mn, double *mx,
                    double *lo, double *hi) {
  *mn = (double)INFINITY;
  *mx = -(double)INFINITY;
  for (int k = 0; k < TUI_CURVES; k++) {
    drawn[k] = 0;
    for (int i = 0; i < s->n; i++)
      if (s->v[k][i] > 0.0 && isfinite(s->v[k][i])) {
        double l = log10(s->v[k][i]);
        *mn = fmin(*mn, l);
        *mx = fmax(*mx, l);
        drawn[k] = 1;
      }
  }
  if (!(*mx >= *mn)) return -1;
  *hi = ceil(*mx + 1e-9);
  *lo = floor(*mn);
  if (*hi - *lo < 2) *lo = *hi - 2;
  if (*hi - *lo > MAX_DECADES) *lo = *hi - MAX_DECADES;
  return 0;
}

int tui_plot_hold(const tui_spectrum *s, double *lo, double *hi) {
  int drawn[TUI_CURVES];
  double mn, mx, nlo, nhi;
  if (s->n < 2 || y_extent(s, drawn, &mn, &mx, &nlo, &nhi) != 0) return -1;
  /* a curve below a clipped (MAX_DECADES) range does not count as leaving */
  int inside = *hi > *lo && fmax(mn, nlo) >= *lo && mx <= *hi;
  if (!inside) {
    *lo = nlo;
    *hi = nhi;
  }
  return 0;
}

static void plot_curves(tui_canvas *cv, const tui_spectrum *s, const int *drawn,
                        double lo, double hi) {
  int dx = tui_canvas_dots_x(cv), dy = tui_canvas_dots_y(cv);
  double lf0 = log10(s->fmin), lf1 = log10(s->fmax);
  /* noises first, the total over them, the signal on top */
  static const int order[TUI_CURVES] = {1, 2, 3, 4, 5, 0};
  for (int o = 0; o < TUI_CURVES; o++) {
    int k = order[o], have = 0, px = 0, py = 0;
    if (!drawn[k]) continue;
    for (int i = 0; i < s->n; i++) {
      double v = s->v[k][i];
      if (!(v > 0.0 && isfinite(v))) {
        have = 0;
        continue;
      }
      int x = (int)lround((log10(s->f[i]) - lf0) / (lf1 - lf0) * (dx - 1));
      double yy = (hi - log10(v)) / (hi - lo) * (dy - 1);
      if (yy > dy) yy = dy; /* clip far below the range to just off the edge */
      int y = (int)lround(yy);
      if (have) tui_canvas_line(cv, px, py, x, y, k);
      else tui_canvas_dot(cv, x, y, k);
      px = x;
      py = y;
      have = 1;
    }
  }
}

static void paint_canvas(const tui_view *v, const tui_canvas *cv, int y0, int x0) {
  for (int y = 0; y < cv->h; y++)
    for (int x = 0; x < cv->w; x++) {
      if (!cv->dots[y][x]) continue;
      int k = cv->curve[y][x];
      int attr = tui_colors_mono() ? (k == 0 ? (int)A_BOLD : (int)A_NORMAL)
                                   : tui_attr(TUI_ROLE_CURVE + k);
      if (v->utf8 && cv->braille)
        put_wide(y0 + y, x0 + x, tui_canvas_braille(cv->dots[y][x]), attr);
      else {
        attrset((attr_t)attr);
        mvaddch(y0 + y, x0 + x, (chtype)(unsigned char)tui_curve_marker(k));
        attrset(A_NORMAL);
      }
    }
}

static void legend(const tui_view *v, const tui_rect *r, const int *drawn) {
  int x = r->x;
  tui_putf(r->y, x, r->w, tui_attr(TUI_ROLE_HEADER), "Spectrum %s", v->c->spec.id);
  x += 10 + (int)strlen(v->c->spec.id);
  int braille = v->utf8 && !tui_colors_mono();
  for (int k = 0; k < TUI_CURVES && x < r->x + r->w; k++) {
    if (!drawn[k]) continue;
    char item[24];
    if (braille)
      snprintf(item, sizeof item, "-%s ", curve_name[k]);
    else
      snprintf(item, sizeof item, "%c=%s ", tui_curve_marker(k), curve_name[k]);
    int attr = tui_colors_mono() ? (int)A_NORMAL : tui_attr(TUI_ROLE_CURVE + k);
    tui_put(r->y, x, r->x + r->w - x, attr, item);
    x += (int)strlen(item);
  }
}

static void y_axis(const tui_rect *r, int ph, double lo, double hi) {
  int every = 1;
  while ((hi - lo) / every + 1 > ph) every++;
  for (int d = (int)hi; d >= (int)lo; d -= every) {
    int row = (int)lround((hi - d) / (hi - lo) * (ph - 1));
    tui_putf(r->y + 1 + row, r->x, YLAB_W, A_NORMAL, "1e%d", d);
  }
}

/* The x axis: '+' at decades, the signal-above-noise band as '='. */
static void x_axis(const tui_view *v, const tui_rect *r, int pw) {
  const tui_spectrum *s = &v->c->spec;
  int y = r->y + r->h - 2, x0 = r->x + YLAB_W;
  double lf0 = log10(s->fmin), lf1 = log10(s->fmax);
  for (int x = 0; x < pw; x++) {
    double lf = lf0 + (lf1 - lf0) * (x + 0.5) / pw;
    int i = (int)lround((lf - lf0) / (lf1 - lf0) * (s->n - 1));
    int band = i >= 0 && i < s->n && s->v[0][i] > s->v[TUI_CURVES - 1][i];
    mvaddch(y, x0 + x, band ? (chtype)'=' | (chtype)tui_attr(TUI_ROLE_BAND) : '-');
  }
  int last = -10;
  for (int d = (int)ceil(lf0 - 1e-9); d <= (int)floor(lf1 + 1e-9); d++) {
    int x = (int)lround((d - lf0) / (lf1 - lf0) * (pw - 1));
    mvaddch(y, x0 + x, '+');
    char lab[16];
    snprintf(lab, sizeof lab, "1e%d", d);
    int lx = x - (int)strlen(lab) / 2;
    if (lx < 0) lx = 0;
    if (lx > last + 1 && lx + (int)strlen(lab) <= pw) {
      tui_put(y + 1, x0 + lx, (int)strlen(lab), A_NORMAL, lab);
      last = lx + (int)strlen(lab);
    }
  }
  tui_put(y + 1, r->x, YLAB_W, A_NORMAL, "f/Hz");
}

void tui_draw_spectrum(const tui_view *v) {
  static tui_canvas cv; /* 160 kB: off the stack */
  const tui_rect *r = &v->lay.spectrum;
  const tui_spectrum *s = &v->c->spec;
  int drawn[TUI_CURVES];
  double lo, hi;
  int pw = r->w - YLAB_W, ph = r->h - 4;
  if (pw < 4 || ph < 2) return;
  double mn, mx;
  if (s->n < 2 || y_extent(s, drawn, &mn, &mx, &lo, &hi) != 0) {
    tui_putf(r->y, r->x, r->w, tui_attr(TUI_ROLE_ERROR), "Spectrum %s: no data", s->id);
    return;
  }
  if (v->yhi > v->ylo) { /* the held range (tui_plot_hold) */
    lo = v->ylo;
    hi = v->yhi;
  }
  legend(v, r, drawn);
  /* what the y axis shows (as --spectrum's header) and what '=' means */
  tui_put(r->y + 1, r->x, r->w, tui_attr(TUI_ROLE_STALE),
          "y: |a| [m s^-2 Hz^-1], ASD [m s^-2 Hz^-1/2]; '=' signal > noise");
  tui_rect pr = {r->y + 1, r->x, r->h - 1, r->w}; /* the plot below it */
  tui_canvas_init(&cv, pw, ph, v->utf8 && !tui_colors_mono());
  plot_curves(&cv, s, drawn, lo, hi);
  paint_canvas(v, &cv, pr.y + 1, pr.x + YLAB_W);
  y_axis(&pr, ph, lo, hi);
  x_axis(v, &pr, pw);
}

void tui_draw_budget(const tui_view *v) {
  const tui_rect *r = &v->lay.budget;
  int row = v->st->frow;
  if (row >= v->c->shown.n || r->h < 1) return;
  const double *share = v->c->shown.f[row].share;
  if (r->h == 1) { /* compact: one line */
    char line[128];
    int n = snprintf(line, sizeof line, "budget:");
    for (int k = 0; k < NOISE_COUNT && n < (int)sizeof line; k++)
      n += snprintf(line + n, sizeof line - (size_t)n, " %s %.0f%%", engine_noise_name(k),
                    100.0 * share[k]);
    tui_put(r->y, r->x, r->w, A_NORMAL, line);
    return;
  }
  /* the id before the words around it: "T3-DM-Com2" in 28 columns */
  const char *id = v->c->shown.f[row].id;
  int idw = (int)strlen(id);
  tui_putf(r->y, r->x, r->w, tui_attr(TUI_ROLE_HEADER), "%s %s%s",
           idw + 24 <= r->w ? "Noise budget" : "Budget", id,
           idw + 18 <= r->w ? " (SNR loss)" : "");
  int bw = r->w - 11;
  for (int k = 0; k < NOISE_COUNT && k + 1 < r->h; k++) {
    int y = r->y + 1 + k, n = (int)lround(share[k] * bw);
    double pct = 100.0 * share[k];
    tui_putf(y, r->x, 10, A_NORMAL, "%-4s%5.1f%%", engine_noise_name(k), pct);
    int attr = tui_colors_mono() ? (int)A_NORMAL : tui_attr(TUI_ROLE_CURVE + 1 + k);
    for (int x = 0; x < n && x < bw; x++) {
      if (v->utf8) put_wide(y, r->x + 11 + x, 0x2588u, attr);
      else {
        attrset((attr_t)attr);
        mvaddch(y, r->x + 11 + x, '#');
        attrset(A_NORMAL);
      }
    }
  }
}

/* The painters above for the field panel (draw_field.c). */
void tui_plot_paint(const tui_view *v, const tui_canvas *cv, int y0, int x0) {
  paint_canvas(v, cv, y0, x0);
}

void tui_plot_y_axis(const tui_rect *r, int ph, double lo, double hi) {
  y_axis(r, ph, lo, hi);
}
