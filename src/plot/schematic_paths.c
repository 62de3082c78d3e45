/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* fig:tdisuper a: optical paths between three satellites, as measured
 * with one laser, and after TDI (equal effective lengths). */
#include <math.h>
#include <stdio.h>

#include "plot_internal.h"
#include "schematic_internal.h"

/* The side of a detector box: room for its "D" at the tick size. */
static double detector_size(const sch_ctx *c) {
  return fmax(18, 1.6 * c->t->font_tick / c->s);
}

/* A detector D box at (x, y). */
static void detector(const sch_ctx *c, double x, double y) {
  theme_color q = sch_noise_color(c, SCH_QUANTUM);
  double d = detector_size(c);
  sch_box(c, x, y - d / 2, d, d, sch_mix(c->t->background, q, 0.25), q, "D",
          c->t->font_tick);
}

/* An unrolled path: segments of the given lengths and colours from x0. */
static double bar(const sch_ctx *c, double x0, double y, const double *len,
                  const theme_color *col, int n, const char *const *lab) {
  double x = x0;
  for (int i = 0; i < n; i++) {
    sch_arrow(c, x, y, x + len[i], y, col[i], 1.6, 1, 0);
    if (lab && lab[i])
      sch_text(c, x + len[i] / 2, y - 3, lab[i], c->t->font_tick,
               c->t->foreground, PLOT_ANCHOR_S);
    x += len[i];
  }
  return x;
}

int sch_tdi_paths(const sch_ctx *c) {
  const theme *t = c->t;
  theme_color fg = t->foreground;
  theme_color ca = theme_palette(t, 0), cb = theme_palette(t, 3);
  theme_color body = {0.82, 0.82, 0.80, 1};
  double x1 = 40, x2 = 170, x3 = 390; /* L12 < L23 */
  double y = 46;
  /* (i) true optical paths */
  sch_text(c, 4, 6, "<b>(i)</b> true optical paths", t->font_label, fg,
           PLOT_ANCHOR_NW);
  sch_arrow(c, x2 - 14, y - 4, x1 + 14, y - 4, ca, 1.1, 1, 0);
  sch_arrow(c, x1 + 14, y + 4, x2 - 14, y + 4, ca, 1.1, 1, 0);
  sch_arrow(c, x2 + 14, y - 4, x3 - 14, y - 4, cb, 1.1, 1, 0);
  sch_arrow(c, x3 - 14, y + 4, x2 + 14, y + 4, cb, 1.1, 1, 0);
  const double xs[3] = {x1, x2, x3};
  for (int i = 0; i < 3; i++) {
    sch_satellite(c, xs[i], y, 16, body);
    char l[32];
    snprintf(l, sizeof l, "S<sub>%d</sub>", i + 1);
    sch_text(c, xs[i], y + 8, l, t->font_tick, fg, PLOT_ANCHOR_N);
  }
  sch_text(c, (x1 + x2) / 2, y + 6, "L<sub>12</sub>", t->font_tick, fg,
           PLOT_ANCHOR_N);
  sch_text(c, (x2 + x3) / 2, y + 6, "L<sub>23</sub>", t->font_tick, fg,
           PLOT_ANCHOR_N);
  cairo_save(c->cr);
  plot_set_color(c->cr, sch_noise_color(c, SCH_LASER));
  cairo_arc(c->cr, x2, y, 2.6, 0, 2 * M_PI);
  cairo_fill(c->cr);
  cairo_restore(c->cr);
  sch_text(c, x2, y - 10, "laser", t->font_tick,
           sch_noise_color(c, SCH_LASER), PLOT_ANCHOR_S);
  sch_line(c, 2, 96, c->W - 2, 96, t->grid, 0.5, 0);

  /* (ii) both round trips measured against the same laser at S2 */
  /* unrolled lengths in proportion to the separations drawn above */
  double s = 220.0 / (2 * (x3 - x1)); /* room for the notes at the right */
  double l12 = (x2 - x1) * 2 * s, l23 = (x3 - x2) * 2 * s;
  sch_text(c, 4, 102, "<b>(ii)</b> measured with one laser", t->font_label,
           fg, PLOT_ANCHOR_NW);
  double x0 = 60;
  const double la[1] = {l12}, lb[1] = {l23};
  const theme_color cA[1] = {ca}, cB[1] = {cb};
  static const char *const tA[1] = {"2L<sub>12</sub>"};
  static const char *const tB[1] = {"2L<sub>23</sub>"};
  /* the bars low enough that the first one's label clears the heading
   * at print size (the 2L12 touched it) */
  double e1 = bar(c, x0, 140, la, cA, 1, tA);
  double e2 = bar(c, x0, 166, lb, cB, 1, tB);
  detector(c, e1 + 2, 140);
  detector(c, e2 + 2, 166);
  sch_text(c, x0 - 6, 153, "laser", t->font_tick,
           sch_noise_color(c, SCH_LASER), PLOT_ANCHOR_E);
  sch_text(c, c->W - 6, 153,
           "unequal lengths:\nlaser phase noise\ndoes not cancel",
           t->font_tick, fg, PLOT_ANCHOR_E);
  (void)e2;
  sch_line(c, 2, 188, c->W - 2, 188, t->grid, 0.5, 0);

  /* (iii) TDI: each beam delayed by the other arm */
  sch_text(c, 4, 194, "<b>(iii)</b> after TDI: equal effective lengths",
           t->font_label, fg, PLOT_ANCHOR_NW);
  const double a3[2] = {l12, l23}, b3[2] = {l23, l12};
  const theme_color ca3[2] = {ca, cb}, cb3[2] = {cb, ca};
  static const char *const ta3[2] = {"2L<sub>12</sub>", "2L<sub>23</sub>"};
  static const char *const tb3[2] = {"2L<sub>23</sub>", "2L<sub>12</sub>"};
  double ea = bar(c, x0, 230, a3, ca3, 2, ta3);
  double eb = bar(c, x0, 262, b3, cb3, 2, tb3);
  (void)eb;
  /* both end on one detector */
  sch_line(c, ea, 230, ea + 10, 246, fg, 0.6, 0);
  sch_line(c, ea, 262, ea + 10, 246, fg, 0.6, 0);
  detector(c, ea + 10, 246);
  sch_text(c, x0 - 6, 246, "laser", t->font_tick,
           sch_noise_color(c, SCH_LASER), PLOT_ANCHOR_E);
  sch_dimension(c, x0, 290, ea, 290,
                "2L<sub>12</sub> + 2L<sub>23</sub> for both beams",
                PLOT_ANCHOR_N);
  sch_text(c, ea + 16 + detector_size(c), 246,
           "equal lengths:\nlaser phase\nnoise cancels", t->font_tick, fg,
           PLOT_ANCHOR_W);
  return PLOT_OK;
}
