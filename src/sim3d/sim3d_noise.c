/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Quantum noise on the fitted series, the noise realisations and the
 * formal (Cramer-Rao) error of a solved case.
 *
 * Range: white range noise of sigma = asd sqrt(fs/2) per sample, asd the
 * link's quantum noise on the range (sim3d_range_asd: delta_QN / sqrt2 by
 * the 1D model's convention, delta_QN with SIM3D_QN_SINGLE).
 * TDI: each link's phase noise n_k is white; the delayed copy in TDIcomb,
 * n(t_k - 2 tau), is taken by linear interpolation between samples, so the
 * combination carries (2 tau / dt)(n_k - n_k-1) per link and its running
 * sum (sim3d_observe) carries (2 tau / dt)(n_k - n_-1): white, plus one
 * constant that the fit absorbs in its offset parameter.
 *
 * Optional accelerometer and laser noise (sim3d_colored.c) are added to
 * each realisation.  They are coloured: the fit is then generalised least
 * squares (sim3d_gls.c), whose formal error includes them, unless c->ols
 * asks for ordinary least squares (unbiased, but its formal error is the
 * white quantum noise's only, and the Monte Carlo scatter the precision). */
#include "sim3d/sim3d.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdlib.h>

#include "model/constants.h"
#include "model/optics.h"

/* Relative coefficient error of the least-squares fit of noise alone. */
static double fit_noise(size_t n, const double *gain, const double *noise) {
  double g = 0;
  for (size_t k = 0; k < n; k++) g += gain[k] * noise[k];
  return g;
}

/* The gain row and the formal error: ordinary least squares (s->gain)
 * for white noise, generalised least squares (sim3d_gls.c) with coloured
 * noise unless c->ols.  The OLS formal error assumes the white noise
 * alone; the gain is orthogonal to the TDI offset column, so the constant
 * part of the TDI noise drops out either way. */
static int fit_gain(const sim3d_solution *s, const georeport_params *p,
                    const sim3d_config *c, double white_var, sim3d_colored *w,
                    double *buf, const double **gain, double *formal) {
  if (w && !c->ols) {
    *gain = buf;
    return sim3d_gls_gain(s, p, c, white_var, w, buf, formal);
  }
  double gg = 0;
  for (size_t k = 0; k < s->n; k++) gg += s->gain[k] * s->gain[k];
  *gain = s->gain;
  *formal = sqrt(white_var * gg);
  return GSL_SUCCESS;
}

static void draw_noise(const sim3d_solution *s, const sim3d_config *c,
                       const double amp[2], gsl_rng *rng, double *noise) {
  if (c->obs != SIM3D_OBS_TDI) {
    for (size_t k = 0; k < s->n; k++) noise[k] = gsl_ran_gaussian(rng, amp[0]);
    return;
  }
  double first0 = gsl_ran_gaussian(rng, 1.0), first1 = gsl_ran_gaussian(rng, 1.0);
  for (size_t k = 0; k < s->n; k++) {
    double g0 = gsl_ran_gaussian(rng, 1.0), g1 = gsl_ran_gaussian(rng, 1.0);
    noise[k] = amp[0] * (g0 - first0) - amp[1] * (g1 - first1);
  }
}

/* The rms factor of the spectral derivative on white noise: the
 * range-rate noise of one sample is the range noise times this. */
static double derivative_gain(size_t n, double step) {
  double sum = 0, dw = 2.0 * M_PI / ((double)n * step);
  for (size_t k = 1; 2 * k < n; k++) sum += 2.0 * (double)(k * k) * dw * dw;
  return sqrt(sum / (double)n);
}

/* The result's fields that need no noise: geometry, noise levels and
 * the amplitudes amp of the two white terms of one fitted sample. */
static void describe(const sim3d_solution *s, const georeport_params *p,
                     const sim3d_config *c, sim3d_result *r, double amp[2]) {
  *r = (sim3d_result){.truth = s->truth, .prior = s->prior,
                      .noise_free_estimate = s->estimate, .sep12 = s->sep12,
                      .sep23 = c->nsat == 3 ? s->sep23 : 0.0,
                      .samples = s->n, .degree = s->degree,
                      .iterations = s->iterations, .parameters = s->npar};
  r->noise_free_relative_error = fabs(s->truth - s->estimate) / fabs(s->truth);
  double jj = 0;
  for (size_t k = 0; k < s->n; k++) jj += s->jac[k * (size_t)s->npar] * s->jac[k * (size_t)s->npar];
  r->partial_rms = sqrt(jj / (double)s->n);
  int nlink = c->nsat == 3 ? 2 : 1;
  double seps[2] = {s->sep12, s->sep23};
  for (int i = 0; i < nlink; i++) {
    r->delta_qn[i] = optics_delta_qn(seps[i], c->squeezed, p);
    r->range_noise[i] =
        sim3d_range_sigma(sim3d_range_asd(r->delta_qn[i], c->qn_convention), c->step);
  }
  amp[0] = r->range_noise[0];
  amp[1] = 0.0;
  if (c->obs == SIM3D_OBS_TDI) {
    /* Link 1-0 is delayed by the other arm's light time and vice versa. */
    amp[0] = 2.0 * s->sep23 / GR_C_LIGHT / c->step * r->range_noise[0];
    amp[1] = 2.0 * s->sep12 / GR_C_LIGHT / c->step * r->range_noise[1];
  }
  r->obs_noise = hypot(amp[0], amp[1]);
  if (c->obs == SIM3D_OBS_RANGE_RATE) r->obs_noise *= derivative_gain(s->n, c->step);
}

/* The standard error of sqrt(mean x) from the sums of x = dn^2 and x^2
 * over K realisations: the sample variance of x over K gives that of the
 * mean square, and d sqrt(m) = dm / (2 sqrt(m)). */
static double spread_of_rms(double sx, double sx2, int k) {
  if (k < 2 || !(sx > 0)) return (double)NAN;
  double m = sx / k, var = (sx2 / k - m * m) * k / (k - 1.0);
  return sqrt(fmax(var, 0.0) / k) / (2.0 * sqrt(m));
}

/* The noise realisations: noise has 3 s->n doubles (the series and two
 * scratch series for the coloured noise); w: FFT tables, with coloured
 * noise or the range rate. */
static int realise(const sim3d_solution *s, const georeport_params *p,
                   const sim3d_config *c, const double amp[2],
                   const double *gain, sim3d_colored *w, double *noise,
                   sim3d_result *r) {
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  /* The coloured noise has its own stream (another generator, same
   * seed), so that switching it on leaves the quantum draws of every
   * realisation unchanged. */
  int colored = c->accel_noise || c->laser_noise;
  gsl_rng *crng = colored ? gsl_rng_alloc(gsl_rng_taus2) : NULL;
  int status = rng && (!colored || crng) ? GSL_SUCCESS : GSL_ENOMEM;
  if (rng) gsl_rng_set(rng, c->seed);
  if (crng) gsl_rng_set(crng, c->seed);
  /* Linearised: no noise-free estimate, the truth stands in for it. */
  double base = isnan(s->estimate) ? s->truth : s->estimate;
  double sum = 0, sum2 = 0, sumn = 0, sumn4 = 0;
  for (int k = 0; !status && k < c->realisations; k++) {
    draw_noise(s, c, amp, rng, noise);
    if (crng) status = sim3d_colored_add(s, p, c, w, crng, noise + s->n,
                                         noise + 2 * s->n, noise);
    if (!status && c->obs == SIM3D_OBS_RANGE_RATE)
      status = sim3d_spectral_derivative(w, c->step, noise);
    double dn = fit_noise(s->n, gain, noise);
    sumn += dn * dn;
    sumn4 += dn * dn * dn * dn;
    /* Not (est - truth) / truth: at 1e-16 relative, est cannot hold the
     * noise part (one ulp of C is 1.1e-16 of it). */
    double e = (base - s->truth) / s->truth + dn;
    if (k == 0) r->estimate = base + dn * s->truth;
    sum += fabs(e);
    sum2 += e * e;
  }
  r->realisations = c->realisations;
  r->relative_error = sum / c->realisations;
  r->rms_relative_error = sqrt(sum2 / c->realisations);
  r->noise_relative_error = sqrt(sumn / c->realisations);
  r->noise_relative_error_se = spread_of_rms(sumn, sumn4, c->realisations);
  r->precision = 1.0 / r->relative_error;
  if (rng) gsl_rng_free(rng);
  if (crng) gsl_rng_free(crng);
  return status;
}

int sim3d_solution_noise(const sim3d_solution *s, const georeport_params *p,
                         const sim3d_config *c, sim3d_result *r) {
  int rate = c->obs == SIM3D_OBS_RANGE_RATE;
  /* The range rate's noise is never white: no OLS formal error for it. */
  if (rate && c->ols) {
    r->failure = "the range rate is fitted by GLS only";
    return GSL_EINVAL;
  }
  double amp[2];
  describe(s, p, c, r, amp);
  /* the series, two scratch series for the coloured noise, the GLS gain */
  int colored = c->accel_noise || c->laser_noise;
  double *buf = malloc(4 * s->n * sizeof *buf);
  sim3d_colored *w = colored || rate ? sim3d_colored_alloc(s->n) : NULL;
  const double *gain = NULL;
  int status = buf && (!(colored || rate) || w) ? GSL_SUCCESS : GSL_ENOMEM;
  /* The unknown is C / C_truth: its sigma is the relative error. */
  if (!status)
    status = fit_gain(s, p, c, amp[0] * amp[0] + amp[1] * amp[1], w,
                      buf + 3 * s->n, &gain, &r->formal_relative_error);
  if (!status && !c->noise_free && c->realisations >= 1) {
    status = realise(s, p, c, amp, gain, w, buf, r);
  } else {
    r->estimate = s->estimate;
    r->relative_error = r->rms_relative_error = r->noise_free_relative_error;
    r->precision = 1.0 / r->relative_error;
  }
  free(buf);
  sim3d_colored_free(w);
  if (status) r->failure = "drawing the noise realisations and fitting them";
  return status;
}

int sim3d_run(const georeport_params *p, const sim3d_field *prior,
              const sim3d_config *c, sim3d_result *r) {
  sim3d_solution s;
  int status = sim3d_solve(p, prior, c, &s);
  if (status) {
    r->failure = s.failure;
    return status;
  }
  status = sim3d_solution_noise(&s, p, c, r);
  sim3d_solution_free(&s);
  return status;
}
