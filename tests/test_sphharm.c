/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Spherical harmonics (issue 10): the gradient of every coefficient's
 * term against central differences of its potential, closed forms at low
 * degree, and stability at degree 360 at the poles and the equator. */
#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdlib.h>

#include "sphharm/sphharm.h"
#include "testutil.h"

#define GM 3.986004415e14
#define RE 6378136.3

/* Central differences of each coefficient's potential, step 1 m from
 * 6900 km: truncation ~ (h/r)^2 l^2 ~ 1e-11 at l = 20, rounding ~ 1e-10
 * of the gradient scale GM/r^2; tolerance 1e-7 of that scale. */
START_TEST(gradient_is_potential_derivative) {
  const int N = 20;
  sphharm_ws w;
  ck_assert_int_eq(sphharm_alloc(&w, N), 0);
  size_t n = sphharm_count(N);
  double *gc = malloc(3 * n * sizeof *gc), *gs = malloc(3 * n * sizeof *gs);
  double *vp = malloc(n * sizeof *vp), *vm = malloc(n * sizeof *vm);
  double *sp = malloc(n * sizeof *sp), *sm = malloc(n * sizeof *sm);
  const double pts[][3] = {{6.9e6, 0, 0},
                           {3.1e6, -4.2e6, 4.5e6},
                           {-1.0e5, 2.0e4, 6.95e6},
                           {2.0e6, 6.0e6, -2.5e6}};
  for (size_t k = 0; k < sizeof pts / sizeof *pts; k++) {
    ck_assert_int_eq(sphharm_gradient(&w, GM, RE, pts[k], 0, gc, gs), 0);
    double r = sqrt(pts[k][0] * pts[k][0] + pts[k][1] * pts[k][1] +
                    pts[k][2] * pts[k][2]);
    double scale = GM / (r * r), h = 1.0;
    for (int c = 0; c < 3; c++) {
      double xp[3] = {pts[k][0], pts[k][1], pts[k][2]};
      double xm[3] = {pts[k][0], pts[k][1], pts[k][2]};
      xp[c] += h;
      xm[c] -= h;
      sphharm_potential(&w, GM, RE, xp, vp, sp);
      sphharm_potential(&w, GM, RE, xm, vm, sm);
      for (size_t i = 0; i < n; i++) {
        ck_assert_double_eq_tol(gc[3 * i + c], (vp[i] - vm[i]) / (2 * h),
                                1e-7 * scale);
        ck_assert_double_eq_tol(gs[3 * i + c], (sp[i] - sm[i]) / (2 * h),
                                1e-7 * scale);
      }
    }
  }
  free(gc); free(gs); free(vp); free(vm); free(sp); free(sm);
  sphharm_free(&w);
}
END_TEST

/* C20: V = GM/r (R/r)^2 sqrt5 (3 t^2 - 1)/2, so a = GM R^2 sqrt5 / (2 r^5)
 * [ (3 - 15 z^2/r^2) x, same y, (9 - 15 z^2/r^2) z ]; C00 is -GM x/r^3;
 * C11 = sqrt3 GM/r^2 (R/r) x/r has the gradient of sqrt3 GM R x / r^3. */
START_TEST(low_degree_closed_forms) {
  sphharm_ws w;
  ck_assert_int_eq(sphharm_alloc(&w, 4), 0);
  size_t n = sphharm_count(4);
  double gc[3 * 15], gs[3 * 15];
  ck_assert_uint_eq(n, 15);
  const double x[3] = {3.3e6, -2.1e6, 5.4e6};
  double r2 = x[0] * x[0] + x[1] * x[1] + x[2] * x[2], r = sqrt(r2);
  ck_assert_int_eq(sphharm_gradient(&w, GM, RE, x, 0, gc, gs), 0);
  double z2 = x[2] * x[2] / r2, k = GM * RE * RE * sqrt(5.0) / (2 * pow(r, 5));
  const double *c20 = gc + 3 * sphharm_index(2, 0);
  ck_assert_rel(c20[0], k * (3 - 15 * z2) * x[0], 1e-13);
  ck_assert_rel(c20[1], k * (3 - 15 * z2) * x[1], 1e-13);
  ck_assert_rel(c20[2], k * (9 - 15 * z2) * x[2], 1e-13);
  for (int c = 0; c < 3; c++) {
    ck_assert_rel(gc[c], -GM * x[c] / (r2 * r), 1e-14);
    ck_assert_double_eq(gs[3 * sphharm_index(2, 0) + c], 0.0);
  }
  /* C11: sqrt3 GM R x / r^3: d/dx = sqrt3 GM R (1/r^3 - 3 x^2/r^5). */
  const double *c11 = gc + 3 * sphharm_index(1, 1);
  double s3 = sqrt(3.0) * GM * RE;
  ck_assert_rel(c11[0], s3 * (1 / (r2 * r) - 3 * x[0] * x[0] / (r2 * r2 * r)), 1e-13);
  ck_assert_rel(c11[2], s3 * (-3 * x[0] * x[2] / (r2 * r2 * r)), 1e-13);
  sphharm_free(&w);
}
END_TEST

/* Independent reference: the unscaled forward column recursion in long
 * double, whose range (1e-4951) holds u^360 for every u used here. */
static long double ref_pbar(int l, int m, long double t, long double u) {
  long double pmm = 1.0L;
  for (int k = 1; k <= m; k++)
    pmm *= u * sqrtl((2.0L * k + 1) / (2.0L * k)) * (k == 1 ? sqrtl(2.0L) : 1.0L);
  if (l == m) return pmm;
  long double p1 = sqrtl(2.0L * m + 3) * t * pmm, p0 = pmm;
  for (int n = m + 2; n <= l; n++) {
    long double nm = (long double)(n - m) * (n + m);
    long double a = sqrtl((2.0L * n - 1) * (2.0L * n + 1) / nm);
    long double b = sqrtl((2.0L * n + 1) * (n + m - 1.0L) * (n - m - 1.0L) /
                          (nm * (2.0L * n - 3)));
    long double p2 = a * t * p1 - b * p0;
    p0 = p1;
    p1 = p2;
  }
  return p1;
}

/* Degree 360: the addition theorems sum_m Pbar_lm^2 = 2l+1 and sum_m
 * (dPbar_lm/dphi)^2 + m^2 (Pbar_lm/u)^2 = (2l+1) l(l+1) (the surface
 * gradient of the addition theorem) to 1e-10, at the poles, the equator
 * and between; every value finite; Pbar_lm matches the long-double
 * recursion to 1e-10 (absolute; Pbar is of order 1). */
START_TEST(stable_at_degree_360) {
  const int N = 360;
  sphharm_ws w;
  ck_assert_int_eq(sphharm_alloc(&w, N), 0);
  const double lats[] = {90.0, -90.0, 0.0, 89.999, 45.0, -30.0, 1e-3, 88.0};
  for (size_t k = 0; k < sizeof lats / sizeof *lats; k++) {
    double phi = lats[k] * M_PI / 180;
    double t = sin(phi), u = fabs(lats[k]) == 90.0 ? 0.0 : cos(phi);
    sphharm_legendre(&w, t, u);
    for (int l = 0; l <= N; l++) {
      double s0 = 0.0, s1 = 0.0;
      for (int m = 0; m <= l; m++) {
        size_t i = sphharm_index(l, m);
        ck_assert(isfinite(w.p[i]) && isfinite(w.dp[i]) && isfinite(w.pu[i]));
        s0 += w.p[i] * w.p[i];
        s1 += w.dp[i] * w.dp[i] + (double)m * m * w.pu[i] * w.pu[i];
      }
      ck_assert_rel(s0, 2.0 * l + 1, 1e-10);
      if (l > 0) ck_assert_rel(s1, (2.0 * l + 1) * l * (l + 1.0), 1e-10);
    }
    const int ms[] = {0, 1, 2, 90, 180, 359, 360};
    for (size_t j = 0; j < sizeof ms / sizeof *ms; j++)
      for (int l = ms[j]; l <= N; l += 37) {
        double ref = (double)ref_pbar(l, ms[j], t, u);
        ck_assert_double_eq_tol(w.p[sphharm_index(l, ms[j])], ref, 1e-10);
      }
  }
  /* At the north pole Pbar_l0 = sqrt(2l+1) and every m > 0 vanishes. */
  sphharm_legendre(&w, 1.0, 0.0);
  ck_assert_rel(w.p[sphharm_index(360, 0)], sqrt(721.0), 1e-12);
  ck_assert_double_eq(w.p[sphharm_index(360, 1)], 0.0);
  sphharm_free(&w);
}
END_TEST

START_TEST(refuses_bad_input) {
  sphharm_ws w;
  ck_assert_int_eq(sphharm_alloc(&w, -1), GSL_EINVAL);
  sphharm_free(&w);
  ck_assert_int_eq(sphharm_alloc(&w, 2), 0);
  double g[3 * 6], s[3 * 6], o[3] = {0, 0, 0};
  ck_assert_int_eq(sphharm_gradient(&w, GM, RE, o, 0, g, s), GSL_EDOM);
  sphharm_free(&w);
}
END_TEST

int main(void) {
  Suite *s = suite_create("sphharm");
  TCase *tc = tcase_create("core");
  tcase_set_timeout(tc, 60);
  tcase_add_test(tc, gradient_is_potential_derivative);
  tcase_add_test(tc, low_degree_closed_forms);
  tcase_add_test(tc, stable_at_degree_360);
  tcase_add_test(tc, refuses_bad_input);
  suite_add_tcase(s, tc);
  return testutil_run(s);
}
