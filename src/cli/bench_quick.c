/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The quick-look field method's figures (issue 11: degree 120 under 20 ms
 * on one core), in --bench and --bench field: O2 over 30 days at 30 s,
 * the CPU time of this thread (CLOCK_THREAD_CPUTIME_ID, so that other
 * processes on a shared core do not count; OpenBLAS held to this one
 * thread, as the interactive view holds it), best of BENCH_QUICK_REPEATS.
 * Two figures per degree: field_quick_run alone (a workspace allocated,
 * the lumped coefficients computed, freed), and a run on a kept workspace
 * whose orbit it already holds (another formation or noise on the same
 * orbit: the interactive view's case); and the problem's set-up (the
 * noise PSD per bin) before either. */
#define _POSIX_C_SOURCE 200809L /* clock_gettime */
#include "config.h"

#include <cblas.h>
#include <math.h>
#include <stdlib.h>
#include <time.h>

#include "field/field_quick.h"
#include "model/cpu_clock.h"
#include "cli.h"
#include "sim3d/sim3d.h"

#define BENCH_QUICK_DAYS 30
#define BENCH_QUICK_REPEATS 9

typedef struct {
  double setup, run, kept; /* seconds, best of the repeats */
} quick_times;

/* One repeat: the set-up, field_quick_run, and a run on w (whose orbit
 * the first repeat's run put there). */
static int quick_once(const engine_formation *f, const georeport_params *p,
                      const field_settings *s, const double *love, field_quick_ws *w,
                      quick_times *t) {
  field_problem pb;
  field_result r, rk;
  double t0 = cpu_clock_thread();
  int rc = field_problem_init(&pb, f, p, s);
  double t1 = cpu_clock_thread();
  if (rc) return rc;
  rc = field_quick_run(&pb, love, 0.01, &r);
  double t2 = cpu_clock_thread();
  if (!rc) rc = field_quick_run_ws(w, &pb, love, 0.01, &rk);
  double t3 = cpu_clock_thread();
  t->setup = fmin(t->setup, t1 - t0);
  t->run = fmin(t->run, t2 - t1);
  t->kept = fmin(t->kept, t3 - t2);
  field_result_free(&r);
  field_result_free(&rk);
  field_problem_free(&pb);
  return rc;
}

static int quick_time(const georeport_params *p, int degree, quick_times *t) {
  engine_formation f;
  char err[200];
  if (engine_compile(formation_builtin_find("O2"), &f, err, sizeof err)) return -1;
  field_settings s = {degree, 86400.0, 30.0, BENCH_QUICK_DAYS, 0.0,
                      SIM3D_GM, SIM3D_RADIUS, SIM3D_OMEGA};
  double *love = calloc((size_t)degree + 1, sizeof *love);
  field_quick_ws *w = field_quick_alloc(degree);
  int rc = love && w ? 0 : -1;
  t->setup = t->run = t->kept = HUGE_VAL;
  for (int i = 0; i < BENCH_QUICK_REPEATS && !rc; i++) rc = quick_once(&f, p, &s, love, w, t);
  field_quick_free(w);
  free(love);
  engine_formation_free(&f);
  return rc ? -1 : 0;
}

int cli_bench_quick(FILE *out, const georeport_params *p) {
  int threads = openblas_get_num_threads();
  openblas_set_num_threads(1);
  fprintf(out, "\nGravity field, quick-look method (--field --method quick, O2, %d "
               "days at 30 s; CPU time of one thread, best of %d):\n",
          BENCH_QUICK_DAYS, BENCH_QUICK_REPEATS);
  int rc = 0;
  for (int degree = 60; degree <= 120 && !rc; degree += 60) {
    quick_times t;
    rc = quick_time(p, degree, &t);
    if (rc) break;
    char label[64];
    snprintf(label, sizeof label, "degree %d: field_quick_run", degree);
    fprintf(out, "%-44s %9.3g ms%s (problem set-up %.3g ms)\n", label, 1e3 * t.run,
            degree == 120 ? "  under 20 ms on one core" : "", 1e3 * t.setup);
    snprintf(label, sizeof label, "degree %d: workspace kept, same orbit", degree);
    fprintf(out, "%-44s %9.3g ms\n", label, 1e3 * t.kept);
  }
  openblas_set_num_threads(threads);
  return rc || ferror(out) ? -1 : 0;
}
