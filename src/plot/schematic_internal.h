/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Drawing primitives shared by the schematic drawings (src/plot). */
#ifndef GEOREPORT_SCHEMATIC_INTERNAL_H
#define GEOREPORT_SCHEMATIC_INTERNAL_H
#include <cairo.h>
#include <stddef.h>

#include "plot/plot.h"
#include "plot/schematic.h"

/* A drawing context: design units are points at natural size, scaled to
 * fit the caller's rectangle. */
typedef struct {
  cairo_t *cr;
  const theme *t;
  const schematic_args *a;
  double W, H; /* design size */
  double s;    /* page points per design unit */
} sch_ctx;

/* Noise colours of fig:scheme b: laser, quantum, accelerometer,
 * non-gravitational (the theme's noise roles). */
theme_color sch_noise_color(const sch_ctx *c, int which);
/* Its colour and dash (the theme's noise roles). */
theme_line sch_noise_line(const sch_ctx *c, int which);
enum { SCH_LASER = 0, SCH_QUANTUM = 1, SCH_ACCEL = 2, SCH_NG = 3 };

/* Text at (x, y) in design units whose size is in page points: the
 * theme's sizes whatever the scale (7 to 9 pt at print size), so the
 * drawings leave room for it. */
void sch_text(const sch_ctx *c, double x, double y, const char *markup,
              double size, theme_color col, int anchor);
/* The width of such a text, in design units. */
double sch_text_width(const sch_ctx *c, const char *markup, double size);
void sch_line(const sch_ctx *c, double x0, double y0, double x1, double y1,
              theme_color col, double w, int dash);
/* An arrow from (x0,y0) to (x1,y1), heads at the end and/or the start. */
void sch_arrow(const sch_ctx *c, double x0, double y0, double x1, double y1,
               theme_color col, double w, int head_end, int head_start);
/* A dimension line with end bars and a label at its middle. */
void sch_dimension(const sch_ctx *c, double x0, double y0, double x1,
                   double y1, const char *label, int anchor);
/* A satellite: body with two solar panels, centred at (x, y). */
void sch_satellite(const sch_ctx *c, double x, double y, double size,
                   theme_color body);
/* A rounded box with a centred label; stroke colour and fill. */
void sch_box(const sch_ctx *c, double x, double y, double w, double h,
             theme_color fill, theme_color stroke, const char *markup,
             double size);
/* The same with an outline in a theme line's colour and dash. */
void sch_box_line(const sch_ctx *c, double x, double y, double w, double h,
                  theme_color fill, theme_line stroke, const char *markup,
                  double size);
/* The Earth's surface as a shallow arc across [x0,x1] at height y. */
void sch_ground(const sch_ctx *c, double x0, double x1, double y);
/* The point mass: a dark disc labelled M. */
void sch_point_mass(const sch_ctx *c, double x, double y, double r);

theme_color sch_mix(theme_color a, theme_color b, double f);
theme_color sch_alpha(theme_color a, double alpha);

/* Formats a parameter value with a unit (locale-independent, 3 digits). */
void sch_value(char *buf, size_t len, double v, double scale,
               const char *unit);

/* The drawings, in design units (c->W x c->H). */
int sch_formation(const sch_ctx *c, const formation_def *f, double x,
                  double y, double w, double h, unsigned flags, char *err,
                  size_t errlen);
int sch_multscheme(const sch_ctx *c, char *err, size_t errlen);
/* The layouts sch_multscheme draws, for p (schematic_check). */
int sch_multscheme_check(const georeport_params *p, char *err,
                         size_t errlen);
int sch_geometry(const sch_ctx *c);
int sch_measurement_chain(const sch_ctx *c);
int sch_tdi_paths(const sch_ctx *c);
int sch_optical_loss(const sch_ctx *c);
int sch_six_sat_drift(const sch_ctx *c, char *err, size_t errlen);

#endif
