/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* A small plotting layer over a cairo_t, independent of the output format
 * (src/plot).  All page coordinates are in points (1/72 in), y down.
 * Text goes through Pango markup ("α<sup>T</sup><sub>3</sub>",
 * "Hz<sup>-1/2</sup>"); numbers are formatted independently of the locale.
 *
 * Typical use:
 *   plot_output o;  plot_surface_open(&o, "fig.pdf", PLOT_FMT_PDF, 400, 300, 0, err, n);
 *   plot_axes ax;   plot_axes_init(&ax, o.cr, &theme, 0, 0, 400, 300);
 *   ax.x.scale = PLOT_LOG; ax.x.min = 1e-4; ax.x.max = 1; plot_axis_set_label(&ax.x, "Frequency", "Hz");
 *   ... same for ax.y; snprintf(ax.title, ...);
 *   plot_axes_layout(&ax, err, n);   // validates, places the inner box
 *   plot_axes_draw(&ax);             // background, grid, ticks, labels
 *   plot_line(&ax, x, y, n, &style); plot_fill_between(...); ...
 *   plot_axes_finish(&ax);           // frame on top, legend, title
 *   plot_surface_close(&o, err, n);  // temporary file renamed on success
 * Status returns: 0 (PLOT_OK) or PLOT_EINVAL / PLOT_EIO with a message in
 * the caller's buffer; nothing is printed. */
#ifndef GEOREPORT_PLOT_H
#define GEOREPORT_PLOT_H
#include "config/atomic_file.h"
#include <stddef.h>
#include <cairo.h>
#include "plot/theme.h"

#define PLOT_OK 0
#define PLOT_EINVAL 2   /* bad arguments (same value as THEME_EINVAL) */
#define PLOT_EIO 5      /* cannot write the output file               */

/* ---- ticks (pure functions) ------------------------------------------ */
#define PLOT_MAX_TICKS 96
#define PLOT_TICK_LABEL_LEN 64
/* Labelled ticks of any axis, whatever its range. */
#define PLOT_MIN_LABELS 4
#define PLOT_MAX_LABELS 10

typedef struct {
  double value;
  int major;                         /* 1 major (labelled), 0 minor     */
  char label[PLOT_TICK_LABEL_LEN];   /* Pango markup, "" for minor ticks */
} plot_tick;

typedef struct {
  int n;
  double step;        /* linear: major step; log: decades per major     */
  plot_tick t[PLOT_MAX_TICKS];
} plot_ticks;

/* Linear ticks on [min,max] (either order; ticks ascending), steps of
 * 1, 2 or 5 x 10^k giving PLOT_MIN_LABELS..PLOT_MAX_LABELS majors, the
 * count nearest `target` (<= 0: 6; clamped to that span), with minor
 * ticks between.  A degenerate range (min == max) is widened by |min|/10
 * (1 if min is 0) each side.  Returns 0, or PLOT_EINVAL if a bound is not
 * finite. */
int plot_ticks_linear(double min, double max, int target, plot_ticks *out);

/* Log ticks on [min,max] (either order, both > 0), always
 * PLOT_MIN_LABELS..PLOT_MAX_LABELS labelled.  With four or more decades
 * inside: majors at decades labelled "10<sup>n</sup>" (every k-th decade
 * when there are many, step = k, k in 1 2 3 5 10 20 50 100 200; other
 * decades become unlabelled minor ticks, every k/5-th when k >= 10),
 * minors at 2..9 x 10^n up to ten decades.  Fewer decades: labelled
 * majors at 1-2-5 (else 1-2-3-5, else 1..9, else 1-3) x 10^n, formatted
 * by plot_format_number (3 digits, markup: "2", "0.5",
 * "5×10<sup>-13</sup>"; all in powers of ten when one is: one format an
 * axis), step = 0; a range too narrow even for that gets
 * linear ticks.  A degenerate range is widened by sqrt(10) each way.
 * Returns 0 or PLOT_EINVAL (non-positive or non-finite bounds). */
int plot_ticks_log(double min, double max, int target, plot_ticks *out);

/* Drops the 2..9 x 10^n minor ticks of a log axis drawn len pt long when
 * a decade is shorter than PLOT_LOG_MINOR_DECADE_PT: the 8-9 gap (0.05
 * decade) would be under 1.5 pt and the minors merge into a bar (issue
 * 12: ten decades on a single-column panel).  Unlabelled decade ticks
 * stay. */
#define PLOT_LOG_MINOR_DECADE_PT 30.0
void plot_ticks_thin_log(plot_ticks *t, double min, double max, double len);

/* Formats a tick value as Pango markup, locale-independently.
 * Linear (is_log = 0): with as many decimals as the step needs
 * ("0.375", "-3", "1.5"), "0" for values within step*1e-9 of zero, and
 * "2.5×10<sup>-7</sup>" when |value| or step is outside [1e-3,1e5).
 * Log: "10<sup>-12</sup>" for exact decades, "2×10<sup>-12</sup>" else.
 * Returns the length written (snprintf-like, truncates). */
int plot_format_tick(double value, double step, int is_log, char *buf,
                     size_t len);

/* Formats v with `sig` significant digits, locale-independently, as
 * plain text ("1.23e-12" style when exponent is outside [-3,5)); markup
 * = 1 writes "1.23×10<sup>-12</sup>" instead.  Returns the length. */
int plot_format_number(double v, int sig, int markup, char *buf, size_t len);

/* Turns the formations' ASCII symbols into markup: "alpha^T_3" ->
 * "α<sup>T</sup><sub>3</sub>", "alpha^{T}_{3,DM}", Greek names (alpha
 * beta gamma delta Delta phi mu sigma tau ...), "sqrt(Hz)" -> "√Hz".
 * Text outside ^/_ groups is escaped for Pango.  Returns the length. */
int plot_markup_from_ascii(const char *ascii, char *out, size_t len);

/* Escapes &, <, > for Pango.  Returns the length. */
int plot_markup_escape(const char *text, char *out, size_t len);

/* ---- axes ---------------------------------------------------------- */
typedef enum { PLOT_LINEAR = 0, PLOT_LOG = 1 } plot_scale;

#define PLOT_LABEL_LEN 160
typedef struct {
  int scale;                     /* plot_scale                            */
  double min, max;               /* data range; min > max draws reversed  */
  char label[PLOT_LABEL_LEN];    /* Pango markup                          */
  char unit[PLOT_LABEL_LEN];     /* Pango markup, shown as "label [unit]" */
  int target_ticks;              /* 0: automatic                          */
  int hide;                      /* 1: no ticks or labels on this axis    */
} plot_axis;

/* 0..1 position of v along the axis (0 at min), NaN if v cannot be shown
 * (not finite, or <= 0 on a log axis).  Not clamped. */
double plot_axis_frac(const plot_axis *a, double v);
/* Inverse of plot_axis_frac. */
double plot_axis_value(const plot_axis *a, double frac);
/* Copies label and unit (either may be NULL). */
void plot_axis_set_label(plot_axis *a, const char *label_markup,
                         const char *unit_markup);

/* A corner or edge middle is where the legend goes if it covers no curve
 * there; else it goes where AUTO puts it. */
typedef enum {
  PLOT_LEGEND_AUTO = 0,   /* a free corner/edge, else outside (pick)     */
  PLOT_LEGEND_NE, PLOT_LEGEND_NW, PLOT_LEGEND_SE, PLOT_LEGEND_SW,
  PLOT_LEGEND_N, PLOT_LEGEND_S,
  PLOT_LEGEND_OUTSIDE,    /* right of the box, or below it when the
                             room asked for is wide (legend_room_w)     */
  PLOT_LEGEND_NONE,
  PLOT_LEGEND_W, PLOT_LEGEND_E /* middle of the left / right edge */
} plot_legend_pos;

typedef enum {
  PLOT_DASH_SOLID = THEME_DASH_SOLID,
  PLOT_DASH_DASHED = THEME_DASH_DASHED,
  PLOT_DASH_DOTTED = THEME_DASH_DOTTED,
  PLOT_DASH_DASHDOT = THEME_DASH_DASHDOT
} plot_dash;

typedef struct {
  theme_color color;
  double width;          /* pt; <= 0: theme line_data                    */
  int dash;              /* plot_dash                                    */
  const char *label;     /* legend markup, NULL or "": no legend entry  */
  int right;             /* plot_line: against the right axis (y2a)     */
} plot_style;

/* Style of the i-th curve: palette colour, theme dash, data width. */
plot_style plot_style_palette(const theme *t, int i, const char *label);

/* ---- legend placement (pure functions) ------------------------------ */
typedef struct { double x, y, w, h; } plot_rect;
typedef struct { float x0, y0, x1, y1; } plot_seg;  /* page points */

/* Total length of the segments inside r (each clipped to it). */
double plot_cover_length(const plot_rect *r, const plot_seg *s, size_t n);
/* The rectangle of a w x h legend at pos (a corner or edge middle,
 * PLOT_LEGEND_NE .. PLOT_LEGEND_S, W, E) inside box, inset from its edges.
 * Returns 0, or PLOT_EINVAL for another pos. */
int plot_legend_rect(const plot_rect *box, double w, double h, int pos,
                     plot_rect *out);
/* Where a w x h legend covers no drawn segment: the first free one of
 * pref (if it is a corner or edge middle), NE, NW, SW, SE, N, S, where a
 * candidate is free when its rectangle grown by PLOT_LEGEND_MARGIN holds
 * none of the segments; among free candidates the least fill(rect, ctx)
 * (fill NULL: the first).  Returns the position and its rectangle in
 * *out, or PLOT_LEGEND_OUTSIDE when every candidate covers a curve. */
#define PLOT_LEGEND_MARGIN 2.0
typedef double (*plot_fill_fn)(const plot_rect *r, void *ctx);
int plot_legend_pick(const plot_rect *box, double w, double h, int pref,
                     const plot_seg *s, size_t n, plot_fill_fn fill,
                     void *ctx, plot_rect *out);

/* Columns of a legend laid out below the axes: entries of widths ew[0..n)
 * row-major in as many columns as fit avail, each column as wide as its
 * widest entry (colw, at least n long).  Returns the columns (>= 1). */
int plot_legend_columns(const double *ew, int n, double avail, double *colw);

#define PLOT_MAX_LEGEND 24
#define PLOT_LEGEND_ERRORBAR 3 /* plot_legend_entry.kind of plot_errorbars */
#define PLOT_MAX_SEGS 4096
#define PLOT_OCC_NX 32
#define PLOT_OCC_NY 24
typedef struct {
  int kind;              /* 0 line, 1 filled box, 2 hatched box, 3 line
                            with a point and its error bar
                            (PLOT_LEGEND_ERRORBAR)                       */
  plot_style style;      /* label copied into text                       */
  char text[PLOT_LABEL_LEN];
} plot_legend_entry;

typedef struct {
  cairo_t *cr;
  const theme *t;
  double x, y, w, h;             /* outer rectangle on the page [pt]     */
  double px, py, pw, ph;         /* inner (data) box, set by layout      */
  plot_axis xa, ya;              /* x and y axes                          */
  plot_axis y2a;                 /* right y axis, when y2_on              */
  int y2_on;
  char title[PLOT_LABEL_LEN];    /* markup, "" none                       */
  char panel[16];                /* panel tag such as "a)", "" none       */
  int legend_pos;                /* plot_legend_pos                       */
  int grid;                      /* 1 (default): major grid lines         */
  int colorbar;                  /* 1: reserve room for a colour bar      */
  int laid_out;
  plot_ticks xt, yt, y2t;
  int nlegend;
  plot_legend_entry legend[PLOT_MAX_LEGEND];
  unsigned short occ[PLOT_OCC_NY][PLOT_OCC_NX]; /* filled areas' occupancy */
  /* the drawn curves and reference lines (and their labels' boxes) in
   * page points, that an AUTO legend must not cover; beyond
   * PLOT_MAX_SEGS they go to occ */
  size_t nseg;
  plot_seg seg[PLOT_MAX_SEGS];
  /* legend: room the caller reserves for an OUTSIDE legend (0: 28 % of
   * w), and what plot_axes_finish chose: legend_at (a position, OUTSIDE
   * when no spot inside was free) and its size legend_w x legend_h */
  double legend_room_w, legend_room_h;
  double legend_room_bw, legend_room_bh; /* the same in columns below    */
  int legend_below;              /* OUTSIDE goes below (set by layout)    */
  int legend_at;
  double legend_w, legend_h;
  double legend_bw, legend_bh;   /* its size in columns below the axes    */
  plot_rect legend_box;          /* where it was drawn (page points)      */
  /* linear axes with large or tiny values are labelled in units of
   * 10^exp, shown in the axis title ("[10<sup>5</sup> m]"); set by
   * layout, 0 = plain */
  int xexp, yexp, y2exp;
  /* colour bar, set by plot_heatmap */
  int cb_set, cb_log;
  double cb_min, cb_max;
  char cb_label[PLOT_LABEL_LEN];
  char cb_colormap[THEME_NAME_LEN];
} plot_axes;

/* Sets defaults: outer rectangle, linear 0..1 axes, AUTO legend, grid. */
void plot_axes_init(plot_axes *ax, cairo_t *cr, const theme *t, double x,
                    double y, double w, double h);
/* Validates the axes (finite ranges, > 0 on log axes; a degenerate range
 * is widened), computes ticks and the inner box from the label sizes.
 * Returns 0 or PLOT_EINVAL with a message. */
int plot_axes_layout(plot_axes *ax, char *err, size_t errlen);
/* Background, grid, ticks, tick labels, axis labels (needs layout). */
void plot_axes_draw(plot_axes *ax);
/* Axes frame on top of the data, colour bar, legend, title and panel. */
void plot_axes_finish(plot_axes *ax);

/* Data -> page and page -> data (needs layout). */
double plot_x_to_page(const plot_axes *ax, double x);
double plot_y_to_page(const plot_axes *ax, double y);
/* The right axis (y2_on). */
double plot_y2_to_page(const plot_axes *ax, double y);
double plot_page_to_x(const plot_axes *ax, double px);
double plot_page_to_y(const plot_axes *ax, double py);

/* ---- data ---------------------------------------------------------- */
/* A polyline through (x[i], y[i]), clipped to the inner box; the line
 * breaks at NaN/Inf points and at non-positive values on log axes.
 * Returns 0 or PLOT_EINVAL (NULL arrays, no layout). */
int plot_line(plot_axes *ax, const double *x, const double *y, size_t n,
              const plot_style *s);
/* Points (x[i], y[i]) on the left axis, each with a vertical bar from
 * lo[i] to hi[i] (a bar end off a log axis runs to the box edge), in s's
 * colour, solid; s->label adds a legend entry: a line in s's style with
 * a point and its bar (the caller draws the line through the points).
 * The legend avoids them as it avoids curves.  Returns 0 or
 * PLOT_EINVAL. */
int plot_errorbars(plot_axes *ax, const double *x, const double *y,
                   const double *lo, const double *hi, size_t n,
                   const plot_style *s);
/* Fills between y0[i] and y1[i] (y0 NULL: the bottom of the box); with
 * mask non-NULL only over runs of points where mask[i] != 0, each run
 * extended to the crossing points by linear interpolation of
 * (y1 - y0) in axis coordinates.  label non-NULL adds a legend box. */
int plot_fill_between(plot_axes *ax, const double *x, const double *y0,
                      const double *y1, size_t n, const unsigned char *mask,
                      theme_color fill, const char *label);
/* Hatches the data rectangle [x0,x1] x [y0,y1]; NaN bounds mean the edge
 * of the box (e.g. x0 = NaN, x1 = 160e3 hatches everything left of 160
 * km).  Colour: theme hatch.  label non-NULL adds a legend entry. */
int plot_hatch_region(plot_axes *ax, double x0, double x1, double y0,
                      double y1, const char *label);
/* Vertical / horizontal reference line over the whole box, with optional
 * text (markup) written along it near the top / right.  A line outside
 * the box or within 1.5 pt of its frame is drawn as an arrowhead just
 * inside the nearest edge (top for vertical lines, right for horizontal
 * ones) pointing out, with the text beside it: never invisible.  Lines
 * and their texts are kept clear of an AUTO legend. */
int plot_vline(plot_axes *ax, double x, const plot_style *s,
               const char *text);
int plot_hline(plot_axes *ax, double y, const plot_style *s,
               const char *text);

/* A grid of values: z[j * nx + i] at (x[i], y[j]), x and y ascending
 * cell centres.  Contours interpolate in log x, log y and log z where
 * the flags say so (the axes' and the colour scale's): a contour on log
 * scales then lies where the plotted surface crosses its level. */
typedef struct {
  size_t nx, ny;
  const double *x, *y, *z;
  int xlog, ylog, zlog;
} plot_grid;

typedef struct {
  int log;               /* logarithmic colour scale                    */
  double zmin, zmax;     /* NaN: from the data (finite, > 0 if log)     */
  const char *label;     /* colour bar label markup                      */
  const char *unit;      /* colour bar unit markup                       */
  const char *colormap;  /* NULL: the theme's                            */
} plot_heatmap_opts;

/* Draws the cells (non-finite cells left blank) and records the colour
 * bar that plot_axes_finish draws (set ax->colorbar = 1 before layout to
 * leave room).  Returns 0 or PLOT_EINVAL. */
int plot_heatmap(plot_axes *ax, const plot_grid *g,
                 const plot_heatmap_opts *o, char *err, size_t errlen);
/* Contour lines at the given levels (marching squares with linear
 * interpolation; ambiguous saddles resolved by the cell mean), each
 * labelled with its value when label_levels (log_labels: 10^n style).
 * Returns 0 or PLOT_EINVAL. */
int plot_contours(plot_axes *ax, const plot_grid *g, const double *levels,
                  size_t nlevels, const plot_style *s, int label_levels,
                  char *err, size_t errlen);

/* Segments of the contour of one level, in data coordinates: calls
 * emit(x0, y0, x1, y1, ctx) for every segment.  Returns the count. */
typedef void (*plot_segment_fn)(double x0, double y0, double x1, double y1,
                                void *ctx);
size_t plot_marching_squares(const plot_grid *g, double level,
                             plot_segment_fn emit, void *ctx);

/* ---- text ---------------------------------------------------------- */
typedef enum {
  PLOT_ANCHOR_NW = 0, PLOT_ANCHOR_N, PLOT_ANCHOR_NE,
  PLOT_ANCHOR_W, PLOT_ANCHOR_C, PLOT_ANCHOR_E,
  PLOT_ANCHOR_SW, PLOT_ANCHOR_S, PLOT_ANCHOR_SE
} plot_anchor;

/* Draws markup at page point (x, y) with the given anchor, size [pt] and
 * rotation [rad, counter-clockwise]; font: theme family, falling back to
 * "Sans".  wrap_w > 0 wraps (and aligns left) at that width.  Invalid
 * markup is drawn as plain text.  Returns 0. */
int plot_text(cairo_t *cr, const theme *t, double x, double y,
              const char *markup, double size_pt, theme_color c, int anchor,
              double angle, double wrap_w);
/* Size of the markup as plot_text would draw it. */
void plot_text_size(cairo_t *cr, const theme *t, const char *markup,
                    double size_pt, double wrap_w, double *w, double *h);
/* Markup at data coordinates (clipped to nothing: may leave the box). */
int plot_text_data(plot_axes *ax, double x, double y, const char *markup,
                   int anchor);
/* A caption block (caption font size, wrapped to w) at page (x, y);
 * returns the height used through *used_h (may be NULL). */
int plot_caption(cairo_t *cr, const theme *t, double x, double y, double w,
                 const char *markup, double *used_h);

/* Sets dash pattern and width on cr for a style (helpers for drawings). */
void plot_apply_style(cairo_t *cr, const theme *t, const plot_style *s);
void plot_set_color(cairo_t *cr, theme_color c);

/* Records the axes drawn on cr (for tests: the legend entries, with the
 * resolved colour and dash of each line a reader sees): from now on
 * plot_axes_finish calls fn(ax, ctx) for every axes finished on cr.
 * Returns 0 or PLOT_EINVAL (out of memory). */
typedef void (*plot_legend_fn)(const plot_axes *ax, void *ctx);
int plot_record_legends(cairo_t *cr, plot_legend_fn fn, void *ctx);

/* ---- output -------------------------------------------------------- */
typedef enum { PLOT_FMT_PDF = 0, PLOT_FMT_SVG = 1, PLOT_FMT_PNG = 2 } plot_format;
#define PLOT_DEFAULT_DPI 150.0
#define PLOT_PATH_LEN 4096

/* "pdf" "svg" "png" (case-insensitive) -> plot_format; 0 or PLOT_EINVAL. */
int plot_format_parse(const char *name, int *out);
const char *plot_format_ext(int format);  /* "pdf" "svg" "png" */

typedef struct {
  int format;
  cairo_surface_t *surface;
  cairo_t *cr;                 /* draw here, in points                   */
  double width_pt, height_pt, dpi;
  int pages;                   /* pages shown so far (PDF)               */
  atomic_file file;            /* the temporary file and the target      */
  int failed;
  int write_errno;             /* errno of the first failed write, or 0  */
  /* SVG is collected in memory and its cairo surface ids renumbered by
   * first appearance at close, so that the bytes do not depend on how
   * many surfaces the process made before */
  unsigned char *mem;
  size_t memlen, memcap;
} plot_output;

/* Opens an output of width x height points.  PNG: dpi (<= 0: 150) sets
 * the pixel size (width_pt * dpi / 72) and cr is scaled so drawing stays
 * in points.  Output goes to a temporary file "PATH.tmpXXXXXX" in the
 * same directory.  PDF dates are fixed (SOURCE_DATE_EPOCH if set, else
 * 2000-01-01T00:00:00Z); SVG uses pt units.  cairo numbers SVG
 * surfaces ("surfaceN") with a per-process counter; the close renumbers
 * them by first appearance, so the same drawing gives the same SVG bytes
 * in any process and at any point of it.  Returns 0, PLOT_EINVAL or
 * PLOT_EIO. */
int plot_surface_open(plot_output *o, const char *path, int format,
                      double width_pt, double height_pt, double dpi,
                      char *err, size_t errlen);
/* PDF document title/subject metadata (before drawing). */
void plot_surface_set_title(plot_output *o, const char *title,
                            const char *subject);
/* Ends the current page and starts a new one (PDF only; others: EINVAL). */
int plot_surface_next_page(plot_output *o, char *err, size_t errlen);
/* Finishes, writes and renames the temporary file onto path.  Returns 0
 * or PLOT_EIO (the temporary file is removed).  Always frees o. */
int plot_surface_close(plot_output *o, char *err, size_t errlen);
/* Frees o and removes the temporary file without writing. */
void plot_surface_abort(plot_output *o);

/* The fixed epoch used for metadata: SOURCE_DATE_EPOCH or 946684800. */
long long plot_source_date_epoch(void);

#endif
