/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Sweeps of one figure of merit over many parameter sets. */
#include "model/sweep.h"

#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "model/analysis.h"
#include "model/constants.h"
#include "model/optics.h"
#include "optimum_cache.h"
#include "parallel.h"

static const struct {
  const char *name, *unit;
} quantities[QUANTITY_COUNT] = {
    [QUANTITY_MDM] = {"mdm", "kg"},
    [QUANTITY_SNR] = {"snr", ""},
    [QUANTITY_MDM_OPT] = {"mdm_opt", "kg"},
    [QUANTITY_L_OPT] = {"l_opt", "m"},
    [QUANTITY_TDI_GAIN] = {"tdi_gain", ""},
    [QUANTITY_TDI_GAIN_OPT] = {"tdi_gain_opt", ""},
    [QUANTITY_TDI_GAIN_ND] = {"tdi_gain_nondestructive", ""},
    [QUANTITY_SNR_RATIO] = {"snr_ratio", ""},
    [QUANTITY_DELTA_QN] = {"delta_qn", "m Hz^-1/2"},
    [QUANTITY_EFF_SQUEEZING] = {"eff_squeezing", "dB"},
    [QUANTITY_RECEIVED_POWER] = {"received_power", "W"},
    [QUANTITY_REQ_XT] = {"req_xt", ""},
    [QUANTITY_REQ_A0] = {"req_a0", "m s^-2 Hz^-1/2"},
    [QUANTITY_REQ_XT_GAIN] = {"req_xt_gain", ""},
    [QUANTITY_REQ_A0_GAIN] = {"req_a0_gain", ""},
    [QUANTITY_EQUIV_A0] = {"equiv_a0", "m s^-2 Hz^-1/2"},
    [QUANTITY_FIELD_RESOLUTION] = {"field_resolution_km", "km"},
    [QUANTITY_FIELD_RMS] = {"field_rms", ""},
    [QUANTITY_FIELD_EWH] = {"field_ewh", "m"},
};

int sweep_quantity_is_field(int q) {
  return q == QUANTITY_FIELD_RESOLUTION || q == QUANTITY_FIELD_RMS ||
         q == QUANTITY_FIELD_EWH;
}

const char *sweep_quantity_name(int q) {
  return q >= 0 && q < QUANTITY_COUNT ? quantities[q].name : NULL;
}

const char *sweep_quantity_unit(int q) {
  return q >= 0 && q < QUANTITY_COUNT ? quantities[q].unit : NULL;
}

int sweep_quantity_find(const char *name) {
  for (int q = 0; q < QUANTITY_COUNT; q++)
    if (strcmp(quantities[q].name, name) == 0) return q;
  return -1;
}

/* Searched once per formation, parameters and range: a report's mdm_opt
 * and l_opt panels (MDM_sat_height) sweep the same points. */
static int optimum(const sweep_spec *s, const engine_formation *f,
                   const georeport_params *p, analysis_optimum *o) {
  double lo = s->lmin > 0 ? s->lmin : ANALYSIS_L_MIN;
  double hi = s->lmax > 0 ? s->lmax : ANALYSIS_L_MAX;
  int status;
  if (optimum_cache_find(f->optima, p, lo, hi, o, &status)) return status;
  status = analysis_optimal_separation(f, p, lo, hi, o);
  optimum_cache_add(f->optima, p, lo, hi, o, status);
  return status;
}

static int gain(const sweep_spec *s, const georeport_params *p, int at_opt,
                double *out) {
  double a = GR_NAN, b = GR_NAN;
  int status;
  if (!s->ref) return GSL_EINVAL;
  if (at_opt) {
    analysis_optimum oa, ob;
    status = optimum(s, s->ref, p, &oa);
    if (status == GSL_SUCCESS) status = optimum(s, s->f, p, &ob);
    if (status == GSL_SUCCESS) {
      a = oa.mdm;
      b = ob.mdm;
    }
  } else {
    status = analysis_mdm(s->ref, p, ANALYSIS_TOL, &a);
    if (status == GSL_SUCCESS) status = analysis_mdm(s->f, p, ANALYSIS_TOL, &b);
  }
  *out = status == GSL_SUCCESS ? a / b : GR_NAN;
  return status;
}

static int requirement(const sweep_spec *s, const georeport_params *p, int q,
                       double *out) {
  analysis_requirements r;
  int status = analysis_qn_requirements(s->f, p, &r);
  double now = p->lpn_model == LPN_REQUIREMENT ? p->xc : p->xT;
  *out = GR_NAN; /* r is unset when the search could not start */
  if (status != GSL_SUCCESS) return status;
  switch (q) {
    case QUANTITY_REQ_XT: *out = r.xT; break;
    case QUANTITY_REQ_A0: *out = r.a0; break;
    case QUANTITY_REQ_XT_GAIN: *out = now / r.xT; break;
    default: *out = p->a0 / r.a0; break;
  }
  return status;
}

static int optics_quantity(const sweep_spec *s, const georeport_params *p,
                           int q, double *out) {
  optics_link o;
  optics_link_eval(p->L12, s->f->def.squeezed, p, &o);
  *out = q == QUANTITY_DELTA_QN ? o.delta_qn
       : q == QUANTITY_EFF_SQUEEZING ? o.eff_squeezing_db
                                     : o.received_power;
  return GSL_SUCCESS;
}

/* The quick-look field error of the formation at p (issue 11). */
static int field_quantity(const sweep_spec *s, const georeport_params *p,
                          double *out) {
  field_problem pb;
  field_result r;
  if (!s->field || !s->love) return GSL_EINVAL;
  int l = s->field_degree > 0 ? s->field_degree : s->field->degree;
  if (l < FIELD_MIN_DEGREE || l > s->field->degree) return GSL_EINVAL;
  int status = field_problem_init(&pb, s->f, p, s->field);
  if (status) return status;
  memset(&r, 0, sizeof r);
  status = field_quick_run(&pb, s->love, s->field_threshold, &r);
  field_problem_free(&pb);
  if (status == GSL_SUCCESS) {
    if (s->quantity == QUANTITY_FIELD_RESOLUTION)
      *out = r.resolution_km;
    else if (s->quantity == QUANTITY_FIELD_RMS)
      *out = r.rms[l - 2];
    else
      *out = (s->field_cumulative ? r.cumulative_ewh : r.ewh)[l - 2];
  }
  field_result_free(&r);
  return status;
}

int sweep_point(const sweep_spec *s, const georeport_params *p, double *out) {
  analysis_optimum o;
  int status;
  *out = GR_NAN;
  switch (s->quantity) {
    case QUANTITY_MDM:
      return analysis_mdm(s->f, p, ANALYSIS_TOL, out);
    case QUANTITY_SNR:
      status = analysis_mdm(s->f, p, ANALYSIS_TOL, out);
      *out = 3.0 * p->M / *out;
      return status;
    case QUANTITY_MDM_OPT:
    case QUANTITY_L_OPT:
      status = optimum(s, s->f, p, &o);
      if (status == GSL_SUCCESS)
        *out = s->quantity == QUANTITY_MDM_OPT ? o.mdm : o.L;
      return status;
    case QUANTITY_TDI_GAIN:
    case QUANTITY_TDI_GAIN_OPT:
      return gain(s, p, s->quantity == QUANTITY_TDI_GAIN_OPT, out);
    case QUANTITY_TDI_GAIN_ND:
      status = gain(s, p, 0, out);
      *out = fmax(1.0, *out); /* T3 keeps O2's measurement */
      return status;
    case QUANTITY_SNR_RATIO:
      if (!s->ref) return GSL_EINVAL;
      return analysis_snr_ratio(s->f, s->ref, p,
                                s->freq > 0 ? s->freq : p->v0 / (2.0 * p->L12),
                                out);
    case QUANTITY_DELTA_QN:
    case QUANTITY_EFF_SQUEEZING:
    case QUANTITY_RECEIVED_POWER:
      return optics_quantity(s, p, s->quantity, out);
    case QUANTITY_REQ_XT:
    case QUANTITY_REQ_A0:
    case QUANTITY_REQ_XT_GAIN:
    case QUANTITY_REQ_A0_GAIN:
      return requirement(s, p, s->quantity, out);
    case QUANTITY_EQUIV_A0:
      if (!s->ref) return GSL_EINVAL;
      return analysis_equivalent_a0(s->f, s->ref, p, out);
    case QUANTITY_FIELD_RESOLUTION:
    case QUANTITY_FIELD_RMS:
    case QUANTITY_FIELD_EWH:
      return field_quantity(s, p, out);
    default:
      return GSL_EINVAL;
  }
}

typedef struct {
  const sweep_spec *s;
  const georeport_params *params;
  double *out;
  int *status;
} sweep_job;

static void sweep_worker(size_t i, void *vjob) {
  sweep_job *j = vjob;
  j->status[i] = sweep_point(j->s, &j->params[i], &j->out[i]);
  if (j->status[i] != GSL_SUCCESS) j->out[i] = GR_NAN;
}

int sweep_run(const sweep_spec *s, const georeport_params *params, size_t n,
              int threads, double *out,
              void (*progress)(size_t done, size_t total, void *ctx),
              void *ctx) {
  int first = GSL_SUCCESS, stack[256];
  int *status = n <= 256 ? stack : malloc(n * sizeof *status);
  if (!status) return GSL_ENOMEM;
  sweep_job job = {s, params, out, status};
  /* FFTW's planner (field_quick_run) is not thread-safe */
  if (sweep_quantity_is_field(s->quantity)) threads = 1;
  parallel_for(n, threads, sweep_worker, &job, progress, ctx);
  for (size_t i = 0; i < n && first == GSL_SUCCESS; i++) first = status[i];
  if (status != stack) free(status);
  return first;
}
