/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Variational equations: the prior orbit and its sensitivities to the
 * estimated parameters, integrated together in one odeiv2 system.
 *
 * For a parameter p the sensitivity s = (dx/dp, dv/dp) obeys
 *   d/dt dx/dp = dv/dp,
 *   d/dt dv/dp = G(x) dx/dp + dg/dp,
 * with G the gravity gradient along the prior orbit and dg/dp the
 * coefficient's own acceleration g_k (zero for the initial states, whose
 * sensitivities start at the unit vectors).  G is the central term's
 * GM (3 x x^T / r^5 - I / r^3) plus the rest of the field's gradient
 * tensor, both analytic: the rest from sim3d_gravity_gradient (second
 * derivatives of eq:grav_pot) in the same pass as its acceleration.
 * That is one field pass per satellite and stage where forward
 * differences (step h = 10 m) took four, and exact to rounding where
 * those had a truncation of h / r = 1.4e-6 of the rest (~1e-9 of G):
 * the coefficient's partial now matches differenced propagations to
 * 2e-11 on the 3000 s test arc, where it was 7e-9
 * (tests/test_sim3d_estimate.c).  One-day formal errors moved by 1e-7 ..
 * 3e-6 (2e-5 .. 2e-4 with TDI and the states estimated), to within 1e-8
 * of those from a central-difference gradient at 200 and 2000 km (2e-6
 * with TDI); at 1 km both scatter by rounding (1e-6, 1e-2 with TDI). */
#include "sim3d/sim3d.h"
#include "sim3d_internal.h"

#include <gsl/gsl_errno.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
  const sim3d_field *f0, *unit;
  double gm, omega;
  sim3d_workspace *w;
  int nsat, ncol;            /* ncol: 1 (coefficient) or 7 (+ states)  */
  double *ref;               /* n * 6 nsat                             */
  sim3d_sensitivity *sens;
} var_ctx;

static size_t sat_dim(const var_ctx *c) { return 6 * (1 + (size_t)c->ncol); }

/* G p in the inertial frame. */
static void gradient_times(const var_ctx *c, double ct, double st,
                           const double r[3], double ge[3][3],
                           const double p[3], double out[3]) {
  double rr = sqrt(sim3d_dot3(r, r)), r3 = rr * rr * rr;
  double rp = sim3d_dot3(r, p), pe[3], qe[3], q[3];
  sim3d_to_fixed(ct, st, p, pe);
  for (int i = 0; i < 3; i++)
    qe[i] = ge[i][0] * pe[0] + ge[i][1] * pe[1] + ge[i][2] * pe[2];
  sim3d_to_inertial(ct, st, qe, q);
  for (int i = 0; i < 3; i++)
    out[i] = c->gm * (3.0 * r[i] * rp / (r3 * rr * rr) - p[i] / r3) + q[i];
}

static int rhs(double t, const double y[], double dydt[], void *vctx) {
  const var_ctx *c = vctx;
  double th = c->omega * t, ct = cos(th), st = sin(th);
  size_t dim = sat_dim(c);
  for (int k = 0; k < c->nsat; k++) {
    const double *r = y + dim * (size_t)k;
    double *dr = dydt + dim * (size_t)k;
    double xe[3], g0[3], gk[3], ge[3][3], a[3];
    sim3d_to_fixed(ct, st, r, xe);
    /* f0 has no C00: ge is the rest's gradient, the central term's is
     * added in gradient_times. */
    sim3d_gravity_gradient(c->f0, c->w, xe, g0, ge);
    sim3d_gravity(c->unit, c->w, xe, a);
    sim3d_to_inertial(ct, st, a, gk);
    sim3d_to_inertial(ct, st, g0, a);
    double rr = sqrt(sim3d_dot3(r, r)), r3 = rr * rr * rr;
    for (int j = 0; j < 3; j++) {
      dr[j] = r[3 + j];
      dr[3 + j] = -c->gm * r[j] / r3 + a[j];
    }
    for (int col = 0; col < c->ncol; col++) {
      const double *s = r + 6 * (col + 1);
      double *ds = dr + 6 * (col + 1);
      gradient_times(c, ct, st, r, ge, s, ds + 3);
      for (int j = 0; j < 3; j++) {
        ds[j] = s[3 + j];
        if (col == 0) ds[3 + j] += gk[j];
      }
    }
  }
  return GSL_SUCCESS;
}

/* Sample i into the tracks: the reference, the coefficient's column for
 * every satellite, and each state column for its own satellite only. */
static void store(size_t i, const double *y, void *vctx) {
  const var_ctx *c = vctx;
  size_t dim = sat_dim(c), ns = (size_t)c->nsat;
  for (size_t k = 0; k < ns; k++) {
    const double *r = y + dim * k;
    size_t at = (i * ns + k) * 6;
    memcpy(c->ref + at, r, 6 * sizeof *r);
    memcpy(c->sens->col[0].y + at, r + 6, 6 * sizeof *r);
    for (int j = 1; j < c->ncol; j++)
      memcpy(c->sens->col[1 + 6 * k + (size_t)(j - 1)].y + at, r + 6 * (j + 1),
             6 * sizeof *r);
  }
}

void sim3d_sensitivity_free(sim3d_sensitivity *s) {
  for (int i = 0; s->col && i < s->npar; i++) sim3d_track_free(&s->col[i]);
  free(s->col);
  s->col = NULL;
  s->npar = 0;
}

static int sensitivity_alloc(sim3d_sensitivity *s, int npar, size_t n,
                             int nsat, double step) {
  s->npar = npar;
  s->col = calloc((size_t)npar, sizeof *s->col);
  if (!s->col) return GSL_ENOMEM;
  for (int i = 0; i < npar; i++) {
    /* calloc: a state column is zero for the other satellites. */
    s->col[i] = (sim3d_track){n, nsat, step,
                              calloc(n * 6 * (size_t)nsat, sizeof(double))};
    if (!s->col[i].y) return GSL_ENOMEM;
  }
  return GSL_SUCCESS;
}

int sim3d_propagate_sensitivity(const sim3d_field *prior, const sim3d_coef *k,
                                int nsat, const double *y0, int states,
                                double arc, double step,
                                const sim3d_tolerance *tol, sim3d_track *ref,
                                sim3d_sensitivity *sens) {
  ref->y = NULL;
  ref->n = 0;
  memset(sens, 0, sizeof *sens);
  sim3d_field f0, unit;
  int status = sim3d_propagation_fields(prior, k, nsat, arc, step, &f0, &unit);
  if (status) return status;
  size_t n = sim3d_sample_count(arc, step);
  var_ctx ctx = {&f0, &unit, prior->gm, prior->omega,
                 sim3d_workspace_alloc(prior->nmax), nsat, states ? 7 : 1,
                 malloc(n * 6 * (size_t)nsat * sizeof *ref->y), sens};
  size_t dim = sat_dim(&ctx) * (size_t)nsat;
  double *y = calloc(dim, sizeof *y);
  status = ctx.w && ctx.ref && y ? GSL_SUCCESS : GSL_ENOMEM;
  if (!status)
    status = sensitivity_alloc(sens, 1 + (states ? 6 * nsat : 0), n, nsat, step);
  for (int s = 0; !status && s < nsat; s++) {
    double *r = y + sat_dim(&ctx) * (size_t)s;
    memcpy(r, y0 + 6 * s, 6 * sizeof *r);
    /* d state / d initial state = I at t = 0. */
    for (int j = 1; j < ctx.ncol; j++) r[6 * (j + 1) + (j - 1)] = 1.0;
  }
  gsl_odeiv2_system sys = {rhs, NULL, dim, &ctx};
  if (!status)
    status = sim3d_integrate_samples(&sys, y, n, step,
                                     sim3d_fixed_substeps(tol, step), tol,
                                     store, &ctx);
  free(y);
  sim3d_workspace_free(ctx.w);
  sim3d_field_free(&f0);
  sim3d_field_free(&unit);
  if (status) {
    free(ctx.ref);
    sim3d_sensitivity_free(sens);
    return status;
  }
  *ref = (sim3d_track){n, nsat, step, ctx.ref};
  return GSL_SUCCESS;
}
