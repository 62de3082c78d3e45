/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The results table (one row per visible formation) and the headline
 * figures above or beside it. */
#include "config.h"

#include <curses.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "colors.h"
#include "config/registry.h"
#include "draw.h"

#define COL_W 10     /* "2.05e+18~ ", "143.6 Mt~ ", "Lopt [km] " */
#define RATIO_W 16  /* the MDM/baseline column at most */
#define RATIO_MIN 11 /* "x9.756e+01 " */

/* A number in its column: lit while it is new, dim while stale. */
static void cell(const tui_view *v, int y, int x, int slot, double val, int stale,
                 char mark, int mass) {
  char num[32], text[40];
  if (mass && !v->st->mass_kg && fabs(val) >= 1e3 && fabs(val) < 1e15)
    registry_format_mass(val, num, sizeof num); /* else %.2e as in kg */
  else
    tui_format_value(val, 0, 0, num, sizeof num);
  snprintf(text, sizeof text, "%s%c", num, stale ? '~' : mark);
  int attr = stale ? tui_attr(TUI_ROLE_STALE)
                   : tui_lit(v, slot) ? tui_attr(TUI_ROLE_CHANGED) : (int)A_NORMAL;
  tui_put(y, x, COL_W, attr, text);
}

static char bound_mark(const analysis_optimum *o) {
  if (!o->at_bound) return ' ';
  return o->at_bound < 0 ? '<' : '>';
}

/* Width of the formation column: the longest id. */
static int id_width(const results_set *r) {
  int w = 9;
  for (int i = 0; i < r->n; i++)
    if ((int)strlen(r->f[i].id) > w) w = (int)strlen(r->f[i].id);
  return w + 2;
}

/* The MDM/baseline column: as wide as its header "MDM/NAME", so that
 * the resolution still fits at 80 columns. */
static int ratio_width(const tui_view *v) {
  int n = (int)strlen(v->st->baseline_name) + 5;
  return n < RATIO_MIN ? RATIO_MIN : n > RATIO_W ? RATIO_W : n;
}

static void row(const tui_view *v, int y, int i) {
  const results_formation *f = &v->c->shown.f[i];
  int sel = i == v->st->frow, w = id_width(&v->c->shown), x = v->lay.table.x + w;
  int focus = sel && v->st->panel == TUI_PANEL_RESULTS;
  int stale = !tui_cache_fresh(v->c);
  int attr = focus ? tui_attr(TUI_ROLE_SELECTED) : sel ? (int)A_BOLD : (int)A_NORMAL;
  tui_putf(y, v->lay.table.x, w, attr, "%c%-*s", sel ? '>' : ' ', w - 1, f->id);
  if (f->status != GSL_SUCCESS) {
    tui_putf(y, x, v->lay.table.w - w, tui_attr(TUI_ROLE_ERROR), "failed: %s",
             gsl_strerror(f->status));
    return;
  }
  int s = i * TUI_HL_ROW;
  cell(v, y, x, s + 0, f->mdm, 0, ' ', 1);
  cell(v, y, x + COL_W, s + 1, f->snr, 0, ' ', 0);
  cell(v, y, x + 2 * COL_W, s + 2, f->optimum.L / 1e3, stale, bound_mark(&f->optimum), 0);
  cell(v, y, x + 3 * COL_W, s + 3, f->optimum.mdm, stale, ' ', 1);
  const char *dom = f->dominant >= 0 && f->dominant < NOISE_COUNT
                        ? engine_noise_name(f->dominant) : "-";
  tui_put(y, x + 4 * COL_W, 6, (int)A_NORMAL, dom);
  /* the MDM/baseline column right after the noise (it stays on screen
   * at 80 columns), then the field columns (EWH, resolution) */
  int rx = x + 4 * COL_W + 6, rw = v->lay.table.w - w - 4 * COL_W - 6;
  if (v->st->baseline_on) {
    char num[32];
    tui_format_value(f->mdm, tui_baseline_mdm(v->st, &v->c->shown, i), 1, num,
                     sizeof num);
    tui_put(y, rx, rw < ratio_width(v) ? rw : ratio_width(v), A_BOLD, num);
    rx += ratio_width(v);
  }
  rx += tui_draw_field_cells(v, y, rx, i) + 2;
  /* an infinite MDM says why (no light, no signal) */
  int why_x = rx - x;
  if (f->mdm_why && v->lay.table.w - w > why_x + 2)
    tui_putf(y, x + why_x, v->lay.table.w - w - why_x, tui_attr(TUI_ROLE_ERROR), "%s",
             f->mdm_why);
}

void tui_draw_results(const tui_view *v) {
  const tui_rect *r = &v->lay.table;
  int rows[RESULTS_MAX_FORMATIONS];
  int n = tui_visible_rows(v->st, rows);
  int w = id_width(&v->c->shown);
  char ratio[80] = "";
  if (v->st->baseline_on) /* what is divided by what */
    snprintf(ratio, sizeof ratio, "MDM/%s", v->st->baseline_name);
  tui_putf(r->y, r->x, r->w, tui_attr(TUI_ROLE_HEADER), " %-*s%-*s%-*s%-*s%-*s%-6s%-*s",
           w - 1, "formation", COL_W, v->st->mass_kg ? "MDM [kg]" : "MDM", COL_W, "SNR(M)",
           COL_W, "Lopt [km]", COL_W, "MDM@Lopt", "noise",
           v->st->baseline_on ? ratio_width(v) : 0, ratio);
  tui_draw_field_header(v, r->y,
                        r->x + w + 4 * COL_W + 6 + (v->st->baseline_on ? ratio_width(v) : 0));
  int first = tui_table_first(v->st, r->h - 1);
  for (int k = first; k < n && k - first + 1 < r->h; k++)
    if (rows[k] < v->c->shown.n) row(v, r->y + 1 + k - first, rows[k]);
  /* a scrolled table says which rows it shows on the free line under
   * it (on the header it would cover the last column's name) */
  if (first > 0 || n - first > r->h - 1) {
    char pos[40];
    int last = first + r->h - 1 < n ? first + r->h - 1 : n;
    int len = snprintf(pos, sizeof pos, "rows %d-%d of %d", first + 1, last, n);
    tui_put(r->y + r->h, r->x + r->w - len, len, tui_attr(TUI_ROLE_STALE), pos);
  }
}

/* One headline figure; slot indexes the headline highlights.  Returns
 * the column after it. */
static int figure(const tui_view *v, int y, int x, int w, int slot, const char *label,
                  double val, double base, const char *unit) {
  char num[32], ratio[40] = "";
  if (isfinite(val))
    snprintf(num, sizeof num, "%.3g", val);
  else
    snprintf(num, sizeof num, "-");
  /* a whole-set figure has a baseline in another (or the pinned) mission */
  int other = v->st->baseline_on == TUI_BASELINE_PINNED ||
              v->st->baseline_on == TUI_BASELINE_MISSION;
  if (other) {
    ratio[0] = ' ';
    tui_format_value(val, base, 1, ratio + 1, sizeof ratio - 1);
  }
  int lit = tui_lit(v, RESULTS_MAX_FORMATIONS * TUI_HL_ROW + slot);
  int lw = (int)strlen(label);
  tui_put(y, x, w, A_NORMAL, label);
  tui_putf(y, x + lw + 1, w - lw - 1, lit ? tui_attr(TUI_ROLE_CHANGED) : (int)A_BOLD, "%s%s%s%s",
           num, unit[0] ? " " : "", unit, ratio);
  return x + lw + 1 + (int)(strlen(num) + strlen(unit) + (unit[0] != 0) + strlen(ratio));
}

/* The two readings of "quantum-noise limited" (doc/model.md): the
 * noise-budget share of QN, which a "QN-limited" answer uses (limited at
 * 50 %), and the requirement line eq:req1/eq:req2, the laser and
 * accelerometer levels at which each alone would equal QN. */
/* QN-limited: a QN share of at least one half.  A share solved for 0.5
 * (s, --solve) lands within the solver's 1e-13 of it on either side; the
 * screen shows one decimal, so "50.0%" must read QN-limited. */
static int qn_limited(double share) { return share >= 0.5 * (1.0 - 1e-9); }

static void requirements(const tui_view *v, int y, int x, int w) {
  const tui_rect *h = &v->lay.headline;
  int row = v->st->frow;
  if (row >= v->c->shown.n || y + 3 > h->y + h->h) return;
  const results_formation *f = &v->c->shown.f[row];
  int stale = !tui_cache_fresh(v->c);
  int attr = stale ? tui_attr(TUI_ROLE_STALE) : (int)A_NORMAL;
  char xt[32], a0[32];
  tui_format_value(f->req.xT, 0, 0, xt, sizeof xt);
  tui_format_value(f->req.a0, 0, 0, a0, sizeof a0);
  tui_putf(y, x, w, tui_attr(TUI_ROLE_HEADER), "Quantum noise of %s%s", f->id,
           stale ? " (computing)" : "");
  tui_putf(y + 1, x, w, A_BOLD, "budget: QN %.1f%%%s", 100.0 * f->share[NOISE_QN],
           qn_limited(f->share[NOISE_QN]) ? " QN-limited" : " (limited at >=50%)");
  tui_putf(y + 2, x, w, attr, "eq:req1/2: %s %s a0 %s",
           v->c->p.lpn_model == LPN_REQUIREMENT ? "x_c" : "x_T", xt, a0);
}

/* The same in one line under the figures (narrow screens). */
static void requirements_line(const tui_view *v, int y, int w) {
  int row = v->st->frow;
  if (row >= v->c->shown.n) return;
  const results_formation *f = &v->c->shown.f[row];
  char xt[32], a0[32];
  tui_format_value(f->req.xT, 0, 0, xt, sizeof xt);
  tui_format_value(f->req.a0, 0, 0, a0, sizeof a0);
  tui_putf(y, 1, w - 1, tui_cache_fresh(v->c) ? (int)A_NORMAL : tui_attr(TUI_ROLE_STALE),
           "QN %s: budget %.1f%%%s | eq:req1/2 %s %s a0 %s", f->id,
           100.0 * f->share[NOISE_QN],
           qn_limited(f->share[NOISE_QN]) ? " QN-limited" : " (limited >=50%)",
           v->c->p.lpn_model == LPN_REQUIREMENT ? "x_c" : "x_T", xt, a0);
}

/* The baseline's own MDM for the selected row, next to the ratio. */
static void baseline_line(const tui_view *v, int y, int x, int w) {
  const tui_rect *h = &v->lay.headline;
  int row = v->st->frow;
  if (!v->st->baseline_on || row >= v->c->shown.n || y >= h->y + h->h) return;
  double base = tui_baseline_mdm(v->st, &v->c->shown, row);
  char b[32], cur[32];
  registry_format_mass(base, b, sizeof b);
  registry_format_mass(v->c->shown.f[row].mdm, cur, sizeof cur);
  tui_putf(y, x, w, tui_attr(TUI_ROLE_HEADER), "MDM/%s of %s:", v->st->baseline_name,
           v->c->shown.f[row].id);
  tui_putf(y + 1, x, w, A_BOLD, "%s / %s", cur, b);
}

void tui_draw_headline(const tui_view *v) {
  const results_set *r = &v->c->shown, *b = &v->st->baseline;
  const tui_rect *h = &v->lay.headline;
  char snr_label[64];
  snprintf(snr_label, sizeof snr_label, "SNR ratio T3/O2 at v0/2L = %.3g Hz:", r->f_peak);
  if (v->lay.headline_beside) {
    int x = h->x + 1, w = h->w - 1, y = h->y;
    tui_put(y++, x, w, tui_attr(TUI_ROLE_HEADER), "Headline");
    figure(v, y++, x, w, 0, "TDI gain MDM(O2)/MDM(T3):", r->tdi_gain, b->tdi_gain, "");
    figure(v, y++, x, w, 1, "  non-destructive max(1,gain):", r->tdi_gain_nondestructive,
           b->tdi_gain_nondestructive, "");
    figure(v, y++, x, w, 2, snr_label, r->snr_ratio, b->snr_ratio, "");
    figure(v, y++, x, w, 3, "received power:", r->link_coherent.received_power,
           b->link_coherent.received_power, "W");
    figure(v, y++, x, w, 4, "delta_QN (coherent):", r->link_coherent.delta_qn,
           b->link_coherent.delta_qn, "m Hz^-1/2");
    figure(v, y++, x, w, 5, "effective squeezing (S2):", r->link.eff_squeezing_db,
           b->link.eff_squeezing_db, "dB");
    requirements(v, y + 1, x, w);
    baseline_line(v, y + 5, x, w);
    return;
  }
  int half = h->w / 2;
  /* each after the one before, which a ratio lengthens ("0.444 x0.6501") */
  int x2 = figure(v, h->y, 1, half - 1, 0, "TDI gain", r->tdi_gain, b->tdi_gain, "") + 1;
  if (x2 < 22) x2 = 22;
  int x3 = figure(v, h->y, x2, h->w - x2, 1, "max(1,gain)", r->tdi_gain_nondestructive,
                  b->tdi_gain_nondestructive, "") + 1;
  if (x3 < half) x3 = half;
  figure(v, h->y, x3, h->w - x3, 2, "SNR T3/O2 at v0/2L:", r->snr_ratio, b->snr_ratio, "");
  figure(v, h->y + 1, 1, 27, 3, "P_rx", r->link_coherent.received_power,
         b->link_coherent.received_power, "W");
  figure(v, h->y + 1, 28, 30, 4, "delta_QN", r->link_coherent.delta_qn,
         b->link_coherent.delta_qn, "m/rtHz");
  figure(v, h->y + 1, 58, h->w - 58, 5, "squeezing", r->link.eff_squeezing_db,
         b->link.eff_squeezing_db, "dB");
  if (h->h > 2) requirements_line(v, h->y + 2, h->w);
}
