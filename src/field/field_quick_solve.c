/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* A Hermitian block of the quick-look method: Jacobi scaling, Cholesky
 * H = R^H R (LAPACKE zpotrf), the condition number (zpocon), R^-1
 * (ztrtri); the inverse's diagonal is the squared norm of each row of
 * R^-1, since H^-1 = R^-1 R^-H (half the work of zpotri). */
#include "field_quick_solve.h"

#include <gsl/gsl_errno.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>

#include "field/field.h"

static int scale(size_t n, double complex *h, double *d) {
  for (size_t i = 0; i < n; i++) {
    double hii = creal(h[i + i * n]);
    if (!(hii > 0.0) || !isfinite(hii)) return GSL_ESING;
    d[i] = 1.0 / sqrt(hii);
  }
  for (size_t j = 0; j < n; j++)
    for (size_t i = 0; i <= j; i++) h[i + j * n] *= d[i] * d[j];
  return GSL_SUCCESS;
}

static int factorise(size_t n, double complex *h, double *condition) {
  lapack_int N = (lapack_int)n;
  double anorm = LAPACKE_zlanhe(LAPACK_COL_MAJOR, '1', 'U', N, h, N), rcond = 0;
  if (LAPACKE_zpotrf(LAPACK_COL_MAJOR, 'U', N, h, N) != 0) return GSL_ESING;
  if (LAPACKE_zpocon(LAPACK_COL_MAJOR, 'U', N, h, N, anorm, &rcond) != 0)
    return GSL_ESING;
  *condition = rcond > 0.0 ? 1.0 / rcond : HUGE_VAL;
  return rcond < FIELD_SINGULAR_RCOND ? GSL_ESING : GSL_SUCCESS;
}

int field_hermitian_solve(size_t n, double complex *h, double *sigma,
                          double *condition) {
  double *d = malloc(n * sizeof *d);
  if (!d) return GSL_ENOMEM;
  *condition = HUGE_VAL;
  lapack_int N = (lapack_int)n;
  int status = scale(n, h, d);
  if (!status) status = factorise(n, h, condition);
  if (!status && LAPACKE_ztrtri(LAPACK_COL_MAJOR, 'U', 'N', N, h, N) != 0)
    status = GSL_ESING;
  for (size_t i = 0; i < n && !status; i++) {
    double s = 0.0;
    for (size_t j = i; j < n; j++) {
      double complex x = h[i + j * n];
      s += creal(x) * creal(x) + cimag(x) * cimag(x);
    }
    sigma[i] = sqrt(s) * d[i];
  }
  free(d);
  return status;
}
