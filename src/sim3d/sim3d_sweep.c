/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Sweeps of the 3D simulation over separation x aperture x squeezing.
 * Aperture and squeezing change only the noise level, so each separation
 * is solved once (sim3d_solve) and its points share the solution; the
 * separations of a shard run in parallel (parallel_for). */
#include "sim3d/sim3d.h"

#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdlib.h>

#include "../model/parallel.h"

size_t sim3d_sweep_count(const sim3d_sweep_spec *s) {
  return s->nsep * s->nap * s->nsq;
}

void sim3d_sweep_shard(const sim3d_sweep_spec *s, size_t k, size_t nparts,
                       size_t *first, size_t *count) {
  size_t n = sim3d_sweep_count(s);
  if (nparts == 0 || k >= nparts) {
    *first = *count = 0;
    return;
  }
  *first = n * k / nparts;
  *count = n * (k + 1) / nparts - *first;
}

/* The paper's grids, 15 separations log-spaced over three decades,
 * 10^(3k/14): fig_3Dapersq from 1 km to 1000 km with a = 5, 15, 25 cm,
 * with and without squeezing; Fig:TDI_SNlim from 10 km to 10 000 km (its
 * optimum lies at thousands of km), one aperture, no squeezing. */
static const double aperture_seps[15] = {
    1e3,     1.638e3, 2.683e3, 4.394e3, 7.197e3, 11.79e3, 19.31e3, 31.62e3,
    51.79e3, 84.83e3, 138.9e3, 227.6e3, 372.8e3, 610.5e3, 1e6};
static const double tdi_seps[15] = {
    10e3,    16.38e3, 26.83e3, 43.94e3, 71.97e3, 117.9e3, 193.1e3, 316.2e3,
    517.9e3, 848.3e3, 1.389e6, 2.276e6, 3.728e6, 6.105e6, 10e6};
static const double paper_apertures[3] = {0.05, 0.15, 0.25};
static const int paper_squeezing[2] = {0, 1};

void sim3d_sweep_aperture_spec(sim3d_sweep_spec *s) {
  *s = (sim3d_sweep_spec){aperture_seps, 15, paper_apertures, 3, paper_squeezing, 2};
}

void sim3d_sweep_tdi_spec(sim3d_sweep_spec *s) {
  *s = (sim3d_sweep_spec){tdi_seps, 15, paper_apertures + 2, 1, paper_squeezing, 1};
}

typedef struct {
  const georeport_params *p;
  const sim3d_field *prior;
  const sim3d_config *c;
  const sim3d_sweep_spec *s;
  size_t first, count, sep0;   /* sep0: separation index of task 0 */
  sim3d_sweep_point *out;
} sweep_ctx;

static void run_separation(size_t task, void *vctx) {
  const sweep_ctx *x = vctx;
  size_t isep = x->sep0 + task, per = x->s->nap * x->s->nsq;
  georeport_params p = *x->p;
  p.L12 = p.L23 = x->s->separations[isep];
  sim3d_solution sol;
  int status = sim3d_solve(&p, x->prior, x->c, &sol);
  for (size_t j = 0; j < per; j++) {
    size_t idx = isep * per + j;
    if (idx < x->first || idx >= x->first + x->count) continue;
    sim3d_sweep_point *pt = &x->out[idx - x->first];
    size_t iap = j / x->s->nsq, isq = j % x->s->nsq;
    sim3d_config c = *x->c;
    pt->separation = p.L12;
    pt->aperture = p.aperture = x->s->apertures[iap];
    pt->squeezed = c.squeezed = x->s->squeezed[isq];
    pt->status = status ? status : sim3d_solution_noise(&sol, &p, &c, &pt->r);
    if (status) pt->r.failure = sol.failure;
  }
  if (!status) sim3d_solution_free(&sol);
}

int sim3d_sweep(const georeport_params *p, const sim3d_field *prior,
                const sim3d_config *c, const sim3d_sweep_spec *s,
                size_t first, size_t count, int threads,
                void (*progress)(size_t done, size_t total, void *),
                void *pctx, sim3d_sweep_point *out) {
  if (first + count > sim3d_sweep_count(s)) return GSL_EINVAL;
  if (count == 0) return GSL_SUCCESS;
  size_t per = s->nap * s->nsq;
  size_t sep0 = first / per, sep1 = (first + count - 1) / per;
  sweep_ctx x = {p, prior, c, s, first, count, sep0, out};
  parallel_for(sep1 - sep0 + 1, threads, run_separation, &x, progress, pctx);
  for (size_t i = 0; i < count; i++)
    if (out[i].status) return out[i].status;
  return GSL_SUCCESS;
}
