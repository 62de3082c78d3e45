/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Fully normalised spherical harmonics and the gradient of each
 * coefficient's potential term (see sphharm.h for the method). */
#include "sphharm/sphharm.h"

#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

int sphharm_alloc(sphharm_ws *w, int nmax) {
  memset(w, 0, sizeof *w);
  if (nmax < 0 || nmax > SPHHARM_MAX_DEGREE) return GSL_EINVAL;
  size_t n = sphharm_count(nmax);
  w->nmax = nmax;
  w->a = malloc(n * sizeof *w->a);
  w->b = malloc(n * sizeof *w->b);
  w->q = malloc(n * sizeof *w->q);
  w->p = malloc(n * sizeof *w->p);
  w->dp = malloc(n * sizeof *w->dp);
  w->pu = malloc(n * sizeof *w->pu);
  w->cm = malloc((size_t)(nmax + 1) * sizeof *w->cm);
  w->sm = malloc((size_t)(nmax + 1) * sizeof *w->sm);
  if (!w->a || !w->b || !w->q || !w->p || !w->dp || !w->pu || !w->cm ||
      !w->sm) {
    sphharm_free(w);
    return GSL_ENOMEM;
  }
  sphharm_recursion_coefs(nmax, w->a, w->b);
  return GSL_SUCCESS;
}

void sphharm_free(sphharm_ws *w) {
  free(w->a);
  free(w->b);
  free(w->q);
  free(w->p);
  free(w->dp);
  free(w->pu);
  free(w->cm);
  free(w->sm);
  memset(w, 0, sizeof *w);
}

void sphharm_recursion_coefs(int nmax, double *a, double *b) {
  for (int m = 0; m <= nmax; m++)
    for (int l = m + 2; l <= nmax; l++) {
      double lm = (double)(l - m) * (l + m);
      a[sphharm_index(l, m)] = sqrt((2.0 * l - 1) * (2.0 * l + 1) / lm);
      b[sphharm_index(l, m)] = sqrt((2.0 * l + 1) * (l + m - 1.0) *
                                    (l - m - 1.0) / (lm * (2.0 * l - 3)));
    }
}

/* q_lm = Pbar_lm / u^m: the sectoral seed q_mm = sqrt3 prod_k
 * sqrt((2k+1)/2k) carries no power of u, so it never underflows. */
void sphharm_scaled(int nmax, double t, const double *a, const double *b,
                    double *q) {
  double qmm = 1.0;
  for (int m = 0; m <= nmax; m++) {
    if (m == 1)
      qmm = sqrt(3.0);
    else if (m > 1)
      qmm *= sqrt((2.0 * m + 1) / (2.0 * m));
    q[sphharm_index(m, m)] = qmm;
    if (m + 1 > nmax) continue;
    q[sphharm_index(m + 1, m)] = sqrt(2.0 * m + 3) * t * qmm;
    for (int l = m + 2; l <= nmax; l++) {
      size_t i = sphharm_index(l, m);
      q[i] = a[i] * t * q[sphharm_index(l - 1, m)] -
             b[i] * q[sphharm_index(l - 2, m)];
    }
  }
}

/* dPbar_lm/dphi = (sqrt((l-m)(l+m+1)) c_m+ Pbar_l,m+1 - sqrt((l+m)(l-m+1))
 * c_m- Pbar_l,m-1) / 2 from the unnormalised identity dP_lm/dphi =
 * (P_l,m+1 - (l+m)(l-m+1) P_l,m-1)/2; the normalisation's (2 - delta_m0)
 * gives c_0+ = sqrt2 (with no m-1 term) and c_1- = sqrt2. */
static double dlat(const sphharm_ws *w, int l, int m) {
  double up = m < l ? w->p[sphharm_index(l, m + 1)] : 0.0;
  if (m == 0) return sqrt(0.5 * l * (l + 1.0)) * up;
  double down = w->p[sphharm_index(l, m - 1)] * (m == 1 ? M_SQRT2 : 1.0);
  return 0.5 * (sqrt((double)(l - m) * (l + m + 1)) * up -
                sqrt((double)(l + m) * (l - m + 1)) * down);
}

void sphharm_legendre(sphharm_ws *w, double t, double u) {
  int N = w->nmax;
  sphharm_scaled(N, t, w->a, w->b, w->q);
  double um1 = 1.0; /* u^(m-1) for m >= 1 */
  for (int m = 0; m <= N; m++) {
    double um = m == 0 ? 1.0 : um1 * u;
    for (int l = m; l <= N; l++) {
      size_t i = sphharm_index(l, m);
      w->p[i] = w->q[i] * um;
      w->pu[i] = m == 0 ? 0.0 : w->q[i] * um1;
    }
    if (m > 0) um1 = um;
  }
  for (int l = 0; l <= N; l++)
    for (int m = 0; m <= l; m++) w->dp[sphharm_index(l, m)] = dlat(w, l, m);
}

/* Spherical coordinates of x and the multiple-angle table. */
typedef struct {
  double r, t, u, cl, sl;
} sph_point;

static int locate(sphharm_ws *w, const double x[3], sph_point *s) {
  double rho = hypot(x[0], x[1]);
  s->r = hypot(rho, x[2]);
  if (!(s->r > 0.0)) return GSL_EDOM;
  s->t = x[2] / s->r;
  s->u = rho / s->r;
  double lam = atan2(x[1], x[0]);
  s->cl = cos(lam);
  s->sl = sin(lam);
  /* Direct evaluation: no drift of the angle-addition recurrence over 360
   * orders. */
  for (int m = 0; m <= w->nmax; m++) {
    w->cm[m] = cos(m * lam);
    w->sm[m] = sin(m * lam);
  }
  sphharm_legendre(w, s->t, s->u);
  return GSL_SUCCESS;
}

int sphharm_potential(sphharm_ws *w, double gm, double radius,
                      const double x[3], double *vc, double *vs) {
  sph_point s;
  int status = locate(w, x, &s);
  if (status) return status;
  double f = gm / s.r, q = radius / s.r;
  for (int l = 0; l <= w->nmax; l++, f *= q)
    for (int m = 0; m <= l; m++) {
      size_t i = sphharm_index(l, m);
      vc[i] = f * w->p[i] * w->cm[m];
      vs[i] = f * w->p[i] * w->sm[m];
    }
  return GSL_SUCCESS;
}

/* a = (dV/dr) e_r + (1/r dV/dphi) e_phi + (1/(r u) dV/dlam) e_lam with
 * e_r = (u cl, u sl, t), e_phi = (-t cl, -t sl, u), e_lam = (-sl, cl, 0);
 * at a pole lam = atan2(0, 0) = 0 picks one valid frame. */
static void to_cartesian(const sph_point *s, double ar, double aphi,
                         double alam, double *g) {
  g[0] = (ar * s->u - aphi * s->t) * s->cl - alam * s->sl;
  g[1] = (ar * s->u - aphi * s->t) * s->sl + alam * s->cl;
  g[2] = ar * s->t + aphi * s->u;
}

int sphharm_gradient(sphharm_ws *w, double gm, double radius,
                     const double x[3], int lmin, double *gc, double *gs) {
  sph_point s;
  int status = locate(w, x, &s);
  if (status) return status;
  double q = radius / s.r, f = gm / (s.r * s.r) * pow(q, lmin);
  for (int l = lmin; l <= w->nmax; l++, f *= q)
    for (int m = 0; m <= l; m++) {
      size_t i = sphharm_index(l, m);
      double ar = -(l + 1.0) * f * w->p[i], aphi = f * w->dp[i];
      double alam = m * f * w->pu[i];
      to_cartesian(&s, ar * w->cm[m], aphi * w->cm[m], -alam * w->sm[m],
                   gc + 3 * i);
      to_cartesian(&s, ar * w->sm[m], aphi * w->sm[m], alam * w->cm[m],
                   gs + 3 * i);
    }
  return GSL_SUCCESS;
}
