/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Per-degree error spectra from the formal errors (Wahr et al. 1998 for
 * the equivalent water height), the spatial resolution, and the load
 * Love numbers' interpolation. */
#include "field/field.h"

#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

void field_result_free(field_result *r) {
  free(r->sigma);
  free(r->rms);
  r->sigma = r->rms = NULL;
}

static int alloc_curves(field_result *r, int degree) {
  size_t nl = (size_t)degree - 1;
  r->rms = malloc(5 * nl * sizeof *r->rms);
  if (!r->rms) return GSL_ENOMEM;
  r->geoid = r->rms + nl;
  r->cumulative_geoid = r->geoid + nl;
  r->ewh = r->cumulative_geoid + nl;
  r->cumulative_ewh = r->ewh + nl;
  return GSL_SUCCESS;
}

/* l* where the cumulative EWH first reaches the threshold, log-linear
 * between the bracketing degrees; NAN when it never does. */
static double crossing(const field_result *r) {
  int N = r->degree;
  if (r->cumulative_ewh[0] >= r->threshold) return 2.0;
  for (int l = 3; l <= N; l++) {
    double c1 = r->cumulative_ewh[l - 2], c0 = r->cumulative_ewh[l - 3];
    if (c1 >= r->threshold)
      return (l - 1) + (log(r->threshold) - log(c0)) / (log(c1) - log(c0));
  }
  return (double)NAN;
}

int field_summarise(const field_problem *pb, const double *love,
                    double threshold, field_result *r) {
  int N = pb->s.degree;
  r->degree = N;
  r->threshold = threshold;
  r->nunknowns = pb->nunknowns;
  r->observations = pb->nsamples * (size_t)pb->narcs;
  if (!r->rms && alloc_curves(r, N)) return GSL_ENOMEM;
  double R = pb->s.radius, cg = 0.0, ce = 0.0;
  size_t j = 0;
  for (int l = 2; l <= N; l++) {
    double s = 0.0;
    for (; j < pb->nunknowns && pb->pl[j] == l; j++) s += r->sigma[j] * r->sigma[j];
    double ewh = R * FIELD_RHO_AVE / (3.0 * FIELD_RHO_W) * (2.0 * l + 1) /
                 (1.0 + love[l]) * sqrt(s);
    r->rms[l - 2] = sqrt(s / (2.0 * l + 1));
    r->geoid[l - 2] = R * sqrt(s);
    r->ewh[l - 2] = ewh;
    cg += R * R * s;
    ce += ewh * ewh;
    r->cumulative_geoid[l - 2] = sqrt(cg);
    r->cumulative_ewh[l - 2] = sqrt(ce);
  }
  double ls = crossing(r);
  r->resolution_km = isnan(ls) ? (double)NAN : FIELD_HALF_WAVELENGTH_KM / ls;
  return GSL_SUCCESS;
}

int field_love_interpolate(const int *deg, const double *k, int count,
                           int degree, double *love) {
  if (count < 1 || deg[0] != 0) return GSL_EINVAL;
  for (int i = 1; i < count; i++)
    if (deg[i] <= deg[i - 1]) return GSL_EINVAL;
  int i = 0;
  for (int l = 0; l <= degree; l++) {
    while (i + 1 < count && deg[i + 1] <= l) i++;
    if (i + 1 < count) {
      double f = (double)(l - deg[i]) / (deg[i + 1] - deg[i]);
      love[l] = k[i] + f * (k[i + 1] - k[i]);
    } else {
      love[l] = l == deg[i] ? k[i] : k[i] * deg[i] / (double)l;
    }
  }
  return GSL_SUCCESS;
}
