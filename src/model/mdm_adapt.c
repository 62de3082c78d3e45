/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Why not gsl_integration_qagp: it fixes the 21-point Kronrod rule, and on
 * the MDM integrand (smooth in ln f between the signal nulls) every break
 * interval then meets 1e-8 several orders over (1e-16 reached), at 2.5 to
 * 4 times the evaluations a fixed Gauss-Legendre rule needs (issue 13).
 * The 15-point rule meets the goal on the first pass in most intervals;
 * the driver is qagp's (bisect the worst interval) without its
 * extrapolation, which an integrand without end-point singularities never
 * needs.  The rule itself is GSL's (gsl_integration_qk15). */
#include "model/mdm_adapt.h"

#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdlib.h>

typedef struct {
  double a, b, v, e;
} piece;

static void rule(const gsl_function *fn, piece *p) {
  double resabs, resasc;
  gsl_integration_qk15(fn, p->a, p->b, &p->v, &p->e, &resabs, &resasc);
}

static int worst_piece(const piece *p, int n) {
  int w = 0;
  for (int i = 1; i < n; i++)
    if (p[i].e > p[w].e) w = i;
  return w;
}

/* The first pass, interval by interval, stopping in the tail: above
 * tail_from the intervals are whole oscillations of a decaying envelope,
 * so one that adds less than tail_rel of the sum is not small by a null,
 * and the rest falls faster still.  Before that, once one adds less than
 * widen_rel of the sum (far below the goal), each piece takes twice the
 * intervals of the last: however rough the rule on many oscillations, its
 * error cannot exceed what they add, and a slowly decaying tail (TDI-alpha
 * at 10 000 km: e^-0.2 per oscillation) otherwise takes 15 evaluations
 * for each of the 35 between the two levels.  *stop: the last break point
 * used. */
static int first_pass(const gsl_function *fn, const double *u, int n,
                      const mdm_adapt_goal *g, piece *p, double *sum,
                      int *stop) {
  int m = 0, done = 0, i = 0, stride = 1;
  *sum = 0.0;
  while (i + 1 < n && !done) {
    int j = i + stride < n - 1 ? i + stride : n - 1;
    p[m] = (piece){u[i], u[j], 0.0, 0.0};
    rule(fn, &p[m]);
    *sum += p[m].v;
    int tail = u[j] > g->tail_from;
    done = g->tail_rel > 0.0 && tail && fabs(p[m].v) < g->tail_rel * fabs(*sum);
    if (tail && fabs(p[m].v) < g->widen_rel * fabs(*sum)) stride *= 2;
    m++;
    i = j;
  }
  *stop = i;
  return m;
}

static double total_err(const piece *p, int n) {
  double e = 0.0; /* summed afresh: a running sum drifts with bisections */
  for (int i = 0; i < n; i++) e += p[i].e;
  return e;
}

int mdm_adapt(const gsl_function *fn, const double *u, int n,
              const mdm_adapt_goal *goal, mdm_adapt_result *out) {
  int cap = goal->max_pieces > n ? goal->max_pieces : n;
  piece *p = malloc((size_t)cap * sizeof *p);
  if (!p) return GSL_ENOMEM;
  double sum;
  int m = first_pass(fn, u, n, goal, p, &sum, &out->stop), status = GSL_SUCCESS;
  double err = total_err(p, m);
  while (err > goal->rel_tol * fabs(sum)) {
    if (m >= cap) {
      status = GSL_EMAXITER;
      break;
    }
    int w = worst_piece(p, m);
    double mid = 0.5 * (p[w].a + p[w].b);
    if (!(mid > p[w].a && mid < p[w].b)) {
      status = GSL_EROUND;
      break;
    }
    double old_v = p[w].v;
    p[m] = (piece){mid, p[w].b, 0.0, 0.0};
    p[w].b = mid;
    rule(fn, &p[w]);
    rule(fn, &p[m]);
    sum += p[w].v + p[m].v - old_v;
    m++;
    err = total_err(p, m);
  }
  out->value = 0.0; /* summed afresh too, in order */
  for (int i = 0; i < m; i++) out->value += p[i].v;
  out->err = err;
  out->pieces = m;
  free(p);
  return status;
}
