/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* fig:scheme: a) the two-satellite geometry, b) the measurement chain. */
#include <math.h>
#include <stdio.h>

#include "plot_internal.h"
#include "schematic_internal.h"

static theme_color body_color(void) {
  theme_color b = {0.82, 0.82, 0.80, 1};
  return b;
}

int sch_geometry(const sch_ctx *c) {
  const theme *t = c->t;
  const georeport_params *p = c->a->p;
  double yg = 205, ys = 78, xm = 190, x1 = 300, x2 = 120;
  sch_ground(c, 6, c->W - 6, yg);
  sch_text(c, c->W * 0.78, yg + 16, "Earth", t->font_tick, t->foreground,
           PLOT_ANCHOR_C);
  /* orbit track */
  sch_line(c, 30, ys, c->W - 20, ys, sch_mix(t->foreground, t->background,
                                             0.6), 0.5, PLOT_DASH_DASHED);
  /* distances to the point mass */
  theme_color dist = sch_mix(t->foreground, t->background, 0.35);
  sch_line(c, xm, yg + 3, x1, ys, dist, 0.7, PLOT_DASH_DASHED);
  sch_line(c, xm, yg + 3, x2, ys, dist, 0.7, PLOT_DASH_DASHED);
  sch_text(c, (xm + x1) / 2 + 8, (yg + ys) / 2 + 10,
           "\xe2\x88\x9a(h<sup>2</sup> + x<sup>2</sup>)",
           t->font_label, t->foreground, PLOT_ANCHOR_W);
  /* height and along-track distance */
  char hl[96] = "h", ll[96] = "L<sub>12</sub>", v[64];
  if (p) {
    sch_value(v, sizeof v, p->h, 1e3, "km");
    snprintf(hl, sizeof hl, "h = %s", v);
    sch_value(v, sizeof v, p->L12, 1e3, "km");
    snprintf(ll, sizeof ll, "L<sub>12</sub> = %s", v);
  }
  sch_dimension(c, xm, yg - 6, xm, ys + 2, "", PLOT_ANCHOR_W);
  /* high up, where the distance lines leave room for it */
  sch_text(c, xm + 4, ys + 38, hl, t->font_tick, t->foreground,
           PLOT_ANCHOR_W);
  sch_dimension(c, xm, ys + 24, x1, ys + 24, "x", PLOT_ANCHOR_S);
  sch_dimension(c, x2, ys - 40, x1, ys - 40, ll, PLOT_ANCHOR_S);
  /* the laser link */
  theme_color red = sch_noise_color(c, SCH_LASER);
  sch_arrow(c, x2 + 28, ys - 3, x1 - 28, ys - 3, red, 0.9, 1, 0);
  sch_arrow(c, x1 - 28, ys + 3, x2 + 28, ys + 3, red, 0.9, 1, 0);
  sch_satellite(c, x1, ys, 20, body_color());
  sch_satellite(c, x2, ys, 20, body_color());
  /* each name on the outer side of its satellite: the distance line to
   * the point mass and the x dimension arrive from the inner side (they
   * crossed S1's name) */
  sch_text(c, x1 + 4, ys + 10, "S<sub>1</sub>", t->font_label, t->foreground,
           PLOT_ANCHOR_NW);
  sch_text(c, x2 - 4, ys + 10, "S<sub>2</sub>", t->font_label, t->foreground,
           PLOT_ANCHOR_NE);
  /* non-gravitational forces (blue), flight direction */
  theme_color blue = sch_noise_color(c, SCH_NG);
  for (int k = 0; k < 2; k++) {
    double xs = k ? x1 : x2;
    sch_arrow(c, xs + 6, ys - 18, xs - 14, ys - 18, blue, 1.2, 1, 0);
  }
  sch_text(c, x2 - 16, ys - 18, "a<sup>ng</sup>", t->font_tick, blue,
           PLOT_ANCHOR_E);
  sch_arrow(c, x1 + 34, ys, x1 + 62, ys, t->foreground, 0.8, 1, 0);
  sch_text(c, x1 + 48, ys - 3, "v<sub>0</sub>", t->font_label, t->foreground,
           PLOT_ANCHOR_S);
  sch_point_mass(c, xm, yg + 3, 9);
  return PLOT_OK;
}

/* A component box coloured by the noise it carries (which < 0: plain). */
static void part(const sch_ctx *c, double x, double y, double w, double h,
                 int which, const char *label) {
  theme_line plain = {sch_mix(c->t->foreground, c->t->background, 0.2),
                      THEME_DASH_SOLID};
  theme_line stroke = which >= 0 ? sch_noise_line(c, which) : plain;
  theme_color fill = which >= 0 ? sch_mix(c->t->background, stroke.color, 0.22)
                                : sch_mix(c->t->background,
                                          c->t->foreground, 0.06);
  sch_box_line(c, x, y, w, h, fill, stroke, label, c->t->font_tick);
}

int sch_measurement_chain(const sch_ctx *c) {
  const theme *t = c->t;
  theme_color fg = t->foreground, red = sch_noise_color(c, SCH_LASER);
  theme_color frame = sch_mix(fg, t->background, 0.55);
  /* the two spacecraft */
  sch_box(c, 8, 24, 226, 184, sch_alpha(t->background, 0), frame, NULL, 0);
  sch_box(c, 286, 24, 226, 184, sch_alpha(t->background, 0), frame, NULL, 0);
  sch_text(c, 14, 28, "<b>S<sub>1</sub></b> (master)", t->font_label, fg,
           PLOT_ANCHOR_NW);
  sch_text(c, 506, 28, "<b>S<sub>2</sub></b> (transponder)", t->font_label,
           fg, PLOT_ANCHOR_NE);
  /* S1: cavity-stabilised laser, beam splitter, photodetector, LRP */
  part(c, 20, 58, 40, 26, SCH_LASER, "OC");
  part(c, 80, 58, 52, 26, -1, "Laser");
  part(c, 176, 56, 30, 30, -1, "BS");
  part(c, 172, 120, 38, 26, SCH_QUANTUM, "PD");
  part(c, 90, 120, 46, 26, -1, "LRP");
  part(c, 20, 166, 50, 26, SCH_ACCEL, "AC");
  sch_line(c, 60, 71, 80, 71, red, 1.2, PLOT_DASH_SOLID);
  sch_arrow(c, 132, 71, 176, 71, red, 0.9, 1, 0);
  sch_arrow(c, 191, 86, 191, 120, red, 0.9, 1, 0);
  sch_arrow(c, 172, 133, 136, 133, fg, 0.7, 1, 0);
  sch_text(c, 113, 148, "phase", t->font_tick, fg,
           PLOT_ANCHOR_N);
  /* S2: beam splitter, photodetector, phase-locked loop, laser */
  part(c, 314, 56, 30, 30, -1, "BS");
  part(c, 310, 120, 38, 26, SCH_QUANTUM, "PD");
  part(c, 384, 120, 46, 26, -1, "PLL");
  part(c, 384, 58, 52, 26, -1, "Laser");
  part(c, 450, 166, 50, 26, SCH_ACCEL, "AC");
  sch_arrow(c, 329, 86, 329, 120, red, 0.9, 1, 0);
  sch_arrow(c, 348, 133, 384, 133, fg, 0.7, 1, 0);
  sch_arrow(c, 407, 120, 407, 84, fg, 0.7, 1, 0);
  sch_text(c, 411, 104, "10 MHz\noffset", t->font_tick, fg,
           PLOT_ANCHOR_W);
  sch_arrow(c, 384, 71, 344, 71, red, 0.9, 1, 0);
  /* the inter-satellite beams */
  sch_arrow(c, 206, 66, 314, 66, red, 1.1, 1, 0);
  sch_arrow(c, 314, 77, 206, 77, red, 1.1, 1, 0);
  sch_text(c, 260, 62, "L<sub>12</sub>", t->font_label, fg, PLOT_ANCHOR_S);
  /* non-gravitational forces on both spacecraft */
  theme_color blue = sch_noise_color(c, SCH_NG);
  sch_arrow(c, 150, 228, 150, 204, blue, 1.6, 1, 0);
  sch_arrow(c, 370, 228, 370, 204, blue, 1.6, 1, 0);
  sch_text(c, 158, 222, "a<sup>ng</sup>", t->font_tick, blue, PLOT_ANCHOR_W);
  sch_text(c, 378, 222, "a<sup>ng</sup>", t->font_tick, blue, PLOT_ANCHOR_W);
  /* colour key */
  static const char *const names[] = {"laser phase noise", "quantum noise",
                                      "accelerometer noise",
                                      "non-gravitational forces"};
  static const int which[] = {SCH_LASER, SCH_QUANTUM, SCH_ACCEL, SCH_NG};
  /* in rows that wrap at the drawing's width (text at page size) */
  double kx = 14, ky = 253, row = t->font_tick * 1.6 / c->s;
  for (int k = 0; k < 4; k++) {
    theme_line col = sch_noise_line(c, which[k]);
    double tw = sch_text_width(c, names[k], t->font_tick);
    if (kx + 24 + tw > c->W - 4 && kx > 14) {
      kx = 14;
      ky += row;
    }
    sch_box_line(c, kx, ky - 6, 20, 12, sch_mix(t->background, col.color, 0.5),
                 col, NULL, 0);
    kx += 8;
    sch_text(c, kx + 16, ky, names[k], t->font_tick, fg, PLOT_ANCHOR_W);
    kx += 16 + tw + 16;
  }
  return PLOT_OK;
}
