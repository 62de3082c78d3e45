/* Potential eq:grav_pot and its gradient in the Earth-fixed frame.
 *
 * The gradient is taken in spherical coordinates and rotated to
 * Cartesian.  With P_nm = u^m q_nm (u = cos lat, t = sin lat) every term
 * that carries 1/u in the textbook form is finite:
 *   dP_nm/dlat      = k_nm u^(m+1) q_n,m+1 - m t u^(m-1) q_nm,
 *                     k_nm = sqrt((n-m)(n+m+1) / (m == 0 ? 2 : 1)),
 *   P_nm / u        = u^(m-1) q_nm                  (m >= 1),
 * so the acceleration is regular at the poles themselves. */
#include "georeport/sim3d.h"
#include "sim3d_internal.h"

#include <math.h>
#include <stdlib.h>

sim3d_workspace *sim3d_workspace_alloc(int nmax) {
  if (nmax < 0 || nmax > SIM3D_MAX_DEGREE) return NULL;
  sim3d_workspace *w = calloc(1, sizeof *w);
  if (!w) return NULL;
  size_t nc = sim3d_ncoef(nmax + 1), nn = (size_t)nmax + 2;
  w->nmax = nmax;
  w->a = calloc(nc, sizeof *w->a);
  w->b = calloc(nc, sizeof *w->b);
  w->q = calloc(nc, sizeof *w->q);
  w->k = calloc(nc, sizeof *w->k);
  w->rn = calloc(nn, sizeof *w->rn);
  w->um = calloc(nn, sizeof *w->um);
  w->cm = calloc(nn, sizeof *w->cm);
  w->sm = calloc(nn, sizeof *w->sm);
  if (!w->a || !w->b || !w->q || !w->k || !w->rn || !w->um || !w->cm || !w->sm) {
    sim3d_workspace_free(w);
    return NULL;
  }
  sim3d_recursion_coefs(nmax + 1, w->a, w->b);
  for (int m = 0; m <= nmax; m++)
    for (int n = m; n <= nmax; n++)
      w->k[sim3d_index(n, m)] =
          sqrt((double)(n - m) * (n + m + 1) / (m == 0 ? 2.0 : 1.0));
  return w;
}

void sim3d_workspace_free(sim3d_workspace *w) {
  if (!w) return;
  free(w->a);
  free(w->b);
  free(w->q);
  free(w->k);
  free(w->rn);
  free(w->um);
  free(w->cm);
  free(w->sm);
  free(w);
}

typedef struct {
  double r, t, u, cl, sl;
  int nmax;
} sph;

/* Spherical quantities and the per-degree/per-order tables. */
static sph prepare(const sim3d_field *f, sim3d_workspace *w, const double x[3]) {
  sph s;
  double rxy = hypot(x[0], x[1]);
  s.r = hypot(rxy, x[2]);
  s.t = x[2] / s.r;
  s.u = rxy / s.r;
  s.cl = rxy > 0 ? x[0] / rxy : 1.0;
  s.sl = rxy > 0 ? x[1] / rxy : 0.0;
  s.nmax = f->nmax < w->nmax ? f->nmax : w->nmax;
  /* One extra degree: dP/dlat reads q_n,m+1. */
  sim3d_legendre_column(s.nmax + 1, s.t, w->a, w->b, w->q);
  double ratio = f->radius / s.r;
  w->rn[0] = w->um[0] = w->cm[0] = 1.0;
  w->sm[0] = 0.0;
  for (int k = 1; k <= s.nmax + 1; k++) {
    w->rn[k] = w->rn[k - 1] * ratio;
    w->um[k] = w->um[k - 1] * s.u;
    /* cos, sin of k lon by the angle-addition recurrence. */
    w->cm[k] = w->cm[k - 1] * s.cl - w->sm[k - 1] * s.sl;
    w->sm[k] = w->sm[k - 1] * s.cl + w->cm[k - 1] * s.sl;
  }
  return s;
}

double sim3d_potential(const sim3d_field *f, sim3d_workspace *w,
                       const double x[3]) {
  sph s = prepare(f, w, x);
  double sum = 0.0;
  for (int m = 0; m <= s.nmax; m++) {
    double part = 0.0;
    for (int n = m; n <= s.nmax; n++) {
      size_t i = sim3d_index(n, m);
      part += w->rn[n] * w->q[i] * (f->c[i] * w->cm[m] + f->s[i] * w->sm[m]);
    }
    sum += w->um[m] * part;
  }
  return f->gm / s.r * sum;
}

void sim3d_gravity(const sim3d_field *f, sim3d_workspace *w,
                   const double x[3], double a[3]) {
  sph s = prepare(f, w, x);
  double sr = 0.0, sp = 0.0, sl = 0.0; /* radial, latitude, longitude */
  for (int m = 0; m <= s.nmax; m++) {
    double pr = 0.0, pp1 = 0.0, pp2 = 0.0, pl = 0.0;
    double cm = w->cm[m], sm = w->sm[m];
    for (int n = m; n <= s.nmax; n++) {
      size_t i = sim3d_index(n, m);
      double c = f->c[i], sn = f->s[i];
      double term = c * cm + sn * sm;
      double rq = w->rn[n] * w->q[i];
      pr += (n + 1) * rq * term;
      pp1 += w->k[i] * w->rn[n] * w->q[sim3d_index(n, m + 1)] * term;
      pp2 += rq * term;
      pl += rq * (sn * cm - c * sm);
    }
    sr += w->um[m] * pr;
    sp += w->um[m + 1] * pp1;
    if (m > 0) {
      sp -= m * s.t * w->um[m - 1] * pp2;
      sl += m * w->um[m - 1] * pl;
    }
  }
  double g = f->gm / (s.r * s.r);
  double ar = -g * sr, ap = g * sp, al = g * sl;
  /* r^ = (u cl, u sl, t), lat^ = (-t cl, -t sl, u), lon^ = (-sl, cl, 0). */
  a[0] = ar * s.u * s.cl - ap * s.t * s.cl - al * s.sl;
  a[1] = ar * s.u * s.sl - ap * s.t * s.sl + al * s.cl;
  a[2] = ar * s.t + ap * s.u;
}
