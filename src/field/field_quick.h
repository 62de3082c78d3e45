/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* A reusable workspace of the quick-look method (field_quick_run in
 * georeport/field.h, doc/field.md).  It holds what depends on the degree
 * alone (buffers, an FFT plan, Legendre recursion coefficients) and the
 * lumped coefficients of the last orbit it saw (a, inclination, GM, R):
 * a run on another formation, another noise PSD or mission length over
 * the same orbit skips them, so a view that recomputes every formation
 * on each key allocates one workspace per degree and keeps it.
 *
 *   field_quick_ws *w = field_quick_alloc(60);
 *   for each formation: field_problem_init(&pb, ...);
 *       field_quick_run_ws(w, &pb, love, threshold, &r); ...
 *   field_quick_free(w);
 *
 * Not thread-safe: one workspace per thread, and field_quick_alloc (it
 * plans an FFT with FFTW) in one thread at a time. */
#ifndef GEOREPORT_FIELD_QUICK_H
#define GEOREPORT_FIELD_QUICK_H
#include "georeport/field.h"

typedef struct field_quick_ws field_quick_ws;

/* A workspace for problems of this degree (FIELD_MIN_DEGREE ..
 * FIELD_MAX_DEGREE); NULL when out of memory or out of range. */
field_quick_ws *field_quick_alloc(int degree);
void field_quick_free(field_quick_ws *w);

/* field_quick_run on w: the same results, statuses and r (to be freed
 * with field_result_free); GSL_EBADLEN when pb's degree is not w's. */
int field_quick_run_ws(field_quick_ws *w, const field_problem *pb, const double *love,
                       double threshold, field_result *r);

#endif
