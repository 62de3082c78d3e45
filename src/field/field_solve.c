/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The normal equations solved: Jacobi scaling (the partials of degree 2
 * and degree N differ by (R/r)^N and the weights by the noise shape),
 * Cholesky (LAPACKE dpotrf), the condition number (dpocon), the solution
 * (dpotrs) and the inverse's diagonal (dpotri). */
#include "field/field.h"

#include <gsl/gsl_errno.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>

static int scale(size_t n, double *a, double *d) {
  for (size_t i = 0; i < n; i++) {
    double aii = a[i + i * n];
    if (!(aii > 0.0) || !isfinite(aii)) return GSL_ESING;
    d[i] = 1.0 / sqrt(aii);
  }
  for (size_t j = 0; j < n; j++)
    for (size_t i = 0; i <= j; i++) a[i + j * n] *= d[i] * d[j];
  return GSL_SUCCESS;
}

static int factorise(size_t n, double *a, double *condition) {
  lapack_int N = (lapack_int)n;
  double anorm = LAPACKE_dlansy(LAPACK_COL_MAJOR, '1', 'U', N, a, N), rcond = 0;
  if (LAPACKE_dpotrf(LAPACK_COL_MAJOR, 'U', N, a, N) != 0) return GSL_ESING;
  if (LAPACKE_dpocon(LAPACK_COL_MAJOR, 'U', N, a, N, anorm, &rcond) != 0)
    return GSL_ESING;
  *condition = rcond > 0.0 ? 1.0 / rcond : HUGE_VAL;
  return rcond < FIELD_SINGULAR_RCOND ? GSL_ESING : GSL_SUCCESS;
}

int field_solve(size_t n, double *a, double *rhs, double *sigma,
                double *condition) {
  double *d = malloc(n * sizeof *d);
  if (!d) return GSL_ENOMEM;
  *condition = HUGE_VAL;
  lapack_int N = (lapack_int)n;
  int status = scale(n, a, d);
  if (!status) status = factorise(n, a, condition);
  if (!status && rhs) {
    for (size_t i = 0; i < n; i++) rhs[i] *= d[i];
    if (LAPACKE_dpotrs(LAPACK_COL_MAJOR, 'U', N, 1, a, N, rhs, N) != 0)
      status = GSL_ESING;
    for (size_t i = 0; i < n; i++) rhs[i] *= d[i];
  }
  if (!status && LAPACKE_dpotri(LAPACK_COL_MAJOR, 'U', N, a, N) != 0)
    status = GSL_ESING;
  for (size_t i = 0; i < n && !status; i++)
    sigma[i] = sqrt(a[i + i * n]) * d[i];
  free(d);
  return status;
}
