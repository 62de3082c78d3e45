/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* sim3d estimation: Encke deviations against plain propagation, the
 * partial against a finite difference, noise-free recovery, the Monte
 * Carlo scatter against the formal error, 1/noise scaling, TDI and the
 * sweep's shards.  Short arcs (one orbit or less) keep it to seconds. */
#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "config/registry.h"
#include "sim3d/sim3d.h"
#include "model/spectra.h"
#include "sim3d_fixture.h"
#include "testutil.h"


static void short_case(sim3d_config *c) {
  sim3d_config_default(c);
  c->arc = 3000.0;
  c->step = 10.0;
}

static double rms_rel_diff(const double *a, const double *b, size_t n) {
  double num = 0, den = 0;
  for (size_t k = 0; k < n; k++) {
    num += (a[k] - b[k]) * (a[k] - b[k]);
    den += b[k] * b[k];
  }
  return sqrt(num / den);
}

/* Observed change of the range for coefficient change dc and initial
 * state change dy0 (Encke). */
static double *change_series_at(const sim3d_config *c, double dc,
                                const double *dy0, size_t *n) {
  double y0[12], sep[2] = {params.L12, params.L23};
  sim3d_initial_states(&prior, params.h, c->inclination, 2, sep, y0);
  sim3d_track ref, dev;
  ck_assert_int_eq(sim3d_propagate_deviation(&prior, &c->coef, dc, 2, y0, dy0, c->arc,
                                             c->step, &c->tol, &ref, &dev), 0);
  double *out = malloc(ref.n * sizeof *out);
  ck_assert_int_eq(sim3d_observe_change(&ref, &dev, SIM3D_OBS_RANGE, out), 0);
  *n = ref.n;
  sim3d_track_free(&ref);
  sim3d_track_free(&dev);
  return out;
}

static double *change_series(const sim3d_config *c, double dc, size_t *n) {
  return change_series_at(c, dc, NULL, n);
}

/* Column j of the solution's Jacobian. */
static double *jac_column(const sim3d_solution *s, int j) {
  double *col = malloc(s->n * sizeof *col);
  for (size_t k = 0; k < s->n; k++) col[k] = s->jac[k * (size_t)s->npar + (size_t)j];
  return col;
}

/* Encke's deviation equals the difference of two plain propagations to
 * the rounding of the latter (~1e-9 m on a 3000 s arc), with dc large
 * enough (10 %) that the difference is well resolved. */
START_TEST(encke_matches_plain) {
  sim3d_config c;
  short_case(&c);
  double *slot = sim3d_coef_slot(&prior, &c.coef), c0 = *slot, dc = 0.1 * c0;
  size_t n;
  double *dev = change_series(&c, dc, &n);
  double y0[12], sep[2] = {params.L12, params.L23};
  sim3d_initial_states(&prior, params.h, c.inclination, 2, sep, y0);
  sim3d_track a, b;
  ck_assert_int_eq(sim3d_propagate(&prior, 2, y0, c.arc, c.step, &c.tol, &a), 0);
  *slot = c0 + dc;
  ck_assert_int_eq(sim3d_propagate(&prior, 2, y0, c.arc, c.step, &c.tol, &b), 0);
  *slot = c0;
  double *ra = malloc(n * sizeof *ra), *rb = malloc(n * sizeof *rb);
  sim3d_observe(&a, SIM3D_OBS_RANGE, ra);
  sim3d_observe(&b, SIM3D_OBS_RANGE, rb);
  for (size_t k = 0; k < n; k++) rb[k] -= ra[k];
  ck_assert(rms_rel_diff(dev, rb, n) < 1e-5);
  free(ra);
  free(rb);
  free(dev);
  sim3d_track_free(&a);
  sim3d_track_free(&b);
}
END_TEST

/* The partial used by the fit (variational equations) against an
 * independent finite difference (one-sided, step 1e-5) of re-propagated
 * orbits. */
START_TEST(partial_matches_finite_difference) {
  sim3d_config c;
  short_case(&c);
  sim3d_solution s;
  ck_assert_int_eq(sim3d_solve(&params, &prior, &c, &s), 0);
  double h = 1e-5;
  size_t n;
  double *fd = change_series(&c, h * s.truth, &n);
  ck_assert_uint_eq(n, s.n);
  for (size_t k = 0; k < n; k++) fd[k] /= h;
  /* The one-sided difference carries the curvature, O(h); the
   * variational equations use the analytic gradient: measured 2e-11. */
  ck_assert(rms_rel_diff(fd, s.jac, n) < 1e-9);
  free(fd);
  sim3d_solution_free(&s);
}
END_TEST

/* The initial-state partials against differenced propagations from
 * moved initial states: 1 mm in position, 1 um/s in velocity (curvature
 * of the range in the state: ~1 mm / L = 1e-8; measured 1e-9 to 3.5e-8). */
START_TEST(state_partials_match_finite_difference) {
  sim3d_config c;
  short_case(&c);
  c.states = 1;
  sim3d_solution s;
  ck_assert_int_eq(sim3d_solve(&params, &prior, &c, &s), 0);
  ck_assert_int_eq(s.npar, 13);
  static const int comps[][2] = {{0, 0}, {0, 4}, {1, 2}, {1, 3}};
  for (size_t i = 0; i < sizeof comps / sizeof *comps; i++) {
    int sat = comps[i][0], j = comps[i][1];
    double h = j < 3 ? 1e-3 : 1e-6, dy0[12] = {0};
    dy0[6 * sat + j] = h;
    size_t n;
    double *fd = change_series_at(&c, 0.0, dy0, &n);
    for (size_t k = 0; k < n; k++) fd[k] /= h;
    double *col = jac_column(&s, 1 + 6 * sat + j);
    double d = rms_rel_diff(fd, col, n);
    ck_assert_msg(d < 3e-7, "sat %d state %d: %g", sat, j, d);
    free(fd);
    free(col);
  }
  sim3d_solution_free(&s);
}
END_TEST

/* 60 s rk8pd steps (SIM3D_FIXED_STEP) against 20 s: measured 3e-13 on
 * this arc. */
START_TEST(fixed_step_60s) {
  sim3d_config c;
  short_case(&c);
  c.step = 60.0;
  c.linearised = 1;
  sim3d_solution a, b;
  ck_assert_int_eq(sim3d_solve(&params, &prior, &c, &a), 0);
  c.tol.substeps = 3;
  ck_assert_int_eq(sim3d_solve(&params, &prior, &c, &b), 0);
  ck_assert_uint_eq(a.n, 51);
  ck_assert(rms_rel_diff(a.jac, b.jac, a.n) < 1e-11);
  sim3d_solution_free(&a);
  sim3d_solution_free(&b);
}
END_TEST

/* The linearised fit (no truth orbit) gives the full fit's noise part
 * and formal error: both come from the same gain row; only the
 * noise-free estimate is missing (NaN). */
START_TEST(linearised_matches_full) {
  sim3d_config c;
  short_case(&c);
  c.realisations = 20;
  params.P0 = 1e-9;
  sim3d_result full, lin;
  ck_assert_int_eq(sim3d_run(&params, &prior, &c, &full), 0);
  c.linearised = 1;
  ck_assert_int_eq(sim3d_run(&params, &prior, &c, &lin), 0);
  ck_assert(lin.formal_relative_error == full.formal_relative_error);
  ck_assert(lin.noise_relative_error == full.noise_relative_error);
  ck_assert(isnan(lin.noise_free_estimate));
  /* E is the noise part alone, not rounded through C^ (whose ulp is
   * 1.1e-16 of C, the size of the noise at the mission's levels). */
  ck_assert_rel(lin.rms_relative_error, lin.noise_relative_error, 1e-12);
  ck_assert_int_eq(lin.iterations, 0);
  /* Realisation 0: the truth plus the same noise response. */
  ck_assert_rel(lin.estimate - lin.truth, full.estimate - full.noise_free_estimate, 1e-9);
}
END_TEST

/* Estimating the initial states too: the noise-free fit still recovers
 * the coefficient, the scatter still matches the formal error, and the
 * coefficient's formal error can only grow (a marginal variance of a
 * larger fit): on this half-orbit arc by 2100 x (measured), as twelve
 * states and one coefficient are hard to tell apart in 3000 s. */
START_TEST(states_estimated) {
  sim3d_config c;
  short_case(&c);
  c.noise_free = 1;
  c.states = 1;
  sim3d_result r;
  ck_assert_int_eq(sim3d_run(&params, &prior, &c, &r), 0);
  ck_assert_msg(r.relative_error < 1e-6, "%g", r.relative_error);
  ck_assert_int_eq(r.parameters, 13);
  c.noise_free = 0;
  c.realisations = 400;
  params.P0 = 1e-9;
  ck_assert_int_eq(sim3d_run(&params, &prior, &c, &r), 0);
  ck_assert_rel(r.rms_relative_error, r.formal_relative_error, 0.14);
  c.states = 0;
  sim3d_result q;
  ck_assert_int_eq(sim3d_run(&params, &prior, &c, &q), 0);
  ck_assert(r.formal_relative_error > 1.1 * q.formal_relative_error);
  /* TDI: 3 x 6 states and the offset. */
  c.states = 1;
  c.nsat = 3;
  c.obs = SIM3D_OBS_TDI;
  c.realisations = 200;
  ck_assert_int_eq(sim3d_run(&params, &prior, &c, &r), 0);
  ck_assert_int_eq(r.parameters, 20);
  ck_assert_rel(r.rms_relative_error, r.formal_relative_error, 0.2);
  ck_assert(r.noise_free_relative_error < 1e-6);
}
END_TEST

START_TEST(noise_free_recovery) {
  const char *coefs[] = {"C55", "S31", "C22", "S74"};
  for (size_t i = 0; i < sizeof coefs / sizeof *coefs; i++) {
    sim3d_config c;
    short_case(&c);
    c.noise_free = 1;
    ck_assert_int_eq(sim3d_coef_parse(coefs[i], &c.coef), 0);
    sim3d_result r;
    ck_assert_int_eq(sim3d_run(&params, &prior, &c, &r), 0);
    ck_assert_msg(r.relative_error < 1e-6, "%s: %g", coefs[i], r.relative_error);
    ck_assert_rel(r.truth, 1.01 * r.prior, 1e-15);
    ck_assert_rel(r.estimate, r.truth, 1e-6);
    ck_assert_uint_eq(r.samples, 301);
  }
}
END_TEST

/* Noise large enough (P0 = 1 nW: sigma ~ 1e-9 m) that the numerical floor
 * is negligible.  K = 400: the rms scatter estimates the formal sigma to
 * 1/sqrt(2K) = 3.5 %; 4 sigma allowed.  The mean |E| is sqrt(2/pi) sigma. */
START_TEST(scatter_matches_formal) {
  sim3d_config c;
  short_case(&c);
  c.realisations = 400;
  params.P0 = 1e-9;
  sim3d_result r;
  ck_assert_int_eq(sim3d_run(&params, &prior, &c, &r), 0);
  ck_assert(r.formal_relative_error > 1e3 * r.noise_free_relative_error);
  ck_assert_rel(r.rms_relative_error, r.formal_relative_error, 0.14);
  ck_assert_rel(r.relative_error, sqrt(2 / M_PI) * r.formal_relative_error, 0.14);
  ck_assert_rel(r.precision, 1.0 / r.relative_error, 1e-15);
  /* the default convention: the 1D model's, delta_QN / sqrt2 on the range */
  ck_assert_rel(r.range_noise[0], r.delta_qn[0] * M_SQRT1_2 * sqrt(0.5 / c.step), 1e-15);
}
END_TEST

/* Issue 9: the quantum-noise convention.  dual (default) is the 1D
 * model's: twice its range ASD, as acceleration, is sn_aspec's link noise
 * spectra_qn (the 1D link measures 2 r).  single puts delta_QN on the
 * range: every formal error and noise part is exactly sqrt2 larger, for
 * one link and for TDI (same seed, the same draws scaled). */
START_TEST(qn_conventions) {
  for (double f = 1e-4; f < 1.0; f *= 10) {
    double w2 = 4.0 * M_PI * M_PI * f * f, dq = 8.866e-14;
    ck_assert_rel(2.0 * sim3d_range_asd(dq, SIM3D_QN_DUAL) * w2, spectra_qn(f, dq), 1e-15);
    ck_assert(sim3d_range_asd(dq, SIM3D_QN_SINGLE) == dq);
  }
  for (int nsat = 2; nsat <= 3; nsat++) {
    sim3d_config c;
    short_case(&c);
    c.linearised = 1;
    c.realisations = 5;
    if (nsat == 3) {
      c.nsat = 3;
      c.obs = SIM3D_OBS_TDI;
    }
    sim3d_solution s;
    ck_assert_int_eq(sim3d_solve(&params, &prior, &c, &s), 0);
    sim3d_result dual, single;
    ck_assert_int_eq(c.qn_convention, SIM3D_QN_DUAL);
    ck_assert_int_eq(sim3d_solution_noise(&s, &params, &c, &dual), 0);
    c.qn_convention = SIM3D_QN_SINGLE;
    ck_assert_int_eq(sim3d_solution_noise(&s, &params, &c, &single), 0);
    sim3d_solution_free(&s);
    ck_assert(dual.delta_qn[0] == single.delta_qn[0]);
    ck_assert_rel(single.range_noise[0], M_SQRT2 * dual.range_noise[0], 1e-15);
    ck_assert_rel(single.formal_relative_error, M_SQRT2 * dual.formal_relative_error, 1e-14);
    ck_assert_rel(single.noise_relative_error, M_SQRT2 * dual.noise_relative_error, 1e-13);
    ck_assert_rel(single.obs_noise, M_SQRT2 * dual.obs_noise, 1e-14);
  }
}
END_TEST

/* Same seed, 4x the power: delta_QN halves, the noise part of every
 * realisation halves, so does the formal error. */
START_TEST(precision_scales_with_noise) {
  sim3d_config c;
  short_case(&c);
  c.realisations = 20;
  params.P0 = 1e-9;
  sim3d_result a, b;
  ck_assert_int_eq(sim3d_run(&params, &prior, &c, &a), 0);
  params.P0 = 4e-9;
  ck_assert_int_eq(sim3d_run(&params, &prior, &c, &b), 0);
  ck_assert_rel(b.delta_qn[0], a.delta_qn[0] / 2, 1e-12);
  ck_assert_rel(b.formal_relative_error, a.formal_relative_error / 2, 1e-9);
  ck_assert_rel(b.noise_relative_error, a.noise_relative_error / 2, 1e-6);
  ck_assert_rel(b.precision, 2 * a.precision, 1e-3);
}
END_TEST

START_TEST(tdi_three_satellites) {
  sim3d_config c;
  short_case(&c);
  c.nsat = 3;
  c.obs = SIM3D_OBS_TDI;
  c.realisations = 200;
  params.P0 = 1e-9;
  sim3d_result r;
  ck_assert_int_eq(sim3d_run(&params, &prior, &c, &r), 0);
  ck_assert(r.noise_free_relative_error < 1e-6);
  ck_assert_rel(r.rms_relative_error, r.formal_relative_error, 0.2);
  /* TDI suppresses the signal at short arms: worse than one link. */
  sim3d_config c2;
  short_case(&c2);
  sim3d_result r2;
  ck_assert_int_eq(sim3d_run(&params, &prior, &c2, &r2), 0);
  ck_assert(r.formal_relative_error > r2.formal_relative_error);
  /* Wrong satellite count for the observable. */
  c.nsat = 2;
  ck_assert_int_ne(sim3d_run(&params, &prior, &c, &r), 0);
}
END_TEST

START_TEST(bad_cases) {
  sim3d_config c;
  short_case(&c);
  sim3d_result r;
  c.coef = (sim3d_coef){0, 12, 3}; /* above the degree */
  ck_assert_int_eq(sim3d_run(&params, &prior, &c, &r), GSL_EINVAL);
  short_case(&c);
  prior.c[sim3d_index(5, 5)] = 0.0; /* E undefined */
  ck_assert_int_eq(sim3d_run(&params, &prior, &c, &r), GSL_EDOM);
  ck_assert_str_eq(r.failure, "the coefficient's prior value is 0");
  prior.c[sim3d_index(5, 5)] = 1e-7;
  /* A chord longer than the orbit's diameter (issue 9: a bare GSL
   * "singularity" message): refused, and the step is named. */
  params.L12 = 2.0 * (prior.radius + params.h) * (1.0 + 1e-15);
  ck_assert_int_eq(sim3d_geometry_check(&params, &prior, &c), GSL_EDOM);
  ck_assert_int_eq(sim3d_run(&params, &prior, &c, &r), GSL_EDOM);
  ck_assert_ptr_nonnull(strstr(r.failure, "exceeds the orbit's diameter"));
  params.L12 = sim3d_max_chord(&prior, params.h);
  ck_assert_int_eq(sim3d_geometry_check(&params, &prior, &c), GSL_SUCCESS);
  /* an orbit of fewer than SIM3D_STEPS_PER_ORBIT integration steps */
  ck_assert_rel(sim3d_orbit_period(&prior, 500e3), 5676.98, 1e-5);
  ck_assert(sim3d_integration_step(&c) == c.step);
  c.step = 120.0;
  ck_assert(sim3d_integration_step(&c) == 60.0);
  double gm = prior.gm;
  prior.gm = gm * pow(5676.98 / (SIM3D_STEPS_PER_ORBIT * 60.0), 2) * 1.001;
  ck_assert_int_eq(sim3d_geometry_check(&params, &prior, &c), GSL_EDOM);
  prior.gm = gm * pow(5676.98 / (SIM3D_STEPS_PER_ORBIT * 60.0), 2) * 0.999;
  ck_assert_int_eq(sim3d_geometry_check(&params, &prior, &c), GSL_SUCCESS);
  prior.gm = gm;
  c.step = 10.0;
  params.L12 = 100e3;
  params.L23 = 1e9; /* not flown by two satellites */
  ck_assert_int_eq(sim3d_geometry_check(&params, &prior, &c), GSL_SUCCESS);
  c.nsat = 3;
  c.obs = SIM3D_OBS_TDI;
  ck_assert_int_eq(sim3d_geometry_check(&params, &prior, &c), GSL_EDOM);
  /* Fewer samples than parameters: the failing step is named. */
  short_case(&c);
  params.L23 = 100e3;
  c.states = 1;
  c.arc = 5.0 * c.step; /* 6 samples, 13 parameters */
  ck_assert_int_ne(sim3d_run(&params, &prior, &c, &r), 0);
  ck_assert_str_eq(r.failure, "the least-squares factorisation of the partials");
}
END_TEST

/* Shards cover the sweep exactly once, and a sharded sweep equals the
 * whole one point by point. */
START_TEST(sweep_shards) {
  static const double seps[] = {20e3, 100e3};
  static const double aps[] = {0.05, 0.25};
  static const int sq[] = {0, 1};
  sim3d_sweep_spec s = {seps, 2, aps, 2, sq, 2};
  ck_assert_uint_eq(sim3d_sweep_count(&s), 8);
  size_t total = 0, first, count;
  for (size_t k = 0; k < 3; k++) {
    sim3d_sweep_shard(&s, k, 3, &first, &count);
    ck_assert_uint_eq(first, total);
    total += count;
  }
  ck_assert_uint_eq(total, 8);
  sim3d_config c;
  short_case(&c);
  c.arc = 1000.0;
  c.realisations = 5;
  sim3d_sweep_point all[8], part[8];
  ck_assert_int_eq(sim3d_sweep(&params, &prior, &c, &s, 0, 8, 2, NULL, NULL, all), 0);
  sim3d_sweep_shard(&s, 1, 3, &first, &count);
  ck_assert_int_eq(sim3d_sweep(&params, &prior, &c, &s, first, count, 1, NULL, NULL, part), 0);
  for (size_t i = 0; i < count; i++) {
    ck_assert(part[i].separation == all[first + i].separation);
    ck_assert(part[i].r.relative_error == all[first + i].r.relative_error);
  }
  /* Squeezing lowers delta_QN at short separations; a larger aperture
   * collects more light. */
  ck_assert(all[1].r.delta_qn[0] < all[0].r.delta_qn[0]);
  ck_assert(all[2].r.delta_qn[0] < all[0].r.delta_qn[0]);
  ck_assert(all[0].r.formal_relative_error > all[2].r.formal_relative_error);
}
END_TEST

int main(void) {
  Suite *s = suite_create("sim3d_estimate");
  TCase *tc = tcase_create("estimate");
  tcase_add_checked_fixture(tc, setup, teardown);
  tcase_set_timeout(tc, 60);
  tcase_add_test(tc, encke_matches_plain);
  tcase_add_test(tc, qn_conventions);
  tcase_add_test(tc, partial_matches_finite_difference);
  tcase_add_test(tc, state_partials_match_finite_difference);
  tcase_add_test(tc, fixed_step_60s);
  tcase_add_test(tc, linearised_matches_full);
  tcase_add_test(tc, states_estimated);
  tcase_add_test(tc, noise_free_recovery);
  tcase_add_test(tc, scatter_matches_formal);
  tcase_add_test(tc, precision_scales_with_noise);
  tcase_add_test(tc, tdi_three_satellites);
  tcase_add_test(tc, bad_cases);
  tcase_add_test(tc, sweep_shards);
  suite_add_tcase(s, tc);
  return testutil_run(s);
}
