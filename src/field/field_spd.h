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
 * R^-H).  A caller after the largest condition number of many
 * matrices passes the largest so far as known: when an upper bound of
 * a's (||a||_1 ||a^-1||_1 <= ||a||_1 max_j sqrt(b_jj) sum_i sqrt(b_ii),
 * b = a^-1) is at most known, condition is that bound and the estimate
 * is skipped (it could not be the largest, nor singular when known is
 * not); known = 0: always the estimate.  Returns 0; GSL_ESING
 * (condition set) when a is not positive definite or its reciprocal
 * condition is below FIELD_SINGULAR_RCOND. */
int field_spd_solve(int kind, size_t n, double *a, double *rhs, double *sigma,
                    double *condition, double known, double *work);

#endif
