/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Spectra of one formation into caller arrays, and one-parameter sweeps
 * of a figure of merit. */
#include "config.h"

#include <math.h>
#include <stdlib.h>

#include <gsl/gsl_errno.h>

#include "api_internal.h"
#include "model/analysis.h"
#include "config/registry.h"
#include "model/spectra.h"
#include "model/sweep.h"

int georeport_band(georeport_mission *m, double *fmin, double *fmax) {
  api_begin(m);
  *fmin = m->m.p.fmin;
  *fmax = spectra_band_fmax(&m->m.p);
  return GEOREPORT_OK;
}

static int frequencies_ok(georeport_mission *m, const double *f, size_t n) {
  for (size_t i = 0; i < n; i++)
    if (!(f[i] > 0.0) || !isfinite(f[i]))
      return api_fail(m, GEOREPORT_EINVAL,
                      "frequency %zu is %g: expected a finite number above 0",
                      i, f[i]);
  return GEOREPORT_OK;
}

static void sample(const engine_bound *b, const double *f, size_t n,
                   double *signal, double *noise, double *total) {
  for (size_t i = 0; i < n; i++) {
    engine_point pt;
    double t = engine_eval(b, f[i], &pt);
    if (signal) signal[i] = pt.signal;
    for (int k = 0; noise && k < NOISE_COUNT; k++)
      noise[(size_t)k * n + i] = sqrt(pt.psd[k]);
    if (total) total[i] = sqrt(t);
  }
}

int georeport_spectrum(georeport_mission *m, const char *id, const double *f,
                       size_t n, double *signal, double *noise, double *total) {
  api_begin(m);
  int st = frequencies_ok(m, f, n);
  engine_formation *form = NULL;
  if (!st) st = api_compile_new(m, id, &form);
  if (st) return st;
  engine_bound b;
  int rc = engine_bind(form, &m->m.p, &b);
  if (rc) {
    st = api_fail(m, api_status(rc), "formation %s: cannot evaluate: %s", id,
                  gsl_strerror(rc));
  } else {
    sample(&b, f, n, signal, noise, total);
    engine_bound_free(&b);
  }
  api_formation_free(form);
  return st;
}

/* params[i]: the mission with param at values[i], each refused as
 * georeport_set_value would refuse it. */
static int sweep_params(georeport_mission *m, const registry_param *r,
                        const double *values, size_t n,
                        georeport_params *params) {
  for (size_t i = 0; i < n; i++) {
    char why[400];
    const char *names[REGISTRY_MAX_INVOLVED + 1];
    params[i] = m->m.p;
    if (registry_set(&params[i], r, values[i], why, sizeof why) != 0 ||
        registry_check(&params[i], names, why, sizeof why) != 0)
      return api_fail(m, GEOREPORT_EINVAL, "%s (value %zu): %s", r->name, i,
                      why);
  }
  return GEOREPORT_OK;
}

static int quantity(georeport_mission *m, const char *name, int *q) {
  *q = name ? sweep_quantity_find(name) : -1;
  if (*q >= 0) return GEOREPORT_OK;
  return api_fail(m, GEOREPORT_ENOTFOUND, "unknown quantity '%.40s' (known: "
                  "mdm, snr, mdm_opt, l_opt, tdi_gain, ...)",
                  name ? name : "(null)");
}

int georeport_sweep(georeport_mission *m, const char *id,
                    const char *quantity_name, const char *param,
                    const double *values, size_t n, double *out) {
  api_begin(m);
  const void *reg;
  int q;
  int st = quantity(m, quantity_name, &q);
  if (!st) st = api_param(m, param, &reg);
  georeport_params *params = st ? NULL : malloc((n ? n : 1) * sizeof *params);
  if (!st && !params) st = api_fail(m, GEOREPORT_ENOMEM, "out of memory");
  if (!st) st = sweep_params(m, reg, values, n, params);
  engine_formation *f = NULL, *ref = NULL;
  if (!st) st = api_compile_new(m, id, &f);
  if (!st) st = api_compile_new(m, "O2", &ref);
  if (!st) {
    sweep_spec s = {.quantity = q, .f = f, .ref = ref, .lmin = ANALYSIS_L_MIN,
                    .lmax = ANALYSIS_L_MAX};
    /* A point that cannot be computed is NaN, as the reports draw it. */
    sweep_run(&s, params, n, 0, out, NULL, NULL);
  }
  api_formation_free(f);
  api_formation_free(ref);
  free(params);
  return st;
}
