/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The normal equations solved (field_spd.h): Jacobi scaling (the
 * partials of degree 2 and degree N differ by (R/r)^N and the weights by
 * the noise shape), Cholesky (LAPACK dpotrf / zpotrf), the condition
 * number (dpocon / zpocon), the solution (dpotrs) and R^-1 (dtrtri /
 * ztrtri), whose rows' squared norms are the inverse's diagonal (half
 * the work of dpotri).  The LAPACKE _work calls skip LAPACKE's NaN
 * scans of the input: the scaling has checked the diagonal, and a NaN
 * elsewhere fails the factorisation or the condition. */
#include "georeport/field.h"
#include "field_spd.h"

#include <gsl/gsl_errno.h>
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

static int factorise(int w, size_t n, double *a, double *work, double *condition) {
  lapack_int N = (lapack_int)n, *iwork = (lapack_int *)(void *)(work + 5 * n);
  double rcond = 0.0, anorm;
  lapack_complex_double *z = (lapack_complex_double *)(void *)a;
  lapack_complex_double *zwork = (lapack_complex_double *)(void *)work;
  if (w == FIELD_SPD_REAL) {
    anorm = LAPACKE_dlansy_work(LAPACK_COL_MAJOR, '1', 'U', N, a, N, work);
    if (LAPACKE_dpotrf_work(LAPACK_COL_MAJOR, 'U', N, a, N) != 0) return GSL_ESING;
    if (LAPACKE_dpocon_work(LAPACK_COL_MAJOR, 'U', N, a, N, anorm, &rcond, work, iwork))
      return GSL_ESING;
  } else {
    anorm = LAPACKE_zlanhe_work(LAPACK_COL_MAJOR, '1', 'U', N, z, N, work);
    if (LAPACKE_zpotrf_work(LAPACK_COL_MAJOR, 'U', N, z, N) != 0) return GSL_ESING;
    if (LAPACKE_zpocon_work(LAPACK_COL_MAJOR, 'U', N, z, N, anorm, &rcond, zwork,
                            work + 4 * n))
      return GSL_ESING;
  }
  *condition = rcond > 0.0 ? 1.0 / rcond : HUGE_VAL;
  return rcond < FIELD_SINGULAR_RCOND ? GSL_ESING : GSL_SUCCESS;
}

/* R^-1 in place and the squared norms of its rows, column by column. */
static int inverse_diagonal(int w, size_t n, double *a, double *s2) {
  lapack_int N = (lapack_int)n;
  int info = w == FIELD_SPD_REAL
                 ? LAPACKE_dtrtri_work(LAPACK_COL_MAJOR, 'U', 'N', N, a, N)
                 : LAPACKE_ztrtri_work(LAPACK_COL_MAJOR, 'U', 'N', N,
                                       (lapack_complex_double *)(void *)a, N);
  if (info != 0) return GSL_ESING;
  for (size_t i = 0; i < n; i++) s2[i] = 0.0;
  for (size_t j = 0; j < n; j++)
    for (size_t i = 0; i <= j; i++)
      for (int c = 0; c < w; c++) s2[i] += AT(a, i, j)[c] * AT(a, i, j)[c];
  return GSL_SUCCESS;
}

int field_spd_solve(int w, size_t n, double *a, double *rhs, double *sigma,
                    double *condition, double *work) {
  double *d = work + 6 * n;
  *condition = HUGE_VAL;
  int status = scale(w, n, a, d);
  if (!status) status = factorise(w, n, a, work, condition);
  if (!status && rhs) {
    for (size_t i = 0; i < n; i++) rhs[i] *= d[i];
    lapack_int N = (lapack_int)n;
    if (LAPACKE_dpotrs_work(LAPACK_COL_MAJOR, 'U', N, 1, a, N, rhs, N) != 0)
      status = GSL_ESING;
    for (size_t i = 0; i < n; i++) rhs[i] *= d[i];
  }
  if (!status) status = inverse_diagonal(w, n, a, sigma);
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
