/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The field of a simulation evaluated by src/sphharm (sphharm_sum_*):
 * sim3d keeps no Legendre code of its own. */
#include <math.h>
#include <stdlib.h>

#include "sim3d/sim3d.h"
#include "sphharm/sphharm.h"
#include "sim3d_internal.h"

struct sim3d_workspace {
  sphharm_sum_ws sum;
};

sim3d_workspace *sim3d_workspace_alloc(int nmax) {
  if (nmax < 0 || nmax > SIM3D_MAX_DEGREE) return NULL;
  sim3d_workspace *w = malloc(sizeof *w);
  if (w && sphharm_sum_alloc(&w->sum, nmax)) {
    sphharm_sum_free(&w->sum);
    free(w);
    return NULL;
  }
  return w;
}

void sim3d_workspace_free(sim3d_workspace *w) {
  if (!w) return;
  sphharm_sum_free(&w->sum);
  free(w);
}

static sphharm_coefs coefs(const sim3d_field *f) {
  sphharm_coefs c = {f->nmax, f->gm, f->radius, f->c, f->s};
  return c;
}

/* The one failure, GSL_EDOM at the geocentre, is inside the Earth: no
 * orbit reaches it, and there the sums would be NaN, which the
 * integrators refuse. */
double sim3d_potential(const sim3d_field *f, sim3d_workspace *w,
                       const double x[3]) {
  sphharm_coefs c = coefs(f);
  double v = NAN;
  sphharm_sum_potential(&w->sum, &c, x, &v);
  return v;
}

void sim3d_gravity(const sim3d_field *f, sim3d_workspace *w,
                   const double x[3], double a[3]) {
  sphharm_coefs c = coefs(f);
  if (sphharm_sum_acceleration(&w->sum, &c, x, a))
    a[0] = a[1] = a[2] = NAN;
}

void sim3d_gravity_gradient(const sim3d_field *f, sim3d_workspace *w,
                            const double x[3], double a[3], double g[3][3]) {
  sphharm_coefs c = coefs(f);
  if (sphharm_sum_hessian(&w->sum, &c, x, a, g))
    a[0] = a[1] = a[2] = NAN;
}
