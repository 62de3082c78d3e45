/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The summed field of src/sphharm (sphharm_sum_*), which --sim3d
 * propagates in, at degrees 2, 60 and 360, each degree alone with
 * coefficients of order 1 so that the highest degree is not lost under
 * the lower ones: the acceleration against central differences of the
 * potential and against the per-coefficient gradients of sphharm_gradient
 * (another path: Pbar_lm itself, the neighbours m +- 1, cos m lam by
 * direct evaluation); the tensor symmetric, traceless (Laplace), against
 * central differences of the acceleration.  Points at 1.02 R: generic,
 * on the equator, 1e-6 rad from either pole and on the pole. */
#include <gsl/gsl_cblas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdlib.h>

#include "sphharm/sphharm.h"
#include "testutil.h"

#define GM 3.986004415e14
#define RE 6378136.3

static const int degrees[] = {2, 60, 360};
enum { NDEG = sizeof degrees / sizeof *degrees, NPT = 7 };

/* Coefficients of degree l only, standard normal, S_l0 = 0. */
static sphharm_coefs degree_alone(int l, unsigned long seed) {
  size_t n = sphharm_count(l);
  double *c = calloc(n, sizeof *c), *s = calloc(n, sizeof *s);
  ck_assert(c && s);
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(r, seed);
  for (int m = 0; m <= l; m++) {
    c[sphharm_index(l, m)] = gsl_ran_ugaussian(r);
    if (m > 0) s[sphharm_index(l, m)] = gsl_ran_ugaussian(r);
  }
  gsl_rng_free(r);
  sphharm_coefs f = {l, GM, RE, c, s};
  return f;
}

static void coefs_free(sphharm_coefs *f) {
  free((double *)f->c);
  free((double *)f->s);
}

static void point(int k, double x[3]) {
  const double lat[NPT] = {0.61, 0.0, -1.1, M_PI / 2 - 1e-6,
                           -M_PI / 2 + 1e-6, M_PI / 2, -M_PI / 2};
  const double lon[NPT] = {2.3, -0.4, 5.9, 1.0, -2.0, 0.0, 0.0};
  double r = 1.02 * RE;
  x[0] = r * cos(lat[k]) * cos(lon[k]);
  x[1] = r * cos(lat[k]) * sin(lon[k]);
  x[2] = r * sin(lat[k]);
}

static double norm3(const double a[3]) { return cblas_dnrm2(3, a, 1); }

/* Five-point central differences along axis j of the n values of fn at
 * x, step h: d[i] ~ d fn_i / d x_j, truncation (l h / r)^4 / 30. */
typedef int (*eval_fn)(sphharm_sum_ws *w, const sphharm_coefs *f,
                       const double x[3], double *out);
static void difference(eval_fn fn, sphharm_sum_ws *w, const sphharm_coefs *f,
                       const double x[3], int j, double h, int n, double *d) {
  static const double step[4] = {-2, -1, 1, 2}, weight[4] = {1, -8, 8, -1};
  for (int i = 0; i < n; i++) d[i] = 0;
  for (int k = 0; k < 4; k++) {
    double y[3] = {x[0], x[1], x[2]}, v[3];
    y[j] += step[k] * h;
    ck_assert_int_eq(fn(w, f, y, v), 0);
    for (int i = 0; i < n; i++) d[i] += weight[k] * v[i] / (12 * h);
  }
}

static int potential(sphharm_sum_ws *w, const sphharm_coefs *f,
                     const double x[3], double *v) {
  return sphharm_sum_potential(w, f, x, v);
}
static int acceleration(sphharm_sum_ws *w, const sphharm_coefs *f,
                        const double x[3], double *a) {
  return sphharm_sum_acceleration(w, f, x, a);
}

/* The step of the differences: l h / r = 1e-3, truncation 3e-14; the
 * rounding of the differenced sums over h then dominates: measured at
 * most 3.5e-9 of |a| from the potential, 1.1e-9 of the tensor's norm from
 * the acceleration; allowed 1e-8. */
static double fd_step(int l) { return 1e-3 * 1.02 * RE / l; }

START_TEST(acceleration_is_potential_gradient) {
  for (int d = 0; d < NDEG; d++) {
    sphharm_coefs f = degree_alone(degrees[d], 11);
    sphharm_sum_ws w;
    ck_assert_int_eq(sphharm_sum_alloc(&w, f.nmax), 0);
    for (int k = 0; k < NPT; k++) {
      double x[3], a[3], dv;
      point(k, x);
      ck_assert_int_eq(sphharm_sum_acceleration(&w, &f, x, a), 0);
      for (int j = 0; j < 3; j++) {
        difference(potential, &w, &f, x, j, fd_step(f.nmax), 1, &dv);
        double err = fabs(a[j] - dv) / norm3(a);
        ck_assert_msg(err <= 1e-8, "degree %d point %d axis %d: %.3g of |a|",
                      degrees[d], k, j, err);
      }
    }
    sphharm_sum_free(&w);
    coefs_free(&f);
  }
}
END_TEST

/* sum_m C_lm dA/dC_lm + S_lm dA/dS_lm of sphharm_gradient: the rounding
 * of 2l + 1 terms of either path, measured at most 2.3e-13 of |a| (l =
 * 360 near a pole); allowed 1e-12. */
START_TEST(acceleration_is_sum_of_partials) {
  for (int d = 0; d < NDEG; d++) {
    int l = degrees[d];
    sphharm_coefs f = degree_alone(l, 12);
    sphharm_sum_ws w;
    sphharm_ws g;
    ck_assert_int_eq(sphharm_sum_alloc(&w, l), 0);
    ck_assert_int_eq(sphharm_alloc(&g, l), 0);
    size_t n = sphharm_count(l);
    double *gc = malloc(3 * n * sizeof *gc), *gs = malloc(3 * n * sizeof *gs);
    ck_assert(gc && gs);
    for (int k = 0; k < NPT; k++) {
      double x[3], a[3], b[3] = {0, 0, 0};
      point(k, x);
      ck_assert_int_eq(sphharm_sum_acceleration(&w, &f, x, a), 0);
      ck_assert_int_eq(sphharm_gradient(&g, GM, RE, x, l, gc, gs), 0);
      for (int m = 0; m <= l; m++) {
        size_t i = sphharm_index(l, m);
        for (int j = 0; j < 3; j++)
          b[j] += f.c[i] * gc[3 * i + j] + f.s[i] * gs[3 * i + j];
      }
      for (int j = 0; j < 3; j++) {
        double err = fabs(a[j] - b[j]) / norm3(a);
        ck_assert_msg(err <= 1e-12, "degree %d point %d axis %d: %.3g of |a|",
                      l, k, j, err);
      }
    }
    free(gc);
    free(gs);
    sphharm_free(&g);
    sphharm_sum_free(&w);
    coefs_free(&f);
  }
}
END_TEST

/* Symmetric to 1e-14 and traceless to 1e-12 of the tensor's norm
 * (measured 1.2e-16 and 4.5e-13: the trace cancels sums of 2l + 1 terms,
 * the asymmetry only the rotation to Cartesian); the acceleration that
 * of sphharm_sum_acceleration to the bit; columns against the differences of the acceleration (the
 * step of fd_step), allowed 1e-8 of the norm. */
START_TEST(hessian_symmetric_traceless_and_derivative) {
  for (int d = 0; d < NDEG; d++) {
    sphharm_coefs f = degree_alone(degrees[d], 13);
    sphharm_sum_ws w;
    ck_assert_int_eq(sphharm_sum_alloc(&w, f.nmax), 0);
    for (int k = 0; k < NPT; k++) {
      double x[3], a[3], b[3], g[3][3];
      point(k, x);
      ck_assert_int_eq(sphharm_sum_hessian(&w, &f, x, a, g), 0);
      ck_assert_int_eq(sphharm_sum_acceleration(&w, &f, x, b), 0);
      double norm = cblas_dnrm2(9, &g[0][0], 1); /* Frobenius */
      ck_assert(norm > 0);
      double tr = fabs(g[0][0] + g[1][1] + g[2][2]) / norm;
      ck_assert_msg(tr <= 1e-12, "degree %d point %d: trace %.3g", degrees[d],
                    k, tr);
      for (int i = 0; i < 3; i++) {
        ck_assert(a[i] == b[i]);
        for (int j = 0; j < i; j++)
          ck_assert_msg(fabs(g[i][j] - g[j][i]) <= 1e-14 * norm,
                        "degree %d point %d: g[%d][%d]", degrees[d], k, i, j);
      }
      for (int j = 0; j < 3; j++) {
        double da[3];
        difference(acceleration, &w, &f, x, j, fd_step(f.nmax), 3, da);
        for (int i = 0; i < 3; i++) {
          double err = fabs(g[i][j] - da[i]) / norm;
          ck_assert_msg(err <= 1e-8, "degree %d point %d g[%d][%d]: %.3g",
                        degrees[d], k, i, j, err);
        }
      }
    }
    sphharm_sum_free(&w);
    coefs_free(&f);
  }
}
END_TEST

/* The central term alone: a = -GM x / r^3, g = GM (3 x x^T / r^2 - I) / r^3. */
START_TEST(central_term) {
  double c = 1.0, s = 0.0, x[3] = {3.0e6, -4.0e6, 5.0e6}, a[3], g[3][3], v;
  sphharm_coefs f = {0, GM, RE, &c, &s};
  sphharm_sum_ws w;
  ck_assert_int_eq(sphharm_sum_alloc(&w, 0), 0);
  double r = norm3(x), r3 = r * r * r;
  ck_assert_int_eq(sphharm_sum_potential(&w, &f, x, &v), 0);
  ck_assert_rel(v, GM / r, 1e-15);
  ck_assert_int_eq(sphharm_sum_hessian(&w, &f, x, a, g), 0);
  for (int i = 0; i < 3; i++) {
    ck_assert_rel(a[i], -GM * x[i] / r3, 1e-14);
    for (int j = 0; j < 3; j++)
      ck_assert_double_eq_tol(
          g[i][j], GM / r3 * (3 * x[i] * x[j] / (r * r) - (i == j)),
          1e-14 * GM / r3);
  }
  sphharm_sum_free(&w);
}
END_TEST

/* The degree range and the geocentre are refused. */
START_TEST(refusals) {
  sphharm_sum_ws w;
  ck_assert_int_eq(sphharm_sum_alloc(&w, -1), GSL_EINVAL);
  sphharm_sum_free(&w);
  ck_assert_int_eq(sphharm_sum_alloc(&w, SPHHARM_MAX_DEGREE + 1), GSL_EINVAL);
  sphharm_sum_free(&w);
  double c = 1.0, s = 0.0, x[3] = {0, 0, 0}, a[3] = {7, 7, 7}, g[3][3], v;
  sphharm_coefs f = {0, GM, RE, &c, &s};
  ck_assert_int_eq(sphharm_sum_alloc(&w, 0), 0);
  ck_assert_int_eq(sphharm_sum_potential(&w, &f, x, &v), GSL_EDOM);
  ck_assert_int_eq(sphharm_sum_acceleration(&w, &f, x, a), GSL_EDOM);
  ck_assert_int_eq(sphharm_sum_hessian(&w, &f, x, a, g), GSL_EDOM);
  ck_assert(a[0] == 7 && a[1] == 7 && a[2] == 7);
  sphharm_sum_free(&w);
}
END_TEST

int main(void) {
  Suite *s = suite_create("sphharm_sum");
  TCase *tc = tcase_create("core");
  tcase_set_timeout(tc, 120);
  tcase_add_test(tc, acceleration_is_potential_gradient);
  tcase_add_test(tc, acceleration_is_sum_of_partials);
  tcase_add_test(tc, hessian_symmetric_traceless_and_derivative);
  tcase_add_test(tc, central_term);
  tcase_add_test(tc, refusals);
  suite_add_tcase(s, tc);
  return testutil_run(s);
}
