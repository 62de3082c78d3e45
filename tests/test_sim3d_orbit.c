/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* sim3d orbits: conservation and Kepler's law in a point-mass field, the
 * J2 nodal precession, and the tolerances. */
#include <gsl/gsl_fit.h>
#include <math.h>
#include <stdlib.h>

#include "sim3d/sim3d.h"
#include "testutil.h"

static double energy(const double *y, double gm) {
  double r = sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]);
  return 0.5 * (y[3] * y[3] + y[4] * y[4] + y[5] * y[5]) - gm / r;
}

static void angmom(const double *y, double h[3]) {
  h[0] = y[1] * y[5] - y[2] * y[4];
  h[1] = y[2] * y[3] - y[0] * y[5];
  h[2] = y[0] * y[4] - y[1] * y[3];
}

/* Degree 0, one day, default tolerances: energy and every component of
 * the angular momentum to 1e-10 (of |h|). */
START_TEST(point_mass_conserves) {
  sim3d_field f;
  sim3d_field_init(&f, 0);
  double y0[6], sep[2] = {0, 0};
  sim3d_initial_states(&f, 500e3, 80.0 * M_PI / 180, 1, sep, y0);
  sim3d_tolerance tol;
  sim3d_tolerance_default(&tol);
  sim3d_track t;
  ck_assert_int_eq(sim3d_propagate(&f, 1, y0, 86400.0, 60.0, &tol, &t), 0);
  ck_assert_uint_eq(t.n, 1441);
  double h0[3], e0 = energy(y0, f.gm), hn0;
  angmom(y0, h0);
  hn0 = sqrt(h0[0] * h0[0] + h0[1] * h0[1] + h0[2] * h0[2]);
  for (size_t k = 0; k < t.n; k += 60) {
    const double *y = sim3d_track_state(&t, k, 0);
    double h[3];
    angmom(y, h);
    ck_assert_rel(energy(y, f.gm), e0, 1e-10);
    for (int j = 0; j < 3; j++) ck_assert(fabs(h[j] - h0[j]) <= 1e-10 * hn0);
  }
  sim3d_track_free(&t);
  sim3d_field_free(&f);
}
END_TEST

/* After one Kepler period 2 pi sqrt(a^3 / GM) the satellite is back. */
START_TEST(kepler_period) {
  sim3d_field f;
  sim3d_field_init(&f, 0);
  double y0[6], sep[2] = {0, 0}, a = f.radius + 400e3;
  sim3d_initial_states(&f, 400e3, 1.0, 1, sep, y0);
  double T = 2 * M_PI * sqrt(a * a * a / f.gm);
  sim3d_tolerance tol;
  sim3d_tolerance_default(&tol);
  sim3d_track t;
  ck_assert_int_eq(sim3d_propagate(&f, 1, y0, T, T, &tol, &t), 0);
  ck_assert_uint_eq(t.n, 2);
  const double *y = sim3d_track_state(&t, 1, 0);
  double d = hypot(hypot(y[0] - y0[0], y[1] - y0[1]), y[2] - y0[2]);
  /* Half a period earlier it is on the far side. */
  ck_assert(d < 1e-9 * a);
  sim3d_track_free(&t);
  ck_assert_int_eq(sim3d_propagate(&f, 1, y0, T / 2, T / 2, &tol, &t), 0);
  y = sim3d_track_state(&t, 1, 0);
  ck_assert_rel(y[0], -y0[0], 1e-9);
  sim3d_track_free(&t);
  sim3d_field_free(&f);
}
END_TEST

/* J2 only, i = 80 deg, two days: the slope of the node longitude matches
 * -3/2 n J2 (R/a)^2 cos i to 1 %. */
START_TEST(j2_nodal_precession) {
  sim3d_field f;
  sim3d_field_init(&f, 2);
  f.c[sim3d_index(2, 0)] = SIM3D_C20;
  double incl = 80.0 * M_PI / 180, h = 500e3, a = f.radius + h;
  double y0[6], sep[2] = {0, 0};
  sim3d_initial_states(&f, h, incl, 1, sep, y0);
  sim3d_tolerance tol;
  sim3d_tolerance_default(&tol);
  sim3d_track t;
  double arc = 2 * 86400.0, step = 60.0;
  ck_assert_int_eq(sim3d_propagate(&f, 1, y0, arc, step, &tol, &t), 0);
  double *tt = malloc(t.n * sizeof *tt), *node = malloc(t.n * sizeof *node);
  for (size_t k = 0; k < t.n; k++) {
    double hv[3];
    angmom(sim3d_track_state(&t, k, 0), hv);
    tt[k] = (double)k * step;
    node[k] = atan2(hv[0], -hv[1]);
  }
  double c0, c1, cov00, cov01, cov11, sumsq;
  gsl_fit_linear(tt, 1, node, 1, t.n, &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
  double n = sqrt(f.gm / (a * a * a)), j2 = -SIM3D_C20 * sqrt(5.0);
  double want = -1.5 * n * j2 * (f.radius / a) * (f.radius / a) * cos(incl);
  ck_assert_rel(c1, want, 0.01);
  free(tt);
  free(node);
  sim3d_track_free(&t);
  sim3d_field_free(&f);
}
END_TEST

/* The default tolerances are converged: tightening them 100x moves a
 * degree-10 orbit by less than 1 mm after one orbit. */
START_TEST(tolerances_converged) {
  sim3d_field f;
  sim3d_field_default(&f, 10, 1);
  double y0[12], sep[2] = {100e3, 0};
  sim3d_initial_states(&f, 500e3, 89.0 * M_PI / 180, 2, sep, y0);
  sim3d_tolerance tol, tight;
  sim3d_tolerance_default(&tol);
  tight = tol;
  tight.epsabs /= 100;
  tol.epsrel = 1e-12; /* what the default's 1e-14 improves on */
  sim3d_track a, b;
  ck_assert_int_eq(sim3d_propagate(&f, 2, y0, 5700.0, 100.0, &tol, &a), 0);
  sim3d_tolerance_default(&tol);
  ck_assert_int_eq(sim3d_propagate(&f, 2, y0, 5700.0, 100.0, &tight, &b), 0);
  const double *ya = sim3d_track_state(&a, a.n - 1, 1);
  const double *yb = sim3d_track_state(&b, b.n - 1, 1);
  ck_assert(hypot(hypot(ya[0] - yb[0], ya[1] - yb[1]), ya[2] - yb[2]) < 1e-3);
  /* Separation kept by construction: the chord at t = 0 is L. */
  const double *s0 = sim3d_track_state(&a, 0, 0), *s1 = sim3d_track_state(&a, 0, 1);
  ck_assert_rel(hypot(hypot(s0[0] - s1[0], s0[1] - s1[1]), s0[2] - s1[2]), 100e3, 1e-12);
  sim3d_track_free(&a);
  sim3d_track_free(&b);
  sim3d_field_free(&f);
}
END_TEST

int main(void) {
  Suite *s = suite_create("sim3d_orbit");
  TCase *tc = tcase_create("orbit");
  tcase_set_timeout(tc, 60);
  tcase_add_test(tc, point_mass_conserves);
  tcase_add_test(tc, kepler_period);
  tcase_add_test(tc, j2_nodal_precession);
  tcase_add_test(tc, tolerances_converged);
  suite_add_tcase(s, tc);
  return testutil_run(s);
}
