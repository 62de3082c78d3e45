/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* --print --json: the result set as one JSON object (schema in issue 2
 * and README.md).  Parameters are split by registry group: the
 * "conventions" group goes to "conventions", everything else to
 * "parameters"; the alias L (it sets L12 and L23) is left out so that
 * every value appears once. */
#include "config.h"

#include <math.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "cli.h"
#include "config/registry.h"
#include "json.h"

static int is_alias(const registry_param *r) {
  return r->offset2 != REGISTRY_NO_OFFSET;
}

static void param_value(json_writer *w, const georeport_params *p,
                        const registry_param *r) {
  double v = registry_get(p, r);
  if (r->kind == PARAM_CHOICE) {
    const char *name = registry_choice_name(r, (int)v);
    if (name)
      json_string(w, r->name, name);
    else
      json_null(w, r->name);
  } else {
    json_number(w, r->name, v);
  }
}

static void param_group(json_writer *w, const char *key,
                        const georeport_params *p, int conventions) {
  json_begin_object(w, key);
  for (size_t i = 0; i < registry_count(); i++) {
    const registry_param *r = registry_at(i);
    int is_conv = strcmp(r->group, "conventions") == 0;
    if (!is_alias(r) && is_conv == conventions) param_value(w, p, r);
  }
  json_end_object(w);
}

static void noise_share(json_writer *w, const results_formation *f) {
  json_begin_object(w, "noise_share");
  for (int k = 0; k < NOISE_COUNT; k++)
    json_number(w, engine_noise_name(k), f->share[k]);
  json_end_object(w);
}

static void reason(json_writer *w, const char *key, const char *why,
                   int status) {
  char text[160];
  if (!why) return;
  snprintf(text, sizeof text, "%s%s%s", why, status ? ": " : "",
           status ? gsl_strerror(status) : "");
  json_string(w, key, text);
}

/* Why a value is null (or the MDM infinite, also null): keyed like the
 * value; a figure that is there has no entry. */
static void reasons(json_writer *w, const results_formation *f) {
  json_begin_object(w, "reasons");
  reason(w, "mdm_kg", f->mdm_why, 0);
  reason(w, "mdm_ewh_m", f->mdm_why, 0);
  reason(w, "snr", f->mdm_why, 0);
  reason(w, "optimal_separation_m", f->optimum.why, 0);
  reason(w, "mdm_at_optimum_kg", f->optimum.why, 0);
  reason(w, "qn_limit_xT", f->req.xT_why, f->req.xT_status);
  reason(w, "qn_limit_a0", f->req.a0_why, f->req.a0_status);
  json_end_object(w);
}

/* A failed row keeps its keys (so consumers need no special case) but
 * carries nulls and the reason. */
static void formation(json_writer *w, const results_formation *f) {
  int ok = f->status == GSL_SUCCESS;
  const double nan = (double)NAN;
  json_begin_object(w, f->id);
  json_number(w, "mdm_kg", ok ? f->mdm : nan);
  json_number(w, "mdm_ewh_m", ok ? f->mdm_ewh : nan);
  json_number(w, "snr", ok ? f->snr : nan);
  json_number(w, "optimal_separation_m", ok ? f->optimum.L : nan);
  json_number(w, "mdm_at_optimum_kg", ok ? f->optimum.mdm : nan);
  json_bool(w, "optimum_at_bound", ok && f->optimum.at_bound);
  if (ok && f->dominant >= 0 && f->dominant < NOISE_COUNT)
    json_string(w, "dominant_noise", engine_noise_name(f->dominant));
  else
    json_null(w, "dominant_noise");
  noise_share(w, f);
  json_number(w, "qn_limit_xT", ok ? f->req.xT : nan);
  json_number(w, "qn_limit_a0", ok ? f->req.a0 : nan);
  json_number(w, "mdm_relative_accuracy", ok ? fmax(f->mdm_rel_err, ANALYSIS_TOL) : nan);
  if (ok) reasons(w, f);
  if (!ok) json_string(w, "error", gsl_strerror(f->status));
  json_end_object(w);
}

static void quantum(json_writer *w, const results_set *r) {
  json_begin_object(w, "quantum");
  json_number(w, "received_power_w", r->link_coherent.received_power);
  json_number(w, "delta_qn_m_rthz", r->link_coherent.delta_qn);
  json_number(w, "delta_qn_squeezed_m_rthz", r->link.delta_qn);
  json_number(w, "effective_squeezing_db", r->link.eff_squeezing_db);
  json_end_object(w);
}

void cli_json_params(json_writer *w, const georeport_params *p) {
  param_group(w, "parameters", p, 0);
  param_group(w, "conventions", p, 1);
}

int cli_print_json(FILE *out, const georeport_params *p, const results_set *r) {
  json_writer w;
  json_init(&w, out);
  json_begin_object(&w, NULL);
  cli_json_params(&w, p);
  json_begin_object(&w, "formations");
  for (int i = 0; i < r->n; i++) formation(&w, &r->f[i]);
  json_end_object(&w);
  json_number(&w, "tdi_gain", r->tdi_gain);
  json_number(&w, "tdi_gain_nondestructive", r->tdi_gain_nondestructive);
  json_number(&w, "snr_ratio_at_peak", r->snr_ratio);
  json_number(&w, "f_peak_hz", r->f_peak);
  quantum(&w, r);
  json_end_object(&w);
  return ferror(out) ? -1 : 0;
}
