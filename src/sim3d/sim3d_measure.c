/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The measured series of sim3d_observe and the range noise level. */
#include "sim3d/sim3d.h"

#include <gsl/gsl_errno.h>
#include <math.h>

#include "model/constants.h"

static double link_range(const double *a, const double *b, double *rate) {
  double d[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  double v[3] = {b[3] - a[3], b[4] - a[4], b[5] - a[5]};
  double r = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  if (rate) *rate = (d[0] * v[0] + d[1] * v[1] + d[2] * v[2]) / r;
  return r;
}

int sim3d_observe(const sim3d_track *t, sim3d_obs obs, double *out) {
  if (obs == SIM3D_OBS_TDI && t->nsat != 3) return GSL_EINVAL;
  if (obs != SIM3D_OBS_TDI && t->nsat < 2) return GSL_EINVAL;
  double sum = 0.0;
  for (size_t k = 0; k < t->n; k++) {
    const double *s0 = sim3d_track_state(t, k, 0);
    const double *s1 = sim3d_track_state(t, k, 1);
    double rate10, r10 = link_range(s1, s0, &rate10);
    if (obs == SIM3D_OBS_RANGE) {
      out[k] = r10;
    } else if (obs == SIM3D_OBS_RANGE_RATE) {
      out[k] = rate10;
    } else {
      double rate12, r12 = link_range(s1, sim3d_track_state(t, k, 2), &rate12);
      /* Round-trip light times of the two arms at this sample. */
      double d10 = 2.0 * r10 / GR_C_LIGHT, d12 = 2.0 * r12 / GR_C_LIGHT;
      sum += d12 * rate10 - d10 * rate12;
      out[k] = sum;
    }
  }
  return GSL_SUCCESS;
}

/* White noise of one-sided PSD delta^2 sampled at fs carries its power
 * from 0 to the Nyquist frequency fs/2: variance delta^2 fs / 2. */
double sim3d_range_sigma(double asd, double step) { return asd * sqrt(0.5 / step); }

/* eq:maintxtlpn: a link measures 2 r (the round trip, "GRACE-FO measures
 * twice the phase") as the sum of the two satellites' one-way
 * measurements; sn_aspec gives that sum the noise sqrt2 delta_QN ("two
 * measurements are made").  The 1D model compares it with the doubled
 * signal 2 (a_lead - a_trail) (doc/model.md, erratum 1), i.e. with
 * delta_QN / sqrt2 per metre of range: the same here by default. */
double sim3d_range_asd(double delta_qn, int qn_convention) {
  return qn_convention == SIM3D_QN_SINGLE ? delta_qn : delta_qn * M_SQRT1_2;
}

/* Range and range rate of link a -> b and their changes when the states
 * move by da, db, without forming the absolute values twice. */
typedef struct {
  double r, rate, dr, drate;
} link_delta;

/* Relative position d and velocity v of b from a, and their changes e, w. */
static void relative(const double *a, const double *b, const double *da,
                     const double *db, double d[3], double v[3], double e[3],
                     double w[3]) {
  for (int j = 0; j < 3; j++) {
    d[j] = b[j] - a[j];
    v[j] = b[3 + j] - a[3 + j];
    e[j] = db[j] - da[j];
    w[j] = db[3 + j] - da[3 + j];
  }
}

static link_delta link_change(const double *a, const double *b, const double *da,
                              const double *db) {
  double d[3], v[3], e[3], w[3];
  relative(a, b, da, db, d, v, e, w);
  link_delta L;
  double dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  double de = d[0] * e[0] + d[1] * e[1] + d[2] * e[2];
  double ee = e[0] * e[0] + e[1] * e[1] + e[2] * e[2];
  double dv = d[0] * v[0] + d[1] * v[1] + d[2] * v[2];
  double dw = d[0] * w[0] + d[1] * w[1] + d[2] * w[2];
  double ev = e[0] * v[0] + e[1] * v[1] + e[2] * v[2];
  double ew = e[0] * w[0] + e[1] * w[1] + e[2] * w[2];
  L.r = sqrt(dd);
  L.rate = dv / L.r;
  /* |d + e| - |d| = (2 d.e + e.e) / (|d + e| + |d|) */
  double r2 = sqrt(dd + 2.0 * de + ee);
  L.dr = (2.0 * de + ee) / (r2 + L.r);
  /* (d+e).(v+w)/r2 - d.v/r = [(d.w + e.v + e.w) r - d.v dr] / (r r2) */
  L.drate = ((dw + ev + ew) * L.r - dv * L.dr) / (L.r * r2);
  return L;
}

/* The same to first order in da, db (derivatives of the states). */
static link_delta link_linear(const double *a, const double *b, const double *da,
                              const double *db) {
  double d[3], v[3], e[3], w[3];
  relative(a, b, da, db, d, v, e, w);
  link_delta L;
  L.r = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  double dv = d[0] * v[0] + d[1] * v[1] + d[2] * v[2];
  L.rate = dv / L.r;
  L.dr = (d[0] * e[0] + d[1] * e[1] + d[2] * e[2]) / L.r;
  double dw = d[0] * w[0] + d[1] * w[1] + d[2] * w[2];
  double ev = e[0] * v[0] + e[1] * v[1] + e[2] * v[2];
  L.drate = (dw + ev) / L.r - L.rate * L.dr / L.r;
  return L;
}

typedef link_delta (*link_fn)(const double *, const double *, const double *,
                              const double *);

/* Change of the series from the link changes; quadratic says whether the
 * products of two changes count (finite changes) or not (first order). */
static int observe_delta(const sim3d_track *ref, const sim3d_track *dev,
                         sim3d_obs obs, link_fn link, int quadratic,
                         double *out) {
  if (ref->n != dev->n || ref->nsat != dev->nsat) return GSL_EINVAL;
  if (obs == SIM3D_OBS_TDI && ref->nsat != 3) return GSL_EINVAL;
  if (obs != SIM3D_OBS_TDI && ref->nsat < 2) return GSL_EINVAL;
  double sum = 0.0, k2 = 2.0 / GR_C_LIGHT, q = quadratic ? 1.0 : 0.0;
  for (size_t k = 0; k < ref->n; k++) {
    link_delta a = link(sim3d_track_state(ref, k, 1), sim3d_track_state(ref, k, 0),
                        sim3d_track_state(dev, k, 1), sim3d_track_state(dev, k, 0));
    if (obs == SIM3D_OBS_RANGE) {
      out[k] = a.dr;
    } else if (obs == SIM3D_OBS_RANGE_RATE) {
      out[k] = a.drate;
    } else {
      link_delta b = link(sim3d_track_state(ref, k, 1), sim3d_track_state(ref, k, 2),
                          sim3d_track_state(dev, k, 1), sim3d_track_state(dev, k, 2));
      /* Change of d12 rate10 - d10 rate12 (see sim3d_observe). */
      double p = b.r * a.drate + b.dr * a.rate + q * b.dr * a.drate;
      double r = a.r * b.drate + a.dr * b.rate + q * a.dr * b.drate;
      sum += k2 * (p - r);
      out[k] = sum;
    }
  }
  return GSL_SUCCESS;
}

int sim3d_observe_linear(const sim3d_track *ref, const sim3d_track *d,
                         sim3d_obs obs, double *out) {
  return observe_delta(ref, d, obs, link_linear, 0, out);
}

int sim3d_observe_change(const sim3d_track *ref, const sim3d_track *dev,
                         sim3d_obs obs, double *out) {
  return observe_delta(ref, dev, obs, link_change, 1, out);
}
