/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Spherical harmonics of the gravitational potential (geodesy
 * normalisation: fully normalised, 4 pi, no Condon-Shortley phase)
 *
 *   V = GM/r sum_l (R/r)^l sum_m Pbar_lm(sin phi) (C_lm cos m lam + S_lm sin m lam)
 *
 * and, per coefficient, the Earth-fixed Cartesian gradient of its term:
 * the partials d(acceleration)/dC_lm and d/dS_lm that a field recovery
 * needs.  Legendre functions come from the forward column recursion on
 * the scaled functions q_lm = Pbar_lm / u^m (u = cos phi), stable to
 * degree 360 and beyond (Holmes & Featherstone 2002): the u^m that
 * underflows near the poles is multiplied back in last, where an
 * underflow to 0 is the correct limit.  The latitude derivative uses the
 * neighbours m +- 1 of the same degree and the longitude term Pbar_lm/u
 * = q_lm u^(m-1), so nothing divides by u: the poles are regular points.
 * Pure functions; the workspace holds the recursion coefficients. */
#ifndef GEOREPORT_SPHHARM_H
#define GEOREPORT_SPHHARM_H
#include <stddef.h>

#define SPHHARM_MAX_DEGREE 2700 /* the recursion's tested range is 360 */

/* Index of (l, m), 0 <= m <= l, in the triangular arrays. */
static inline size_t sphharm_index(int l, int m) {
  return (size_t)l * (size_t)(l + 1) / 2 + (size_t)m;
}
/* Entries of a triangular array to degree nmax. */
static inline size_t sphharm_count(int nmax) {
  return sphharm_index(nmax + 1, 0);
}

typedef struct {
  int nmax;
  double *a, *b;      /* column recursion coefficients                 */
  double *q;          /* scaled functions q_lm                         */
  double *p;          /* Pbar_lm                                        */
  double *dp;         /* d Pbar_lm / d phi                              */
  double *pu;         /* Pbar_lm / u (m >= 1; 0 for m = 0)              */
  double *cm, *sm;    /* cos m lam, sin m lam                           */
} sphharm_ws;

/* Returns 0, GSL_EINVAL (nmax outside 0..SPHHARM_MAX_DEGREE) or
 * GSL_ENOMEM; sphharm_free is safe after either. */
int sphharm_alloc(sphharm_ws *w, int nmax);
void sphharm_free(sphharm_ws *w);

/* Pbar_lm(t), dPbar_lm/dphi, Pbar_lm/u into w->p, w->dp, w->pu for
 * t = sin phi, u = cos phi >= 0 (t^2 + u^2 = 1). */
void sphharm_legendre(sphharm_ws *w, double t, double u);

/* The potential term of every coefficient at the Earth-fixed point x:
 * vc[i] = dV/dC_lm, vs[i] = dV/dS_lm (i = sphharm_index(l, m); vs is 0
 * for m = 0).  Returns GSL_EDOM at the origin. */
int sphharm_potential(sphharm_ws *w, double gm, double radius,
                      const double x[3], double *vc, double *vs);

/* The gradient of every coefficient's term at x: gc[3 i + k] =
 * d a_k / dC_lm, gs[3 i + k] = d a_k / dS_lm, Cartesian Earth-fixed
 * components k = 0, 1, 2, for degrees lmin..nmax (entries below lmin
 * are left alone).  Returns GSL_EDOM at the origin. */
int sphharm_gradient(sphharm_ws *w, double gm, double radius,
                     const double x[3], int lmin, double *gc, double *gs);

/* The column recursion shared by every evaluation here: coefficients
 * a_lm, b_lm (l >= m + 2) of q_lm = a_lm t q_l-1,m - b_lm q_l-2,m into
 * a, b (sphharm_count(nmax) entries each), and the scaled functions q_lm
 * = Pbar_lm / u^m (t = sin phi) to degree nmax from those tables. */
void sphharm_recursion_coefs(int nmax, double *a, double *b);
void sphharm_scaled(int nmax, double t, const double *a, const double *b,
                    double *q);

/* ---- a field summed (sphharm_sum.c) ------------------------------
 * The potential, acceleration and gravity-gradient tensor of one field
 * (coefficients c, s at sphharm_index, degrees 0..nmax, C00 included),
 * summed order by order on the scaled q_lm without forming Pbar_lm; the
 * 1/u of the longitude terms cancels analytically, so the poles are
 * regular points.  The propagators' inner loop (--sim3d). */
typedef struct {
  int nmax;
  double gm, radius;
  const double *c, *s;
} sphharm_coefs;

typedef struct {
  int nmax;
  double *a, *b, *q;         /* sphharm_count(nmax + 1): q_l,m+1, +2 read */
  double *k;                 /* k_lm of dPbar/dphi                         */
  double *k2;                /* k_lm k_l,m+1 of d2Pbar/dphi2, 0 if m+2 > l */
  double *rn, *um, *cm, *sm; /* (R/r)^l, u^m, cos m lam, sin m lam:
                                nmax + 3 entries, u^(m+2) is read         */
} sphharm_sum_ws;

/* Returns 0, GSL_EINVAL (nmax outside 0..SPHHARM_MAX_DEGREE) or
 * GSL_ENOMEM; sphharm_sum_free is safe after either. */
int sphharm_sum_alloc(sphharm_sum_ws *w, int nmax);
void sphharm_sum_free(sphharm_sum_ws *w);

/* V, a = grad V, and with a the tensor g[i][j] = d a_i / d x_j at the
 * Earth-fixed point x, degrees above w->nmax ignored.  The acceleration of
 * sphharm_sum_hessian is that of sphharm_sum_acceleration to the bit.
 * Return GSL_EDOM at the origin (outputs left alone). */
int sphharm_sum_potential(sphharm_sum_ws *w, const sphharm_coefs *f,
                          const double x[3], double *v);
int sphharm_sum_acceleration(sphharm_sum_ws *w, const sphharm_coefs *f,
                             const double x[3], double a[3]);
int sphharm_sum_hessian(sphharm_sum_ws *w, const sphharm_coefs *f,
                        const double x[3], double a[3], double g[3][3]);

#endif
