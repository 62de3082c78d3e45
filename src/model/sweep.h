/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Sweeps: one figure of merit of one formation evaluated over many
 * parameter sets (a curve, or the cells of a map), shared among the cores.
 * The views build the parameter sets from the registry; the model only
 * evaluates them. */
#ifndef GEOREPORT_SWEEP_H
#define GEOREPORT_SWEEP_H
#include <stddef.h>
#include "model/engine.h"
#include "field/field.h"

typedef enum {
  QUANTITY_MDM = 0,        /* minmass [kg]                                */
  QUANTITY_SNR,            /* SNR of p.M                                  */
  QUANTITY_MDM_OPT,        /* MDM at the optimal separation [kg]          */
  QUANTITY_L_OPT,          /* optimal separation [m]                      */
  QUANTITY_TDI_GAIN,       /* MDM(ref) / MDM(formation): ref normally O2  */
  QUANTITY_TDI_GAIN_OPT,   /* the same with both at their optimal L       */
  QUANTITY_TDI_GAIN_ND,    /* max(1, TDI_GAIN): non-destructive (fig4new) */
  QUANTITY_SNR_RATIO,      /* SNR density ratio formation / ref at freq   */
  QUANTITY_DELTA_QN,       /* delta_QN of the formation's light at L12    */
  QUANTITY_EFF_SQUEEZING,  /* effective squeezing at L12 [dB]             */
  QUANTITY_RECEIVED_POWER, /* eta P0 at L12 [W]                           */
  QUANTITY_REQ_XT,         /* x_T (x_c) at the QN limit (eq:req1/2)        */
  QUANTITY_REQ_A0,         /* a0 at the QN limit                           */
  QUANTITY_REQ_XT_GAIN,    /* current x_T / required x_T (improvement)     */
  QUANTITY_REQ_A0_GAIN,    /* current a0 / required a0                     */
  QUANTITY_EQUIV_A0,       /* a0 giving ref the MDM of the formation       */
  /* Gravity-field errors by the quick-look method (field_quick_run) for
   * the spec's field settings (issue 11): */
  QUANTITY_FIELD_RESOLUTION, /* half wavelength where the cumulative EWH
                                error reaches the threshold [km]; NaN
                                when the degree does not reach it      */
  QUANTITY_FIELD_RMS,      /* degree RMS of the coefficients at l         */
  QUANTITY_FIELD_EWH,      /* EWH degree error at l, or cumulative to l [m] */
  QUANTITY_COUNT
} quantity_t;

const char *sweep_quantity_name(int q);   /* "mdm", "l_opt", ...        */
const char *sweep_quantity_unit(int q);   /* "kg", "m", "", ...          */
int sweep_quantity_find(const char *name); /* -1 when unknown            */

typedef struct {
  int quantity;                      /* quantity_t                       */
  const engine_formation *f;         /* the formation                    */
  const engine_formation *ref;       /* for gains and ratios (or NULL)   */
  double freq;                       /* SNR_RATIO: frequency [Hz], 0 =
                                        v0 / 2 L12 of each point         */
  double lmin, lmax;                 /* optimum search range [m]         */
  /* QUANTITY_FIELD_*: the run's settings (field_problem_init), the load
   * Love numbers k'_l for l = 0..field->degree, the resolution's
   * threshold [m], the degree l of RMS and EWH (0: field->degree) and
   * whether the EWH is cumulative to l. */
  const field_settings *field;
  const double *love;
  double field_threshold;
  int field_degree;
  int field_cumulative;
} sweep_spec;

/* One point; NaN (and a non-zero status) where it cannot be computed. */
int sweep_point(const sweep_spec *s, const georeport_params *p, double *out);

/* 1 for the QUANTITY_FIELD_* quantities. */
int sweep_quantity_is_field(int q);

/* out[i] for params[i], i < n, using up to `threads` threads (0:
 * jobs_default, the affinity mask's CPUs or GEOREPORT_JOBS; field
 * quantities run on one, as FFTW's planner must).  progress, when not
 * NULL, is called from the calling thread with the number of points done
 * so far.  Returns the first non-zero
 * status of a point (the other points are still computed). */
int sweep_run(const sweep_spec *s, const georeport_params *params, size_t n,
              int threads, double *out,
              void (*progress)(size_t done, size_t total, void *ctx),
              void *ctx);

#endif
