/* A whole recovery: the arcs' normals added, solved, summarised. */
#include "georeport/field.h"

#include <gsl/gsl_errno.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int field_run(const field_problem *pb, const double *love, double threshold,
              void (*progress)(int done, int total, void *ctx), void *ctx,
              field_result *r) {
  memset(r, 0, sizeof *r);
  size_t u = pb->nunknowns;
  double *nmat = calloc(u * u, sizeof *nmat);
  r->sigma = malloc(u * sizeof *r->sigma);
  int status = nmat && r->sigma ? GSL_SUCCESS : GSL_ENOMEM;
  for (int a = 0; a < pb->narcs && !status; a++) {
    status = field_arc_accumulate(pb, a, nmat, NULL, NULL, NULL, &r->timing);
    if (progress) progress(a + 1, pb->narcs, ctx);
  }
  double t = now();
  if (!status) status = field_solve(u, nmat, NULL, r->sigma, &r->condition);
  r->timing.solution = now() - t;
  free(nmat);
  if (!status) status = field_summarise(pb, love, threshold, r);
  return status;
}
