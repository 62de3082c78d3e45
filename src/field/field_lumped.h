/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Lumped coefficients along the nominal orbit (field_quick.c): the
 * potential of every (l, m) on the orbit with the Earth frame frozen
 * (node longitude 0), V_lm(u) = sum_k V_lmk e^{i k u}, u the argument of
 * latitude.  V_lm(u) is a trigonometric polynomial of degree l in u with
 * terms k = -l, -l + 2, ..., l only, so M/2 >= N + 1 samples on u in
 * [0, pi) give every V_lmk without aliasing.  V(-u) = (-1)^(l+m)
 * conj V(u) makes V_lmk = i^((l+m) mod 2) v_lmk with v_lmk real: the
 * table holds v only, for every order, and depends on the orbit alone
 * (a, i, GM, R), so a workspace keeps it across formations. */
#ifndef GEOREPORT_FIELD_LUMPED_H
#define GEOREPORT_FIELD_LUMPED_H
#include <complex.h>
#include <stddef.h>

#include "georeport/field.h"
#include "georeport/sphharm.h"

typedef struct {
  int degree, M2;           /* samples u_j = pi j / M2, j < M2 (even) */
  int npts;                 /* M2 / 2 + 1: u in [0, pi/2]             */
  double orbit[4];          /* a, i, GM, R of the table               */
  int built;                /* the table holds orbit's v              */
  size_t *off;              /* [sphharm_index(l, m)]: (l, m)'s start  */
  double *v;                /* v_lmk at off + (k + l) / 2             */
  /* scratch of the build */
  double *a, *b, *t;        /* recursion coefficients, sin phi(u_j)   */
  double *q, *q1, *q2;      /* Pbar_lm / u^m at the npts points       */
  double complex *c, *cm;   /* cos phi e^{i lambda}, its m-th power   */
  double complex *tw;       /* e^{-i u_j}, j < M2                     */
  double complex *z;        /* pairs of degrees, M2 samples each      */
  void *plan;               /* FFTW plan of one column of z           */
} field_lumped;

/* The tables for degree (2..FIELD_MAX_DEGREE).  Returns 0 or
 * GSL_ENOMEM; field_lumped_free after either.  Plans an FFT: FFTW's
 * planner is not thread-safe. */
int field_lumped_alloc(field_lumped *fl, int degree);
/* v for pb's orbit (pb->s.degree == fl->degree); nothing to do when the
 * table already holds it.  Returns 0. */
int field_lumped_build(field_lumped *fl, const field_problem *pb);
void field_lumped_free(field_lumped *fl);

/* v_lmk, k = -l, -l + 2, ..., l, of order m and degree l. */
static inline const double *field_lumped_v(const field_lumped *fl, int l, int m) {
  return fl->v + fl->off[sphharm_index(l, m)];
}

#endif
