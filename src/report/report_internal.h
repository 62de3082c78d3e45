/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Helpers shared by the sources of src/report; not part of the API. */
#ifndef GEOREPORT_REPORT_INTERNAL_H
#define GEOREPORT_REPORT_INTERNAL_H
#include <stddef.h>

#include "config/cfgdoc.h"
#include "model/engine.h"
#include "plot/plot.h"
#include "report/report.h"
#include "sim3d/sim3d.h"
#include "model/sweep.h"

/* ---- loading (report_load*.c) ---- */
typedef struct {
  const cfg_doc *d;
  char *err;
  size_t errlen;
  const report *r;            /* the report being read: its formations */
} rl_ctx;

/* Optional members: absent leaves *out untouched. */
int rl_string(rl_ctx *c, const config_setting_t *g, const char *name,
              char *out, size_t len);
int rl_bool(rl_ctx *c, const config_setting_t *g, const char *name,
            int *out);
int rl_int(rl_ctx *c, const config_setting_t *g, const char *name, int lo,
           int hi, int *out);
/* A number, or a string with a unit of the SI unit si ("200 km"). */
/* A print width: "single-column" (3.39 in), "double-column" (7.0 in)
 * or a length "3.5 in", "86 mm", "8.6 cm", "250 pt" (1 to 20 in), in pt. */
#define REPORT_SINGLE_COLUMN (3.39 * 72.0)
#define REPORT_DOUBLE_COLUMN (7.0 * 72.0)
int rl_width(rl_ctx *c, const config_setting_t *g, const char *name,
             double *out);
int rl_value(rl_ctx *c, const config_setting_t *g, const char *name,
             const char *si, double *out);
int rl_sets(rl_ctx *c, const config_setting_t *g, const char *name,
            report_sets *out);
int rl_formation(rl_ctx *c, const config_setting_t *g, const char *name,
                 char *out);
/* Which list of quantities a panel type names (rl_quantity's kind). */
#define RL_Q_SWEEP 0
#define RL_Q_FREQUENCY 1
#define RL_Q_SIM3D 2
#define RL_Q_FIELD 3
int rl_quantity_kind(int type);
int rl_quantity(rl_ctx *c, const config_setting_t *g, const char *name,
                int kind, int *out);
int rl_dash(rl_ctx *c, const config_setting_t *g, const char *name,
            int *out);
/* A line colour: a palette slot (integer) or a theme role name
 * ("reference", ...), into *slot or *role; a literal colour is refused,
 * since it could not follow the theme. */
int rl_line_color(rl_ctx *c, const config_setting_t *g, const char *name,
                  int *slot, int *role);
/* What an axis is: shown results (min, max only), a swept registry
 * parameter (param required), or the frequency (from, to preset). */
#define RL_AXIS_SHOWN 0
#define RL_AXIS_SWEPT 1
#define RL_AXIS_FREQUENCY 2
int rl_axis(rl_ctx *c, const config_setting_t *g, const char *name,
            int mode, report_axis *a);
/* A panel without curves but with a formation is one curve of its own
 * settings; without either, an error. */
int rl_default_curve(rl_ctx *c, const config_setting_t *g, report_panel *pn);
/* sim3d panels (report_sim3d_load.c): the `simulation` group (only on
 * sim3d panels), the separation axis, and curves that the simulation can
 * fly (2 satellites, or 3 with TDI). */
int rl_sim3d(rl_ctx *c, const config_setting_t *g, report_panel *pn);
int rl_sim3d_axes(rl_ctx *c, const config_setting_t *g, report_panel *pn);
int rl_sim3d_curves(rl_ctx *c, const config_setting_t *g, report_panel *pn);
/* field panels (report_field_load.c): the `field` group and
 * `cumulative` (only on field panels). */
int rl_field(rl_ctx *c, const config_setting_t *g, report_panel *pn);
/* extra: further keys allowed in g (figure-level ones), NULL-terminated. */
int rl_panel(rl_ctx *c, const config_setting_t *g, int type,
             const char *const *extra, report_panel *pn);

/* The report's mission over the defaults, then every figure over it
 * (report_check_figure). */
int report_check_own(const report *r, char *err, size_t errlen);

/* ---- quantities of frequency panels ---- */
typedef enum {
  REPORT_FQ_SNR_RATIO = 0,     /* analysis_snr_ratio(f, ref)       */
  REPORT_FQ_SIGNAL_TRANSFER,   /* |H(f)| of the signal combination */
  REPORT_FQ_TDI_NOISE_FACTOR,  /* spectra_tdi_noise_factor         */
  REPORT_FQ_COUNT
} report_fq;
const char *report_fq_name(int q);
int report_fq_find(const char *name);

/* ---- units and labels (report_units.c) ---- */
/* "m s^-2 Hz^-1/2" -> "m s<sup>-2</sup> Hz<sup>-1/2</sup>" */
void report_unit_markup(const char *unit, char *out, size_t len);
/* Three significant digits as markup: "51.2", "5.12×10<sup>4</sup>". */
void report_format_value(double v, char *out, size_t len);
/* Plain text of Pango markup, for CSV headers. */
void report_markup_plain(const char *markup, char *out, size_t len);
/* Axis / legend text of a quantity ("Minimum detectable mass"). */
const char *report_quantity_label(int q);
const char *report_fq_label(int q);
/* Legend symbol of a formation: "α<sup>T</sup><sub>3</sub>". */
void report_formation_markup(const report *r, const char *id, char *out,
                             size_t len);

/* ---- formations ---- */
const engine_formation *report_formations_get(report_formations *fs,
                                              const char *id, char *err,
                                              size_t errlen);

/* ---- data ---- */
report_column *report_data_add(report_panel_data *d, int role, int curve,
                               int kind, const char *name, const char *unit,
                               size_t n);
void report_panel_data_free(report_panel_data *d);
/* Counts the NaN of d's computed columns into out (failed, total,
 * status, the first one described). */
void report_note_failures(const report_panel_data *d,
                          report_figure_data *out);
int report_compute_spectrum(const report *r, const report_figure *f,
                            const report_panel *pn,
                            const georeport_params *base,
                            report_formations *fs, int npoints,
                            report_panel_data *d, char *err, size_t errlen);
/* Field panels (report_field.c): per curve the degree errors of
 * field_run (or field_quick_run) and the resolution, and Kaula's rule;
 * scale < 1 stops at that share of the degree. */
int report_compute_field(const report *r, const report_figure *f,
                         const report_panel *pn, const georeport_params *base,
                         report_formations *fs, double scale,
                         report_panel_data *d, char *err, size_t errlen);
/* A sweep or map of a field quantity: s gets the panel's field settings
 * and the Love numbers, loaded into *love (the caller frees it; NULL
 * for other quantities). */
int report_field_spec(const report *r, const report_panel *pn,
                      sweep_spec *s, double **love, char *err, size_t errlen);
/* Computed reference lines (report_vline.quantity >= 0) of a panel. */
int report_compute_marks(const report *r, const report_figure *f,
                         const report_panel *pn, const georeport_params *base,
                         report_formations *fs, report_panel_data *d,
                         char *err, size_t errlen);
/* sim3d panels (report_sim3d.c): every sim3d panel of f shares one
 * simulation sweep per geometry (see there). */
typedef struct report_sim3d_cache report_sim3d_cache;
void report_sim3d_cache_free(report_sim3d_cache *c);
int report_compute_sim3d(const report *r, const report_figure *f,
                         const report_panel *pn, const georeport_params *base,
                         report_formations *fs, double points_scale,
                         double sim_scale, report_sim3d_cache **cache,
                         report_panel_data *d, char *err, size_t errlen);
/* The progress sink of the run (report_formations_set_progress). */
report_progress_fn report_formations_progress(const report_formations *fs,
                                              void **ctx);
/* The sim3d configuration of a panel: settings, arc x sim_scale, the
 * curve's formation (squeezing, satellites, TDI). */
int report_sim3d_config(const report *r, const report_panel *pn,
                        const report_curve *cv,
                        double sim_scale, sim3d_config *out);
const char *report_sim3d_quantity_label(int q);
int report_compute_table(const report *r, const report_figure *f,
                         const report_panel *pn, const georeport_params *base,
                         report_formations *fs, report_panel_data *d,
                         char *err, size_t errlen);
/* Points of axis a after thinning by scale (at least 3). */
int report_axis_points(const report_axis *a, double scale);
/* "FILE:LINE: " + message into err; returns status. */
int report_fail(const report *r, int line, int status, char *err,
                size_t errlen, const char *fmt, ...)
    __attribute__((format(printf, 6, 7)));
/* The effective formation / reference / quantity of curve c. */
const char *report_curve_formation(const report_panel *pn,
                                   const report_curve *c);
const char *report_curve_ref(const report_panel *pn, const report_curve *c);
int report_curve_quantity(const report_panel *pn, const report_curve *c);

/* ---- drawing (report_draw*.c) ---- */
/* A panel whose legend covers curves wherever it goes inside is drawn
 * first to learn that (full) and the legend's size, then once more with
 * the legend outside (its size may grow in the smaller axes: the larger
 * counts), then with room for it.  report_draw_figure hangs it on the
 * panel's cairo_t (user data), for report_axes_init / _finish. */
typedef struct {
  int full;          /* out: an inside legend found no free spot        */
  int outside;       /* in: put the legend outside                      */
  double w, h;       /* its size [pt]                                   */
  double bw, bh;     /* its size in columns below the axes [pt]         */
} report_legend_fit;

typedef struct {
  const report *r;
  const report_figure *f;
  const report_figure_data *d;
  const georeport_params *base;
  const theme *t;
  cairo_t *cr;
} report_draw_ctx;
/* Panels of the figure in the rectangle. */
int report_draw_figure(const report_draw_ctx *c, double x, double y,
                       double w, double h, char *err, size_t errlen);
int report_draw_xy(const report_draw_ctx *c, const report_panel *pn,
                   const report_panel_data *d, double x, double y, double w,
                   double h, char *err, size_t errlen);
int report_draw_field(const report_draw_ctx *c, const report_panel *pn,
                      const report_panel_data *d, double x, double y, double w,
                      double h, char *err, size_t errlen);
int report_draw_spectrum(const report_draw_ctx *c, const report_panel *pn,
                         const report_panel_data *d, double x, double y,
                         double w, double h, char *err, size_t errlen);
/* One "NAME=VALUE" override (registry syntax) or "NAME*=F": the current
 * value times F > 0.  0, or non-zero with the reason in why. */
int report_apply_set(georeport_params *p, const char *set, char *why,
                     size_t wlen);
/* Draws Y column k of d as a line through its points with the
 * Monte-Carlo spread of its REPORT_COL_BAR columns (sim3d noise
 * precision), in s's style, with s's legend entry (the line with a point
 * and its bar); returns 1, or 0 (nothing drawn) without bars: the caller
 * draws the line then. */
int report_draw_spread(plot_axes *ax, const report_panel *pn,
                       const report_panel_data *d, int k, const double *x,
                       const double *y, const plot_style *s);
/* Significant digits of a paper's number as printed ("3e11": 1,
 * "1.414": 4), 0 when it is not a finite positive number. */
int report_paper_digits(const char *printed);
/* 1 when v rounds or cuts to the printed number at its digits (the
 * paper does both), else 0. */
int report_paper_agrees(const char *printed, double v);
/* The contour levels of a map: want of them (at most
 * REPORT_MAP_MAX_LEVELS), evenly spaced strictly inside the finite data
 * (in log z when lg, positive data only), rounded to two digits.
 * Returns the count (0 when the data have no range). */
#define REPORT_MAP_MAX_LEVELS 40
size_t report_map_levels(int lg, int want, const double *z, size_t n,
                         double *levels);
int report_draw_map(const report_draw_ctx *c, const report_panel *pn,
                    const report_panel_data *d, double x, double y, double w,
                    double h, char *err, size_t errlen);
int report_draw_table(const report_draw_ctx *c, const report_panel *pn,
                      const report_panel_data *d, double x, double y,
                      double w, double h, char *err, size_t errlen);
/* The height a table panel w wide takes: each row as high as its
 * tallest (wrapped) cell, measured in c's theme. */
double report_table_height(const report_draw_ctx *c, const report_panel *pn,
                           const report_panel_data *d, double w);
/* report_figure_size, with c's data and theme measuring tables. */
void report_figure_size_of(const report_draw_ctx *c, double *w, double *h);
/* Range of the columns of a role in display units (finite, > 0 on log
 * axes), with a margin. */
/* The same over the curves of one side (right: 0 left, 1 right, -1 both;
 * pn may be NULL with -1). */
void report_side_range(const report_panel_data *d, const report_panel *pn,
                       int right, int role, double factor, int log_scale,
                       double *lo, double *hi);
void report_data_range(const report_panel_data *d, int role, double factor,
                       int log_scale, double *lo, double *hi);
/* The axis's own min/max where given, else lo/hi [display units]. */
void report_axis_range(plot_axis *pa, const report_axis *a, double lo,
                       double hi);
/* c->v / factor, malloc'ed. */
double *report_scaled(const report_column *c, double factor);
/* Hatched regions (lines = 0, under the data) or reference lines (fixed,
 * and the computed ones in d when d is not NULL). */
void report_draw_marks(plot_axes *ax, const report_panel *pn,
                       const report_panel_data *d, int lines);
/* plot_axes_finish, telling c->fit where the legend went. */
void report_axes_finish(plot_axes *ax, const report_draw_ctx *c);
/* plot_axes_init with the panel's title, tag and legend position. */
void report_axes_init(plot_axes *ax, const report_draw_ctx *c,
                      const report_panel *pn, double x, double y, double w,
                      double h);
/* The style of a line whose identity is palette slot `slot` (a theme
 * role when slot < 0) and line variant `variant` (a report's style, -1:
 * the theme's own): theme_curve_line / theme_role_line. */
plot_style report_line_style(const theme *t, int slot, int role, int variant,
                             const char *label);
/* The style of reference line v: its slot's or role's colour, its own
 * `style` as the dash (the slot's or role's when it has none). */
plot_style report_vline_style(const theme *t, const report_vline *v);
/* plot_axes_layout (errors name the figure) and plot_axes_draw. */
int report_axes_layout(plot_axes *ax, const report_draw_ctx *c,
                       const report_panel *pn, char *err, size_t errlen);
/* Axis setup from a report axis (display unit applied). */
void report_setup_axis(plot_axis *pa, const report_axis *a,
                       const char *default_label, const char *si_unit);
/* The theme at print size: axis labels 8 pt, all text 7 to 9 pt in the
 * theme's ratios, curves 0.75 to 1 pt (figures with a print width). */
theme report_print_theme(const theme *t);

/* ---- pages (report_pages.c) ---- */
int report_page_title(cairo_t *cr, const theme *t, const report *r,
                      const mission *m, double w, double h);
int report_page_summary(const report_draw_ctx *c, const report_figure *table,
                        const report_figure_data *td, const double *seconds,
                        const int *which, int n, double w, double h,
                        char *err, size_t errlen);
int report_page_figure(const report_draw_ctx *c, int number, double w,
                       double h, char *err, size_t errlen);

#endif
