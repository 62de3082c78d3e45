/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Figures of merit that search over parameters: optimal separation,
 * quantum-noise-limit requirements, equivalent accelerometer noise, TDI
 * gain, SNR ratio.  All take a compiled formation and a parameter set and
 * return GSL status codes. */
#ifndef GEOREPORT_ANALYSIS_H
#define GEOREPORT_ANALYSIS_H
#include "model/engine.h"

#define ANALYSIS_TOL 1e-8      /* relative accuracy of a reported MDM */

/* Why a figure is missing (NaN) or infinite: a fixed text, NULL when the
 * figure is there.  Views show it (--print footnotes, --json "reasons",
 * the interactive view); a failure also keeps its GSL status. */
#define ANALYSIS_WHY_FAILED "the search failed"
#define ANALYSIS_WHY_UNDETECTABLE "undetectable: the MDM is infinite at every separation"

int analysis_mdm(const engine_formation *f, const georeport_params *p,
                 double rel_tol, double *mdm);

/* Separation (both arms, L12 = L23 = L) that minimises the MDM: a log-L
 * scan over [lo, hi] brackets the minimum, GSL's Brent minimiser refines
 * it.  at_bound is -1 (+1) when the minimum lies on the lower (upper)
 * edge of the range, else 0. */
typedef struct {
  double L;         /* [m]  */
  double mdm;       /* [kg] */
  int at_bound;     /* -1 lower edge, +1 upper edge, 0 inside */
  const char *why;  /* NULL, or why L and mdm are missing/infinite */
} analysis_optimum;
#define ANALYSIS_L_MIN 10.0
#define ANALYSIS_L_MAX 1.0e7
int analysis_optimal_separation(const engine_formation *f,
                                const georeport_params *p, double lo,
                                double hi, analysis_optimum *out);

/* eq:req1 = eq:req2: the x_T (or x_c, following lpn_model) and the a0 at
 * which the LPN (AN) weighted integral equals the QN one, by root finding
 * in log space.  NaN, with the reason, where the formation has no such
 * noise (not applicable) or the root search failed (status says how). */
typedef struct {
  double xT;  /* laser noise constant at the QN limit (x_T or x_c)   */
  double a0;  /* accelerometer white noise at the QN limit            */
  const char *xT_why, *a0_why; /* NULL when the value is there        */
  int xT_status, a0_status;    /* GSL status of each root search      */
} analysis_requirements;
int analysis_qn_requirements(const engine_formation *f,
                             const georeport_params *p,
                             analysis_requirements *out);

/* Both searches with what a caller computing several results of f at p
 * already holds: b, f bound at p (the optimum's first reference, the
 * requirements' bound; NULL: bind), and rows (mdm_rows.h) that every
 * integral of both reads and extends (NULL: each search its own).  The
 * same values as the functions above, to rounding. */
struct mdm_rows;
int analysis_optimal_separation_with(const engine_formation *f,
                                     const georeport_params *p, double lo,
                                     double hi, const engine_bound *b,
                                     struct mdm_rows *rows,
                                     analysis_optimum *out);
int analysis_qn_requirements_with(const engine_formation *f,
                                  const georeport_params *p, engine_bound *b,
                                  struct mdm_rows *rows,
                                  analysis_requirements *out);

/* a0 that gives the reference formation (normally T3) the MDM of f. */
int analysis_equivalent_a0(const engine_formation *f,
                           const engine_formation *ref,
                           const georeport_params *p, double *a0);

/* SNR with TDI over SNR without (laser noise excluded) at frequency f:
 * ratio of |s|/sqrt(S_AN+S_QN+S_NG) of tdi over that of base. */
int analysis_snr_ratio(const engine_formation *tdi,
                       const engine_formation *base,
                       const georeport_params *p, double f, double *ratio);

#endif
