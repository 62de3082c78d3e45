/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* sim3d gravity field: the Legendre functions of src/sphharm it uses
 * (orthonormality, closed forms, stability at high degree and near the
 * poles), the gradient against the potential, the gradient tensor against
 * the gradient, and the built-in field. */
#include <gsl/gsl_integration.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sim3d/sim3d.h"
#include "sphharm/sphharm.h"
#include "testutil.h"

/* Scaled functions q_nm(t) = P_nm(t) / (1 - t^2)^(m/2) to degree n. */
static void legendre_scaled(int n, double t, double *q) {
  size_t nc = sphharm_count(n);
  double *a = malloc(nc * sizeof *a), *b = malloc(nc * sizeof *b);
  ck_assert(a && b);
  sphharm_recursion_coefs(n, a, b);
  sphharm_scaled(n, t, a, b, q);
  free(a);
  free(b);
}

/* P_nm(sin lat) to degree n. */
static void legendre(int n, double lat, double *p) {
  sphharm_ws w;
  ck_assert_int_eq(sphharm_alloc(&w, n), 0);
  sphharm_legendre(&w, sin(lat), cos(lat));
  memcpy(p, w.p, sphharm_count(n) * sizeof *p);
  sphharm_free(&w);
}

enum { NQ = 6 };
/* Triangle sizes as constants (sim3d_ncoef is a function). */
#define NCOEF(n) (((n) + 1) * ((n) + 2) / 2)

typedef struct {
  int l, k, m;
} pair;

static double product(double t, void *vp) {
  const pair *p = vp;
  double q[NCOEF(NQ)];
  /* P = (1 - t^2)^(m/2) q */
  legendre_scaled(NQ, t, q);
  return pow(1.0 - t * t, p->m) * q[sim3d_index(p->l, p->m)] *
         q[sim3d_index(p->k, p->m)];
}

/* 4 pi normalisation: int_-1^1 P_lm P_km dt = 2 (2 - delta_m0) delta_lk. */
START_TEST(orthonormality) {
  gsl_integration_glfixed_table *tab = gsl_integration_glfixed_table_alloc(20);
  for (int m = 0; m <= NQ; m++)
    for (int l = m; l <= NQ; l++)
      for (int k = m; k <= NQ; k++) {
        pair p = {l, k, m};
        gsl_function fn = {product, &p};
        /* 20-point Gauss-Legendre is exact for polynomials of degree 39. */
        double v = gsl_integration_glfixed(&fn, -1.0, 1.0, tab);
        double want = l == k ? 2.0 * (m == 0 ? 1.0 : 2.0) : 0.0;
        ck_assert_msg(fabs(v - want) < 1e-10, "l %d k %d m %d: %.16g", l, k, m, v);
      }
  gsl_integration_glfixed_table_free(tab);
}
END_TEST

START_TEST(closed_forms) {
  double p[NCOEF(4)];
  const double lats[] = {-1.3, -0.4, 0.0, 0.2, 0.77, 1.5};
  for (size_t i = 0; i < sizeof lats / sizeof *lats; i++) {
    double phi = lats[i], t = sin(phi), u = cos(phi);
    legendre(4, phi, p);
    ck_assert_rel(p[sim3d_index(0, 0)], 1.0, 1e-13);
    ck_assert_rel(p[sim3d_index(1, 0)], sqrt(3.0) * t, 1e-13);
    ck_assert_rel(p[sim3d_index(1, 1)], sqrt(3.0) * u, 1e-13);
    ck_assert_rel(p[sim3d_index(2, 0)], sqrt(5.0) * (1.5 * t * t - 0.5), 1e-13);
    ck_assert_rel(p[sim3d_index(2, 1)], sqrt(15.0) * t * u, 1e-13);
    ck_assert_rel(p[sim3d_index(2, 2)], sqrt(15.0) / 2 * u * u, 1e-13);
    ck_assert_rel(p[sim3d_index(3, 0)], sqrt(7.0) * (2.5 * t * t * t - 1.5 * t), 1e-13);
    ck_assert_rel(p[sim3d_index(3, 3)], sqrt(35.0 / 8.0) * u * u * u, 1e-13);
    ck_assert_rel(p[sim3d_index(4, 0)],
                  3.0 * (35 * pow(t, 4) - 30 * t * t + 3) / 8.0, 1e-13);
  }
}
END_TEST

/* Addition theorem for the real 4 pi-normalised functions:
 * sum_m P_lm(t)^2 = 2l + 1 for every t. */
START_TEST(high_degree_and_poles) {
  enum { N = 150 };
  static double p[NCOEF(N)];
  const double half = M_PI / 2;
  const double lats[] = {half - 1e-8, -half + 1e-8, half - 1e-12, half, 1.2, 0.3, 0.0};
  for (size_t i = 0; i < sizeof lats / sizeof *lats; i++) {
    legendre(N, lats[i], p);
    for (int l = 0; l <= N; l++) {
      double sum = 0;
      for (int m = 0; m <= l; m++) {
        double v = p[sim3d_index(l, m)];
        ck_assert_msg(isfinite(v), "P(%d,%d) at %g not finite", l, m, lats[i]);
        sum += v * v;
      }
      ck_assert_rel(sum, 2.0 * l + 1, 1e-11);
    }
  }
}
END_TEST

/* The gradient against a central difference of the potential; C00 is
 * dropped so that the difference resolves the non-central part. */
START_TEST(gradient_matches_potential) {
  sim3d_field f;
  ck_assert_int_eq(sim3d_field_default(&f, 30, 7), 0);
  f.c[0] = 0.0;
  sim3d_workspace *w = sim3d_workspace_alloc(30);
  const double pts[][3] = {{4.0e6, 3.0e6, 5.1e6}, {-6.8e6, 1.0e5, -2.0e5},
                           {1e-3, 2e-3, 6.9e6}, {1.0e6, -6.5e6, 2.0e6}};
  for (size_t i = 0; i < sizeof pts / sizeof *pts; i++) {
    double a[3], h = 5.0, norm = 0;
    sim3d_gravity(&f, w, pts[i], a);
    for (int j = 0; j < 3; j++) norm += a[j] * a[j];
    norm = sqrt(norm);
    for (int j = 0; j < 3; j++) {
      double xp[3] = {pts[i][0], pts[i][1], pts[i][2]}, xm[3] = {xp[0], xp[1], xp[2]};
      xp[j] += h;
      xm[j] -= h;
      double d = (sim3d_potential(&f, w, xp) - sim3d_potential(&f, w, xm)) / (2 * h);
      ck_assert_msg(fabs(a[j] - d) <= 1e-7 * norm, "point %zu axis %d: %.15g vs %.15g",
                    i, j, a[j], d);
    }
  }
  sim3d_workspace_free(w);
  sim3d_field_free(&f);
}
END_TEST

/* ---- gravity gradient tensor ---- */

static double frobenius(double g[3][3]) {
  double s = 0;
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) s += g[i][j] * g[i][j];
  return sqrt(s);
}

/* Central difference of sim3d_gravity, step h along every axis. */
static void difference_tensor(const sim3d_field *f, sim3d_workspace *w,
                              const double x[3], double h, double d[3][3]) {
  for (int j = 0; j < 3; j++) {
    double xp[3] = {x[0], x[1], x[2]}, xm[3] = {x[0], x[1], x[2]}, ap[3], am[3];
    xp[j] += h;
    xm[j] -= h;
    sim3d_gravity(f, w, xp, ap);
    sim3d_gravity(f, w, xm, am);
    for (int i = 0; i < 3; i++) d[i][j] = (ap[i] - am[i]) / (2 * h);
  }
}

/* Low and high latitudes, 89.9 deg, 1e-6 rad from either pole and the
 * poles themselves (u = 0 exactly: longitude undefined, only regular
 * forms survive). */
enum { NPT = 9 };
static void tensor_point(int k, double x[3]) {
  const double deg = M_PI / 180, half = M_PI / 2;
  const double lat[NPT] = {0.0, 0.4 * deg, -63 * deg, 89.9 * deg, -89.9 * deg,
                           half - 1e-6, -half + 1e-6, half, -half};
  static const double lon[NPT] = {0.3, 2.0, -2.5, 1.0, -0.7, 0.9, 3.0, 0.0, 0.0};
  double r = k % 2 ? 6.9e6 : 7.4e6, u = k >= 7 ? 0.0 : cos(lat[k]);
  x[0] = r * u * cos(lon[k]);
  x[1] = r * u * sin(lon[k]);
  x[2] = r * sin(lat[k]);
}

/* Default field of degree n without C00, all degrees (J2-dominated) or
 * degree n alone (so that its orders, m = 1 and 2 near the poles among
 * them, dominate the tensor). */
static void tensor_field(sim3d_field *f, int n, int only) {
  ck_assert_int_eq(sim3d_field_default(f, n, 11), 0);
  for (int l = 0; l < (only ? n : 1); l++)
    for (int m = 0; m <= l; m++) f->c[sim3d_index(l, m)] = f->s[sim3d_index(l, m)] = 0;
}

/* Against central differences of sim3d_gravity (h = 10 m: truncation
 * (n h / r)^2 / 6 < 1e-8 at degree 60, rounding 1e-16 r / (n h) < 1e-12
 * of the tensor): 1e-6 of the tensor's norm allowed, measured 1e-9. */
START_TEST(gradient_tensor_matches_differences) {
  static const int degs[] = {2, 10, 60};
  sim3d_workspace *w = sim3d_workspace_alloc(60);
  for (size_t d = 0; d < 3; d++)
    for (int only = 0; only < 2; only++) {
      sim3d_field f;
      tensor_field(&f, degs[d], only);
      for (int k = 0; k < NPT; k++) {
        double x[3], a[3], g[3][3], fd[3][3];
        tensor_point(k, x);
        sim3d_gravity_gradient(&f, w, x, a, g);
        difference_tensor(&f, w, x, 10.0, fd);
        double norm = frobenius(g), err = 0;
        for (int i = 0; i < 3; i++)
          for (int j = 0; j < 3; j++) err = fmax(err, fabs(g[i][j] - fd[i][j]));
        ck_assert_msg(norm > 0 && err <= 1e-6 * norm,
                      "degree %d%s point %d: %g of the norm", degs[d],
                      only ? " only" : "", k, err / norm);
      }
      sim3d_field_free(&f);
    }
  sim3d_workspace_free(w);
}
END_TEST

/* The full field with C00, and degree n alone: symmetric (1e-12),
 * traceless (Laplace, 1e-10; with C00 the central term is 1e3 x the
 * rest, so degree n alone checks the rest's algebra) and the
 * acceleration that of sim3d_gravity (1e-14).  Measured: 1e-14, 2e-16
 * and bit for bit. */
START_TEST(gradient_tensor_symmetric_traceless) {
  static const int degs[] = {2, 10, 60};
  sim3d_workspace *w = sim3d_workspace_alloc(60);
  for (size_t d = 0; d < 6; d++) {
    sim3d_field f;
    if (d < 3)
      ck_assert_int_eq(sim3d_field_default(&f, degs[d], 11), 0);
    else
      tensor_field(&f, degs[d - 3], 1);
    for (int k = 0; k < NPT; k++) {
      double x[3], a[3], b[3], g[3][3];
      tensor_point(k, x);
      sim3d_gravity_gradient(&f, w, x, a, g);
      sim3d_gravity(&f, w, x, b);
      double norm = frobenius(g), an = sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
      double tr = g[0][0] + g[1][1] + g[2][2];
      ck_assert_msg(fabs(tr) <= 1e-10 * norm, "degree %d%s point %d: trace %g of the norm",
                    degs[d % 3], d < 3 ? "" : " only", k, tr / norm);
      for (int i = 0; i < 3; i++) {
        ck_assert_msg(fabs(a[i] - b[i]) <= 1e-14 * an, "degree %d point %d: a[%d]",
                      degs[d % 3], k, i);
        for (int j = 0; j < i; j++)
          ck_assert_msg(fabs(g[i][j] - g[j][i]) <= 1e-12 * norm,
                        "degree %d point %d: g[%d][%d] asymmetric", degs[d % 3], k, i, j);
      }
    }
    sim3d_field_free(&f);
  }
  sim3d_workspace_free(w);
}
END_TEST

/* C00 alone: GM (3 x x^T / r^5 - I / r^3). */
START_TEST(gradient_tensor_central_term) {
  sim3d_field f;
  ck_assert_int_eq(sim3d_field_init(&f, 4), 0);
  sim3d_workspace *w = sim3d_workspace_alloc(4);
  for (int k = 0; k < NPT; k++) {
    double x[3], a[3], g[3][3];
    tensor_point(k, x);
    sim3d_gravity_gradient(&f, w, x, a, g);
    double r2 = x[0] * x[0] + x[1] * x[1] + x[2] * x[2], r = sqrt(r2);
    double scale = SIM3D_GM / (r2 * r);
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++) {
        double want = scale * (3 * x[i] * x[j] / r2 - (i == j));
        ck_assert_msg(fabs(g[i][j] - want) <= 1e-14 * scale, "point %d g[%d][%d]", k, i, j);
      }
  }
  sim3d_workspace_free(w);
  sim3d_field_free(&f);
}
END_TEST

START_TEST(central_term_and_default_field) {
  sim3d_field f, g;
  ck_assert_int_eq(sim3d_field_init(&f, 0), 0);
  sim3d_workspace *w = sim3d_workspace_alloc(0);
  double x[3] = {3e6, -4e6, 5e6}, a[3], r = sqrt(50e12);
  sim3d_gravity(&f, w, x, a);
  for (int j = 0; j < 3; j++) ck_assert_rel(a[j], -SIM3D_GM * x[j] / (r * r * r), 1e-14);
  ck_assert_rel(sim3d_potential(&f, w, x), SIM3D_GM / r, 1e-15);
  /* The Kaula field is the same at low degree whatever nmax. */
  sim3d_field_free(&f);
  ck_assert_int_eq(sim3d_field_default(&f, 8, 3), 0);
  ck_assert_int_eq(sim3d_field_default(&g, 20, 3), 0);
  for (size_t i = 0; i < sim3d_ncoef(8); i++) {
    ck_assert(f.c[i] == g.c[i]);
    ck_assert(f.s[i] == g.s[i]);
  }
  ck_assert(f.c[sim3d_index(2, 0)] == SIM3D_C20);
  ck_assert(fabs(g.c[sim3d_index(15, 3)]) < 6 * SIM3D_KAULA / 225);
  sim3d_field_free(&f);
  sim3d_field_free(&g);
  sim3d_workspace_free(w);
}
END_TEST

START_TEST(coefficient_names) {
  sim3d_coef k;
  char buf[32];
  ck_assert_int_eq(sim3d_coef_parse("C55", &k), 0);
  ck_assert(!k.is_s && k.n == 5 && k.m == 5);
  ck_assert_int_eq(sim3d_coef_parse("S31", &k), 0);
  ck_assert(k.is_s && k.n == 3 && k.m == 1);
  ck_assert_int_eq(sim3d_coef_parse("C:12:7", &k), 0);
  sim3d_coef_format(&k, buf, sizeof buf);
  ck_assert_str_eq(buf, "C:12:7");
  const char *bad[] = {"C56", "S50", "C10", "X55", "C5", "C555", "", "C:3:", "C:999:1"};
  for (size_t i = 0; i < sizeof bad / sizeof *bad; i++)
    ck_assert_msg(sim3d_coef_parse(bad[i], &k) != 0, "%s accepted", bad[i]);
}
END_TEST

int main(void) {
  Suite *s = suite_create("sim3d_field");
  TCase *tc = tcase_create("field");
  tcase_add_test(tc, orthonormality);
  tcase_add_test(tc, closed_forms);
  tcase_add_test(tc, high_degree_and_poles);
  tcase_add_test(tc, gradient_matches_potential);
  tcase_add_test(tc, gradient_tensor_matches_differences);
  tcase_add_test(tc, gradient_tensor_symmetric_traceless);
  tcase_add_test(tc, gradient_tensor_central_term);
  tcase_add_test(tc, central_term_and_default_field);
  tcase_add_test(tc, coefficient_names);
  suite_add_tcase(s, tc);
  return testutil_run(s);
}
