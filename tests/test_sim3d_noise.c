/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* sim3d coloured noise: the generated series has the requested PSD
 * (averaged periodogram in bands and Parseval, within stated Monte Carlo
 * tolerances), the precision scales as 1/a0 when the accelerometer noise
 * dominates, TDI cancels the laser noise, and a seed gives one result.
 * Short arcs keep it to seconds. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "config/registry.h"
#include "sim3d/sim3d.h"
#include "sim3d_fixture.h"
#include "testutil.h"


#define NREAL 40   /* realisations of the PSD checks */

static double white_asd(double f, const void *ctx) {
  (void)f;
  return *(const double *)ctx;
}

/* Mean over NREAL series of n samples of psd_k / S(f_k) in the bands
 * [edge[i], edge[i+1]), and of the mean square over its expectation
 * sum_k S(f_k) df.  Each psd_k / S is exponential of mean 1 (Nyquist:
 * chi^2_1 / 1), so a band of m bins has Monte Carlo sigma 1/sqrt(NREAL m);
 * the mean square's sigma is sqrt(sum_k (S_k df)^2 / NREAL) / sum S_k df. */
static void check_psd(size_t n, double step, sim3d_asd_fn asd, const void *ctx,
                      const size_t *edge, size_t nedge) {
  sim3d_colored *w = sim3d_colored_alloc(n);
  ck_assert_ptr_nonnull(w);
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, 7);
  double *x = malloc(n * sizeof *x), *psd = malloc((n / 2 + 1) * sizeof *psd);
  double *band = calloc(nedge, sizeof *band);
  double df = 1.0 / ((double)n * step), ms = 0, expect = 0, var = 0;
  for (size_t k = 1; k <= n / 2; k++) {
    double a = asd((double)k * df, ctx), m = a * a * df * (2 * k == n ? 0.5 : 1.0);
    expect += m;
    var += m * m * (2 * k == n ? 2.0 : 1.0);
  }
  for (int r = 0; r < NREAL; r++) {
    sim3d_colored_draw(w, step, asd, ctx, rng, x);
    ck_assert_int_eq(sim3d_colored_series(w, x), 0);
    double s2 = 0, mean = 0;
    for (size_t j = 0; j < n; j++) {
      s2 += x[j] * x[j];
      mean += x[j];
    }
    /* No DC term: the arc is the lowest frequency. */
    ck_assert(fabs(mean) <= 1e-9 * sqrt(s2 * (double)n));
    ms += s2 / (double)n;
    ck_assert_int_eq(sim3d_colored_periodogram(w, step, x, psd), 0);
    for (size_t i = 0; i + 1 < nedge; i++)
      for (size_t k = edge[i]; k < edge[i + 1]; k++) {
        double a = asd((double)k * df, ctx);
        band[i] += psd[k] / (a * a);
      }
  }
  for (size_t i = 0; i + 1 < nedge; i++) {
    double m = (double)(edge[i + 1] - edge[i]) * NREAL;
    ck_assert_rel(band[i] / m, 1.0, 5.0 / sqrt(m));
  }
  ck_assert_rel(ms / NREAL, expect, 5.0 * sqrt(var / NREAL) / expect);
  free(x);
  free(psd);
  free(band);
  gsl_rng_free(rng);
  sim3d_colored_free(w);
}

/* The accelerometer's 1/f^2 (fk) x 1/f^2 (integration) range spectrum on
 * an even length, through the Nyquist bin. */
START_TEST(accel_psd) {
  size_t edge[] = {1, 4, 16, 64, 250, 501};
  check_psd(1000, 5.0, sim3d_accel_range_asd, &params, edge, 6);
}
END_TEST

/* White noise on an odd length: Parseval is then tight (sigma ~ 1 %). */
START_TEST(white_psd_odd) {
  double a = 3e-9;
  size_t edge[] = {1, 100, 500};
  check_psd(999, 2.0, white_asd, &a, edge, 3);
}
END_TEST

/* The laser's range spectrum (requirement model). */
START_TEST(laser_psd) {
  params.lpn_model = LPN_REQUIREMENT;
  size_t edge[] = {1, 8, 64, 256};
  check_psd(512, 10.0, sim3d_laser_range_asd, &params, edge, 4);
}
END_TEST

static void short_case(sim3d_config *c, int nsat) {
  sim3d_config_default(c);
  c->arc = 2000.0;
  c->step = 20.0;
  c->realisations = 20;
  if (nsat == 3) {
    c->nsat = 3;
    c->obs = SIM3D_OBS_TDI;
  }
}

/* The accelerometer noise of a0 = 1e-10 is far above the quantum noise
 * at 100 km, so the ordinary least-squares error is linear in a0 (same
 * seed, same draws): the precision ratio is 10 to 1 %.  The white formal
 * error then says nothing about it: the scatter is far larger. */
START_TEST(precision_scales_with_a0) {
  sim3d_config c;
  short_case(&c, 2);
  c.ols = 1;
  sim3d_solution s;
  ck_assert_int_eq(sim3d_solve(&params, &prior, &c, &s), 0);
  sim3d_result q, r1, r2;
  ck_assert_int_eq(sim3d_solution_noise(&s, &params, &c, &q), 0);
  c.accel_noise = 1;
  params.a0 = 1e-10;
  ck_assert_int_eq(sim3d_solution_noise(&s, &params, &c, &r1), 0);
  params.a0 = 1e-11;
  ck_assert_int_eq(sim3d_solution_noise(&s, &params, &c, &r2), 0);
  ck_assert(q.noise_relative_error < 1e-3 * r2.noise_relative_error);
  ck_assert_rel(r2.precision / r1.precision, 10.0, 0.01);
  ck_assert_rel(r1.noise_relative_error / r2.noise_relative_error, 10.0, 0.01);
  ck_assert(r1.rms_relative_error > 10.0 * r1.formal_relative_error);
  /* The quantum part is unchanged: switched on at a0 = 0 it adds nothing. */
  params.a0 = 0.0;
  ck_assert_int_eq(sim3d_solution_noise(&s, &params, &c, &r1), 0);
  ck_assert(r1.relative_error == q.relative_error);
  sim3d_solution_free(&s);
}
END_TEST

/* Realisation 0's estimate error due to the laser noise alone: the
 * estimate with it minus the estimate without (same seed, same quantum
 * draws), relative to the truth. */
static double laser_part(int nsat) {
  sim3d_config c;
  short_case(&c, nsat);
  c.ols = 1; /* the same estimator for both: the data's laser noise */
  c.realisations = 1;
  sim3d_solution s;
  ck_assert_int_eq(sim3d_solve(&params, &prior, &c, &s), 0);
  sim3d_result off, on;
  ck_assert_int_eq(sim3d_solution_noise(&s, &params, &c, &off), 0);
  c.laser_noise = 1;
  ck_assert_int_eq(sim3d_solution_noise(&s, &params, &c, &on), 0);
  sim3d_solution_free(&s);
  return fabs(on.estimate - off.estimate) / fabs(s.truth);
}

/* With TDI the laser noise contribution is at least 1e3 smaller than on
 * a two-satellite range at the same laser noise: zero for equal arms,
 * second order in 2 pi f (L23 - L12) / c for arms differing by 10 %. */
START_TEST(tdi_cancels_laser) {
  params.lpn_model = LPN_REQUIREMENT;
  double range = laser_part(2), tdi = laser_part(3);
  ck_assert(range > 0.0);
  ck_assert(tdi <= 1e-3 * range);
  params.L23 = 110e3;
  double unequal = laser_part(3);
  ck_assert(unequal <= 1e-3 * range);
}
END_TEST

/* A satellite count the weights do not know is refused, not read past
 * the three weights (issue 9: g[nsat] unchecked). */
START_TEST(colored_refuses_nsat) {
  sim3d_config c;
  short_case(&c, 2);
  c.accel_noise = 1;
  sim3d_solution s;
  ck_assert_int_eq(sim3d_solve(&params, &prior, &c, &s), 0);
  ck_assert(sim3d_colored_psd(&s, &params, &c, 1e-3, 0) > 0);
  sim3d_colored *w = sim3d_colored_alloc(s.n);
  double *buf = calloc(3 * s.n, sizeof *buf);
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_taus2);
  ck_assert_int_eq(sim3d_colored_add(&s, &params, &c, w, rng, buf, buf + s.n, buf + 2 * s.n), 0);
  for (int nsat = -1; nsat <= 40; nsat += 41) {
    c.nsat = nsat;
    ck_assert(isnan(sim3d_colored_psd(&s, &params, &c, 1e-3, 0)));
    ck_assert_int_eq(sim3d_colored_add(&s, &params, &c, w, rng, buf, buf + s.n, buf + 2 * s.n),
                     GSL_EINVAL);
  }
  c.nsat = 3; /* three satellites only with TDI */
  ck_assert(isnan(sim3d_colored_psd(&s, &params, &c, 1e-3, 0)));
  gsl_rng_free(rng);
  free(buf);
  sim3d_colored_free(w);
  sim3d_solution_free(&s);
}
END_TEST

/* One seed, one result; another seed, another. */
START_TEST(deterministic) {
  params.lpn_model = LPN_REQUIREMENT;
  sim3d_config c;
  short_case(&c, 2);
  c.accel_noise = c.laser_noise = 1;
  c.realisations = 3;
  sim3d_solution s;
  ck_assert_int_eq(sim3d_solve(&params, &prior, &c, &s), 0);
  sim3d_result a, b;
  ck_assert_int_eq(sim3d_solution_noise(&s, &params, &c, &a), 0);
  ck_assert_int_eq(sim3d_solution_noise(&s, &params, &c, &b), 0);
  ck_assert(a.estimate == b.estimate);
  ck_assert(a.relative_error == b.relative_error);
  ck_assert(a.rms_relative_error == b.rms_relative_error);
  c.seed = 2;
  ck_assert_int_eq(sim3d_solution_noise(&s, &params, &c, &b), 0);
  ck_assert(a.estimate != b.estimate);
  sim3d_solution_free(&s);
}
END_TEST

/* Generalised least squares with the accelerometer noise dominating:
 * the formal error now describes the scatter (K = 400: rms to 1/sqrt(2K)
 * = 3.5 %, 4 sigma allowed; measured 0.92 here, 0.98 to 1.02 with 4000
 * realisations and three seeds, also for TDI and for laser noise), and it
 * beats ordinary least squares on the same draws by far: the
 * accelerometer's range noise falls as 1/f^2 above fk, and GLS weights
 * the signal where the noise is low (measured rms 5.8e-9 against 3.7e-6;
 * the 1D model's SNR integral weights the same way). */
START_TEST(gls_formal_matches_scatter) {
  sim3d_config c;
  short_case(&c, 2);
  c.accel_noise = 1;
  c.realisations = 400;
  params.a0 = 1e-10;
  sim3d_solution s;
  ck_assert_int_eq(sim3d_solve(&params, &prior, &c, &s), 0);
  sim3d_result gls, ols;
  ck_assert_int_eq(sim3d_solution_noise(&s, &params, &c, &gls), 0);
  ck_assert_rel(gls.noise_relative_error, gls.formal_relative_error, 0.14);
  c.ols = 1;
  ck_assert_int_eq(sim3d_solution_noise(&s, &params, &c, &ols), 0);
  ck_assert(gls.noise_relative_error < 1e-2 * ols.noise_relative_error);
  sim3d_solution_free(&s);
}
END_TEST

/* With no coloured power (a0 = 0, no laser), GLS is OLS: the same
 * estimates and formal error to rounding (TDI: the fit's offset takes
 * the DC component that GLS drops). */
START_TEST(gls_white_is_ols) {
  sim3d_config c;
  short_case(&c, 3);
  c.accel_noise = 1;
  params.a0 = 0.0;
  params.P0 = 1e-9;
  sim3d_solution s;
  ck_assert_int_eq(sim3d_solve(&params, &prior, &c, &s), 0);
  sim3d_result gls, ols;
  ck_assert_int_eq(sim3d_solution_noise(&s, &params, &c, &gls), 0);
  c.ols = 1;
  ck_assert_int_eq(sim3d_solution_noise(&s, &params, &c, &ols), 0);
  ck_assert_rel(gls.formal_relative_error, ols.formal_relative_error, 1e-9);
  ck_assert_rel(gls.noise_relative_error, ols.noise_relative_error, 1e-9);
  sim3d_solution_free(&s);
}
END_TEST

/* The spectral derivative of a sampled periodic series is its exact
 * derivative: sin(2 pi m t / T) -> (2 pi m / T) cos(...), odd and even
 * lengths, to 1e-12 (measured 1.5e-13). */
START_TEST(spectral_derivative_exact) {
  for (size_t n = 999; n <= 1000; n++) {
    double step = 10.0, T = (double)n * step, om = 2.0 * M_PI * 7.0 / T;
    sim3d_colored *w = sim3d_colored_alloc(n);
    double *x = malloc(n * sizeof *x), err = 0;
    for (size_t j = 0; j < n; j++) x[j] = 3.0 * sin(om * step * (double)j) + 2.0;
    ck_assert_int_eq(sim3d_spectral_derivative(w, step, x), 0);
    for (size_t j = 0; j < n; j++)
      err = fmax(err, fabs(x[j] - 3.0 * om * cos(om * step * (double)j)));
    ck_assert_msg(err < 1e-12 * 3.0 * om, "n = %zu: %g", n, err);
    free(x);
    sim3d_colored_free(w);
  }
}
END_TEST

/* The range rate, derived from the range, carries the range's
 * information less its mean: its formal error equals that of the range
 * fitted with the mean dropped (GLS with no coloured power, odd length:
 * no Nyquist bin) to 1e-9 (measured 3e-15), is larger than the range's
 * OLS one, where the mean counts (measured 1.72 x on this half orbit),
 * and its Monte Carlo rms matches it (K = 400, 14 %; measured 0.96). */
START_TEST(range_rate_is_range_without_mean) {
  sim3d_config c;
  short_case(&c, 2);
  c.arc = 3000.0;
  c.step = 10.0;
  c.realisations = 400;
  params.P0 = 1e-9;
  params.a0 = 0.0;
  sim3d_result range, mean_dropped, rate;
  ck_assert_int_eq(sim3d_run(&params, &prior, &c, &range), 0);
  c.accel_noise = 1; /* at a0 = 0: GLS, the mean dropped */
  ck_assert_int_eq(sim3d_run(&params, &prior, &c, &mean_dropped), 0);
  c.accel_noise = 0;
  c.obs = SIM3D_OBS_RANGE_RATE;
  ck_assert_int_eq(sim3d_run(&params, &prior, &c, &rate), 0);
  ck_assert_uint_eq(rate.samples, 301);
  ck_assert_rel(rate.formal_relative_error, mean_dropped.formal_relative_error, 1e-9);
  ck_assert(rate.formal_relative_error > 1.2 * range.formal_relative_error);
  ck_assert_rel(rate.noise_relative_error, rate.formal_relative_error, 0.14);
  c.ols = 1;
  ck_assert_int_eq(sim3d_run(&params, &prior, &c, &rate), GSL_EINVAL);
}
END_TEST

int main(void) {
  Suite *s = suite_create("sim3d_noise");
  TCase *tc = tcase_create("noise");
  tcase_add_checked_fixture(tc, setup, teardown);
  tcase_set_timeout(tc, 60);
  tcase_add_test(tc, accel_psd);
  tcase_add_test(tc, white_psd_odd);
  tcase_add_test(tc, laser_psd);
  tcase_add_test(tc, precision_scales_with_a0);
  tcase_add_test(tc, tdi_cancels_laser);
  tcase_add_test(tc, deterministic);
  tcase_add_test(tc, colored_refuses_nsat);
  tcase_add_test(tc, gls_formal_matches_scatter);
  tcase_add_test(tc, gls_white_is_ols);
  tcase_add_test(tc, spectral_derivative_exact);
  tcase_add_test(tc, range_rate_is_range_without_mean);
  suite_add_tcase(s, tc);
  return testutil_run(s);
}
