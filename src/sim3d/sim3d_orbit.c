/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Orbits: initial states on a circular orbit and the propagation with
 * GSL's odeiv2 (rk8pd, adaptive) in the inertial frame.  The field is
 * Earth-fixed: positions are rotated by -omega t before the gradient is
 * taken and the acceleration rotated back. */
#include "sim3d/sim3d.h"
#include "sim3d_internal.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <math.h>
#include <stdlib.h>

/* rk8pd with a local error below 1e-9 m + 1e-14 |y|: a point-mass orbit
 * keeps its energy and angular momentum to 1e-10 over a day, and 100x
 * tighter tolerances move a degree-10 orbit by < 1 mm after one
 * revolution (tests/test_sim3d_orbit.c).  epsrel 1e-14 is near the
 * rounding of 7000 km positions, so tighter would only cost steps. */
void sim3d_tolerance_default(sim3d_tolerance *t) {
  t->epsabs = 1e-9;
  t->epsrel = 1e-14;
  t->hstart = 1.0;
  t->substeps = 0;
}

void sim3d_track_free(sim3d_track *t) {
  free(t->y);
  t->y = NULL;
  t->n = 0;
}

void sim3d_initial_states(const sim3d_field *f, double height, double incl,
                          int nsat, const double sep[2], double *y0) {
  double a = f->radius + height, v = sqrt(f->gm / a);
  double ci = cos(incl), si = sin(incl), u = 0.0;
  for (int k = 0; k < nsat; k++) {
    /* A chord L subtends 2 asin(L / 2a). */
    if (k > 0) u -= 2.0 * asin(sep[k - 1] / (2.0 * a));
    double cu = cos(u), su = sin(u);
    double *y = y0 + 6 * k;
    y[0] = a * cu;
    y[1] = a * su * ci;
    y[2] = a * su * si;
    y[3] = -v * su;
    y[4] = v * cu * ci;
    y[5] = v * cu * si;
  }
}

double sim3d_max_chord(const sim3d_field *f, double height) {
  return 2.0 * (f->radius + height);
}

double sim3d_orbit_period(const sim3d_field *f, double height) {
  double a = f->radius + height;
  return 2.0 * M_PI * sqrt(a * a * a / f->gm);
}

double sim3d_integration_step(const sim3d_config *c) {
  int sub = sim3d_fixed_substeps(&c->tol, c->step);
  return sub > 0 ? c->step / sub : fmin(c->step, SIM3D_FIXED_STEP);
}

int sim3d_geometry_check(const georeport_params *p, const sim3d_field *f,
                         const sim3d_config *c) {
  double top = sim3d_max_chord(f, p->h);
  int ok = p->L12 > 0 && p->L12 <= top;
  if (c->nsat == 3) ok = ok && p->L23 > 0 && p->L23 <= top;
  ok = ok && f->radius + p->h > 0 &&
       sim3d_orbit_period(f, p->h) >= SIM3D_STEPS_PER_ORBIT * sim3d_integration_step(c);
  return ok ? GSL_SUCCESS : GSL_EDOM;
}

typedef struct {
  const sim3d_field *f;
  sim3d_workspace *w;
  int nsat;
  double *out;             /* n * 6 nsat samples                      */
} ode_ctx;

static int rhs(double t, const double y[], double dydt[], void *vctx) {
  const ode_ctx *c = vctx;
  double th = c->f->omega * t, ct = cos(th), st = sin(th);
  for (int k = 0; k < c->nsat; k++) {
    const double *p = y + 6 * k;
    double *d = dydt + 6 * k;
    double xe[3], ae[3];
    sim3d_to_fixed(ct, st, p, xe);
    sim3d_gravity(c->f, c->w, xe, ae);
    for (int j = 0; j < 3; j++) d[j] = p[3 + j];
    sim3d_to_inertial(ct, st, ae, d + 3);
  }
  return GSL_SUCCESS;
}

static void store(size_t k, const double *y, void *vctx) {
  const ode_ctx *c = vctx;
  size_t dim = 6 * (size_t)c->nsat;
  for (size_t i = 0; i < dim; i++) c->out[k * dim + i] = y[i];
}

int sim3d_propagate(const sim3d_field *f, int nsat, const double *y0,
                    double arc, double step, const sim3d_tolerance *tol,
                    sim3d_track *out) {
  out->y = NULL;
  out->n = 0;
  if (nsat < 1 || nsat > SIM3D_MAX_SAT || !(step > 0) || !(arc >= 0) ||
      arc / step > 1e8)
    return GSL_EINVAL;
  size_t n = sim3d_sample_count(arc, step), dim = 6 * (size_t)nsat;
  ode_ctx ctx = {f, sim3d_workspace_alloc(f->nmax), nsat,
                 malloc(n * dim * sizeof *out->y)};
  gsl_odeiv2_system sys = {rhs, NULL, dim, &ctx};
  int status = ctx.w && ctx.out ? GSL_SUCCESS : GSL_ENOMEM;
  double y[6 * SIM3D_MAX_SAT];
  for (size_t i = 0; i < dim; i++) y[i] = y0[i];
  if (!status)
    status = sim3d_integrate_samples(&sys, y, n, step,
                                     tol->substeps > 0 ? tol->substeps : 0,
                                     tol, store, &ctx);
  sim3d_workspace_free(ctx.w);
  if (status) {
    free(ctx.out);
    return status;
  }
  *out = (sim3d_track){n, nsat, step, ctx.out};
  return GSL_SUCCESS;
}
