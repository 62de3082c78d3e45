/* Estimation of one coefficient (appendix apen:phaseestSNL).
 *
 * Partials by differencing re-propagated orbits: d obs / dC is the
 * central difference of two propagations at C0 (1 +- 1e-3), the same
 * integrator, fixed step sequence and sampling as the truth, so that
 * integration errors common to both cancel.  Every propagation is the
 * deviation from the prior orbit (Encke, sim3d_encke.c).  The fit
 * (Gauss-Newton with that fixed partial, the chord method) iterates on
 * the noise-free truth series until the step is below 1e-12 relative or
 * stops contracting (the floor);
 * the range is so nearly linear in one coefficient that this takes 2-3
 * propagations.  Measured noise-free floor: 1e-15 relative on one orbit,
 * 1e-13 to 1e-10 on one day.  Noise realisations then add the weighted
 * least-squares solution of the noise alone, which is the estimator
 * linearised at the converged point: exact to first order in the noise,
 * and what lets a sweep reuse one solution for every noise level. */
#include "georeport/sim3d.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_multifit.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>


#define PARTIAL_STEP 1e-3   /* relative step of the central difference */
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
  s->jac = NULL;
}

typedef struct {
  const sim3d_config *c;
  sim3d_field f;      /* the prior, truncated to the degree          */
  double prior;
  double y0[6 * SIM3D_MAX_SAT];
} case_ctx;

/* The noise-free observations for coefficient value v, as the change
 * from the prior's (Encke: see sim3d_encke.c). */
static int observe_at(case_ctx *x, double v, double *out) {
  sim3d_track ref, dev;
  int status = sim3d_propagate_deviation(&x->f, &x->c->coef, v - x->prior,
                                         x->c->nsat, x->y0, x->c->arc,
                                         x->c->step, &x->c->tol, &ref, &dev);
  if (!status) status = sim3d_observe_change(&ref, &dev, x->c->obs, out);
  sim3d_track_free(&ref);
  sim3d_track_free(&dev);
  return status;
}

/* Weighted (w = 1) least squares of y on the partials; dx[0] is the
 * relative coefficient step. */
static int fit(const sim3d_solution *s, const double *y, double *dx) {
  gsl_matrix_const_view X = gsl_matrix_const_view_array(s->jac, s->n, (size_t)s->npar);
  gsl_vector_const_view Y = gsl_vector_const_view_array(y, s->n);
  gsl_vector *c = gsl_vector_alloc((size_t)s->npar);
  gsl_matrix *cov = gsl_matrix_alloc((size_t)s->npar, (size_t)s->npar);
  gsl_multifit_linear_workspace *w = gsl_multifit_linear_alloc(s->n, (size_t)s->npar);
  int status = GSL_ENOMEM;
  double chisq;
  if (c && cov && w) {
    status = gsl_multifit_linear(&X.matrix, &Y.vector, c, cov, &chisq, w);
    for (int i = 0; i < s->npar; i++) dx[i] = gsl_vector_get(c, (size_t)i);
  }
  gsl_multifit_linear_free(w);
  gsl_matrix_free(cov);
  gsl_vector_free(c);
  return status;
}

static int solve_case(case_ctx *x, sim3d_solution *s) {
  size_t n = s->n;
  double *truth = malloc(n * sizeof *truth), *cur = malloc(n * sizeof *cur);
  double *plus = malloc(n * sizeof *plus), *r = malloc(n * sizeof *r);
  int status = truth && cur && plus && r ? GSL_SUCCESS : GSL_ENOMEM;
  double h = PARTIAL_STEP * s->truth;
  if (!status) status = observe_at(x, s->truth, truth);
  if (!status) status = observe_at(x, s->prior + h, plus);
  if (!status) status = observe_at(x, s->prior - h, cur);
  if (!status) {
    /* Columns are d obs / d(C / C_truth), so the unknown is O(0.01). */
    for (size_t k = 0; k < n; k++) {
      s->jac[k * (size_t)s->npar] = (plus[k] - cur[k]) / (2.0 * PARTIAL_STEP);
      if (s->npar > 1) s->jac[k * (size_t)s->npar + 1] = 1.0;
      /* The mean of the two is obs(C0) (= 0: the change from the prior)
       * to O(h^2); the iteration corrects the rest with propagations. */
      cur[k] = 0.5 * (plus[k] + cur[k]);
    }
  }
  double est = s->prior;
  double last = HUGE_VAL;
  for (s->iterations = 0; !status && s->iterations < FIT_MAX_ITER;) {
    double dx[2];
    for (size_t k = 0; k < n; k++) r[k] = truth[k] - cur[k];
    status = fit(s, r, dx);
    if (status) break;
    est += dx[0] * s->truth;
    s->iterations++;
    /* Converged, or no longer contracting: the steps are then the
     * rounding noise of the orbits (the floor), and more propagations
     * would only wander within it. */
    if (fabs(dx[0]) < FIT_TOL || fabs(dx[0]) > 0.5 * last) break;
    last = fabs(dx[0]);
    status = observe_at(x, est, cur);
  }
  s->estimate = est;
  free(truth);
  free(cur);
  free(plus);
  free(r);
  return status;
}

int sim3d_solve(const georeport_params *p, const sim3d_field *prior,
                const sim3d_config *c, sim3d_solution *s) {
  memset(s, 0, sizeof *s);
  int degree = c->degree < prior->nmax ? c->degree : prior->nmax;
  if (c->coef.n > degree || (c->nsat != 2 && c->nsat != 3) ||
      (c->obs == SIM3D_OBS_TDI) != (c->nsat == 3) || !(c->step > 0) ||
      !(c->arc >= 2.0 * c->step))
    return GSL_EINVAL;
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
    sim3d_field_free(&x.f);
    return GSL_EDOM;
  }
  double sep[2] = {p->L12, p->L23};
  sim3d_initial_states(&x.f, p->h, c->inclination, c->nsat, sep, x.y0);
  s->n = (size_t)floor(c->arc / c->step + 1e-9) + 1;
  /* TDI: the summed series carries an unknown constant (see noise). */
  s->npar = c->obs == SIM3D_OBS_TDI ? 2 : 1;
  s->jac = malloc(s->n * (size_t)s->npar * sizeof *s->jac);
  status = s->jac ? solve_case(&x, s) : GSL_ENOMEM;
  sim3d_field_free(&x.f);
  if (status) sim3d_solution_free(s);
  return status;
}
