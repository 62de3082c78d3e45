/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Solving for a parameter (issue 13): the value of one registry
 * parameter at which one result (named as --print --json names it)
 * reaches a target.  A scan over the registry's range (log-spaced where
 * the registry steps the parameter in decades) brackets the root, GSL's
 * Brent solver refines it.  Pure: no I/O; the caller names the result
 * and formations, the model only evaluates. */
#ifndef GEOREPORT_SOLVE_H
#define GEOREPORT_SOLVE_H
#include <stddef.h>
#include "field/field.h"
#include "config/registry.h"
#include "model/results.h"

/* One solvable result: "mdm_kg" of a formation, "tdi_gain" of the set. */
typedef struct {
  const char *name;     /* as --print --json names it ("qn_share" for
                           noise_share.qn)                              */
  const char *unit;     /* "kg", "m", "" ...                           */
  int per_formation;    /* written "name(ID)"                           */
  unsigned what;        /* the RESULTS_* parts the value needs          */
  int noise;            /* noise_kind_t of a *_share, else -1           */
  size_t offset;        /* double field of results_formation (per
                           formation) or results_set                    */
  int field;            /* the quick-look field resolution (solve_field),
                           not a part of results_set                    */
} solve_quantity;

size_t solve_quantity_count(void);
const solve_quantity *solve_quantity_at(size_t i);

/* A parsed result name: "qn_share(O2)" -> quantity qn_share, form "O2". */
typedef struct {
  const solve_quantity *q;
  char form[FORMATION_ID_LEN];   /* "" for a quantity of the set */
} solve_result_name;

/* Parses "name(ID)" or "name".  0, or -1 with the problem (and the
 * nearest known name) in err.  The formation id is not checked here. */
int solve_parse_name(const char *text, solve_result_name *out, char *err,
                     size_t errlen);
/* "RESULT=VALUE": the name as solve_parse_name, the value in the
 * result's unit through registry_parse ("0.3 Gt" for a mass).  0, or -1
 * with the problem in err. */
int solve_parse_goal(const char *text, solve_result_name *out, double *target,
                     char *err, size_t errlen);
/* The name as written: "qn_share(O2)". */
void solve_result_label(const solve_result_name *rn, char *buf, size_t len);
/* The value of the result in r; NaN when the formation is not in r or
 * its row failed, or for the field resolution, which r does not hold. */
double solve_result_value(const solve_result_name *rn, const results_set *r);

#define SOLVE_SCAN_PER_DECADE 4   /* log scan: quarter decades, as steps */
#define SOLVE_SCAN_LINEAR 40      /* linear scan: intervals over the range */
#define SOLVE_SCAN_MAX 128
#define SOLVE_MAX_ITER 100

/* What the field resolution ("field_resolution_km(ID)") is computed
 * with: the quick-look method's mission (field_quick_run), the load Love
 * numbers and the cumulative-EWH threshold of the resolution; the
 * caller's choice, so that it is the resolution its view reports. */
typedef struct {
  field_settings s;
  const double *love;    /* k'_l, l = 0..s.degree                       */
  double threshold;      /* [m]                                         */
} solve_field;

typedef struct {
  double value;          /* the parameter value found                    */
  double achieved;       /* the result at value                          */
  double lo, hi;         /* the range searched (the registry's)          */
  double at_lo, at_hi;   /* the result at the ends of the range          */
  double min, max;       /* smallest and largest result the scan saw     */
  int evaluations;       /* results computed                             */
} solve_outcome;

/* Finds the value of param (a real registry parameter) in its range at
 * which the result equals target; the other parameters are those of p.
 * Of several brackets the one nearest the current value (in the scan
 * variable) is refined.  forms/n as results_compute.  field (may be NULL
 * for the other results) sets up the field resolution; where its
 * threshold is not reached by the degree, the resolution is undefined
 * (NaN, skipped like a failed row).  Returns 0; GSL_EDOM when no value in
 * the range reaches target (out->min, max, at_lo, at_hi say what the
 * range gives); GSL_EINVAL for a choice parameter, a target that is not
 * finite, or the field resolution without field; else the GSL status of
 * a failed evaluation or solver. */
int solve_run(const solve_result_name *rn, double target,
              const registry_param *param, const georeport_params *p,
              const engine_formation *forms, int n, const solve_field *field,
              solve_outcome *out);

#endif
