/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The one solver of normal equations (field_solve.c), real symmetric
 * (the numerical method, the quick-look method's real blocks) or complex
 * Hermitian (its complex blocks). */
#ifndef GEOREPORT_FIELD_SPD_H
#define GEOREPORT_FIELD_SPD_H
#include <stddef.h>

#define FIELD_SPD_REAL 1    /* doubles per element */
#define FIELD_SPD_COMPLEX 2

/* Doubles of work field_spd_solve needs for order n. */
static inline size_t field_spd_work(size_t n) { return 7 * n; }

/* a: n x n, column-major, upper triangle, FIELD_SPD_REAL doubles or
 * FIELD_SPD_COMPLEX (re, im) per element; destroyed.  Jacobi scaling,
 * Cholesky a = R^H R, the 1-norm condition number of the scaled matrix,
 * x = a^-1 rhs in place when rhs is given (real only), and sigma_i =
 * sqrt((a^-1)_ii), the squared norm of row i of R^-1 (a^-1 = R^-1
 * R^-H).  Returns 0; GSL_ESING (condition set) when a is not positive
 * definite or its reciprocal condition is below FIELD_SINGULAR_RCOND. */
int field_spd_solve(int kind, size_t n, double *a, double *rhs, double *sigma,
                    double *condition, double *work);

#endif
