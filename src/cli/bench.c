/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* --bench: how fast the model is on this machine, measured against the
 * targets of issues 2 and 13 (one MDM well under 100 µs, an optimal
 * separation under 1 ms, the whole --print result set under 8 ms on one
 * core: run it under taskset -c 0 or with --jobs 1 for that figure).
 *
 * Each figure is the median over BENCH_BATCHES batches of the mean time
 * per call; a batch repeats the call until it lasts BENCH_BATCH_S, so
 * timer resolution and one-off hiccups (page faults, frequency changes)
 * do not decide the number.
 *
 * --bench alone stays quick (seconds); --bench CASE runs one heavy case
 * (bench_cases) alone in the process, so that the peak memory getrusage
 * reports after it is the case's. */
#define _POSIX_C_SOURCE 200809L /* clock_gettime */
#include "config.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>

#include <gsl/gsl_errno.h>

#include "cli.h"
#include "model/jobs.h"
#include "tui/tui.h"
#include "model/mdm.h"
#include "config/registry.h"
#include "model/spectra.h"

#define BENCH_BATCHES 7
#define BENCH_BATCH_S 0.02
#define BENCH_EVAL_POINTS 1000

double cli_bench_now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

typedef struct {
  const char *const *ids; /* O2, T3, T6-DM (static names)      */
  engine_formation f[3];
  engine_bound b[3];
  int ncompiled, nbound;
  const georeport_params *p;
  double freqs[BENCH_EVAL_POINTS];
  int which;   /* formation the timed call uses        */
  double sink; /* keeps results observable             */
} bench_ctx;

typedef int (*bench_fn)(bench_ctx *c);

static int run_mdm(bench_ctx *c) {
  double m;
  int rc = mdm_minimum_mass(&c->b[c->which], ANALYSIS_TOL, &m);
  c->sink += m;
  return rc;
}

static int run_eval(bench_ctx *c) {
  engine_point pt;
  for (int i = 0; i < BENCH_EVAL_POINTS; i++)
    c->sink += engine_eval(&c->b[c->which], c->freqs[i], &pt);
  return 0;
}

static int run_optimum(bench_ctx *c) {
  analysis_optimum o;
  int rc = analysis_optimal_separation(&c->f[c->which], c->p, ANALYSIS_L_MIN,
                                       ANALYSIS_L_MAX, &o);
  c->sink += o.mdm;
  return rc;
}

static int run_results(bench_ctx *c) {
  static results_set r;
  int rc = results_compute(c->p, NULL, 0, RESULTS_ALL, &r);
  c->sink += r.tdi_gain;
  return rc;
}

/* Issue 9's slowest corner: the lowest orbit with the longest arms, the
 * registry's h minimum and L maximum (every oscillation of the band
 * resolved one by one took over 400 s). */
static int run_corner(bench_ctx *c) {
  static results_set r;
  georeport_params q = *c->p;
  q.h = registry_find("h")->min;
  q.L12 = q.L23 = registry_find("L")->max;
  int rc = results_compute(&q, NULL, 0, RESULTS_ALL, &r);
  c->sink += r.tdi_gain;
  return rc;
}

static int cmp_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* Seconds per call, or a negative value when a call failed.  once: a call
 * of a second or more is timed once (its own length beats the timer). */
static double measure(bench_fn fn, bench_ctx *c, int once) {
  double t[BENCH_BATCHES];
  long reps = 1;
  double start = cli_bench_now();
  if (fn(c)) return -1.0; /* warm-up, and the one error check */
  if (once) return cli_bench_now() - start;
  for (;;) {              /* calibrate the batch length */
    double t0 = cli_bench_now();
    for (long i = 0; i < reps; i++) fn(c);
    if (cli_bench_now() - t0 >= BENCH_BATCH_S || reps >= (1L << 24)) break;
    reps *= 2;
  }
  for (int k = 0; k < BENCH_BATCHES; k++) {
    double t0 = cli_bench_now();
    for (long i = 0; i < reps; i++) fn(c);
    t[k] = (cli_bench_now() - t0) / (double)reps;
  }
  qsort(t, BENCH_BATCHES, sizeof t[0], cmp_double);
  return t[BENCH_BATCHES / 2];
}

static int bench_prepare(bench_ctx *c, const georeport_params *p) {
  static const char *const ids[3] = {"O2", "T3", "T6-DM"};
  char err[256];
  c->p = p;
  c->ids = ids;
  for (int i = 0; i < 3; i++) {
    const formation_def *def = formation_builtin_find(ids[i]);
    if (!def || engine_compile(def, &c->f[i], err, sizeof err) != 0) {
      cli_error("--bench: cannot compile %s", ids[i]);
      return CLI_EXIT_FAILURE;
    }
    c->ncompiled++;
    int rc = engine_bind(&c->f[i], p, &c->b[i]);
    if (rc) {
      cli_error("--bench: cannot evaluate %s: %s", ids[i], gsl_strerror(rc));
      return CLI_EXIT_FAILURE;
    }
    c->nbound++;
  }
  double fmax = spectra_band_fmax(p), fmin = CLI_SPECTRUM_FMIN;
  for (int i = 0; i < BENCH_EVAL_POINTS; i++)
    c->freqs[i] =
        fmin * pow(fmax / fmin, (double)i / (double)(BENCH_EVAL_POINTS - 1));
  return CLI_EXIT_OK;
}

static void bench_release(bench_ctx *c) {
  for (int i = 0; i < c->nbound; i++) engine_bound_free(&c->b[i]);
  for (int i = 0; i < c->ncompiled; i++) engine_formation_free(&c->f[i]);
}

typedef struct {
  const char *what;
  bench_fn fn;
  int which;
  double scale;     /* seconds to the printed unit, per point for eval */
  const char *unit; /* two columns wide on screen                     */
  const char *target;
  int once;         /* time one call only (a slow one)              */
} bench_item;

static const bench_item items[] = {
    {"O2 MDM, rel. accuracy 1e-8", run_mdm, 0, 1e6, "µs", "well under 100 µs", 0},
    {"T3 MDM, rel. accuracy 1e-8", run_mdm, 1, 1e6, "µs", "well under 100 µs", 0},
    {"T6-DM MDM, rel. accuracy 1e-8", run_mdm, 2, 1e6, "µs",
     "well under 100 µs", 0},
    {"engine_eval per frequency, O2", run_eval, 0, 1e9 / BENCH_EVAL_POINTS,
     "ns", "", 0},
    {"engine_eval per frequency, T6-DM", run_eval, 2, 1e9 / BENCH_EVAL_POINTS,
     "ns", "", 0},
    {"O2 optimal separation", run_optimum, 0, 1e3, "ms", "under 1 ms", 0},
    {"T6-DM optimal separation", run_optimum, 2, 1e3, "ms", "under 1 ms", 0},
    {"complete --print result set", run_results, 0, 1e3, "ms",
     "under 8 ms on one core", 0},
    {"--print, h = 1 km, L = 100 000 km", run_corner, 0, 1e3, "ms",
     "under 2 s", 1},
};

static int bench_table(FILE *out, bench_ctx *c) {
  size_t n = sizeof items / sizeof items[0];
  fprintf(out,
          "georeport %s benchmark: median of %d batches, "
          "CLOCK_MONOTONIC\n\n",
          PACKAGE_VERSION, BENCH_BATCHES);
  fprintf(out, "threads of the parallel loops: %d (--jobs, GEOREPORT_JOBS, "
               "else the affinity mask)\n\n", jobs_default());
  fprintf(out, "%-34s %12s  %s\n", "measurement", "time", "target");
  for (size_t i = 0; i < n; i++) {
    c->which = items[i].which;
    double s = measure(items[i].fn, c, items[i].once);
    if (s < 0) {
      cli_error("--bench: %s failed", items[i].what);
      return -1;
    }
    /* "%s" without a width: "µs" is three bytes but two columns. */
    fprintf(out, "%-34s %9.3g %s%s%s\n", items[i].what, s * items[i].scale,
            items[i].unit, items[i].target[0] ? "  " : "", items[i].target);
  }
  return ferror(out) ? -1 : 0;
}

/* The interactive view's input path: keystroke to every number
 * recomputed and the screen redrawn (issue 4: well under 30 ms). */
static int bench_tui(const cli_setup *s) {
  tui_config cfg = {s->m, s->forms, s->nforms, NULL, NULL, 1, cli_tui_love()};
  fputs("\ninteractive view (headless, 200 keystrokes on a0):\n", stdout);
  fflush(stdout);
  if (tui_bench(&cfg, 200, stdout) != 0) {
    cli_error("--bench: the interactive view could not start curses");
    return CLI_EXIT_FAILURE;
  }
  return CLI_EXIT_OK;
}

/* The context is large (three compiled formations), so it lives on the
 * heap, not in a static that would keep pointing at this frame's setup. */
static int bench_quick(const cli_setup *s) {
  bench_ctx *c = calloc(1, sizeof *c);
  int status = c ? bench_prepare(c, &s->m.p) : CLI_EXIT_FAILURE;
  if (!status) {
    cli_output out;
    status = cli_output_open(&out);
    if (!status)
      status = cli_output_close(&out, bench_table(out.fp, c) == 0 &&
                                          cli_bench_sim3d(out.fp, &s->m.p) == 0 &&
                                          cli_bench_quick(out.fp, &s->m.p) == 0 &&
                                          fputs("\n(the gravity-field recovery: "
                                                "georeport --bench field)\n",
                                                out.fp) >= 0);
  }
  if (c) bench_release(c);
  free(c);
  if (!status) status = bench_tui(s);
  return status;
}

/* ---- --bench CASE: one heavy case, timed once --------------------- */
typedef struct {
  const char *name;
  int (*run)(FILE *out, const georeport_params *p);
} bench_case;

static const bench_case bench_cases[] = {{"field", cli_bench_field}};

static const bench_case *find_case(const char *name) {
  for (size_t i = 0; i < sizeof bench_cases / sizeof *bench_cases; i++)
    if (strcmp(bench_cases[i].name, name) == 0) return &bench_cases[i];
  return NULL;
}

int cli_bench_case_known(const char *name) { return find_case(name) != NULL; }

static double seconds(struct timeval t) {
  return (double)t.tv_sec + 1e-6 * (double)t.tv_usec;
}

/* The case's wall and CPU time and the process's peak resident set
 * (ru_maxrss, KiB on Linux): the case is all this process has done. */
static int print_usage(FILE *out, double wall) {
  struct rusage u;
  if (getrusage(RUSAGE_SELF, &u)) return -1;
  fprintf(out, "%-44s %9.3g s\n", "the case: wall time", wall);
  fprintf(out, "%-44s %9.3g s\n", "the case: CPU time (user + system)",
          seconds(u.ru_utime) + seconds(u.ru_stime));
  fprintf(out, "%-44s %9.0f MB\n", "peak memory (getrusage ru_maxrss)",
          (double)u.ru_maxrss * 1024.0 / 1e6);
  return ferror(out) ? -1 : 0;
}

static int bench_case_run(const bench_case *k, const cli_setup *s) {
  cli_output out;
  int status = cli_output_open(&out);
  if (status) return status;
  fprintf(out.fp, "georeport %s benchmark, case %s: CLOCK_MONOTONIC, each "
                  "stage timed once\n", PACKAGE_VERSION, k->name);
  double t0 = cli_bench_now();
  int ok = k->run(out.fp, &s->m.p) == 0;
  return cli_output_close(&out, ok && print_usage(out.fp, cli_bench_now() - t0) == 0);
}

int cli_cmd_bench(const cli_options *o) {
  cli_setup s;
  int status = cli_setup_open(o, &s);
  if (status) return status;
  /* main.c refused a case find_case does not know. */
  status = o->noperands ? bench_case_run(find_case(o->operands[0]), &s)
                        : bench_quick(&s);
  cli_setup_free(&s);
  return status;
}
