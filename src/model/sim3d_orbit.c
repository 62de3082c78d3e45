/* Orbits: initial states on a circular orbit and the propagation with
 * GSL's odeiv2 (rk8pd, adaptive) in the inertial frame.  The field is
 * Earth-fixed: positions are rotated by -omega t before the gradient is
 * taken and the acceleration rotated back. */
#include "georeport/sim3d.h"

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

typedef struct {
  const sim3d_field *f;
  sim3d_workspace *w;
  int nsat;
} ode_ctx;

static int rhs(double t, const double y[], double dydt[], void *vctx) {
  const ode_ctx *c = vctx;
  double th = c->f->omega * t, ct = cos(th), st = sin(th);
  for (int k = 0; k < c->nsat; k++) {
    const double *p = y + 6 * k;
    double *d = dydt + 6 * k;
    double xe[3] = {ct * p[0] + st * p[1], -st * p[0] + ct * p[1], p[2]};
    double ae[3];
    sim3d_gravity(c->f, c->w, xe, ae);
    d[0] = p[3];
    d[1] = p[4];
    d[2] = p[5];
    d[3] = ct * ae[0] - st * ae[1];
    d[4] = st * ae[0] + ct * ae[1];
    d[5] = ae[2];
  }
  return GSL_SUCCESS;
}

int sim3d_propagate(const sim3d_field *f, int nsat, const double *y0,
                    double arc, double step, const sim3d_tolerance *tol,
                    sim3d_track *out) {
  out->y = NULL;
  out->n = 0;
  if (nsat < 1 || nsat > SIM3D_MAX_SAT || !(step > 0) || !(arc >= 0) ||
      arc / step > 1e8)
    return GSL_EINVAL;
  size_t n = (size_t)floor(arc / step + 1e-9) + 1, dim = 6 * (size_t)nsat;
  ode_ctx ctx = {f, sim3d_workspace_alloc(f->nmax), nsat};
  out->y = malloc(n * dim * sizeof *out->y);
  gsl_odeiv2_system sys = {rhs, NULL, dim, &ctx};
  gsl_odeiv2_driver *d =
      ctx.w && out->y ? gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd,
                                                      tol->hstart, tol->epsabs,
                                                      tol->epsrel)
                      : NULL;
  int status = d ? GSL_SUCCESS : GSL_ENOMEM;
  double y[6 * SIM3D_MAX_SAT], t = 0.0;
  for (size_t i = 0; i < dim; i++) y[i] = y0[i];
  for (size_t k = 0; status == GSL_SUCCESS && k < n; k++) {
    /* Sample times are k step exactly, not accumulated sums. */
    if (k > 0 && tol->substeps > 0)
      status = gsl_odeiv2_driver_apply_fixed_step(d, &t, step / tol->substeps,
                                                  (unsigned long)tol->substeps, y);
    else if (k > 0)
      status = gsl_odeiv2_driver_apply(d, &t, (double)k * step, y);
    for (size_t i = 0; i < dim; i++) out->y[k * dim + i] = y[i];
  }
  if (d) gsl_odeiv2_driver_free(d);
  sim3d_workspace_free(ctx.w);
  if (status) {
    free(out->y);
    out->y = NULL;
    return status;
  }
  out->n = n;
  out->nsat = nsat;
  out->step = step;
  return GSL_SUCCESS;
}
