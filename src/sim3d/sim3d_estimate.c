/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Estimation of one coefficient and, optionally, the initial states
 * (appendix apen:phaseestSNL).
 *
 * Partials from the variational equations along the prior orbit
 * (sim3d_variational.c), one propagation for all parameters; the tests
 * check them against differenced re-propagated orbits.  The fit is
 * Gauss-Newton with those fixed partials (the chord method) on the
 * noise-free truth: each iteration re-propagates the model at the
 * current estimate as Encke deviations from the prior orbit (coefficient
 * change and initial-state corrections, sim3d_encke.c) until the
 * coefficient's step is below 1e-12 relative or stops contracting (the
 * numerical floor: 1e-15 relative on one orbit, 1e-13 to 1e-10 on one
 * day).  The least squares (sim3d_lsq.c) factor the Jacobian once per
 * case.
 *
 * Noise realisations add the least-squares response to the noise alone,
 * the estimator linearised at the converged point: exact to first order
 * in the noise, and what lets a sweep reuse one solution for every noise
 * level.  That response of the coefficient is the gain row
 * g = Q R^-T e_0 / d_0 (d_0 the coefficient column's scale), so that
 * (C^ - C)/C = g . noise and the formal error is sigma |g|. */
#include "sim3d/sim3d.h"
#include "sim3d_internal.h"

#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define FIT_TOL 1e-12       /* relative step that ends the iteration */
#define FIT_MAX_ITER 6

void sim3d_config_default(sim3d_config *c) {
  memset(c, 0, sizeof *c);
  c->coef = (sim3d_coef){0, 5, 5};
  c->change = 0.01;
  c->degree = 10;
  c->arc = 86400.0;
  c->step = 5.0;
  c->realisations = 10;
  c->seed = 1;
  c->nsat = 2;
  c->obs = SIM3D_OBS_RANGE;
  c->inclination = 89.0 * M_PI / 180.0;
  sim3d_tolerance_default(&c->tol);
}

void sim3d_solution_free(sim3d_solution *s) {
  free(s->jac);
  free(s->gain);
  s->jac = s->gain = NULL;
}

typedef struct {
  const sim3d_config *c;
  sim3d_field f;      /* the prior, truncated to the degree          */
  double prior;
  double y0[6 * SIM3D_MAX_SAT];
  sim3d_lsq lsq;      /* the Jacobian's QR                           */
  sim3d_colored *fft; /* range rate: the spectral derivative's tables */
} case_ctx;

static int nstates(const sim3d_config *c) { return c->states ? 6 * c->nsat : 0; }

/* The range rate is derived from the measured range, as from the phase:
 * its series is the range series' spectral derivative, the same operator
 * as on its noise (sim3d_noise.c), so that signal and noise agree and the
 * range rate carries the range's information less its mean.  Returns the
 * observable to form before that. */
static sim3d_obs formed(const sim3d_config *c) {
  return c->obs == SIM3D_OBS_RANGE_RATE ? SIM3D_OBS_RANGE : c->obs;
}

static int derive(const case_ctx *x, double *series) {
  return x->fft ? sim3d_spectral_derivative(x->fft, x->c->step, series)
                : GSL_SUCCESS;
}

/* The noise-free observations for coefficient value v and initial-state
 * corrections dy0 (NULL: none), as the change from the prior orbit's. */
static int observe_at(case_ctx *x, double v, const double *dy0, double *out) {
  sim3d_track ref, dev;
  int status = sim3d_propagate_deviation(&x->f, &x->c->coef, v - x->prior,
                                         x->c->nsat, x->y0, dy0, x->c->arc,
                                         x->c->step, &x->c->tol, &ref, &dev);
  if (!status) status = sim3d_observe_change(&ref, &dev, formed(x->c), out);
  if (!status) status = derive(x, out);
  sim3d_track_free(&ref);
  sim3d_track_free(&dev);
  return status;
}

/* The Jacobian's columns from the sensitivities; the coefficient's per
 * unit of C / C_truth, so that its unknown is O(0.01). */
static int partials(case_ctx *x, sim3d_solution *s) {
  const sim3d_config *c = x->c;
  sim3d_track ref;
  sim3d_sensitivity sens;
  int status = sim3d_propagate_sensitivity(&x->f, &c->coef, c->nsat, x->y0,
                                           c->states, c->arc, c->step, &c->tol,
                                           &ref, &sens);
  if (status) {
    s->failure = "propagating the prior orbit and its partials";
    return status;
  }
  size_t n = s->n, np = (size_t)s->npar;
  double *col = malloc(n * sizeof *col);
  status = col ? GSL_SUCCESS : GSL_ENOMEM;
  for (int j = 0; !status && j < sens.npar; j++) {
    status = sim3d_observe_linear(&ref, &sens.col[j], formed(c), col);
    if (!status) status = derive(x, col);
    double f = j == 0 ? s->truth : 1.0;
    for (size_t k = 0; !status && k < n; k++) s->jac[k * np + (size_t)j] = f * col[k];
  }
  if (status) s->failure = "forming the partials";
  /* TDI: the running sum's unknown constant. */
  if (np > (size_t)sens.npar)
    for (size_t k = 0; k < n; k++) s->jac[k * np + np - 1] = 1.0;
  free(col);
  sim3d_sensitivity_free(&sens);
  sim3d_track_free(&ref);
  return status;
}

/* Gauss-Newton on the noise-free truth. */
static int iterate(case_ctx *x, sim3d_solution *s) {
  size_t n = s->n, np = (size_t)s->npar;
  int ns = nstates(x->c);
  double *truth = malloc(n * sizeof *truth), *cur = calloc(n, sizeof *cur);
  double *r = malloc(n * sizeof *r), *dx = malloc(np * sizeof *dx);
  double dy0[6 * SIM3D_MAX_SAT] = {0}, offset = 0.0;
  int status = truth && cur && r && dx ? GSL_SUCCESS : GSL_ENOMEM;
  if (!status) status = observe_at(x, s->truth, NULL, truth);
  if (status) s->failure = "propagating the truth orbit";
  /* The model at the prior is the prior orbit itself: cur = 0. */
  double est = s->prior, last = HUGE_VAL;
  for (s->iterations = 0; !status && s->iterations < FIT_MAX_ITER;) {
    for (size_t k = 0; k < n; k++) r[k] = truth[k] - cur[k] - offset;
    status = sim3d_lsq_solve(&x->lsq, r, dx);
    if (status) {
      s->failure = "a Gauss-Newton least-squares step";
      break;
    }
    est += dx[0] * s->truth;
    for (int j = 0; j < ns; j++) dy0[j] += dx[1 + j];
    if (np > (size_t)(1 + ns)) offset += dx[np - 1];
    s->iterations++;
    /* Converged, or no longer contracting: the steps are then the
     * rounding noise of the orbits (the floor), and more propagations
     * would only wander within it. */
    if (fabs(dx[0]) < FIT_TOL || fabs(dx[0]) > 0.5 * last) break;
    last = fabs(dx[0]);
    status = observe_at(x, est, ns ? dy0 : NULL, cur);
    if (status) s->failure = "re-propagating the model orbit in a Gauss-Newton iteration";
  }
  s->estimate = est;
  free(truth);
  free(cur);
  free(r);
  free(dx);
  return status;
}

static int solve_case(case_ctx *x, sim3d_solution *s) {
  int status = partials(x, s);
  if (status) return status;
  status = sim3d_lsq_factor(&x->lsq, s->jac, s->n, (size_t)s->npar);
  if (!status) status = sim3d_lsq_gain(&x->lsq, s->gain);
  if (status) {
    /* the partials are not independent (e.g. a coefficient the arc
     * cannot tell from the initial states) */
    s->failure = "the least-squares factorisation of the partials";
    sim3d_lsq_free(&x->lsq);
    return status;
  }
  if (!status && x->c->linearised) s->estimate = (double)NAN;
  else if (!status) status = iterate(x, s);
  sim3d_lsq_free(&x->lsq);
  return status;
}

int sim3d_solve(const georeport_params *p, const sim3d_field *prior,
                const sim3d_config *c, sim3d_solution *s) {
  memset(s, 0, sizeof *s);
  int degree = c->degree < prior->nmax ? c->degree : prior->nmax;
  if (c->coef.n > degree || (c->nsat != 2 && c->nsat != 3) ||
      (c->obs == SIM3D_OBS_TDI) != (c->nsat == 3) || !(c->step > 0) ||
      !(c->arc >= 2.0 * c->step)) {
    s->failure = "checking the simulation settings";
    return GSL_EINVAL;
  }
  case_ctx x = {.c = c};
  int status = sim3d_field_copy(&x.f, prior, degree);
  if (status) return status;
  s->prior = x.prior = *sim3d_coef_slot(&x.f, &c->coef);
  s->truth = s->prior * (1.0 + c->change);
  s->degree = degree;
  s->sep12 = p->L12;
  s->sep23 = p->L23;
  if (s->truth == 0.0 || !isfinite(s->truth)) {
    /* E = |C - C^| / C needs C != 0. */
    s->failure = "the coefficient's prior value is 0";
    sim3d_field_free(&x.f);
    return GSL_EDOM;
  }
  if (sim3d_geometry_check(p, &x.f, c)) {
    s->failure = "placing the satellites: a separation exceeds the orbit's diameter, "
                 "or the orbit is too short for the integration step";
    sim3d_field_free(&x.f);
    return GSL_EDOM;
  }
  double sep[2] = {p->L12, p->L23};
  sim3d_initial_states(&x.f, p->h, c->inclination, c->nsat, sep, x.y0);
  s->n = sim3d_sample_count(c->arc, c->step);
  s->npar = 1 + nstates(c) + (c->obs == SIM3D_OBS_TDI ? 1 : 0);
  s->offset = c->obs == SIM3D_OBS_TDI ? s->npar - 1 : -1;
  s->jac = malloc(s->n * (size_t)s->npar * sizeof *s->jac);
  s->gain = malloc(s->n * sizeof *s->gain);
  x.fft = c->obs == SIM3D_OBS_RANGE_RATE ? sim3d_colored_alloc(s->n) : NULL;
  status = s->jac && s->gain && (x.fft || c->obs != SIM3D_OBS_RANGE_RATE)
               ? solve_case(&x, s)
               : GSL_ENOMEM;
  sim3d_colored_free(x.fft);
  sim3d_field_free(&x.f);
  if (status) sim3d_solution_free(s);
  return status;
}
