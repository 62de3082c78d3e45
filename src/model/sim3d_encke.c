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
 * and the rest g_r (10^-3 of g) as the directional derivative along dx by
 * a central difference of step H_DIR: plain differencing of g_r(x + dx)
 * and g_r(x) rounds at 1e-17 m s^-2, which over a day left a floor of
 * 1e-10 in the estimated coefficient (measured); the directional
 * difference rounds (H_DIR / |dx|) times lower.  Its truncation,
 * (H_DIR / r)^2 = 2e-8 of the coupling term, and the neglected dx^2 term
 * (|dx|^2 g_r / r^2 ~ 1e-20 m s^-2 for dx = 1 cm) are smooth in dc, the
 * same in the truth and the model, so they do not bias the estimate.
 * What remains is rounding: measured floor 1e-15 relative on one orbit,
 * 1e-13 .. 1e-10 on one day (depending on the separation). */
#include "georeport/sim3d.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <math.h>
#include <stdlib.h>

#define H_DIR 1000.0 /* m */

typedef struct {
  const sim3d_field *f0;     /* prior, without C00                     */
  const sim3d_field *unit;   /* the changed coefficient = 1 only       */
  double gm, omega, dc;
  sim3d_workspace *w;
  int nsat;
} dev_ctx;

static double dot3(const double *a, const double *b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* GM (a/|a|^3 - b/|b|^3) with b = a + d, the central-term difference of
 * -GM x/|x|^3, without cancellation. */
static void central_diff(double gm, const double a[3], const double d[3], double out[3]) {
  double b[3] = {a[0] + d[0], a[1] + d[1], a[2] + d[2]};
  double ra = sqrt(dot3(a, a)), rb = sqrt(dot3(b, b));
  double dr = -(2.0 * dot3(a, d) + dot3(d, d)) / (ra + rb); /* |a| - |b| */
  double ra3 = ra * ra * ra, rb3 = rb * rb * rb;
  double k = dr * (ra * ra + ra * rb + rb * rb) / (ra3 * rb3);
  for (int j = 0; j < 3; j++) out[j] = -gm * (d[j] / rb3 + a[j] * k);
}

static void to_fixed(double ct, double st, const double *x, double *xe) {
  xe[0] = ct * x[0] + st * x[1];
  xe[1] = -st * x[0] + ct * x[1];
  xe[2] = x[2];
}

static int rhs(double t, const double y[], double dydt[], void *vctx) {
  const dev_ctx *c = vctx;
  double th = c->omega * t, ct = cos(th), st = sin(th);
  for (int k = 0; k < c->nsat; k++) {
    const double *r = y + 12 * k, *d = r + 6;
    double *dr = dydt + 12 * k, *dd = dr + 6;
    double x[3] = {r[0] + d[0], r[1] + d[1], r[2] + d[2]};
    double ref_e[3], x_e[3], g_ref[3], g_unit[3], g_c[3], cdiff[3];
    to_fixed(ct, st, r, ref_e);
    to_fixed(ct, st, x, x_e);
    sim3d_gravity(c->f0, c->w, ref_e, g_ref);
    sim3d_gravity(c->unit, c->w, x_e, g_unit);
    central_diff(c->gm, r, d, cdiff);
    double dn = sqrt(dot3(d, d)), rr = sqrt(dot3(r, r)), rr3 = rr * rr * rr;
    double dir[3] = {0, 0, 0};
    if (dn > 0) {
      double de[3], xp[3], xm[3], gp[3], gm[3];
      to_fixed(ct, st, d, de);
      for (int j = 0; j < 3; j++) {
        xp[j] = ref_e[j] + H_DIR * de[j] / dn;
        xm[j] = ref_e[j] - H_DIR * de[j] / dn;
      }
      sim3d_gravity(c->f0, c->w, xp, gp);
      sim3d_gravity(c->f0, c->w, xm, gm);
      for (int j = 0; j < 3; j++) dir[j] = (gp[j] - gm[j]) * (dn / (2.0 * H_DIR));
    }
    /* Earth-fixed parts, rotated back to inertial below. */
    for (int j = 0; j < 3; j++) g_c[j] = dir[j] + c->dc * g_unit[j];
    double gin[3] = {ct * g_c[0] - st * g_c[1], st * g_c[0] + ct * g_c[1], g_c[2]};
    double gref[3] = {ct * g_ref[0] - st * g_ref[1], st * g_ref[0] + ct * g_ref[1],
                      g_ref[2]};
    for (int j = 0; j < 3; j++) {
      dr[j] = r[3 + j];
      dr[3 + j] = -c->gm * r[j] / rr3 + gref[j];
      dd[j] = d[3 + j];
      dd[3 + j] = cdiff[j] + gin[j];
    }
  }
  return GSL_SUCCESS;
}

int sim3d_propagate_deviation(const sim3d_field *prior, const sim3d_coef *k,
                              double dc, int nsat, const double *y0, double arc,
                              double step, const sim3d_tolerance *tol,
                              sim3d_track *ref, sim3d_track *dev) {
  ref->y = dev->y = NULL;
  ref->n = dev->n = 0;
  if (nsat < 1 || nsat > SIM3D_MAX_SAT || !(step > 0) || !(arc >= 0) ||
      arc / step > 1e8 || k->n > prior->nmax)
    return GSL_EINVAL;
  sim3d_field f0, unit;
  int status = sim3d_field_copy(&f0, prior, prior->nmax);
  if (status) return status;
  status = sim3d_field_init(&unit, k->n);
  if (status) {
    sim3d_field_free(&f0);
    return status;
  }
  /* The central term is handled analytically. */
  f0.c[0] = 0.0;
  unit.c[0] = 0.0;
  unit.gm = prior->gm;
  unit.radius = prior->radius;
  *sim3d_coef_slot(&unit, k) = 1.0;
  size_t n = (size_t)floor(arc / step + 1e-9) + 1, dim = 12 * (size_t)nsat;
  /* Fixed steps unless asked otherwise: the same step sequence for every
   * dc makes the integration error a smooth function of dc, so that it
   * cancels in the partial and the fit (adaptive steps left a floor of
   * 1e-10 relative in a one-day estimate). */
  int substeps = tol->substeps > 0 ? tol->substeps
                 : tol->substeps < 0 ? 0
                                     : (int)ceil(step / SIM3D_FIXED_STEP);
  dev_ctx ctx = {&f0, &unit, prior->gm, prior->omega, dc,
                 sim3d_workspace_alloc(prior->nmax), nsat};
  ref->y = malloc(n * 6 * (size_t)nsat * sizeof *ref->y);
  dev->y = malloc(n * 6 * (size_t)nsat * sizeof *dev->y);
  gsl_odeiv2_system sys = {rhs, NULL, dim, &ctx};
  gsl_odeiv2_driver *d = NULL;
  if (ctx.w && ref->y && dev->y)
    d = gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, tol->hstart,
                                      tol->epsabs, tol->epsrel);
  status = d ? GSL_SUCCESS : GSL_ENOMEM;
  double y[12 * SIM3D_MAX_SAT], t = 0.0;
  for (int s = 0; s < nsat; s++)
    for (int j = 0; j < 6; j++) {
      y[12 * s + j] = y0[6 * s + j];
      y[12 * s + 6 + j] = 0.0;
    }
  for (size_t i = 0; status == GSL_SUCCESS && i < n; i++) {
    if (i > 0 && substeps > 0)
      status = gsl_odeiv2_driver_apply_fixed_step(d, &t, step / substeps,
                                                  (unsigned long)substeps, y);
    else if (i > 0)
      status = gsl_odeiv2_driver_apply(d, &t, (double)i * step, y);
    for (int s = 0; s < nsat; s++)
      for (int j = 0; j < 6; j++) {
        ref->y[(i * (size_t)nsat + (size_t)s) * 6 + (size_t)j] = y[12 * s + j];
        dev->y[(i * (size_t)nsat + (size_t)s) * 6 + (size_t)j] = y[12 * s + 6 + j];
      }
  }
  if (d) gsl_odeiv2_driver_free(d);
  sim3d_workspace_free(ctx.w);
  sim3d_field_free(&f0);
  sim3d_field_free(&unit);
  if (status) {
    sim3d_track_free(ref);
    sim3d_track_free(dev);
    return status;
  }
  ref->n = dev->n = n;
  ref->nsat = dev->nsat = nsat;
  ref->step = dev->step = step;
  return GSL_SUCCESS;
}
