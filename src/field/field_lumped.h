/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Lumped coefficients along the nominal orbit (field_quick.c): the
 * potential of every (l, m) on the orbit with the Earth frame frozen
 * (node longitude 0), V_lm(u) = sum_k V_lmk e^{i k u}, u the argument of
 * latitude.  V_lm(u) is a trigonometric polynomial of degree l in u with
 * terms of the parity of l only, so M/2 >= N + 1 samples on u in [0, pi)
 * give every V_lmk without aliasing; field_lumped.c samples the Legendre
 * functions on a quarter of the orbit by symmetry. */
#ifndef GEOREPORT_FIELD_LUMPED_H
#define GEOREPORT_FIELD_LUMPED_H
#include <complex.h>
#include <stddef.h>

#include "field/field.h"
#include "sphharm/sphharm.h"

typedef struct {
  int degree, M2;           /* samples u_j = pi j / M2, j < M2 (even) */
  int npts;                 /* M2 / 2 + 1: u in [0, pi/2]             */
  size_t ntri;              /* sphharm_count(degree)                  */
  double *p;                /* GM/a (R/a)^l Pbar_lm(sin phi(u_j)), order-
                               major: (l, m) at row sum_{m'<m} (N - m'
                               + 1) + l - m, j along the row           */
  double *lam;              /* lambda(u_j)                            */
  double complex *tw;       /* e^{-i u_j}, j < M2                     */
  double complex *em;       /* e^{i m lambda(u_j)} (scratch)          */
  int m;                    /* the order of v                         */
  double complex *v;        /* v[(l - m) M2 + k']: the sums of order m */
} field_lumped;

/* The Legendre table.  Returns 0 or GSL_ENOMEM; field_lumped_free
 * after either. */
int field_lumped_init(field_lumped *fl, const field_problem *pb);
/* The lumped sums of order m into fl->v.  Returns 0 or GSL_ENOMEM. */
int field_lumped_order(field_lumped *fl, int m);
void field_lumped_free(field_lumped *fl);

/* Where M/2 V_lmk of the current order is for |k| <= l, k of the
 * parity of l (the others are 0): at k' = (k - l mod 2) / 2 modulo M/2;
 * degree l + 2's is 2 M/2 further on. */
static inline const double complex *field_lumped_at(const field_lumped *fl, int l,
                                                    int k) {
  int kp = (k - l % 2) / 2;
  size_t j = (size_t)(((kp % fl->M2) + fl->M2) % fl->M2);
  return fl->v + (size_t)(l - fl->m) * (size_t)fl->M2 + j;
}

#endif
