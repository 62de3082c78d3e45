/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* A whole recovery: the arcs' normals added, solved, summarised; a
 * shard's share of the arcs for --shard. */
#include "field/field.h"

#include <gsl/gsl_errno.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Round robin, so that shards of one run cost the same to within an arc
 * whatever the arcs' order. */
int field_shard_arcs(int shard, int nshards, int narcs) {
  if (shard < 1 || shard > nshards || narcs < shard) return 0;
  return (narcs - shard) / nshards + 1;
}

int field_accumulate(const field_problem *pb, int shard, int nshards,
                     double *nmat, void (*progress)(int done, int total, void *ctx),
                     void *ctx, field_timing *tm) {
  int total = field_shard_arcs(shard, nshards, pb->narcs), done = 0;
  int status = GSL_SUCCESS;
  for (int a = shard - 1; a < pb->narcs && !status; a += nshards) {
    status = field_arc_accumulate(pb, a, nmat, NULL, NULL, NULL, tm);
    if (progress) progress(++done, total, ctx);
  }
  return status;
}

int field_finish(const field_problem *pb, double *nmat, const double *love,
                 double threshold, field_result *r) {
  size_t u = pb->nunknowns;
  if (!r->sigma && !(r->sigma = malloc(u * sizeof *r->sigma))) return GSL_ENOMEM;
  double t = now();
  int status = field_solve(u, nmat, NULL, r->sigma, &r->condition);
  r->timing.solution += now() - t;
  if (!status) status = field_summarise(pb, love, threshold, r);
  return status;
}

int field_run(const field_problem *pb, const double *love, double threshold,
              void (*progress)(int done, int total, void *ctx), void *ctx,
              field_result *r) {
  memset(r, 0, sizeof *r);
  size_t u = pb->nunknowns;
  double *nmat = calloc(u * u, sizeof *nmat);
  int status = nmat ? GSL_SUCCESS : GSL_ENOMEM;
  if (!status) status = field_accumulate(pb, 1, 1, nmat, progress, ctx, &r->timing);
  if (!status) status = field_finish(pb, nmat, love, threshold, r);
  free(nmat);
  return status;
}
