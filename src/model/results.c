/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The full result set of a parameter set: what --print, the TUI and the
 * report summary show. */
#include "model/results.h"

#include <gsl/gsl_errno.h>
#include <math.h>

#include "model/constants.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "model/mdm.h"
#include "model/mdm_rows.h"
#include "parallel.h"

static int dominant_of(const double share[NOISE_COUNT]) {
  int best = 0;
  for (int k = 1; k < NOISE_COUNT; k++)
    if (share[k] > share[best]) best = k;
  return best;
}

/* Why the MDM is infinite: no light (the beam misses the aperture, so the
 * quantum noise is infinite), or no signal left in the band. */
static const char *undetectable(const engine_formation *f,
                                const georeport_params *p, double mdm) {
  optics_link o;
  if (isfinite(mdm)) return NULL;
  optics_link_eval(p->L12, f->def.squeezed, p, &o);
  if (!(o.received_power > 0.0))
    return "undetectable: no light received (0 W), the beam misses the aperture";
  return "undetectable: no signal in the band (fmin to fmax)";
}

/* The searches of a row whose MDM is known: they cost most.  b: f bound
 * at p, or NULL; both searches share it and one set of transfers: kept
 * (NULL: this call's own; one that b does not fit is cleared first). */
static int row_searches(const engine_formation *f, const georeport_params *p,
                        engine_bound *b, mdm_rows *kept, unsigned what,
                        results_formation *r) {
  int status = GSL_SUCCESS;
  engine_bound own;
  if (!(what & RESULTS_OPTIMUM)) r->optimum.why = "not computed";
  if (!(what & RESULTS_REQUIREMENTS)) r->req.xT_why = r->req.a0_why = "not computed";
  if (!(what & (RESULTS_OPTIMUM | RESULTS_REQUIREMENTS))) return status;
  if (!b) {
    if ((status = engine_bind(f, p, &own)) != GSL_SUCCESS) return status;
    b = &own;
  }
  mdm_rows *rows = kept ? kept : mdm_rows_new(); /* NULL: each alone */
  if (kept && !mdm_rows_fit(kept, b)) {
    mdm_rows_clear(kept);
    mdm_rows_fit(kept, b);
  }
  if (what & RESULTS_OPTIMUM)
    status = analysis_optimal_separation_with(f, p, ANALYSIS_L_MIN, ANALYSIS_L_MAX,
                                              b, rows, &r->optimum);
  if (status == GSL_SUCCESS && (what & RESULTS_REQUIREMENTS))
    status = analysis_qn_requirements_with(f, p, b, rows, &r->req);
  if (!kept) mdm_rows_free(rows);
  if (b == &own) engine_bound_free(&own);
  return status;
}

static int formation_row(const engine_formation *f, const georeport_params *p,
                         unsigned what, results_formation *r) {
  engine_bound b;
  memset(r, 0, sizeof *r);
  snprintf(r->id, sizeof r->id, "%s", f->def.id);
  r->optimum.L = r->optimum.mdm = r->req.xT = r->req.a0 = GR_NAN;
  r->mdm = r->snr = r->mdm_ewh = GR_NAN;
  r->mdm_why = r->optimum.why = r->req.xT_why = r->req.a0_why = ANALYSIS_WHY_FAILED;
  int status = engine_bind(f, p, &b);
  if (status != GSL_SUCCESS) return status;
  /* Nothing before the searches shares their transfers: then
   * results_add_searches gives the same bits (its rows' MDMs and budgets
   * come from a pass without searches). */
  status = mdm_minimum_mass_acc(&b, ANALYSIS_TOL, &r->mdm, &r->mdm_rel_err);
  if (status == GSL_SUCCESS) status = mdm_noise_budget(&b, r->share);
  if (status == GSL_SUCCESS) {
    r->snr = 3.0 * p->M / r->mdm;
    r->mdm_ewh = mdm_ewh(r->mdm, p->disc_radius);
    r->dominant = dominant_of(r->share);
    r->mdm_why = undetectable(f, p, r->mdm);
    status = row_searches(f, p, &b, NULL, what, r);
  }
  engine_bound_free(&b);
  return status;
}

static int find(const engine_formation *forms, int n, const char *id) {
  for (int i = 0; i < n; i++)
    if (strcmp(forms[i].def.id, id) == 0) return i;
  return -1;
}

/* O2 and T3 for the headline figures: their rows' MDMs (the same bound
 * and tolerance) when the caller's list holds them, else compiled and
 * computed here. */
static int headline(const georeport_params *p, const engine_formation *forms,
                    int n, results_set *out) {
  engine_formation own[2];
  const char *ids[2] = {"O2", "T3"};
  const engine_formation *use[2];
  int compiled[2] = {0, 0}, row[2], status = GSL_SUCCESS;
  char err[160];
  for (int i = 0; i < 2; i++) {
    row[i] = find(forms, n, ids[i]);
    use[i] = row[i] >= 0 ? &forms[row[i]] : &own[i];
    if (row[i] < 0 && status == GSL_SUCCESS) {
      status = engine_compile(formation_builtin_find(ids[i]), &own[i], err,
                              sizeof err);
      compiled[i] = status == GSL_SUCCESS;
    }
  }
  double m[2] = {GR_NAN, GR_NAN};
  out->f_peak = p->v0 / (2.0 * p->L12);
  for (int i = 0; i < 2 && status == GSL_SUCCESS; i++) {
    if (row[i] >= 0 && out->f[row[i]].status == GSL_SUCCESS)
      m[i] = out->f[row[i]].mdm;
    else
      status = analysis_mdm(use[i], p, ANALYSIS_TOL, &m[i]);
  }
  if (status == GSL_SUCCESS)
    status = analysis_snr_ratio(use[1], use[0], p, out->f_peak, &out->snr_ratio);
  out->tdi_gain = m[0] / m[1];
  out->tdi_gain_nondestructive = fmax(1.0, out->tdi_gain);
  for (int i = 0; i < 2; i++)
    if (compiled[i]) engine_formation_free(&own[i]);
  return status;
}

struct results_memo {
  int n;
  mdm_rows *rows[RESULTS_MAX_FORMATIONS];
};

results_memo *results_memo_new(int n) {
  if (n < 0 || n > RESULTS_MAX_FORMATIONS) return NULL;
  results_memo *m = calloc(1, sizeof *m);
  if (!m) return NULL;
  m->n = n;
  for (int i = 0; i < n; i++) {
    m->rows[i] = mdm_rows_new(); /* NULL: none */
    mdm_rows_keep_points(m->rows[i]);
  }
  return m;
}

void results_memo_free(results_memo *m) {
  if (!m) return;
  for (int i = 0; i < m->n; i++) mdm_rows_free(m->rows[i]);
  free(m);
}

/* Rows are independent: share them among the cores (each row's memo is
 * read by its worker alone). */
typedef struct {
  const georeport_params *p;
  const engine_formation *forms;
  unsigned what;
  results_set *out;
  int searches_only; /* the rows hold their MDMs already */
  results_memo *memo;
} row_job;

static void row_worker(size_t i, void *vjob) {
  row_job *j = vjob;
  results_formation *r = &j->out->f[i];
  if (!j->searches_only)
    r->status = formation_row(&j->forms[i], j->p, j->what, r);
  else if (r->status == GSL_SUCCESS)
    r->status = row_searches(&j->forms[i], j->p, NULL,
                             j->memo ? j->memo->rows[i] : NULL, j->what, r);
}

int results_compute(const georeport_params *p, const engine_formation *forms,
                    int n, unsigned what, results_set *out) {
  engine_formation *builtins = NULL;
  char err[160];
  int status = GSL_SUCCESS, nbuilt = 0;
  memset(out, 0, sizeof *out);
  if (!forms) {
    n = formation_builtin_count();
    builtins = calloc((size_t)n, sizeof *builtins);
    if (!builtins) return GSL_ENOMEM;
    nbuilt = n;
    for (int i = 0; i < n && status == GSL_SUCCESS; i++)
      status = engine_compile(formation_builtin(i), &builtins[i], err, sizeof err);
    forms = builtins;
  }
  if (n > RESULTS_MAX_FORMATIONS) status = GSL_EBADLEN;
  if (status != GSL_SUCCESS) n = 0;
  out->n = n;
  row_job job = {p, forms, what, out, 0, NULL};
  if (status == GSL_SUCCESS) parallel_for((size_t)n, 0, row_worker, &job, NULL, NULL);
  optics_link_eval(p->L12, 1, p, &out->link);
  optics_link_eval(p->L12, 0, p, &out->link_coherent);
  if (status == GSL_SUCCESS) status = headline(p, forms, n, out);
  if (builtins) {
    for (int i = 0; i < nbuilt; i++) engine_formation_free(&builtins[i]);
    free(builtins);
  }
  return status;
}

int results_add_searches_memo(const georeport_params *p,
                              const engine_formation *forms, int n,
                              unsigned what, results_set *set,
                              results_memo *memo) {
  if (!forms || n != set->n || (memo && memo->n != n)) return GSL_EINVAL;
  row_job job = {p, forms, what, set, 1, memo};
  parallel_for((size_t)n, 0, row_worker, &job, NULL, NULL);
  return GSL_SUCCESS;
}

int results_add_searches(const georeport_params *p,
                         const engine_formation *forms, int n, unsigned what,
                         results_set *set) {
  return results_add_searches_memo(p, forms, n, what, set, NULL);
}
