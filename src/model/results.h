/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The complete result set the views show: one call, every formation. */
#ifndef GEOREPORT_RESULTS_H
#define GEOREPORT_RESULTS_H
#include "model/analysis.h"
#include "model/optics.h"

#define RESULTS_MAX_FORMATIONS 24

typedef struct {
  char id[FORMATION_ID_LEN];
  int status;                 /* GSL status of the whole row         */
  double mdm;                 /* [kg]; +inf: undetectable (mdm_why)   */
  double mdm_rel_err;         /* accuracy reached, 0: ANALYSIS_TOL met */
  const char *mdm_why;        /* NULL, or why mdm is missing/infinite */
  double mdm_ewh;             /* [m]: mdm over a disc of p.disc_radius */
  double snr;                 /* of p.M                               */
  analysis_optimum optimum;
  int dominant;               /* noise_kind_t                         */
  double share[NOISE_COUNT];  /* SNR-loss budget                      */
  analysis_requirements req;
} results_formation;

typedef struct {
  int n;
  results_formation f[RESULTS_MAX_FORMATIONS];
  double tdi_gain;            /* MDM(O2) / MDM(T3)                    */
  double tdi_gain_nondestructive; /* max(1, tdi_gain): T3 keeps the
                                     O2 measurement (fig4new)          */
  double snr_ratio;           /* T3 over O2 at f_peak                 */
  double f_peak;              /* v0 / 2 L12                           */
  optics_link link;           /* at L12, with squeezing (S2's light)  */
  optics_link link_coherent;  /* at L12, coherent light               */
} results_set;

/* Which parts to compute: the optimum and requirements cost most. */
#define RESULTS_OPTIMUM 1u
#define RESULTS_REQUIREMENTS 2u
#define RESULTS_ALL (RESULTS_OPTIMUM | RESULTS_REQUIREMENTS)

/* forms: compiled formations to report (NULL, n = 0: all built-ins);
 * more than RESULTS_MAX_FORMATIONS: GSL_EBADLEN, nothing computed.
 * O2 and T3 are looked up among the built-ins for the TDI gain. */
int results_compute(const georeport_params *p, const engine_formation *forms,
                    int n, unsigned what, results_set *out);

/* The searches `what` names (optima, requirements) for a set that
 * results_compute made of the same p and forms without them: the rows'
 * MDMs, budgets and the headline stay, bit for bit what results_compute
 * with `what` gives.  A row that failed stays as it was.  GSL_EINVAL when
 * forms is NULL or n is not the set's. */
int results_add_searches(const georeport_params *p,
                         const engine_formation *forms, int n, unsigned what,
                         results_set *set);

/* What the searches of one list of formations keep from call to call:
 * each formation's transfers (mdm_rows.h), valid while its transfers are
 * the same (a noise constant, the arms or M changed: the interactive
 * view's keystrokes), checked term by term at every call and forgotten
 * when they are not.  With it the searches' numbers are results_compute's
 * to rounding (1e-12, tests/test_fast_paths.c), not bit for bit: a
 * transfer may come from a bound at another separation. */
typedef struct results_memo results_memo;
results_memo *results_memo_new(int n);
void results_memo_free(results_memo *m);
/* results_add_searches with memo (NULL: none); n must be the memo's. */
int results_add_searches_memo(const georeport_params *p,
                              const engine_formation *forms, int n,
                              unsigned what, results_set *set,
                              results_memo *memo);

#endif
