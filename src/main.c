/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* georeport's command line: parse the options, reject bad combinations
 * with one line and status 2, dispatch to src/cli.  Nothing else lives
 * here.
 *
 * setlocale() is deliberately never called: every number georeport
 * prints or parses must use '.', whatever the user's LC_NUMERIC. */
#define _GNU_SOURCE /* getopt_long */
#include "config.h"

#include <errno.h>
#include <getopt.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <gsl/gsl_errno.h>

#include "cli/cli.h"
#include "georeport/georeport.h"
#include "model/jobs.h"
#include "tui/tui.h"

/* Long-only options get values outside the char range so that optopt
 * tells them apart from short options. */
enum {
  OPT_PRINT = 256,
  OPT_JSON,
  OPT_PRESET,
  OPT_SET,
  OPT_FORMATION,
  OPT_FORMATION_FILE,
  OPT_SPECTRUM,
  OPT_CSV,
  OPT_POINTS,
  OPT_LIST_PARAMS,
  OPT_LIST_FORMATIONS,
  OPT_LIST_PRESETS,
  OPT_BENCH,
  OPT_DIFF,
  OPT_VERSION,
  OPT_BATCH,
  OPT_FORMAT,
  OPT_THEME,
  OPT_DPI,
  OPT_ONLY,
  OPT_NO_COLOR,
  /* --sim3d (issue 5) */
  OPT_SIM3D,
  OPT_COEFFICIENT,
  OPT_DEGREE,
  OPT_GRAVITY_FILE,
  OPT_ARC,
  OPT_STEP,
  OPT_REALISATIONS,
  OPT_NOISE_FREE,
  OPT_SEED,
  OPT_TDI,
  OPT_ACCEL_NOISE,
  OPT_LASER_NOISE,
  OPT_STATES,
  OPT_LINEARISED,
  OPT_OLS,
  OPT_OBSERVABLE,
  OPT_QN_CONVENTION,
  OPT_SWEEP,
  OPT_SHARD,
  OPT_MERGE,
  /* --field (issue 10) */
  OPT_FIELD,
  OPT_DAYS,
  OPT_NOISE,
  OPT_EWH_THRESHOLD,
  OPT_JOBS,
  /* --solve (issue 13) */
  OPT_SOLVE,
  OPT_FOR,
  OPT_METHOD
};

static const struct option long_options[] = {
    {"print", no_argument, NULL, OPT_PRINT},
    {"jobs", required_argument, NULL, OPT_JOBS},
    {"json", no_argument, NULL, OPT_JSON},
    {"config", required_argument, NULL, 'c'},
    {"preset", required_argument, NULL, OPT_PRESET},
    {"set", required_argument, NULL, OPT_SET},
    {"formation", required_argument, NULL, OPT_FORMATION},
    {"formation-file", required_argument, NULL, OPT_FORMATION_FILE},
    {"spectrum", required_argument, NULL, OPT_SPECTRUM},
    {"csv", no_argument, NULL, OPT_CSV},
    {"points", required_argument, NULL, OPT_POINTS},
    {"list-params", no_argument, NULL, OPT_LIST_PARAMS},
    {"list-formations", no_argument, NULL, OPT_LIST_FORMATIONS},
    {"list-presets", no_argument, NULL, OPT_LIST_PRESETS},
    {"bench", no_argument, NULL, OPT_BENCH},
    {"diff", no_argument, NULL, OPT_DIFF},
    {"batch", no_argument, NULL, OPT_BATCH},
    {"report", required_argument, NULL, 'r'},
    {"output", required_argument, NULL, 'o'},
    {"format", required_argument, NULL, OPT_FORMAT},
    {"theme", required_argument, NULL, OPT_THEME},
    {"dpi", required_argument, NULL, OPT_DPI},
    {"only", required_argument, NULL, OPT_ONLY},
    {"no-color", no_argument, NULL, OPT_NO_COLOR},
    {"sim3d", no_argument, NULL, OPT_SIM3D},
    {"coefficient", required_argument, NULL, OPT_COEFFICIENT},
    {"degree", required_argument, NULL, OPT_DEGREE},
    {"gravity-file", required_argument, NULL, OPT_GRAVITY_FILE},
    {"arc", required_argument, NULL, OPT_ARC},
    {"step", required_argument, NULL, OPT_STEP},
    {"realisations", required_argument, NULL, OPT_REALISATIONS},
    {"noise-free", no_argument, NULL, OPT_NOISE_FREE},
    {"seed", required_argument, NULL, OPT_SEED},
    {"tdi", no_argument, NULL, OPT_TDI},
    {"accelerometer-noise", no_argument, NULL, OPT_ACCEL_NOISE},
    {"laser-noise", no_argument, NULL, OPT_LASER_NOISE},
    {"estimate-states", no_argument, NULL, OPT_STATES},
    {"linearised", no_argument, NULL, OPT_LINEARISED},
    {"ols", no_argument, NULL, OPT_OLS},
    {"observable", required_argument, NULL, OPT_OBSERVABLE},
    {"qn-convention", required_argument, NULL, OPT_QN_CONVENTION},
    {"sweep", required_argument, NULL, OPT_SWEEP},
    {"shard", required_argument, NULL, OPT_SHARD},
    {"merge", no_argument, NULL, OPT_MERGE},
    {"field", no_argument, NULL, OPT_FIELD},
    {"days", required_argument, NULL, OPT_DAYS},
    {"noise", required_argument, NULL, OPT_NOISE},
    {"ewh-threshold", required_argument, NULL, OPT_EWH_THRESHOLD},
    {"solve", required_argument, NULL, OPT_SOLVE},
    {"for", required_argument, NULL, OPT_FOR},
    {"method", required_argument, NULL, OPT_METHOD},
    {"help", no_argument, NULL, 'h'},
    {"version", no_argument, NULL, OPT_VERSION},
    {NULL, 0, NULL, 0}};

/* Parser state beyond cli_options: what is needed to word the errors. */
typedef struct {
  cli_options o;
  const char *mode_name; /* the option that chose the mode */
  int help, version;
  int points_set;
  int batch_option;       /* an option only --batch takes was given */
  int output_option;      /* -o: --batch's directory, --field --shard's file */
  const char *sim3d_name; /* the first option only --sim3d takes */
  const char *shared_name; /* the first of --degree, --arc, --step */
  const char *field_name;  /* the first option only --field takes */
} parsed;

static void print_help(void) {
  fputs(
      "Usage: georeport [MISSION OPTIONS] [--theme NAME] [--no-color]\n"
      "       georeport --batch [-r REPORT] [-o DIR] [--format pdf,png,svg]\n"
      "                 [--theme NAME] [--dpi N] [--only ID]... [MISSION OPTIONS]\n"
      "       georeport --print [--json] [MISSION OPTIONS]\n"
      "       georeport --spectrum ID [--csv] [--points N] [MISSION OPTIONS]\n"
      "       georeport --list-params | --list-formations | --list-presets [--json]\n"
      "       georeport --bench [field] [MISSION OPTIONS]\n"
      "       georeport --solve PARAM --for \"RESULT=VALUE\" [--json] [MISSION OPTIONS]\n"
      "       georeport --diff A B [--json] [--set ...] [--formation ID]...\n"
      "       georeport --sim3d [--json] [SIM3D OPTIONS] [MISSION OPTIONS]\n"
      "       georeport --sim3d --sweep aperture|tdi [--shard K/N] [SIM3D OPTIONS]\n"
      "       georeport --merge FILE...\n"
      "       georeport --field [--formation ID]... [--degree N] [--arc S] [--step S]\n"
      "                 [--days D] [--noise white:ASD] [--ewh-threshold M]\n"
      "                 [--method numerical|quick] [--json|--csv] [MISSION OPTIONS]\n"
      "       georeport --field [FIELD OPTIONS] --shard K/N -o FILE\n"
      "       georeport --field [FIELD OPTIONS] --merge FILE... [--json|--csv]\n"
      "Figures of merit of satellite-geodesy formations (Conlon et al.,\n"
      "\"Enhancing the precision limits of interferometric satellite geodesy\n"
      "missions\"): minimum detectable mass, SNR, optimal separation, noise\n"
      "budget, TDI gain and quantum-noise level.\n"
      "\n"
      "Modes (on a terminal, no mode starts the interactive view;\n"
      "otherwise no mode means --print):\n"
      "      --batch             render a report: PDF, figures, data as CSV\n"
      "  -r, --report NAME|FILE  with --batch: the report (paper, sim3d, or a\n"
      "                          report file; default paper)\n"
      "  -o, --output DIR        with --batch: where (georeport-out)\n"
      "      --format LIST       with --batch: pdf,png,svg (all three)\n"
      "      --dpi N             with --batch: PNG resolution (150)\n"
      "      --only ID           with --batch: this figure only (repeatable)\n"
      "      --theme NAME|FILE   colours and fonts (themes/NAME.theme)\n"
      "      --no-color          interactive view without colours\n"
      "      --print             print the figures of merit\n"
      "      --json              with --print, --sim3d, --list-*: one JSON object\n"
      "      --spectrum ID       signal and noise ASDs of formation ID\n"
      "      --csv               with --spectrum: plain CSV\n"
      "      --points N          with --spectrum: N frequencies (200)\n"
      "      --list-params       the parameter registry as a Markdown table\n"
      "      --list-formations   the built-in formations\n"
      "      --list-presets      the shipped mission presets\n"
      "      --bench             time the model and print the figures (seconds)\n"
      "      --bench field       time one degree-60 --field arc: partials, FFTs,\n"
      "                          accumulation, solution, peak memory (~1 min)\n"
      "      --solve PARAM       the value of PARAM (in its registry range) at\n"
      "                          which a result reaches a value: with --for\n"
      "      --for RESULT=VALUE  with --solve: a result as --print --json names\n"
      "                          it, e.g. \"qn_share(O2)=0.5\", \"mdm_kg(T3)=0.3 Gt\"\n"
      "                          (or field_resolution_km(ID): --field --method\n"
      "                          quick's resolution, its default settings)\n"
      "      --diff A B          two missions (files or presets) side by side:\n"
      "                          the parameters that differ, the results, B/A\n"
      "      --sim3d             3D simulation: estimate one coefficient\n"
      "                          from the noisy inter-satellite range\n"
      "      --merge FILE...     join --sim3d --shard outputs into one sweep\n"
      "      --field             gravity-field error spectra (doc/field.md): per\n"
      "                          degree rms, geoid, EWH, and the resolution\n"
      "      --jobs N            threads for the model's loops (default:\n"
      "                          $GEOREPORT_JOBS, else the CPUs this process\n"
      "                          may use, its affinity mask)\n"
      "  -h, --help              show this help and exit\n"
      "      --version           show the version and exit\n"
      "\n"
      "Mission options (applied as defaults, --preset, -c, then --set):\n"
      "      --preset NAME       start from a shipped preset\n"
      "  -c, --config FILE       load a mission file (libconfig; - reads stdin)\n"
      "      --set NAME=VALUE    override one parameter, e.g. --set a0=1e-12,\n"
      "                          --set L=\"100 km\"; may be repeated\n"
      "      --formation ID      report formation ID (repeatable; default:\n"
      "                          the mission file's list, else all built-ins)\n"
      "      --formation-file FILE  report a formation defined in FILE (with --batch:\n"
      "                          one the report may name)\n"
      "\n"
      "SIM3D options (with --sim3d; see doc/sim3d.md):\n",
      stdout);
  sim3d_settings_write_help(stdout);
  fputs(
      "      --gravity-file FILE prior field from an ICGEM .gfc or CSV file\n"
      "                          (default: built-in Earth J2 + Kaula field)\n"
      "      --tdi               three satellites, TDI combination\n"
      "      --sweep NAME        aperture (fig_3Dapersq) or tdi (Fig:TDI_SNlim)\n"
      "      --shard K/N         with --sweep: part K (1..N) of N only\n"
      "\n"
      "FIELD options (with --field; see doc/field.md):\n"
      "      --formation ID      formation (repeatable; default O2 and T3)\n",
      stdout);
  field_settings_write_help(stdout);
  fputs(
      "      --json, --csv       one JSON object / one CSV row per degree\n"
      "      --shard K/N -o FILE the normal equations of arcs K-1, K-1+N, ...\n"
      "                          into the shard file FILE\n"
      "      --merge FILE...     add shards (written with the same options), solve\n"
      "\n"
      "Exit status: 0 success, 1 computation or write failure, 2 bad input.\n"
      "Documentation: man georeport, and README.md, doc/ in the sources.\n"
      "Report bugs with the issue tracker of the repository georeport came\n"
      "from, quoting 'georeport --version' and the command that failed.\n",
      stdout);
}

static void print_version(void) {
  /* The version of the libgeoreport.so it runs on, which need not be
   * the one it was built with. */
  printf("georeport %s\nlibgeoreport %s\n", PACKAGE_VERSION, georeport_version());
  fputs("Copyright (C) 2026 The georeport developers.\n"
        "License GPL-3.0-or-later: GNU GPL version 3 or later "
        "<https://gnu.org/licenses/gpl.html>.\n"
        "This is free software: you are free to change and redistribute it.\n"
        "There is NO WARRANTY, to the extent permitted by law.\n",
        stdout);
}

/* Every usage error is one line; the hint rides on the same line. */
static int usage_error(const char *what) {
  cli_error("%s; try 'georeport --help'", what);
  return CLI_EXIT_USAGE;
}

static int set_mode(parsed *ps, cli_mode mode, const char *name) {
  char msg[160];
  if (ps->o.mode != CLI_MODE_DEFAULT && ps->o.mode != mode) {
    snprintf(msg, sizeof msg, "%s and %s cannot be combined", ps->mode_name,
             name);
    return usage_error(msg);
  }
  ps->o.mode = mode;
  ps->mode_name = name;
  return 0;
}

static int set_once(const char **slot, const char *value, const char *name) {
  char msg[160];
  if (*slot) {
    snprintf(msg, sizeof msg, "%s given twice", name);
    return usage_error(msg);
  }
  *slot = value;
  return 0;
}

static int parse_points(parsed *ps, const char *text) {
  char msg[200];
  char *end;
  errno = 0;
  long n = strtol(text, &end, 10);
  if (errno || end == text || *end || n < 2 || n > CLI_SPECTRUM_MAX_POINTS) {
    snprintf(msg, sizeof msg,
             "--points: expected an integer from 2 to %d, got '%.40s'",
             CLI_SPECTRUM_MAX_POINTS, text);
    return usage_error(msg);
  }
  ps->o.points = n;
  ps->points_set = 1;
  return 0;
}

/* --jobs N reaches the model's loops as GEOREPORT_JOBS (jobs.h), the
 * one setting they read; set before any thread starts. */
static int parse_jobs(const char *text) {
  char msg[200];
  int jobs;
  if (jobs_parse(text, &jobs) != 0 || setenv(JOBS_ENV, text, 1) != 0) {
    snprintf(msg, sizeof msg,
             "--jobs: expected an integer from 1 to %d, got '%.40s'", JOBS_MAX,
             text);
    return usage_error(msg);
  }
  return 0;
}

/* A GEOREPORT_JOBS the loops could not use is refused, not ignored. */
static int check_jobs_env(void) {
  const char *text = getenv(JOBS_ENV);
  int jobs;
  if (!text || !*text || jobs_parse(text, &jobs) == 0) return 0;
  cli_error("%s: expected an integer from 1 to %d, got '%.40s'", JOBS_ENV,
            JOBS_MAX, text);
  return CLI_EXIT_USAGE;
}

static void add_formation(parsed *ps, int is_file, const char *text) {
  ps->o.forms[ps->o.nforms].is_file = is_file;
  ps->o.forms[ps->o.nforms].text = text;
  ps->o.nforms++;
}

/* getopt's own messages are off (opterr = 0) so that each error is one
 * line in our format.  optopt is 0 for an unknown long option, the
 * option's value (>= 256 for long-only ones) for a misused known one. */
static int bad_option(int c, char **argv) {
  char msg[200];
  const char *arg = argv[optind - 1];
  int is_long = strncmp(arg, "--", 2) == 0;
  int long_misuse = optopt >= 256 || (optopt == 'h' && is_long);
  if (c == ':' && (optopt >= 256 || is_long))
    snprintf(msg, sizeof msg, "option '%.60s' requires an argument", arg);
  else if (c == ':')
    snprintf(msg, sizeof msg, "option requires an argument -- '%c'", optopt);
  else if (long_misuse)
    snprintf(msg, sizeof msg, "option '%.60s' doesn't allow an argument", arg);
  else if (optopt != 0)
    snprintf(msg, sizeof msg, "invalid option -- '%c'", optopt);
  else
    snprintf(msg, sizeof msg, "unknown or ambiguous option '%.60s'", arg);
  return usage_error(msg);
}

static int handle_mission_option(parsed *ps, int c, const char *arg) {
  switch (c) {
  case 'c': return set_once(&ps->o.config, arg, "-c");
  case OPT_PRESET: return set_once(&ps->o.preset, arg, "--preset");
  case OPT_SET: ps->o.sets[ps->o.nsets++] = arg; return 0;
  case OPT_FORMATION: add_formation(ps, 0, arg); return 0;
  case OPT_FORMATION_FILE: add_formation(ps, 1, arg); return 0;
  default: return -1;
  }
}

static int parse_dpi(parsed *ps, const char *text) {
  char msg[200];
  char *end;
  errno = 0;
  long n = strtol(text, &end, 10);
  if (errno || end == text || *end || n < CLI_DPI_MIN || n > CLI_DPI_MAX) {
    snprintf(msg, sizeof msg, "--dpi: expected an integer from %d to %d, got '%.40s'",
             CLI_DPI_MIN, CLI_DPI_MAX, text);
    return usage_error(msg);
  }
  ps->o.dpi = (int)n;
  return 0;
}

/* The options of --batch and of the interactive view. */
static int handle_view_option(parsed *ps, int c, const char *arg) {
  switch (c) {
  case OPT_BATCH: return set_mode(ps, CLI_MODE_BATCH, "--batch");
  case 'r': ps->batch_option = 1; return set_once(&ps->o.report, arg, "-r");
  case 'o': ps->output_option = 1; return set_once(&ps->o.outdir, arg, "-o");
  case OPT_FORMAT:
    ps->batch_option = 1;
    return set_once(&ps->o.formats, arg, "--format");
  case OPT_DPI: ps->batch_option = 1; return parse_dpi(ps, arg);
  case OPT_ONLY: ps->batch_option = 1; ps->o.only[ps->o.nonly++] = arg; return 0;
  case OPT_THEME: return set_once(&ps->o.theme, arg, "--theme");
  case OPT_NO_COLOR: ps->o.no_color = 1; return 0;
  default: return -1;
  }
}

/* The options of --sim3d (issue 5); values are checked by sim3d_cmd.c.
 * The settings are stored by their row of the sim3d_settings.h table. */
static int handle_sim3d_option(parsed *ps, int c, const char *arg) {
  static const struct {
    int c;
    const char *name;
  } names[] = {
      {OPT_COEFFICIENT, "--coefficient"}, {OPT_DEGREE, "--degree"},
      {OPT_ARC, "--arc"}, {OPT_STEP, "--step"},
      {OPT_REALISATIONS, "--realisations"}, {OPT_SEED, "--seed"},
      {OPT_OBSERVABLE, "--observable"}, {OPT_QN_CONVENTION, "--qn-convention"},
      {OPT_NOISE_FREE, "--noise-free"}, {OPT_ACCEL_NOISE, "--accelerometer-noise"},
      {OPT_LASER_NOISE, "--laser-noise"}, {OPT_STATES, "--estimate-states"},
      {OPT_LINEARISED, "--linearised"}, {OPT_OLS, "--ols"},
      {OPT_GRAVITY_FILE, "--gravity-file"}, {OPT_SWEEP, "--sweep"},
      {OPT_SHARD, "--shard"}, {OPT_TDI, "--tdi"},
  };
  if (c == OPT_SIM3D) return set_mode(ps, CLI_MODE_SIM3D, "--sim3d");
  if (c == OPT_MERGE) {
    /* --field --merge merges field shards; plain --merge, sweeps. */
    ps->o.sim3d_merge = 1;
    return 0;
  }
  const char *name = NULL;
  for (size_t i = 0; i < sizeof names / sizeof *names; i++)
    if (names[i].c == c) name = names[i].name;
  if (!name) return -1;
  /* --degree, --arc, --step and --shard serve --field too. */
  int shared = c == OPT_DEGREE || c == OPT_ARC || c == OPT_STEP || c == OPT_SHARD;
  if (shared && !ps->shared_name) ps->shared_name = name;
  if (!shared && !ps->sim3d_name) ps->sim3d_name = name;
  if (!shared) ps->o.sim3d_option = 1;
  const sim3d_setting *s = sim3d_setting_by_option(name);
  if (s) {
    const char **slot = &ps->o.sim3d_value[s - sim3d_setting_at(0)];
    if (!arg) return (*slot = "1"), 0;
    return set_once(slot, arg, name);
  }
  switch (c) {
  case OPT_GRAVITY_FILE: return set_once(&ps->o.sim3d_gravity_file, arg, name);
  case OPT_SWEEP: return set_once(&ps->o.sim3d_sweep, arg, name);
  case OPT_SHARD: return set_once(&ps->o.sim3d_shard, arg, name);
  default: ps->o.sim3d_tdi = 1; return 0; /* OPT_TDI */
  }
}

/* The options only --field takes: rows of the field_settings.h table,
 * whose values field_cmd.c checks. */
static int handle_field_option(parsed *ps, int c, const char *arg) {
  if (c == OPT_FIELD) return set_mode(ps, CLI_MODE_FIELD, "--field");
  const char *name = c == OPT_DAYS ? "--days" : c == OPT_NOISE ? "--noise"
                     : c == OPT_EWH_THRESHOLD ? "--ewh-threshold"
                     : c == OPT_METHOD ? "--method" : NULL;
  const field_setting *s = field_setting_by_option(name);
  if (!s) return -1;
  if (!ps->field_name) ps->field_name = name;
  return set_once(&ps->o.field_value[s - field_setting_at(0)], arg, name);
}

static int handle_option(parsed *ps, int c, const char *arg) {
  int r = handle_mission_option(ps, c, arg);
  if (r < 0) r = handle_field_option(ps, c, arg);
  if (r < 0) r = handle_view_option(ps, c, arg);
  if (r < 0) r = handle_sim3d_option(ps, c, arg);
  if (r >= 0) return r;
  switch (c) {
  case OPT_PRINT: return set_mode(ps, CLI_MODE_PRINT, "--print");
  case OPT_JSON: ps->o.json = 1; return 0;
  case OPT_SPECTRUM:
    ps->o.spectrum_id = arg;
    return set_mode(ps, CLI_MODE_SPECTRUM, "--spectrum");
  case OPT_CSV: ps->o.csv = 1; return 0;
  case OPT_POINTS: return parse_points(ps, arg);
  case OPT_JOBS: return parse_jobs(arg);
  case OPT_LIST_PARAMS:
    return set_mode(ps, CLI_MODE_LIST_PARAMS, "--list-params");
  case OPT_LIST_FORMATIONS:
    return set_mode(ps, CLI_MODE_LIST_FORMATIONS, "--list-formations");
  case OPT_LIST_PRESETS:
    return set_mode(ps, CLI_MODE_LIST_PRESETS, "--list-presets");
  case OPT_BENCH: return set_mode(ps, CLI_MODE_BENCH, "--bench");
  case OPT_DIFF: return set_mode(ps, CLI_MODE_DIFF, "--diff");
  case OPT_SOLVE:
    ps->o.solve_param = arg;
    return set_mode(ps, CLI_MODE_SOLVE, "--solve");
  case OPT_FOR: return set_once(&ps->o.solve_for, arg, "--for");
  case 'h': ps->help = 1; return 0;
  case OPT_VERSION: ps->version = 1; return 0;
  default: return usage_error("internal error: unhandled option");
  }
}

static int reject(const char *option, const char *reason) {
  char msg[200];
  snprintf(msg, sizeof msg, "%s %s", option, reason);
  return usage_error(msg);
}

/* Options that only make sense with some modes. */
static int check_combinations(const parsed *ps) {
  cli_mode m = ps->o.mode;
  int printing = m == CLI_MODE_DEFAULT || m == CLI_MODE_PRINT;
  int listing = m == CLI_MODE_LIST_PARAMS || m == CLI_MODE_LIST_FORMATIONS ||
                m == CLI_MODE_LIST_PRESETS;
  int field = m == CLI_MODE_FIELD;
  int sweep_merge = ps->o.sim3d_merge && !field;
  int solving = m == CLI_MODE_SOLVE;
  if (m == CLI_MODE_DIFF && (ps->o.config || ps->o.preset))
    return reject("--diff", "takes its two missions as operands, not -c or --preset");
  if (ps->o.json && !printing && !listing && m != CLI_MODE_SIM3D && !field &&
      m != CLI_MODE_DIFF && !solving)
    return reject("--json", "applies to --print, --solve, --diff, --sim3d, "
                            "--field and the lists only");
  if (ps->o.solve_for && !solving) return reject("--for", "applies to --solve only");
  if (solving && !ps->o.solve_for)
    return reject("--solve", "needs --for RESULT=VALUE");
  if (ps->o.sim3d_option && (m != CLI_MODE_SIM3D || ps->o.sim3d_merge))
    return reject(ps->sim3d_name, "applies to --sim3d only");
  if (ps->shared_name && ((m != CLI_MODE_SIM3D && !field) || sweep_merge))
    return reject(ps->shared_name, "applies to --sim3d and --field only");
  if (ps->field_name && !field)
    return reject(ps->field_name, "applies to --field only");
  if (field && ps->o.json && ps->o.csv)
    return usage_error("--json and --csv cannot be combined");
  if (sweep_merge && (ps->o.json || ps->o.config || ps->o.preset ||
                      ps->o.nsets || ps->o.nforms))
    return reject("--merge", "takes only shard files");
  if (m == CLI_MODE_SIM3D && ps->o.nforms)
    return reject("--formation", "does not apply to --sim3d");
  if (ps->o.csv && m != CLI_MODE_SPECTRUM && !field)
    return reject("--csv", "applies to --spectrum and --field only");
  if (ps->points_set && m != CLI_MODE_SPECTRUM)
    return reject("--points", "applies to --spectrum only");
  if (listing && (ps->o.config || ps->o.preset || ps->o.nsets || ps->o.nforms))
    return reject(ps->mode_name, "takes no mission options");
  for (int i = 0; i < ps->o.nforms; i++)
    if (!ps->o.forms[i].is_file && !printing && !field && !solving &&
        m != CLI_MODE_DIFF)
      return reject("--formation",
                    "applies to --print, --solve, --diff and --field only");
  if (m == CLI_MODE_BENCH && ps->o.nforms)
    return reject("--formation-file", "does not apply to --bench");
  if (m == CLI_MODE_BENCH && ps->o.noperands && !cli_bench_case_known(ps->o.operands[0]))
    return reject("--bench", "knows one case, 'field' (no case: the quick figures)");
  if (ps->output_option && m != CLI_MODE_BATCH && !field)
    return reject("-o", "applies to --batch and --field --shard only");
  if (ps->batch_option && m != CLI_MODE_BATCH)
    return usage_error("-r, -o, --format, --dpi and --only apply to --batch only");
  if (ps->o.theme && m != CLI_MODE_BATCH && m != CLI_MODE_DEFAULT)
    return reject("--theme", "applies to --batch and the interactive view");
  if (ps->o.no_color && m != CLI_MODE_DEFAULT)
    return reject("--no-color", "applies to the interactive view only");
  return 0;
}

static int parse(int argc, char **argv, parsed *ps) {
  int c;
  opterr = 0;
  if (check_jobs_env()) return CLI_EXIT_USAGE;
  while ((c = getopt_long(argc, argv, ":c:hr:o:", long_options, NULL)) != -1) {
    int r = (c == '?' || c == ':') ? bad_option(c, argv)
                                   : handle_option(ps, c, optarg);
    if (r) return r;
  }
  if (ps->o.sim3d_merge) {
    /* --merge FILE...: the operands are the shard files. */
    if (ps->o.mode == CLI_MODE_DEFAULT) {
      ps->o.mode = CLI_MODE_SIM3D;
      ps->mode_name = "--merge";
    } else if (ps->o.mode != CLI_MODE_SIM3D && ps->o.mode != CLI_MODE_FIELD) {
      return reject(ps->mode_name, "and --merge cannot be combined");
    }
    ps->o.operands = argv + optind;
    ps->o.noperands = argc - optind;
    optind = argc;
  }
  if (ps->o.mode == CLI_MODE_DIFF) {
    /* --diff A B: the two missions are the operands. */
    if (argc - optind != 2)
      return reject("--diff", "takes two missions: files or preset names");
    ps->o.operands = argv + optind;
    ps->o.noperands = 2;
    optind = argc;
  }
  if (ps->o.mode == CLI_MODE_BENCH && optind < argc) {
    /* --bench CASE: one operand names a heavy case (check_combinations). */
    ps->o.operands = argv + optind++;
    ps->o.noperands = 1;
  }
  if (optind < argc) {
    char msg[160];
    snprintf(msg, sizeof msg, "unexpected argument '%.60s'", argv[optind]);
    return usage_error(msg);
  }
  if (ps->help || ps->version) return 0;
  return check_combinations(ps);
}

static int dispatch(const cli_options *o) {
  switch (o->mode) {
  case CLI_MODE_PRINT: return cli_cmd_print(o);
  case CLI_MODE_SPECTRUM: return cli_cmd_spectrum(o);
  case CLI_MODE_LIST_PARAMS: return cli_cmd_list_params(o->json);
  case CLI_MODE_LIST_FORMATIONS: return cli_cmd_list_formations(o->json);
  case CLI_MODE_LIST_PRESETS: return cli_cmd_list_presets(o->json);
  case CLI_MODE_BENCH: return cli_cmd_bench(o);
  case CLI_MODE_BATCH: return cli_cmd_batch(o);
  case CLI_MODE_SIM3D: return cli_cmd_sim3d(o);
  case CLI_MODE_FIELD: return cli_cmd_field(o);
  case CLI_MODE_DIFF: return cli_cmd_diff(o);
  case CLI_MODE_SOLVE: return cli_cmd_solve(o);
  case CLI_MODE_DEFAULT: break;
  }
  /* No mode: the interactive view on a terminal that can show it, else
   * the --print table with a hint (issues 4 and 9: no TERM, TERM=dumb). */
  char why[128] = "not a terminal";
  if (isatty(STDIN_FILENO) && isatty(STDOUT_FILENO) &&
      tui_terminal_check(why, sizeof why) == 0)
    return cli_cmd_tui(o);
  int status = cli_cmd_print(o);
  if (status == CLI_EXIT_OK)
    fprintf(stderr,
            "georeport: %s, so no interactive view; "
            "see 'georeport --help' for the other modes\n",
            why);
  return status;
}

int main(int argc, char **argv) {
  /* The model checks GSL status codes itself; GSL must not abort. */
  gsl_set_error_handler_off();
  parsed ps;
  memset(&ps, 0, sizeof ps);
  ps.o.points = CLI_SPECTRUM_POINTS;
  /* argc bounds the number of repeated options. */
  ps.o.sets = calloc((size_t)argc, sizeof *ps.o.sets);
  ps.o.forms = calloc((size_t)argc, sizeof *ps.o.forms);
  ps.o.only = calloc((size_t)argc, sizeof *ps.o.only);
  ps.o.dpi = CLI_DPI_DEFAULT;
  int status;
  if (!ps.o.sets || !ps.o.forms || !ps.o.only) {
    cli_error("out of memory");
    status = CLI_EXIT_FAILURE;
  } else if ((status = parse(argc, argv, &ps)) == 0) {
    if (ps.help)
      print_help();
    else if (ps.version)
      print_version();
    else
      status = dispatch(&ps.o);
  }
  free(ps.o.sets);
  free(ps.o.forms);
  free(ps.o.only);
  if (status == CLI_EXIT_OK && (fflush(stdout) || ferror(stdout))) {
    cli_error("write error: %s", strerror(errno));
    status = CLI_EXIT_FAILURE;
  }
  return status;
}
