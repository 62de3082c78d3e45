/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Reports (src/report): a report file is data — a title, optional mission
 * overrides and a list of figures, each made of panels of a few generic
 * types (spectrum, sweep, map, frequency, schematic, table, sim3d,
 * field).
 * report_load validates the whole file up front (every error names file,
 * line and setting); report_compute turns a panel into numbers through the
 * model (sweep_run, engine_eval, sim3d_sweep, ...); report_draw_* render
 * them with the plot layer; report_batch writes the PDF, the figure files,
 * the CSV and the mission.  Status returns: 0, REPORT_EINVAL (bad input,
 * exit status 2) or REPORT_EFAIL (computation or write failure, exit
 * status 1). */
#ifndef GEOREPORT_REPORT_H
#define GEOREPORT_REPORT_H
#include <stddef.h>
#include "field/field.h"
#include "config/field_settings.h"
#include "model/formation.h"
#include "config/mission.h"
#include "config/registry.h"
#include "sim3d/sim3d.h"

#define REPORT_OK 0
#define REPORT_EFAIL 1
#define REPORT_EINVAL 2

#define REPORT_STR 160 /* = PLOT_LABEL_LEN */
#define REPORT_CAPTION_LEN 2048
#define REPORT_ID_LEN 48
#define REPORT_UNIT_LEN 32
#define REPORT_SET_LEN 96
#define REPORT_MAX_SETS 12
#define REPORT_MAX_FIGURES 48
#define REPORT_MAX_PANELS 6
#define REPORT_MAX_CURVES 12
#define REPORT_MAX_MARKS 8
#define REPORT_MAX_ROWS 20
#define REPORT_MAX_POINTS 2000
#define REPORT_FORMAT_VERSION 1

typedef enum {
  REPORT_SPECTRUM = 0,
  REPORT_SWEEP,
  REPORT_MAP,
  REPORT_FREQUENCY,
  REPORT_SCHEMATIC,
  REPORT_TABLE,
  REPORT_SIM3D,    /* 3D simulation results against the separation */
  REPORT_FIELD,    /* gravity-field error against the degree (issue 10) */
  REPORT_TYPE_COUNT
} report_type;

const char *report_type_name(int type);

/* "name=value" overrides in registry syntax, with their source lines. */
typedef struct {
  int n;
  char s[REPORT_MAX_SETS][REPORT_SET_LEN];
  int line[REPORT_MAX_SETS];
} report_sets;

/* An axis.  Swept axes name a registry parameter (param) or the
 * frequency (param NULL, unit Hz); values are SI, the display unit only
 * scales labels. */
typedef struct {
  const registry_param *param;
  double from, to;            /* range swept / shown [SI]              */
  int points;                 /* swept points                          */
  int refine;                 /* sim3d: passes adding points about each
                                 curve's best one (report_sim3d.c)      */
  int log;                    /* 1: logarithmic                         */
  double lo, hi;              /* shown range [SI], NaN: from the data   */
  char unit_si[REPORT_UNIT_LEN]; /* SI unit of the values              */
  char unit[REPORT_UNIT_LEN]; /* display unit, "" = SI                  */
  double factor;              /* SI value of one display unit           */
  char label[REPORT_STR];     /* Pango markup; "" = automatic           */
  int line;
} report_axis;

/* One curve of a sweep/frequency panel, one formation of a spectrum, one
 * column of a table. */
typedef struct {
  char label[REPORT_STR];           /* legend, Pango markup            */
  char formation[FORMATION_ID_LEN]; /* "" = the panel's                 */
  char ref[FORMATION_ID_LEN];       /* "" = the panel's                 */
  int quantity;                     /* quantity_t, -1 = the panel's     */
  report_sets set;
  int color;                        /* palette slot, -1 = automatic     */
  int role;                         /* theme_role, -1 = none (a slot)   */
  int dash;                         /* plot_dash, -1 = automatic        */
  int tdi_rescale;                  /* spectrum: divide by the TDI factor */
  int right;                        /* against the panel's right axis y2 */
  int line;
} report_curve;

/* A reference line at a fixed abscissa, or at a 1D-model result
 * (quantity >= 0: sweep_point of formation under the panel's and the
 * line's overrides; its unit must be the x axis's). */
typedef struct {
  double at;                  /* [SI], NaN when computed               */
  char label[REPORT_STR];
  int dash;                   /* plot_dash, -1 = the slot's or role's */
  int color;                  /* palette slot, -1 = the role's        */
  int role;                   /* theme_role (default: reference)       */
  int quantity;               /* quantity_t, -1 = fixed `at`, or
                                 REPORT_VLINE_DESIGN                   */
  char formation[FORMATION_ID_LEN];
  report_sets set;
  int line;
} report_vline;
/* design = true: the line stands at the mission's value of the panel's
 * x parameter (the design point), computed with the other marks. */
#define REPORT_VLINE_DESIGN 1000

/* Settings of a sim3d panel's simulation: the table's report rows
 * (sim3d_settings.h) over sim3d_config_default; the formation sets the
 * satellites and squeezing per curve (report_sim3d_config). */
typedef struct {
  sim3d_config c;
  int line;
} report_sim3d;

/* y quantities of sim3d panels (report_sim3d_quantity_name). */
typedef enum {
  REPORT_S3_PRECISION = 0,    /* 1/E, E the mean |C - C^|/C over the
                                 realisations (the paper's; includes the
                                 noise-free numerical floor)          */
  REPORT_S3_NOISE_PRECISION,  /* 1 / rms of the noise part (C^ - C^0)/C */
  REPORT_S3_FORMAL_PRECISION, /* 1 / formal (Cramer-Rao) error          */
  REPORT_S3_MSE_REDUCTION,    /* noise MSE without / with squeezing     */
  REPORT_S3_COUNT
} report_s3_quantity;
const char *report_sim3d_quantity_name(int q);

/* What a field panel draws (its quantity): the degree error of the
 * normalised coefficients, the geoid height or the EWH. */
typedef enum {
  REPORT_FIELD_RMS = 0,
  REPORT_FIELD_GEOID,
  REPORT_FIELD_EWH,
  REPORT_FIELD_COUNT
} report_field_quantity;
const char *report_field_quantity_name(int q);

/* How the field errors are computed (the `field` group's method). */
#define REPORT_FIELD_NUMERICAL FIELD_METHOD_NUMERICAL /* field_run      */
#define REPORT_FIELD_QUICK FIELD_METHOD_QUICK         /* field_quick_run */

/* The `field` group of a field panel, or of a sweep or map of a field
 * quantity (field_settings.h: the settings of `--field`, its defaults
 * and constraints), and the panel's choice of curve: per degree or
 * cumulative (and at which degree, for sweeps and maps). */
typedef struct {
  field_settings s;
  double threshold;           /* cumulative EWH of the resolution [m]  */
  int method;                 /* REPORT_FIELD_NUMERICAL, _QUICK        */
  int cumulative;             /* root-sum-square over degrees 2..l     */
  int degree_at;              /* sweeps and maps: field_degree, the l
                                 of field_rms and field_ewh (0: degree) */
  int line;
} report_field;

typedef struct {
  double from, to;            /* [SI], NaN = edge of the axes */
  char label[REPORT_STR];
} report_hatch;

/* One headline number: a quantity of a formation under overrides. */
typedef struct {
  char label[REPORT_STR];
  char paper[64];             /* the paper's value, as printed         */
  char paper_value[32];       /* the same as a number in the display
                                 unit ("3e11"), its digits the paper's
                                 rounding; "" = not compared           */
  char note[REPORT_STR];      /* markup beside the agreement marks     */
  int share;                  /* noise_kind_t: the row is that noise's
                                 share of the SNR loss (mdm_noise_budget)
                                 instead of quantity; -1 none          */
  char formation[FORMATION_ID_LEN];
  char ref[FORMATION_ID_LEN];
  int quantity;
  double freq;
  report_sets set;
  char unit[REPORT_UNIT_LEN]; /* display unit                          */
  double factor;
  int line;
} report_row;

/* Spectrum curves */
#define REPORT_NOISE_TOTAL 0  /* signal and total noise                */
#define REPORT_NOISE_EACH 1   /* signal, each noise kind and the total */

typedef struct {
  int type;                   /* report_type                           */
  int line;
  char tag[16];               /* "a)"                                  */
  char title[REPORT_STR];
  report_sets set;
  report_axis x, y, z;        /* z: colour scale of a map              */
  report_axis y2;             /* right axis, when a curve has
                                 axis = "right" (sweep, frequency, sim3d) */
  int has_y2;
  int quantity;               /* quantity_t (sweep, map, frequency)    */
  char formation[FORMATION_ID_LEN];
  char ref[FORMATION_ID_LEN];
  double freq;                /* snr_ratio frequency, 0 = v0/2L        */
  double lmin, lmax;          /* optimal-separation search [m], 0 = model's */
  int ncurves;
  report_curve curves[REPORT_MAX_CURVES];
  int nvlines;
  report_vline vlines[REPORT_MAX_MARKS];
  int nhatch;
  report_hatch hatch[REPORT_MAX_MARKS];
  int noises;                 /* REPORT_NOISE_*                        */
  int shade;                  /* signal above total noise              */
  int ng_reference;           /* spectrum: NGfreqspec at the link length */
  int legend;                 /* plot_legend_pos                       */
  int contours;               /* map: contour lines (0 none)           */
  char kind[32];              /* schematic kind                        */
  int nrows;
  report_row rows[REPORT_MAX_ROWS];
  report_sim3d sim;           /* sim3d panels                          */
  report_field field;         /* field panels                          */
} report_panel;

typedef struct {
  char id[REPORT_ID_LEN];
  int line;
  char title[REPORT_STR];
  char caption[REPORT_CAPTION_LEN];
  report_sets set;
  int columns;                /* panel grid columns, 0 = automatic     */
  double width;               /* print width [pt]: its `width`, else the
                                 report's; 0 = 400 pt a panel          */
  int npanels;
  report_panel panels[REPORT_MAX_PANELS];
} report_figure;

typedef struct {
  char path[4096];
  char name[REPORT_ID_LEN];   /* file name without directory and .cfg */
  char title[REPORT_STR];
  char subtitle[REPORT_STR];
  double width;               /* figures' print width [pt], 0 = none   */
  report_sets mission;        /* applied over the defaults             */
  char mission_source[4200];  /* where the mission came from (markup,
                                 set by the batch; "" = the report's)  */
  int nfig;
  report_figure *fig;         /* nfig figures                          */
  formation_def *user;        /* formation files: the report's
                                 formation_files, then the caller's   */
  int nuser;
} report;

/* Loads and validates a report file.  Returns 0, or REPORT_EINVAL with
 * "FILE:LINE: SETTING: problem" in err. */
int report_load(const char *path, report *out, char *err, size_t errlen);
/* The same with formation files of the caller's (--formation-file), which
 * the report's figures may name as they name the built-ins. */
int report_load_with(const char *path, const char *const *formation_files,
                     int nfiles, report *out, char *err, size_t errlen);
/* The formation of that id: the report's formation files first, then
 * the built-ins; NULL if none. */
const formation_def *report_formation_find(const report *r, const char *id);
void report_free(report *r);
/* The figure with that id, or NULL. */
const report_figure *report_find_figure(const report *r, const char *id);
/* Size of a figure's file [pt]: its print width (the panels in columns,
 * those narrower than 200 pt stacked, each 0.725 as high as wide), or
 * 400 x 290 pt a panel without one. */
void report_figure_size(const report_figure *f, double *w, double *h);

/* Where the default report lives: $GEOREPORT_DATADIR/reports,
 * PKGDATADIR/reports, $srcdir/reports, the source tree, ./reports and the
 * executable's ../reports.  Returns 1 with the path, else 0 (with the
 * directories searched in path). */
int report_find_default(const char *file, char *path, size_t len);

/* Applies overrides to p; REPORT_EINVAL with "FILE:LINE: ..." in err. */
int report_apply_sets(const report *r, const report_sets *s,
                      georeport_params *p, char *err, size_t errlen);
/* Whether f can be computed over base: every mission it computes keeps
 * registry_check (swept parameters at both ends of their axes) and its
 * schematics lay out.  0, or REPORT_EINVAL with "FILE:LINE: SETTING:
 * problem" naming the override, axis or panel to blame.  report_load
 * checks every figure over the report's own mission; the batch checks
 * the figures it renders over the mission of the command line. */
int report_check_figure(const report *r, const report_figure *f,
                        const georeport_params *base, char *err,
                        size_t errlen);
/* The parameters of curve c of panel pn of figure f over base. */
int report_curve_params(const report *r, const report_figure *f,
                        const report_panel *pn, const report_curve *c,
                        const georeport_params *base, georeport_params *out,
                        char *err, size_t errlen);
/* The SI value of one `display` unit of a quantity in SI unit `si`, via
 * the registry's unit parser; NaN if display is not a unit of si. */
double report_unit_factor(const char *si, const char *display);
/* Parses "200 km" (or a bare number) as a value in SI unit si. */
int report_parse_value(const char *si, const char *text, double *out,
                       char *err, size_t errlen);
/* Value i of n of a swept axis [SI]. */
double report_axis_value(const report_axis *a, int i, int n);

/* ---- computed data ------------------------------------------------- */
typedef enum {
  REPORT_COL_X = 0,    /* abscissa of the following curves        */
  REPORT_COL_Y,        /* a curve                                  */
  REPORT_COL_MAP_X,    /* heat map, long format                    */
  REPORT_COL_MAP_Y,
  REPORT_COL_MAP_Z,
  REPORT_COL_TEXT,     /* table text column                        */
  REPORT_COL_MARK,     /* computed reference line (one value)      */
  REPORT_COL_BAR       /* error bar of curve's Y column: kind 0 the
                          lower end, 1 the upper (sim3d spread)    */
} report_col_role;

/* Column roles of spectrum curves. */
#define REPORT_KIND_SIGNAL (-1)
#define REPORT_KIND_TOTAL (-2)
#define REPORT_KIND_NG_REF (-3)
/* Field panels: Kaula's rule, the static signal reference. */
#define REPORT_KIND_KAULA (-4)

typedef struct {
  int role;                   /* report_col_role                       */
  int curve;                  /* index into the panel's curves / rows  */
  int kind;                   /* spectrum: noise_kind_t or KIND_*      */
  char name[REPORT_STR];      /* plain text for the CSV header         */
  char unit[REPORT_UNIT_LEN]; /* SI                                    */
  size_t n;
  double *v;
  char **text;                /* REPORT_COL_TEXT                       */
} report_column;

#define REPORT_MAX_COLUMNS 64
typedef struct {
  int panel;                  /* index in the figure                   */
  size_t nx, ny;              /* map dimensions                        */
  int status;                 /* first non-zero model status (GSL) of a
                                 point, 0: every one computed          */
  int ncols;
  report_column col[REPORT_MAX_COLUMNS];
} report_panel_data;

typedef struct {
  int npanels;
  report_panel_data p[REPORT_MAX_PANELS];
  size_t failed;              /* points the model could not compute   */
  size_t total;               /* points computed or tried             */
  int status;                 /* the first panel status, 0            */
  char first_failed[2 * REPORT_STR]; /* "mdm O2 at a0 = 1e-20 ..."   */
} report_figure_data;

/* "figure ID: N of M points not computed (the first: ...)" when d has
 * failed points, else "". */
void report_failure_text(const report_figure *f, const report_figure_data *d,
                         char *out, size_t len);

/* Compiled formations shared by the panels of a run. */
typedef struct report_formations report_formations;
report_formations *report_formations_new(const report *r);
void report_formations_free(report_formations *fs);
/* The run's sweeps report their progress to fn (points done of the
 * sweep under way; called from the computing thread), e.g. for a live
 * counter on a terminal.  fn NULL: none (the default). */
typedef void (*report_progress_fn)(size_t done, size_t total, void *ctx);
void report_formations_set_progress(report_formations *fs,
                                    report_progress_fn fn, void *ctx);

/* Computes every panel of f (sweeps through sweep_run on all cores).
 * points_scale (0 < s <= 1) thins swept axes, for quick tests. */
int report_compute(const report *r, const report_figure *f,
                   const georeport_params *base, report_formations *fs,
                   double points_scale, report_figure_data *out, char *err,
                   size_t errlen);
/* The same, with sim_scale (0 < s <= 1) shortening the arc of sim3d
 * panels (GEOREPORT_SIM3D_SCALE), for quick tests. */
int report_compute_scaled(const report *r, const report_figure *f,
                          const georeport_params *base, report_formations *fs,
                          double points_scale, double sim_scale,
                          report_figure_data *out, char *err, size_t errlen);
void report_figure_data_free(report_figure_data *d);

/* The number of data columns of a figure (0: a schematic, no CSV). */
int report_data_columns(const report_figure_data *d);
/* Writes the figure's data as CSV (temporary file + rename). */
int report_write_csv(const report_figure_data *d, const report_figure *f,
                     const char *path, char *err, size_t errlen);
/* Writes the CSV's provenance, a JSON object (figure, report, the mission
 * file, the figure's overrides, the thinning, the georeport version), so
 * that the CSV itself stays one header line and the numbers. */
int report_write_csv_meta(const report *r, const report_figure *f,
                          double points_scale, double sim_scale,
                          const char *path, char *err, size_t errlen);

/* ---- the batch ------------------------------------------------------ */
typedef struct {
  const char *report_path;    /* NULL: the default report             */
  const char *outdir;         /* NULL: georeport-out                  */
  unsigned formats;           /* 1 << plot_format                     */
  const char *theme;          /* NULL: the built-in paper theme       */
  int dpi;
  const char *const *only;    /* figure ids, nonly of them            */
  int nonly;
  /* The mission: defaults, the report's mission overrides, then the
   * command line: --preset (a complete mission), -c FILE, each --set. */
  const char *preset;
  const char *config;
  const char *const *sets;
  int nsets;
  double points_scale;        /* 1: as the report says                */
  double sim3d_scale;         /* sim3d arcs x this; 0: 1 (the CLI reads
                                 GEOREPORT_SIM3D_SCALE)               */
  const char *const *formation_files; /* --formation-file FILE...      */
  int nformation_files;
} report_batch_options;

/* Renders the report; progress on stderr.  Returns an exit status
 * (0, 1, 2) with a message in err. */
int report_batch(const report_batch_options *o, char *err, size_t errlen);

#endif
