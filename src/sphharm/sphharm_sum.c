/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* One field summed: the potential eq:grav_pot, its gradient (the
 * acceleration) and its second derivatives (the gravity gradient tensor)
 * in the Earth-fixed frame, from the column recursion of sphharm.c.
 *
 * Both are taken in spherical coordinates and rotated to Cartesian.
 * With P_nm = u^m q_nm (u = cos lat, t = sin lat) every term that
 * carries 1/u in the textbook form is finite:
 *   dP_nm/dlat      = k_nm u^(m+1) q_n,m+1 - m t u^(m-1) q_nm,
 *                     k_nm = sqrt((n-m)(n+m+1) / (m == 0 ? 2 : 1)),
 *   P_nm / u        = u^(m-1) q_nm                  (m >= 1),
 * so the acceleration is regular at the poles themselves.  The first
 * line is dq_nm/dt = k_nm q_n,m+1; once more,
 *   d2P_nm/dlat2    = k2_nm u^(m+2) q_n,m+2 - (2m+1) k_nm t u^m q_n,m+1
 *                     - m u^m q_nm + m (m-1) t^2 u^(m-2) q_nm,
 *                     k2_nm = k_nm k_n,m+1 (0 for m + 2 > n),
 * regular too (m (m-1) u^(m-2) vanishes for m < 2).  The tensor's
 * longitude components carry 1/u and 1/u^2 that cancel analytically
 * between terms (sphharm_sum_hessian), so it is regular at the poles
 * as well.  Stable to degree 360 and beyond for the reason of sphharm.h;
 * cos m lam, sin m lam come from the angle-addition recurrence, not
 * 2 (nmax + 1) calls of cos and sin in the propagators' inner loop; its
 * rounding grows as m eps (4e-14 at m = 360; tests/test_sphharm_sum.c
 * checks degree 360 against sphharm_gradient, which evaluates them
 * directly).  Degree is n here, l in sphharm.h. */
#include "sphharm/sphharm.h"

#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static void fill_k(sphharm_sum_ws *w) {
  int nmax = w->nmax;
  for (int m = 0; m <= nmax; m++)
    for (int n = m; n <= nmax; n++)
      w->k[sphharm_index(n, m)] =
          sqrt((double)(n - m) * (n + m + 1) / (m == 0 ? 2.0 : 1.0));
  /* A separate k2 rather than k[n, m+1]: for m = n that index is
   * (n+1, 0), another function's factor. */
  for (int m = 0; m <= nmax; m++)
    for (int n = m; n <= nmax; n++)
      w->k2[sphharm_index(n, m)] =
          m + 2 > n ? 0.0
                    : w->k[sphharm_index(n, m)] * w->k[sphharm_index(n, m + 1)];
}

int sphharm_sum_alloc(sphharm_sum_ws *w, int nmax) {
  memset(w, 0, sizeof *w);
  if (nmax < 0 || nmax > SPHHARM_MAX_DEGREE) return GSL_EINVAL;
  /* q to degree nmax + 1: the loops read q_l,m+1 and q_l,m+2 at
   * sphharm_index(l, m + 1), (l, m + 2) for l <= nmax, <= (nmax + 1, 1),
   * where k or k2 is 0; the column makes those entries finite. */
  size_t nc = sphharm_count(nmax + 1), nn = (size_t)nmax + 3;
  w->nmax = nmax;
  w->a = calloc(nc, sizeof *w->a);
  w->b = calloc(nc, sizeof *w->b);
  w->q = calloc(nc, sizeof *w->q);
  w->k = calloc(nc, sizeof *w->k);
  w->k2 = calloc(nc, sizeof *w->k2);
  w->rn = calloc(nn, sizeof *w->rn);
  w->um = calloc(nn, sizeof *w->um);
  w->cm = calloc(nn, sizeof *w->cm);
  w->sm = calloc(nn, sizeof *w->sm);
  if (!w->a || !w->b || !w->q || !w->k || !w->k2 || !w->rn || !w->um ||
      !w->cm || !w->sm) {
    sphharm_sum_free(w);
    return GSL_ENOMEM;
  }
  sphharm_recursion_coefs(nmax + 1, w->a, w->b);
  fill_k(w);
  return GSL_SUCCESS;
}

void sphharm_sum_free(sphharm_sum_ws *w) {
  free(w->a);
  free(w->b);
  free(w->q);
  free(w->k);
  free(w->k2);
  free(w->rn);
  free(w->um);
  free(w->cm);
  free(w->sm);
  memset(w, 0, sizeof *w);
}

typedef struct {
  double r, t, u, cl, sl;
  int nmax;
} sph;

/* Spherical quantities and the per-degree/per-order tables. */
static int prepare(const sphharm_coefs *f, sphharm_sum_ws *w,
                   const double x[3], sph *out) {
  sph s;
  double rxy = hypot(x[0], x[1]);
  s.r = hypot(rxy, x[2]);
  if (!(s.r > 0.0)) return GSL_EDOM;
  s.t = x[2] / s.r;
  s.u = rxy / s.r;
  s.cl = rxy > 0 ? x[0] / rxy : 1.0;
  s.sl = rxy > 0 ? x[1] / rxy : 0.0;
  s.nmax = f->nmax < w->nmax ? f->nmax : w->nmax;
  /* One extra degree: dP/dlat reads q_n,m+1. */
  sphharm_scaled(s.nmax + 1, s.t, w->a, w->b, w->q);
  double ratio = f->radius / s.r;
  w->rn[0] = w->um[0] = w->cm[0] = 1.0;
  w->sm[0] = 0.0;
  /* To nmax + 2: d2P/dlat2 reads u^(m+2). */
  for (int k = 1; k <= s.nmax + 2; k++) {
    w->rn[k] = w->rn[k - 1] * ratio;
    w->um[k] = w->um[k - 1] * s.u;
    /* cos, sin of k lon by the angle-addition recurrence. */
    w->cm[k] = w->cm[k - 1] * s.cl - w->sm[k - 1] * s.sl;
    w->sm[k] = w->sm[k - 1] * s.cl + w->cm[k - 1] * s.sl;
  }
  *out = s;
  return GSL_SUCCESS;
}

int sphharm_sum_potential(sphharm_sum_ws *w, const sphharm_coefs *f,
                          const double x[3], double *v) {
  sph s;
  if (prepare(f, w, x, &s)) return GSL_EDOM;
  double sum = 0.0;
  for (int m = 0; m <= s.nmax; m++) {
    double part = 0.0;
    for (int n = m; n <= s.nmax; n++) {
      size_t i = sphharm_index(n, m);
      part += w->rn[n] * w->q[i] * (f->c[i] * w->cm[m] + f->s[i] * w->sm[m]);
    }
    sum += w->um[m] * part;
  }
  *v = f->gm / s.r * sum;
  return GSL_SUCCESS;
}

/* The sums over degree of order m of the acceleration (radial, two
 * latitude parts, longitude) added into the spherical components
 * sum[3], without the factor GM / r^2 (sign of the radial one: -). */
static void add_order(const sph *s, const double *um, int m,
                      const double p[4], double sum[3]) {
  sum[0] += um[m] * p[0];
  sum[1] += um[m + 1] * p[1];
  if (m > 0) {
    sum[1] -= m * s->t * um[m - 1] * p[2];
    sum[2] += m * um[m - 1] * p[3];
  }
}

/* The acceleration from the sums of add_order. */
static void acceleration(const sphharm_coefs *f, const sph *s,
                         const double sum[3], double a[3]) {
  double g = f->gm / (s->r * s->r);
  double ar = -g * sum[0], ap = g * sum[1], al = g * sum[2];
  /* r^ = (u cl, u sl, t), lat^ = (-t cl, -t sl, u), lon^ = (-sl, cl, 0). */
  a[0] = ar * s->u * s->cl - ap * s->t * s->cl - al * s->sl;
  a[1] = ar * s->u * s->sl - ap * s->t * s->sl + al * s->cl;
  a[2] = ar * s->t + ap * s->u;
}

int sphharm_sum_acceleration(sphharm_sum_ws *w, const sphharm_coefs *f,
                             const double x[3], double a[3]) {
  sph s;
  if (prepare(f, w, x, &s)) return GSL_EDOM;
  double sum[3] = {0.0, 0.0, 0.0}; /* radial, latitude, longitude */
  for (int m = 0; m <= s.nmax; m++) {
    double p[4] = {0.0, 0.0, 0.0, 0.0};
    double cm = w->cm[m], sm = w->sm[m];
    for (int n = m; n <= s.nmax; n++) {
      size_t i = sphharm_index(n, m);
      double c = f->c[i], sn = f->s[i];
      double term = c * cm + sn * sm;
      double rq = w->rn[n] * w->q[i];
      p[0] += (n + 1) * rq * term;
      p[1] += w->k[i] * w->rn[n] * w->q[sphharm_index(n, m + 1)] * term;
      p[2] += rq * term;
      p[3] += rq * (sn * cm - c * sm);
    }
    add_order(&s, w->um, m, p, sum);
  }
  acceleration(f, &s, sum, a);
  return GSL_SUCCESS;
}

/* ---- gravity gradient tensor ----------------------------------------
 * Second derivatives of eq:grav_pot.  Per term, with T = C cos m lon +
 * S sin m lon, T' = S cos m lon - C sin m lon, Y = P_nm T, rho = R / r,
 * the Hessian in the orthonormal frame (r^, lat^, lon^) is GM / r^3 sum
 * rho^n times
 *   rr:  (n+1)(n+2) Y
 *   rp: -(n+2) dY/dlat
 *   rl: -(n+2) m u^(m-1) q T'
 *   pp:  d2Y/dlat2 - (n+1) Y
 *   pl:  m [k_nm u^m q_n,m+1 - (m-1) t u^(m-2) q] T'
 *   ll: -[m (m-1) u^(m-2) + (n+1+m) u^m] q T - k_nm t u^m q_n,m+1 T
 * (the covariant Hessian V_ij - Gamma^k_ij V_k divided by the scale
 * factors 1, r, r u).  pl and ll are the textbook
 *   (V_pl + t V_l / u) / (r^2 u),  V_ll / (r^2 u^2) + V_r / r - t V_p / (r^2 u)
 * with the 1/u and 1/u^2 cancelled by hand, so that no term is singular
 * at the poles.  ll is summed on its own, not as -(rr + pp), so that
 * the trace (Laplace: 0) checks the algebra (tests/test_sphharm_sum.c). */

enum { S_R, S_P1, S_P0, S_L,   /* the acceleration's, as sphharm_sum_acceleration */
       S_RR, S_RP1, S_RP0, S_RL, S_PP2, S_PL, S_N };

/* The degree sums of order m.  The first four are formed exactly as in
 * sphharm_sum_acceleration, so that the acceleration is the same to the bit. */
static void order_sums(const sphharm_coefs *f, const sphharm_sum_ws *w,
                       const sph *s, int m, double p[S_N]) {
  double cm = w->cm[m], sm = w->sm[m];
  for (int j = 0; j < S_N; j++) p[j] = 0.0;
  for (int n = m; n <= s->nmax; n++) {
    size_t i = sphharm_index(n, m);
    double c = f->c[i], sn = f->s[i];
    double term = c * cm + sn * sm, tp = sn * cm - c * sm;
    double rq = w->rn[n] * w->q[i];
    double kq = w->k[i] * w->rn[n] * w->q[sphharm_index(n, m + 1)];
    p[S_R] += (n + 1) * rq * term;
    p[S_P1] += kq * term;
    p[S_P0] += rq * term;
    p[S_L] += rq * tp;
    p[S_RR] += (n + 1) * (n + 2) * rq * term;
    p[S_RP1] += (n + 2) * kq * term;
    p[S_RP0] += (n + 2) * rq * term;
    p[S_RL] += (n + 2) * rq * tp;
    p[S_PP2] += w->k2[i] * w->rn[n] * w->q[sphharm_index(n, m + 2)] * term;
    p[S_PL] += kq * tp;
  }
}

/* Order m's part of the spherical Hessian h (rr, rp, rl, pp, pl, ll),
 * without GM / r^3. */
static void add_order_hessian(const sph *s, const double *um, int m,
                              const double p[S_N], double h[6]) {
  double t = s->t;
  h[0] += um[m] * p[S_RR];
  h[1] -= um[m + 1] * p[S_RP1];
  h[3] += um[m + 2] * p[S_PP2] -
          um[m] * ((2 * m + 1) * t * p[S_P1] + m * p[S_P0] + p[S_R]);
  h[5] -= um[m] * (t * p[S_P1] + m * p[S_P0] + p[S_R]);
  if (m > 0) {
    h[1] += m * t * um[m - 1] * p[S_RP0];
    h[2] -= m * um[m - 1] * p[S_RL];
    h[4] += m * um[m] * p[S_PL];
  }
  if (m > 1) {
    double mm = (double)m * (m - 1);
    h[3] += mm * t * t * um[m - 2] * p[S_P0];
    h[4] -= mm * t * um[m - 2] * p[S_L];
    h[5] -= mm * um[m - 2] * p[S_P0];
  }
}

/* g = E H E^T, E's columns r^, lat^, lon^ in Earth-fixed coordinates. */
static void hessian_to_cartesian(const sph *s, double scale, const double h[6],
                                 double g[3][3]) {
  const double e[3][3] = {{s->u * s->cl, -s->t * s->cl, -s->sl},
                          {s->u * s->sl, -s->t * s->sl, s->cl},
                          {s->t, s->u, 0.0}};
  const double hs[3][3] = {{h[0], h[1], h[2]}, {h[1], h[3], h[4]},
                           {h[2], h[4], h[5]}};
  double eh[3][3];
  for (int i = 0; i < 3; i++)
    for (int b = 0; b < 3; b++)
      eh[i][b] = e[i][0] * hs[0][b] + e[i][1] * hs[1][b] + e[i][2] * hs[2][b];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      g[i][j] = scale *
                (eh[i][0] * e[j][0] + eh[i][1] * e[j][1] + eh[i][2] * e[j][2]);
}

int sphharm_sum_hessian(sphharm_sum_ws *w, const sphharm_coefs *f,
                        const double x[3], double a[3], double g[3][3]) {
  sph s;
  if (prepare(f, w, x, &s)) return GSL_EDOM;
  double sum[3] = {0.0, 0.0, 0.0}, h[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  for (int m = 0; m <= s.nmax; m++) {
    double p[S_N];
    order_sums(f, w, &s, m, p);
    add_order(&s, w->um, m, p, sum);
    add_order_hessian(&s, w->um, m, p, h);
  }
  acceleration(f, &s, sum, a);
  hessian_to_cartesian(&s, f->gm / (s.r * s.r * s.r), h, g);
  return GSL_SUCCESS;
}
