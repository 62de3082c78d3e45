/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The command line: what main.c parsed, and the commands and views it
 * dispatches to.  Commands (commands.c, bench.c, lists.c) build the mission
 * and call the model API; views (print_*.c) only format what the model
 * returned.  Every command returns the process exit status. */
#ifndef GEOREPORT_CLI_H
#define GEOREPORT_CLI_H
#include <stddef.h>
#include <stdio.h>
#include "model/engine.h"
#include "field/field.h"
#include "config/field_settings.h"
#include "config/mission.h"
#include "model/results.h"
#include "sim3d/sim3d.h"
#include "config/sim3d_settings.h"

/* Exit statuses (DEVELOPERS): bad input is 2, a failed computation or
 * write is 1. */
#define CLI_EXIT_OK 0
#define CLI_EXIT_FAILURE 1
#define CLI_EXIT_USAGE 2

#define CLI_SPECTRUM_POINTS 200   /* --points default                   */
#define CLI_SPECTRUM_MAX_POINTS 1000000
#define CLI_SPECTRUM_FMIN 1e-5    /* lower end of the --spectrum grid [Hz] */

typedef enum {
  CLI_MODE_DEFAULT = 0,   /* no mode option: the --print table for now */
  CLI_MODE_PRINT,
  CLI_MODE_SPECTRUM,
  CLI_MODE_LIST_PARAMS,
  CLI_MODE_LIST_FORMATIONS,
  CLI_MODE_LIST_PRESETS,
  CLI_MODE_BENCH,
  CLI_MODE_BATCH,         /* --batch: render a report (issue 3)  */
  CLI_MODE_SIM3D,         /* --sim3d, --merge: 3D simulation (issue 5) */
  CLI_MODE_FIELD,         /* --field: gravity-field error spectra (issue 10) */
  CLI_MODE_DIFF,          /* --diff A B: two missions side by side (issue 14) */
  CLI_MODE_SOLVE          /* --solve: a parameter for a target (issue 13) */
} cli_mode;

#define CLI_DPI_DEFAULT 150
#define CLI_DPI_MIN 30
#define CLI_DPI_MAX 1200

/* One --formation ID or --formation-file FILE, kept in command-line order. */
typedef struct {
  int is_file;
  const char *text;
} cli_formation_arg;

/* Everything main.c parsed; strings point into argv. */
typedef struct {
  cli_mode mode;
  int json;                   /* --json                           */
  int csv;                    /* --csv                            */
  long points;                /* --points                         */
  const char *spectrum_id;    /* --spectrum ID                    */
  const char *config;         /* -c FILE                          */
  const char *preset;         /* --preset NAME                    */
  const char **sets;          /* --set NAME=VALUE, in order       */
  int nsets;
  cli_formation_arg *forms;   /* --formation / --formation-file   */
  int nforms;
  /* --batch (issue 3) */
  const char *report;         /* -r FILE                          */
  const char *outdir;         /* -o DIR                           */
  const char *formats;        /* --format pdf,png,svg             */
  int dpi;                    /* --dpi                            */
  const char **only;          /* --only ID, in order              */
  int nonly;
  /* --batch and the interactive view */
  const char *theme;          /* --theme NAME or FILE             */
  int no_color;               /* --no-color (interactive view)    */
  /* --sim3d (issue 5): option text as given, parsed by sim3d_cmd.c;
   * sim3d_value[i] is setting i of the sim3d_settings.h table ("1" for a
   * flag), NULL when not given */
  const char *sim3d_value[SIM3D_SETTINGS_MAX];
  const char *sim3d_gravity_file, *sim3d_sweep, *sim3d_shard;
  int sim3d_tdi;
  int sim3d_option;           /* an option only --sim3d takes was given */
  int sim3d_merge;            /* --merge: the operands are shard files */
  char **operands;            /* non-option arguments (--merge, --diff; --bench CASE) */
  /* --field (issues 10, 11): field_value[i] is the text of row i of the
   * field_settings.h table, NULL when not given; --degree, --arc and
   * --step arrive in their sim3d_value slots */
  const char *field_value[FIELD_SETTINGS_MAX];
  int noperands;
  /* --solve PARAM --for "RESULT=VALUE" (issue 13) */
  const char *solve_param, *solve_for;
} cli_options;

/* setup.c: the mission and the formations the options select. */
typedef struct {
  mission m;
  engine_formation *forms;    /* compiled; NULL with n = 0: all built-ins */
  int nforms;
  formation_def *user;        /* --formation-file definitions (owned)     */
  int nuser;
} cli_setup;

/* The number in environment variable name (GEOREPORT_POINTS_SCALE,
 * GEOREPORT_SIM3D_SCALE): unset or empty is 1, else it must lie in
 * (0, 1].  Returns 0, or CLI_EXIT_USAGE with the message in err. */
int cli_env_scale(const char *name, double *out, char *err, size_t errlen);
/* Defaults, then --preset, then -c FILE, then each --set in order; the
 * file's formations must be built-in ones (cli_setup_init also knows the
 * --formation-file ones).  Returns 0, or CLI_EXIT_USAGE with the message
 * in err. */
int cli_mission_build(const cli_options *o, mission *m, char *err,
                      size_t errlen);
/* Builds the mission and compiles the formations to report: the
 * --formation/--formation-file list if given, else the mission file's
 * list, else every built-in (forms NULL).  Returns 0 or an exit status. */
int cli_setup_init(const cli_options *o, cli_setup *s, char *err,
                   size_t errlen);
/* cli_setup_init for a command: its message goes to stderr (cli_error);
 * returns 0 or the exit status. */
int cli_setup_open(const cli_options *o, cli_setup *s);
void cli_setup_free(cli_setup *s);
/* Finds id among the --formation-file definitions, then the built-ins. */
const formation_def *cli_setup_find(const cli_setup *s, const char *id);
/* "O2, S2, T3, ..." for error messages. */
void cli_known_formations(char *buf, size_t len);

/* output.c: a view renders into memory; only a complete rendering reaches
 * stdout, so a failure never leaves half an output behind. */
typedef struct {
  FILE *fp;                   /* render here                      */
  char *buf;
  size_t len;
} cli_output;
int cli_output_open(cli_output *o);
/* Writes the buffer to stdout when ok; frees it either way.  Returns the
 * exit status (a write error is CLI_EXIT_FAILURE with a message). */
int cli_output_close(cli_output *o, int ok);
/* "georeport: " + message on stderr. */
void cli_error(const char *fmt, ...)
    __attribute__((format(printf, 1, 2)));

/* commands.c */
int cli_cmd_print(const cli_options *o);
int cli_cmd_spectrum(const cli_options *o);
/* bench.c */
int cli_cmd_bench(const cli_options *o);
/* CLOCK_MONOTONIC in seconds (bench.c). */
double cli_bench_now(void);
/* progress.c: "georeport: LABEL: UNIT done/total, S s left" on stderr,
 * only when it is a terminal, at most ten times a second. */
typedef struct {
  char label[64];
  const char *unit;
  int tty;
  double start, last;
} cli_progress;
void cli_progress_init(cli_progress *pr, const char *label, const char *unit);
void cli_progress_update(cli_progress *pr, size_t done, size_t total);
/* sim3d_cmd.c: --shard K/N (NULL: 1/1); 0 or CLI_EXIT_USAGE. */
int cli_parse_shard(const char *text, size_t *k, size_t *n);
/* bench_sim3d.c: the 3D simulation's figures, appended to --bench. */
int cli_bench_sim3d(FILE *out, const georeport_params *p);
/* bench_quick.c: the quick-look field method's times, in --bench and
 * --bench field. */
int cli_bench_quick(FILE *out, const georeport_params *p);
/* bench_field.c: the degree-60 field arc's split, --bench field. */
int cli_bench_field(FILE *out, const georeport_params *p);
/* bench.c: whether --bench CASE names a case (CASE "field"). */
int cli_bench_case_known(const char *name);
/* batch.c (issue 3): --batch */
int cli_cmd_batch(const cli_options *o);
/* tui_cmd.c (issue 4): the interactive view, started when no mode is
 * given and stdin and stdout are terminals */
int cli_cmd_tui(const cli_options *o);
/* k'_l for the interactive view's field panel (TUI_FIELD_DEGREE), or
 * NULL when data/love_numbers.txt cannot be read (said on stderr). */
const double *cli_tui_love(void);
/* sim3d_cmd.c (issue 5): --sim3d one case or a sweep, --merge */
int cli_cmd_sim3d(const cli_options *o);
/* solve_cmd.c (issue 13): --solve */
int cli_cmd_solve(const cli_options *o);
/* field_cmd.c (issue 10): --field */
int cli_cmd_field(const cli_options *o);
/* What field_cmd.c sets up for a run, shard or merge: the settings, the
 * mission and formations, the Love numbers and each formation's problem. */
typedef struct {
  field_settings s;
  double threshold;
  int method;                 /* FIELD_METHOD_* (--method)              */
  cli_setup su;
  double *love;
  field_problem *pb;          /* su.nforms                              */
  const char *ids[FIELD_SHARD_MAX_FORMS];
} cli_field_run;
/* field_shard_cmd.c: --field --shard K/N -o FILE and --field --merge. */
int cli_field_shard(const cli_options *o, const cli_field_run *fr);
int cli_field_merge(const cli_options *o, const cli_field_run *fr,
                    field_result *res);
/* field_cmd.c: the exit status (message on stderr) of field_run's or
 * field_finish's status; field_accumulate's callback for a cli_progress. */
int cli_field_status(const char *id, int degree, int st, const field_result *r);
void cli_field_progress(int done, int total, void *pr);
/* field_love.c: k'_l, l = 0..degree, from data/love_numbers.txt. */
int cli_field_love(int degree, double *love);
/* print_field.c: the --field views. */
typedef struct {
  const field_settings *s;
  const georeport_params *p;
  double threshold;
  const char *method;         /* "numerical" or "quick"                 */
  const engine_formation *forms;
  const field_result *res;
  int n;
} cli_field_view;
int cli_print_field_table(FILE *out, const cli_field_view *v);
int cli_print_field_csv(FILE *out, const cli_field_view *v);
int cli_print_field_json(FILE *out, const cli_field_view *v);
/* lists.c */
/* json: one JSON object keyed by name instead of the text table. */
/* diff_cmd.c: --diff A B (operands[0], operands[1]: files or presets). */
int cli_cmd_diff(const cli_options *o);
int cli_cmd_list_params(int json);
int cli_cmd_list_formations(int json);
int cli_cmd_list_presets(int json);

/* Views: 0 on success, -1 on a write error. */
int cli_print_table(FILE *out, const georeport_params *p,
                    const results_set *r);
int cli_print_json(FILE *out, const georeport_params *p,
                   const results_set *r);
/* points log-spaced frequencies from fmin to fmax inclusive. */
int cli_print_spectrum(FILE *out, const char *id, const engine_bound *b,
                       double fmin, double fmax, long points, int csv);
/* The top of the --spectrum grid: the band's upper limit
 * (spectra_band_fmax).  0, or -1 with a message naming the parameters
 * that set it (fmax, or h and v0 with fmax = 0) when it is not above
 * CLI_SPECTRUM_FMIN, where the grid starts. */
int cli_spectrum_top(const georeport_params *p, double *top, char *err,
                     size_t errlen);
int cli_print_params(FILE *out);
/* print_sim3d.c (issue 5): one case as text or JSON; sweep points as CSV
 * (index first, so that shards can be merged; the sweep's name and
 * number of points last, on every row). */
int cli_print_sim3d(FILE *out, const sim3d_config *c, const sim3d_result *r,
                    int json);
int cli_print_sim3d_csv_header(FILE *out);
int cli_print_sim3d_csv_row(FILE *out, size_t index, const sim3d_sweep_point *pt,
                            const char *sweep, size_t total);

#endif
