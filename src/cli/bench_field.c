/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* --bench field, the gravity-field recovery (issue 10): one arc of one day at
 * 5 s (17 280 samples) at degree 60 (3717 unknowns) for O2, split into
 * partials, FFTs, accumulation (dsyrk) and solution, and the projected
 * 30-day run (30 arcs and one solution).  One day cannot resolve degree
 * 60, so the solution is timed on the arc's normals with a 1 % ridge on
 * the diagonal: what the factorisation and inversion cost does not depend
 * on the values.  Timed once: each stage lasts seconds. */
#include "config.h"

#include <math.h>
#include <stdlib.h>

#include "cli.h"
#include "field/field.h"
#include "sim3d/sim3d.h"

#define BENCH_FIELD_DEGREE 60
#define BENCH_FIELD_STEP 5.0
#define BENCH_FIELD_DAYS 30

/* One arc's stages and the solution into tm; 0 or -1. */
static int arc_split(const georeport_params *p, field_timing *tm, size_t *u) {
  engine_formation f;
  char err[200];
  if (engine_compile(formation_builtin_find("O2"), &f, err, sizeof err)) return -1;
  field_settings s = {BENCH_FIELD_DEGREE, 86400.0, BENCH_FIELD_STEP, 1.0, 0.0,
                      SIM3D_GM, SIM3D_RADIUS, SIM3D_OMEGA};
  field_problem pb;
  int rc = field_problem_init(&pb, &f, p, &s);
  engine_formation_free(&f);
  if (rc) return -1;
  *u = pb.nunknowns;
  double *nmat = calloc(*u * *u, sizeof *nmat);
  double *sigma = malloc(*u * sizeof *sigma), cond;
  rc = nmat && sigma ? field_arc_accumulate(&pb, 0, nmat, NULL, NULL, NULL, tm) : -1;
  for (size_t i = 0; !rc && i < *u; i++) nmat[i + i * *u] *= 1.01;
  double t0 = cli_bench_now();
  if (!rc) rc = field_solve(*u, nmat, NULL, sigma, &cond);
  tm->solution = cli_bench_now() - t0;
  free(nmat);
  free(sigma);
  field_problem_free(&pb);
  return rc ? -1 : 0;
}

int cli_bench_field(FILE *out, const georeport_params *p) {
  field_timing tm = {0, 0, 0, 0};
  size_t u = 0;
  if (arc_split(p, &tm, &u)) {
    cli_error("--bench: the degree-60 field arc failed");
    return -1;
  }
  double arc = tm.partials + tm.ffts + tm.accumulation;
  fprintf(out, "\nGravity field (--field, O2, degree %d: %zu unknowns; one "
               "one-day arc at %g s: 17280 samples; all cores):\n",
          BENCH_FIELD_DEGREE, u, BENCH_FIELD_STEP);
  fprintf(out, "%-44s %9.3g s\n", "one arc: partials", tm.partials);
  fprintf(out, "%-44s %9.3g s\n", "one arc: FFTs and combination", tm.ffts);
  fprintf(out, "%-44s %9.3g s\n", "one arc: accumulation (dsyrk)", tm.accumulation);
  fprintf(out, "%-44s %9.3g s\n", "solution (dpotrf, dpocon, dpotri)", tm.solution);
  fprintf(out, "%-44s %9.3g s (%.0f %% accumulation)\n", "projected 30 days",
          BENCH_FIELD_DAYS * arc + tm.solution,
          100.0 * BENCH_FIELD_DAYS * tm.accumulation /
              (BENCH_FIELD_DAYS * arc + tm.solution));
  if (cli_bench_quick(out, p)) {
    cli_error("--bench: the quick-look field run failed");
    return -1;
  }
  return ferror(out) ? -1 : 0;
}
