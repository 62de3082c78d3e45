/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Lumped coefficients (field_lumped.h).  Along the orbit with the Earth
 * frame frozen (node on x), sin(phi) = sin u sin i and cos(phi)
 * e^{i lambda} = cos u + i sin u cos i, so V_lm(u) = GM/a (R/a)^l
 * q_lm(sin phi) (cos phi e^{i lambda})^m, q_lm = Pbar_lm / cos^m phi the
 * scaled Legendre functions of sphharm.h (their column recursion, run
 * here on all sample points at once, order by order).  Two symmetries:
 * V(u + pi) = (-1)^l V(u) (only k of the parity of l occur) and V(pi -
 * u) = (-1)^m conj V(u) (the same latitude), so the Legendre functions
 * are needed at the M/4 + 1 points of u in [0, pi/2] only.  Per order,
 * FFTs of length M/2 (FFTW3) on u in [0, pi), each series twisted by
 * e^{-i p u} (p = l mod 2), give V_lmk at k = 2 k' + p; since V_lmk /
 * i^((l+m) mod 2) is real, two degrees share one complex FFT (one as the
 * real, one as the imaginary part). */
#include "field_cmplx.h"
#include "field_lumped.h"

#include <fftw3.h>
#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* The smallest even 2^a 3^b 5^c at least n (FFTW's fastest lengths;
 * even: u = pi/2 is a sample). */
static int smooth_size(int n) {
  for (n += n % 2;; n += 2) {
    int r = n;
    for (int p = 2; p <= 5; p++)
      while (r % p == 0) r /= p;
    if (r == 1) return n;
  }
}

int field_lumped_alloc(field_lumped *fl, int degree) {
  memset(fl, 0, sizeof *fl);
  int N = fl->degree = degree;
  fl->M2 = smooth_size(N + 1); /* the l + 1 terms of degree l */
  fl->npts = fl->M2 / 2 + 1;
  size_t ntri = sphharm_count(N), np = (size_t)fl->npts, M2 = (size_t)fl->M2;
  size_t npairs = (size_t)N / 2 + 1, nv = 0;
  fl->off = malloc(ntri * sizeof *fl->off);
  for (int m = 0; fl->off && m <= N; m++)
    for (int l = m; l <= N; l++, nv += (size_t)l + 1) fl->off[sphharm_index(l, m)] = nv;
  fl->v = malloc(nv * sizeof *fl->v);
  fl->a = malloc(ntri * sizeof *fl->a);
  fl->b = malloc(ntri * sizeof *fl->b);
  /* the points' arrays in one block: c, cm, cmt (complex), t, q, q1, q2 */
  fl->c = malloc(np * (3 * sizeof *fl->c + 4 * sizeof *fl->t));
  fl->tw = malloc(M2 * sizeof *fl->tw);
  fl->z = fftw_malloc(npairs * M2 * sizeof *fl->z);
  if (!fl->off || !fl->v || !fl->a || !fl->b || !fl->c || !fl->tw || !fl->z)
    return GSL_ENOMEM;
  fl->cm = fl->c + np;
  fl->cmt = fl->cm + np;
  fl->t = (double *)(void *)(fl->cmt + np);
  fl->q = fl->t + np;
  fl->q1 = fl->q + np;
  fl->q2 = fl->q1 + np;
  sphharm_recursion_coefs(N, fl->a, fl->b);
  for (size_t j = 0; j < M2; j++) fl->tw[j] = cexp(CMPLX(0.0, -M_PI * (double)j / fl->M2));
  int n = fl->M2;
  fftw_complex *d = (fftw_complex *)(void *)fl->z;
  fl->plan = fftw_plan_many_dft(1, &n, 1, d, NULL, 1, n, d, NULL, 1, n, FFTW_FORWARD,
                                FFTW_ESTIMATE);
  return fl->plan ? GSL_SUCCESS : GSL_ENOMEM;
}

/* Degree l of order m (scaled Legendre values q at the points, times f)
 * into its half of pair column col: the samples u_j and their mirrors
 * pi - u_j, x(pi - u) = (-1)^m conj x(u), twisted by e^{-i u} for odd l
 * (cmt; e^{-i (pi - u)} = -conj e^{-i u}), rotated by (-i)^((l+m) mod 2) (real
 * coefficients) and by i for the second degree of the pair: the first
 * writes the real part of the series, the second adds the imaginary. */
static inline void fill_points(const field_lumped *fl, const double *restrict q, double f,
                               int odd, int second, double mirror, double cr, double ci,
                               double *restrict d) {
  const double *restrict cm = (const double *)(const void *)(odd ? fl->cmt : fl->cm);
  int M2 = fl->M2, last = fl->npts - 1; /* u = pi/2: 2 last = M2 */
  /* the mirror's sign, the rotation of the conjugate folded in */
  double ms = ci != 0.0 ? -mirror : mirror;
  for (int j = 0; j <= last; j++) {
    double fq = f * q[j], xr = fq * cm[2 * j], xi = fq * cm[2 * j + 1];
    double zr = cr * xr - ci * xi, zi = cr * xi + ci * xr;
    /* j = 0 and M2/2 are their own mirrors */
    size_t i = 2 * (size_t)j, im = 2 * (size_t)(M2 - j);
    int own = j == 0 || j == last;
    if (second) {
      d[i] += zr;
      d[i + 1] += zi;
      if (!own) d[im] += ms * zr, d[im + 1] += -ms * zi;
    } else {
      d[i] = zr;
      d[i + 1] = zi;
      if (!own) d[im] = ms * zr, d[im + 1] = -ms * zi;
    }
  }
}

static void fill_degree(const field_lumped *fl, int l, int m, const double *q, double f,
                        double complex *col) {
  int odd = l % 2, second = (l - m) % 2;
  double mirror = (m + odd) % 2 ? -1.0 : 1.0;
  /* the rotation x -> (cr xr - ci xi, cr xi + ci xr) by quarter turns */
  int rot = ((l + m) % 2 ? 3 : 0) + second;
  double cr = rot % 2 ? 0.0 : (rot % 4 ? -1.0 : 1.0);
  double ci = rot % 2 ? (rot % 4 == 1 ? 1.0 : -1.0) : 0.0;
  double *d = (double *)(void *)col;
  if (second && odd) fill_points(fl, q, f, 1, 1, mirror, cr, ci, d);
  else if (second) fill_points(fl, q, f, 0, 1, mirror, cr, ci, d);
  else if (odd) fill_points(fl, q, f, 1, 0, mirror, cr, ci, d);
  else fill_points(fl, q, f, 0, 0, mirror, cr, ci, d);
}

/* v of degree l from its transformed pair column: the real or the
 * imaginary part at k' = (k - l mod 2) / 2 modulo M/2, over M/2. */
static void extract_degree(field_lumped *fl, int l, int m, const double complex *col) {
  double *v = fl->v + fl->off[sphharm_index(l, m)], inv = 1.0 / fl->M2;
  const double *d = (const double *)(const void *)col + (l - m) % 2;
  int p = l % 2, kp0 = (-l - p) / 2, kp1 = (l - p) / 2, i = 0;
  for (int kp = kp0; kp < 0; kp++) v[i++] = d[2 * (kp + fl->M2)] * inv;
  for (int kp = 0; kp <= kp1; kp++) v[i++] = d[2 * kp] * inv;
}

/* Order m: the recursion in l on every point (three rotating rows), the
 * columns, the FFTs. */
static void build_order(field_lumped *fl, int m, double qmm, const double *f) {
  int N = fl->degree, np = fl->npts;
  size_t M2 = (size_t)fl->M2;
  double *restrict q = fl->q, *restrict q1 = fl->q1, *restrict q2 = fl->q2;
  const double *restrict t = fl->t;
  double c1 = sqrt(2.0 * m + 3) * qmm;
  for (int j = 0; j < np; j++) {
    fl->cm[j] = m == 0 ? 1.0 : fl->cm[j] * fl->c[j];
    fl->cmt[j] = fl->cm[j] * fl->tw[j]; /* odd l's twist folded in */
  }
  for (int l = m; l <= N; l++) {
    if (l == m) {
      for (int j = 0; j < np; j++) q[j] = qmm;
    } else if (l == m + 1) {
      for (int j = 0; j < np; j++) q[j] = c1 * t[j];
    } else {
      double a = fl->a[sphharm_index(l, m)], b = fl->b[sphharm_index(l, m)];
      for (int j = 0; j < np; j++) q[j] = a * t[j] * q1[j] - b * q2[j];
    }
    fill_degree(fl, l, m, q, f[l], fl->z + (size_t)((l - m) / 2) * M2);
    double *x = q2;
    q2 = q1;
    q1 = q;
    q = x;
  }
  for (int l = m; l <= N; l += 2) {
    double complex *col = fl->z + (size_t)((l - m) / 2) * M2;
    fftw_execute_dft(fl->plan, (fftw_complex *)(void *)col, (fftw_complex *)(void *)col);
    extract_degree(fl, l, m, col);
    if (l + 1 <= N) extract_degree(fl, l + 1, m, col);
  }
}

void field_lumped_build(field_lumped *fl, const field_problem *pb) {
  double orbit[4] = {pb->semi_major, pb->inclination, pb->s.gm, pb->s.radius};
  if (fl->built && !memcmp(orbit, fl->orbit, sizeof orbit)) return;
  double ci = cos(pb->inclination), si = sin(pb->inclination);
  for (int j = 0; j < fl->npts; j++) {
    double u = M_PI * j / fl->M2;
    fl->t[j] = sin(u) * si;
    fl->c[j] = CMPLX(cos(u), sin(u) * ci);
  }
  double f[FIELD_MAX_DEGREE + 1], ratio = pb->s.radius / pb->semi_major;
  f[0] = pb->s.gm / pb->semi_major;
  for (int l = 1; l <= fl->degree; l++) f[l] = f[l - 1] * ratio;
  double qmm = 1.0; /* sphharm_scaled's sectoral seed */
  for (int m = 0; m <= fl->degree; m++) {
    if (m == 1) qmm = sqrt(3.0);
    else if (m > 1) qmm *= sqrt((2.0 * m + 1) / (2.0 * m));
    build_order(fl, m, qmm, f);
  }
  memcpy(fl->orbit, orbit, sizeof orbit);
  fl->built = 1;
}

void field_lumped_free(field_lumped *fl) {
  if (fl->plan) fftw_destroy_plan(fl->plan);
  free(fl->off);
  free(fl->v);
  free(fl->a);
  free(fl->b);
  free(fl->c);
  free(fl->tw);
  fftw_free(fl->z);
  memset(fl, 0, sizeof *fl);
}
