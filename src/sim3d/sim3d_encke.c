/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Encke's method: the orbit in a field that differs from the prior by
 * dc times one coefficient, integrated as the deviation from the prior
 * (reference) orbit, both in one odeiv2 system so that they share every
 * step.
 *
 * Why: a 1 % change of C55 moves the range by ~1 cm, and the quantum
 * noise is ~1e-13 m.  Absolute positions of 7000 km carry rounding of
 * ~1e-9 m per operation that accumulates to ~1e-6 m over a day, which
 * would floor the estimate at ~1e-6 relative (measured).  The deviation
 * dx is ~1e-2 m and its acceleration
 *   g0(x + dx) - g0(x) + dc g_k(x + dx)
 * is formed without cancellation: the central term by the identity
 *   b/|b|^3 - a/|a|^3 = dx/|b|^3 + a (|a|^3 - |b|^3)/(|a|^3 |b|^3),
 *   |a| - |b| = -(2 a.dx + dx.dx) / (|a| + |b|),
 * and the rest g_r (10^-3 of g) as its linear term G_r(x) dx, with the
 * gradient tensor G_r analytic (sim3d_gravity_gradient, second
 * derivatives of eq:grav_pot) from the same pass as g_r(x): plain
 * differencing of g_r(x + dx) and g_r(x) rounds at 1e-17 m s^-2, which
 * over a day left a floor of 1e-10 in the estimated coefficient
 * (measured); G_r dx has no cancellation at all.  (It replaces a
 * directional central difference of step 1 km, two more field
 * evaluations with a truncation of 2e-8 of the term.)  The neglected
 * dx^2 term, |dx|^2 |g_r| / r^2 ~ 1e-20 m s^-2 for dx = 1 cm (the
 * difference neglected it too), is smooth in dc and the initial-state
 * corrections, the same in the truth and the model, so it does not bias
 * the estimate.  What remains is rounding: measured floor 1e-16 ..
 * 1e-13 relative on half an orbit (3000 s), 1e-14 .. 1e-10 on one day
 * (2000 km .. 1 km separation). */
#include "sim3d/sim3d.h"
#include "sim3d_internal.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <math.h>
#include <stdlib.h>

typedef struct {
  const sim3d_field *f0;     /* prior, without C00                     */
  const sim3d_field *unit;   /* the changed coefficient = 1 only       */
  double gm, omega, dc;
  sim3d_workspace *w;
  int nsat;
  double *ref, *dev;         /* n * 6 nsat samples of each            */
} dev_ctx;

/* GM (a/|a|^3 - b/|b|^3) with b = a + d, the central-term difference of
 * -GM x/|x|^3, without cancellation. */
static void central_diff(double gm, const double a[3], const double d[3], double out[3]) {
  double b[3] = {a[0] + d[0], a[1] + d[1], a[2] + d[2]};
  double ra = sqrt(sim3d_dot3(a, a)), rb = sqrt(sim3d_dot3(b, b));
  double dr = -(2.0 * sim3d_dot3(a, d) + sim3d_dot3(d, d)) / (ra + rb); /* |a| - |b| */
  double ra3 = ra * ra * ra, rb3 = rb * rb * rb;
  double k = dr * (ra * ra + ra * rb + rb * rb) / (ra3 * rb3);
  for (int j = 0; j < 3; j++) out[j] = -gm * (d[j] / rb3 + a[j] * k);
}

/* Earth-fixed: g_r at the reference ref, and the deviation's part
 * G_r(ref) dx + dc g_k(x), x = ref + dx: G_r dx is the linear term of
 * g_r(x) - g_r(ref), without cancellation. */
static void rest_and_change(const dev_ctx *c, const double ref[3],
                            const double x[3], const double dx[3],
                            double g_ref[3], double g_dev[3]) {
  double gr[3][3], g_unit[3];
  sim3d_gravity_gradient(c->f0, c->w, ref, g_ref, gr);
  sim3d_gravity(c->unit, c->w, x, g_unit);
  for (int j = 0; j < 3; j++)
    g_dev[j] = sim3d_dot3(gr[j], dx) + c->dc * g_unit[j];
}

static int rhs(double t, const double y[], double dydt[], void *vctx) {
  const dev_ctx *c = vctx;
  double th = c->omega * t, ct = cos(th), st = sin(th);
  for (int k = 0; k < c->nsat; k++) {
    const double *r = y + 12 * k, *d = r + 6;
    double *dr = dydt + 12 * k, *dd = dr + 6;
    double x[3] = {r[0] + d[0], r[1] + d[1], r[2] + d[2]};
    double ref_e[3], x_e[3], de[3], g_ref[3], g_c[3], cdiff[3];
    sim3d_to_fixed(ct, st, r, ref_e);
    sim3d_to_fixed(ct, st, x, x_e);
    sim3d_to_fixed(ct, st, d, de);
    rest_and_change(c, ref_e, x_e, de, g_ref, g_c);
    central_diff(c->gm, r, d, cdiff);
    double rr = sqrt(sim3d_dot3(r, r)), rr3 = rr * rr * rr;
    double gin[3], gref[3];
    sim3d_to_inertial(ct, st, g_c, gin);
    sim3d_to_inertial(ct, st, g_ref, gref);
    for (int j = 0; j < 3; j++) {
      dr[j] = r[3 + j];
      dr[3 + j] = -c->gm * r[j] / rr3 + gref[j];
      dd[j] = d[3 + j];
      dd[3 + j] = cdiff[j] + gin[j];
    }
  }
  return GSL_SUCCESS;
}

static void store(size_t i, const double *y, void *vctx) {
  const dev_ctx *c = vctx;
  for (int s = 0; s < c->nsat; s++)
    for (int j = 0; j < 6; j++) {
      size_t at = (i * (size_t)c->nsat + (size_t)s) * 6 + (size_t)j;
      c->ref[at] = y[12 * s + j];
      c->dev[at] = y[12 * s + 6 + j];
    }
}

int sim3d_propagate_deviation(const sim3d_field *prior, const sim3d_coef *k,
                              double dc, int nsat, const double *y0,
                              const double *dy0, double arc, double step,
                              const sim3d_tolerance *tol, sim3d_track *ref,
                              sim3d_track *dev) {
  ref->y = dev->y = NULL;
  ref->n = dev->n = 0;
  sim3d_field f0, unit;
  int status = sim3d_propagation_fields(prior, k, nsat, arc, step, &f0, &unit);
  if (status) return status;
  size_t n = sim3d_sample_count(arc, step), dim = 12 * (size_t)nsat;
  dev_ctx ctx = {&f0, &unit, prior->gm, prior->omega, dc,
                 sim3d_workspace_alloc(prior->nmax), nsat,
                 malloc(n * 6 * (size_t)nsat * sizeof *ref->y),
                 malloc(n * 6 * (size_t)nsat * sizeof *dev->y)};
  gsl_odeiv2_system sys = {rhs, NULL, dim, &ctx};
  status = ctx.w && ctx.ref && ctx.dev ? GSL_SUCCESS : GSL_ENOMEM;
  double y[12 * SIM3D_MAX_SAT];
  for (int s = 0; s < nsat; s++)
    for (int j = 0; j < 6; j++) {
      y[12 * s + j] = y0[6 * s + j];
      y[12 * s + 6 + j] = dy0 ? dy0[6 * s + j] : 0.0;
    }
  if (!status)
    status = sim3d_integrate_samples(&sys, y, n, step,
                                     sim3d_fixed_substeps(tol, step), tol,
                                     store, &ctx);
  sim3d_workspace_free(ctx.w);
  sim3d_field_free(&f0);
  sim3d_field_free(&unit);
  if (status) {
    free(ctx.ref);
    free(ctx.dev);
    return status;
  }
  *ref = (sim3d_track){n, nsat, step, ctx.ref};
  *dev = (sim3d_track){n, nsat, step, ctx.dev};
  return GSL_SUCCESS;
}
