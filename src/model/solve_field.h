/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The field resolution as a solvable result (solve.h, solve_field.c). */
#ifndef GEOREPORT_SOLVE_FIELD_H
#define GEOREPORT_SOLVE_FIELD_H
#include "model/solve.h"

/* The quick-look resolution [km] of formation f at p: NaN when the
 * threshold is not reached by the degree (status 0) or when the problem
 * or its solve fails (its GSL status in *status). */
double solve_field_resolution(const solve_field *fs, const engine_formation *f,
                              const georeport_params *p, int *status);

#endif
