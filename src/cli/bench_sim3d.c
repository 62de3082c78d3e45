/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* --bench, the 3D simulation (issue 5): field evaluations per second, a
 * one-day arc, one case the paper report's way and the full way, and the
 * paper's aperture sweep on all cores.  Long calls are timed once: they
 * last far longer than the clock's resolution. */
#include "config.h"

#include <math.h>
#include <stdlib.h>

#include "cli.h"
#include "sim3d/sim3d.h"

#define ACC_SECONDS 0.2 /* how long the acceleration loop runs */

/* Accelerations per second at degree n, at points along a polar circle. */
static double accel_rate(int n) {
  sim3d_field f;
  if (sim3d_field_default(&f, n, 1)) return -1;
  sim3d_workspace *w = sim3d_workspace_alloc(n);
  double a[3], sink = 0, t0 = cli_bench_now(), t = 0;
  long calls = 0;
  while (w && (t = cli_bench_now() - t0) < ACC_SECONDS)
    for (int i = 0; i < 1000; i++, calls++) {
      double u = 1e-3 * (double)calls, x[3] = {6.9e6 * cos(u), 0, 6.9e6 * sin(u)};
      sim3d_gravity(&f, w, x, a);
      sink += a[0];
    }
  sim3d_workspace_free(w);
  sim3d_field_free(&f);
  return w && sink == sink ? (double)calls / t : -1;
}

static double arc_time(void) {
  sim3d_field f;
  sim3d_config c;
  sim3d_track tr;
  double y0[12], sep[2] = {200e3, 200e3};
  if (sim3d_field_default(&f, 10, 1)) return -1;
  sim3d_config_default(&c);
  sim3d_initial_states(&f, 500e3, c.inclination, 2, sep, y0);
  double t0 = cli_bench_now();
  int rc = sim3d_propagate(&f, 2, y0, 86400.0, 10.0, &c.tol, &tr);
  double t = cli_bench_now() - t0;
  sim3d_track_free(&tr);
  sim3d_field_free(&f);
  return rc ? -1 : t;
}

/* One case (linearised: the paper report's) or the paper's aperture sweep. */
static double case_time(const georeport_params *p0, int linearised, int sweep) {
  sim3d_field f;
  sim3d_config c;
  georeport_params p = *p0;
  sim3d_config_default(&c);
  c.realisations = 20;
  c.states = c.linearised = linearised;
  c.step = linearised ? 60.0 : 10.0;
  p.L12 = p.L23 = 200e3;
  if (sim3d_field_default(&f, c.degree, 1)) return -1;
  double t0 = cli_bench_now();
  int rc;
  if (sweep) {
    sim3d_sweep_spec s;
    sim3d_sweep_aperture_spec(&s);
    size_t n = sim3d_sweep_count(&s);
    sim3d_sweep_point *pts = calloc(n, sizeof *pts);
    rc = pts ? sim3d_sweep(&p, &f, &c, &s, 0, n, 0, NULL, NULL, pts) : -1;
    free(pts);
  } else {
    sim3d_result r;
    rc = sim3d_run(&p, &f, &c, &r);
  }
  double t = cli_bench_now() - t0;
  sim3d_field_free(&f);
  return rc ? -1 : t;
}

int cli_bench_sim3d(FILE *out, const georeport_params *p) {
  struct {
    const char *what;
    double value;
    const char *unit;
  } rows[] = {
      {"accelerations per second, degree 10", accel_rate(10), "/s"},
      {"accelerations per second, degree 60", accel_rate(60), "/s"},
      {"one-day arc, 2 satellites, 10 s", arc_time(), "s"},
      {"one case: states, linearised, 60 s", case_time(p, 1, 0), "s"},
      {"one case: full fit, 10 s", case_time(p, 0, 0), "s"},
      {"aperture sweep (90 points), like paper.cfg", case_time(p, 1, 1), "s"},
  };
  fputs("\n3D simulation (degree 10 unless said, 200 km, one day; the sweep on "
        "all cores):\n",
        out);
  for (size_t i = 0; i < sizeof rows / sizeof *rows; i++) {
    if (rows[i].value < 0) {
      cli_error("--bench: %s failed", rows[i].what);
      return -1;
    }
    fprintf(out, "%-44s %9.3g %s\n", rows[i].what, rows[i].value, rows[i].unit);
  }
  return ferror(out) ? -1 : 0;
}
