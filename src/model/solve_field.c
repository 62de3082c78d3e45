/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The field resolution of a formation for the solver (issue 13): the
 * quick-look method (field_quick_run) at the trial parameters, so that
 * the value found is the one --field --method quick, or the interactive
 * view's field panel, reports with the same settings. */
#include "config.h"

#include <math.h>

#include <gsl/gsl_errno.h>

#include "solve_field.h"

double solve_field_resolution(const solve_field *fs, const engine_formation *f,
                              const georeport_params *p, int *status) {
  field_problem pb;
  field_result r;
  double km = (double)NAN;
  *status = field_problem_init(&pb, f, p, &fs->s);
  if (*status) return km;
  *status = field_quick_run(&pb, fs->love, fs->threshold, &r);
  if (*status == GSL_SUCCESS) km = r.resolution_km;
  field_result_free(&r);
  field_problem_free(&pb);
  return km;
}
