/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Helpers shared by the files of src/plot (not part of the API). */
#ifndef GEOREPORT_PLOT_INTERNAL_H
#define GEOREPORT_PLOT_INTERNAL_H
#include <stddef.h>
#include <stdio.h>

#include "plot/plot.h"

/* snprintf in the "C" numeric locale, whatever the process locale. */
int plot_cfmt(char *buf, size_t len, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* Formats v as "m×10<sup>e</sup>" ("10<sup>e</sup>" for m = 1), with sig
 * significant digits in m, whatever its size.  Returns the length. */
int plot_format_power(double v, int sig, char *buf, size_t len);

/* Writes a message into a caller buffer (NULL or 0 length: nothing). */
void plot_seterr(char *err, size_t errlen, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* Marks the occupancy grid of the axes' legend placement with the page
 * point (px, py) (weight w), and the segment between two points. */
void plot_occ_point(plot_axes *ax, double px, double py, unsigned w);
void plot_occ_segment(plot_axes *ax, double x0, double y0, double x1,
                      double y1, unsigned w);
/* Marks the cells whose centres lie inside cr's current path (filled
 * areas weigh less than lines). */
void plot_occ_path(plot_axes *ax, unsigned w);
/* Records a drawn segment (page points) that a legend must not cover;
 * a box (text) as its two diagonals. */
void plot_seg_add(plot_axes *ax, double x0, double y0, double x1,
                  double y1);
void plot_seg_box(plot_axes *ax, double x, double y, double w, double h);
/* Adds a legend entry (kind 0 line, 1 box, 2 hatch); ignores NULL/"". */
void plot_legend_add(plot_axes *ax, int kind, const plot_style *s,
                     const char *label);
/* A legend's sample of plot_errorbars: a point at (x, y) with a bar of
 * 0.8 row height. */
void plot_legend_errorbar(cairo_t *cr, const theme *t, const plot_style *s,
                          double x, double y, double row);
/* Draws the legend (plot_axes_finish). */
void plot_legend_draw(plot_axes *ax);
/* Hands the finished axes to the recorder of plot_record_legends. */
void plot_record_axes(const plot_axes *ax);
/* For tests: fn gets the box (device space) of every label a schematic
 * draws on cr, so that a test sees labels that overlap. */
typedef void (*plot_text_fn)(const plot_rect *box, const char *markup,
                             void *ctx);
int plot_record_texts(cairo_t *cr, plot_text_fn fn, void *ctx);
/* Hands a label's box (user space of cr) to that recorder, if any. */
void plot_record_text(cairo_t *cr, double x, double y, double w, double h,
                      const char *markup);
/* Draws the colour bar recorded by plot_heatmap (plot_axes_finish). */
void plot_colorbar_draw(plot_axes *ax);
/* Width reserved right of the box for a colour bar [pt]. */
double plot_colorbar_width(const plot_axes *ax);
/* Hatch pattern of spacing sp [pt] over the current path (fills it). */
void plot_hatch_fill(cairo_t *cr, double x, double y, double w, double h,
                     theme_color c, double sp, double lw);

#endif
