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

/* Cholesky a = R^H R in place; the 1-norm of the scaled matrix into
 * *anorm first. */
static int factorise(int w, size_t n, double *a, double *work, double *anorm) {
  lapack_int N = (lapack_int)n;
  if (w == FIELD_SPD_REAL) {
    *anorm = LAPACKE_dlansy_work(LAPACK_COL_MAJOR, '1', 'U', N, a, N, work);
    return LAPACKE_dpotrf_work(LAPACK_COL_MAJOR, 'U', N, a, N) ? GSL_ESING : GSL_SUCCESS;
  }
  lapack_complex_double *z = (lapack_complex_double *)(void *)a;
  *anorm = LAPACKE_zlanhe_work(LAPACK_COL_MAJOR, '1', 'U', N, z, N, work);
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

int field_spd_solve(int w, size_t n, double *a, double *rhs, double *sigma,
                    double *condition, double *work) {
  double *d = work + 6 * n, anorm = 0.0;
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
  if (!status) status = condition_number(w, n, a, anorm, work, condition);
  if (!status) row_norms(w, n, a, sigma);
  for (size_t i = 0; i < n && !status; i++) sigma[i] = sqrt(sigma[i]) * d[i];
  return status;
}

int field_solve(size_t n, double *nmat, double *rhs, double *sigma,
                double *condition) {
  double *work = malloc(field_spd_work(n) * sizeof *work);
  *condition = HUGE_VAL;
  if (!work) return GSL_ENOMEM;
  int status = field_spd_solve(FIELD_SPD_REAL, n, nmat, rhs, sigma, condition, work);
  free(work);
  return status;
}
