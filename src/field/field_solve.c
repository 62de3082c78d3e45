/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The normal equations solved (field_spd.h): Jacobi scaling (the
 * partials of degree 2 and degree N differ by (R/r)^N and the weights by
 * the noise shape), Cholesky (LAPACK dpotrf / zpotrf), the solution
 * (dpotrs), R^-1 (dtrtri / ztrtri), whose rows' squared norms are the
 * inverse's diagonal (half the work of dpotri), and from it the
 * condition number.  The LAPACKE _work calls skip LAPACKE's NaN
 * scans of the input: the scaling has checked the diagonal, and a NaN
 * elsewhere fails the factorisation or the condition. */
#include "field/field.h"
#include "field_spd.h"

#include <cblas.h>
#include <gsl/gsl_errno.h>
#include <lapack.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>

/* Element (i, j) of a, w doubles each. */
#define AT(a, i, j) ((a) + ((i) + (j) * n) * w)

static int scale(int w, size_t n, double *a, double *d) {
  for (size_t i = 0; i < n; i++) {
    double aii = *AT(a, i, i);
    if (!(aii > 0.0) || !isfinite(aii)) return GSL_ESING;
    d[i] = 1.0 / sqrt(aii);
  }
  for (size_t j = 0; j < n; j++)
    for (size_t i = 0; i <= j; i++)
      for (int c = 0; c < w; c++) AT(a, i, j)[c] *= d[i] * d[j];
  return GSL_SUCCESS;
}

/* The 1-norm of the scaled Hermitian matrix (upper triangle), |a_ij| as
 * sqrt(re^2 + im^2): after the scaling no entry exceeds 1 in magnitude,
 * so nothing overflows, and LAPACK's zlanhe takes hypot per entry (a
 * fifth of a small complex block's solve); the result differs from
 * zlanhe's in the last bits only.  work: n doubles. */
static double hermitian_norm1(size_t n, const double *a, double *work) {
  const int w = FIELD_SPD_COMPLEX;
  double best = 0.0;
  for (size_t i = 0; i < n; i++) work[i] = 0.0;
  for (size_t j = 0; j < n; j++) {
    double sum = 0.0;
    for (size_t i = 0; i < j; i++) {
      const double *x = AT(a, i, j);
      double m = sqrt(x[0] * x[0] + x[1] * x[1]);
      sum += m;
      work[i] += m;
    }
    work[j] = sum + fabs(AT(a, j, j)[0]);
  }
  for (size_t i = 0; i < n; i++) best = fmax(best, work[i]);
  return best;
}

/* Cholesky a = R^H R in place; the 1-norm of the scaled matrix into
 * *anorm first. */
static int factorise(int w, size_t n, double *a, double *work, double *anorm) {
  lapack_int N = (lapack_int)n;
  if (w == FIELD_SPD_REAL) {
    *anorm = LAPACKE_dlansy_work(LAPACK_COL_MAJOR, '1', 'U', N, a, N, work);
    return LAPACKE_dpotrf_work(LAPACK_COL_MAJOR, 'U', N, a, N) ? GSL_ESING : GSL_SUCCESS;
  }
  lapack_complex_double *z = (lapack_complex_double *)(void *)a;
  *anorm = hermitian_norm1(n, a, work);
  return LAPACKE_zpotrf_work(LAPACK_COL_MAJOR, 'U', N, z, N) ? GSL_ESING : GSL_SUCCESS;
}

/* The 1-norm condition number from R^-1 (in a): dpocon's estimate of
 * ||a^-1||_1 (Hager-Higham, LAPACK dlacn2 / zlacn2), each product a^-1
 * x = R^-1 (R^-H x) by two triangular products instead of dpocon's
 * scaled triangular solves. */
static int condition_number(int w, size_t n, const double *a, double anorm, double *work,
                            double *condition) {
  lapack_int N = (lapack_int)n, kase = 0, isave[3], *isgn = (lapack_int *)(void *)(work + 5 * n);
  double est = 0.0;
  do {
    if (w == FIELD_SPD_REAL) {
      double *v = work, *x = work + n;
      LAPACK_dlacn2(&N, v, x, isgn, &est, &kase, isave);
      if (kase) {
        cblas_dtrmv(CblasColMajor, CblasUpper, CblasTrans, CblasNonUnit, N, a, N, x, 1);
        cblas_dtrmv(CblasColMajor, CblasUpper, CblasNoTrans, CblasNonUnit, N, a, N, x, 1);
      }
    } else {
      lapack_complex_double *v = (lapack_complex_double *)(void *)work, *x = v + n;
      LAPACK_zlacn2(&N, v, x, &est, &kase, isave);
      if (kase) {
        cblas_ztrmv(CblasColMajor, CblasUpper, CblasConjTrans, CblasNonUnit, N, a, N, x, 1);
        cblas_ztrmv(CblasColMajor, CblasUpper, CblasNoTrans, CblasNonUnit, N, a, N, x, 1);
      }
    }
  } while (kase);
  double rcond = est > 0.0 && anorm > 0.0 ? 1.0 / est / anorm : 0.0;
  *condition = rcond > 0.0 ? 1.0 / rcond : HUGE_VAL;
  return rcond < FIELD_SINGULAR_RCOND ? GSL_ESING : GSL_SUCCESS;
}

/* R^-1 in place and the squared norms of its rows, column by column. */
static int inverse(int w, size_t n, double *a) {
  lapack_int N = (lapack_int)n;
  int info = w == FIELD_SPD_REAL
                 ? LAPACKE_dtrtri_work(LAPACK_COL_MAJOR, 'U', 'N', N, a, N)
                 : LAPACKE_ztrtri_work(LAPACK_COL_MAJOR, 'U', 'N', N,
                                       (lapack_complex_double *)(void *)a, N);
  return info ? GSL_ESING : GSL_SUCCESS;
}

static void row_norms(int w, size_t n, const double *a, double *s2) {
  for (size_t i = 0; i < n; i++) s2[i] = 0.0;
  for (size_t j = 0; j < n; j++)
    for (size_t i = 0; i <= j; i++)
      for (int c = 0; c < w; c++) s2[i] += AT(a, i, j)[c] * AT(a, i, j)[c];
}

/* An upper bound of ||a^-1||_1 from the diagonal s2 of a^-1 (a
 * Hermitian positive definite: |b_ij| <= sqrt(b_ii b_jj)), widened by
 * far more than the rounding of the estimate, which reads the same R^-1:
 * the estimate never exceeds it. */
static double inverse_norm_bound(size_t n, const double *s2) {
  double sum = 0.0, big = 0.0;
  for (size_t i = 0; i < n; i++) {
    double r = sqrt(s2[i]);
    sum += r;
    big = fmax(big, r);
  }
  return big * sum * (1.0 + 1e-8);
}

int field_spd_solve(int w, size_t n, double *a, double *rhs, double *sigma,
                    double *condition, double known, double *work) {
  double *d = work + 6 * n, *s2 = work + 4 * n, anorm = 0.0;
  *condition = HUGE_VAL;
  int status = scale(w, n, a, d);
  if (!status) status = factorise(w, n, a, work, &anorm);
  if (!status && rhs) {
    for (size_t i = 0; i < n; i++) rhs[i] *= d[i];
    lapack_int N = (lapack_int)n;
    if (LAPACKE_dpotrs_work(LAPACK_COL_MAJOR, 'U', N, 1, a, N, rhs, N) != 0)
      status = GSL_ESING;
    for (size_t i = 0; i < n; i++) rhs[i] *= d[i];
  }
  if (!status) status = inverse(w, n, a);
  if (!status) row_norms(w, n, a, s2);
  double bound = status ? HUGE_VAL : anorm * inverse_norm_bound(n, s2);
  if (!status && bound <= known) *condition = bound;
  else if (!status) status = condition_number(w, n, a, anorm, work, condition);
  for (size_t i = 0; i < n && !status; i++) sigma[i] = sqrt(s2[i]) * d[i];
  return status;
}

int field_solve(size_t n, double *nmat, double *rhs, double *sigma,
                double *condition) {
  double *work = malloc(field_spd_work(n) * sizeof *work);
  *condition = HUGE_VAL;
  if (!work) return GSL_ENOMEM;
  int status = field_spd_solve(FIELD_SPD_REAL, n, nmat, rhs, sigma, condition, 0.0, work);
  free(work);
  return status;
}
