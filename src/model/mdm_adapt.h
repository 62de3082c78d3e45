/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Globally adaptive Gauss-Kronrod integration from given break points,
 * with GSL's 15-point rule (mdm_adapt.c). */
#ifndef GEOREPORT_MDM_ADAPT_H
#define GEOREPORT_MDM_ADAPT_H
#include <gsl/gsl_integration.h>

typedef struct {
  double rel_tol;   /* goal: summed error bars <= rel_tol |integral|      */
  int max_pieces;   /* bisections stop here (GSL_EMAXITER)               */
  double tail_from; /* the first pass may stop above this abscissa ...    */
  double tail_rel;  /* ... once an interval adds < tail_rel of the sum
                       (0: never)                                        */
  double widen_rel; /* above tail_from, once an interval adds less than
                       this of the sum, each next piece spans twice the
                       intervals (0: never)                              */
} mdm_adapt_goal;

typedef struct {
  double value, err; /* the integral and the sum of the error bars       */
  int pieces;        /* intervals at the end                             */
  int stop;          /* u[stop]: the last break point the first pass used */
} mdm_adapt_result;

/* int fn over [u[0], u[n-1]] (or up to u[stop] in the tail), each break
 * interval first, then the interval with the largest error bar bisected
 * until the goal is met.  GSL_SUCCESS, GSL_ENOMEM, GSL_EMAXITER (pieces
 * exhausted) or GSL_EROUND (an interval too narrow to bisect); the
 * result holds the best value in every case but ENOMEM. */
int mdm_adapt(const gsl_function *fn, const double *u, int n,
              const mdm_adapt_goal *goal, mdm_adapt_result *out);

#endif
