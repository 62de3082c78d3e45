/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Coloured noise of the 3D simulation: accelerometer and laser phase
 * noise as range noise, drawn in the frequency domain.
 *
 * A Fourier coefficient z_k (k = 1 .. n/2) of the unnormalised backward
 * transform x_j = sum_k z_k e^{+2 pi i j k / n} contributes, with its
 * conjugate partner z_{n-k}, a variance 4 E|Re z_k|^2 to x; the one-sided
 * PSD S carries S(f_k) df with df = 1 / (n step), so Re and Im of z_k are
 * Gaussians of variance S / (4 n step).  The Nyquist bin (n even) is real
 * and covers half a bin: variance S / (2 n step).  z_0 = 0 and no power
 * below 1/arc: the arc sets the lowest frequency (high-pass at 1/arc).
 *
 * Accelerometer noise: each satellite gets an independent displacement
 * noise U_i along the line of sight with ASD spectra_an_single/(2 pi f)^2
 * (the double integral of its acceleration noise); the formation is
 * along track, so the links are collinear: n10 = U0 - U1, n12 = U1 - U2.
 * Laser noise: one laser at the measuring satellite 1, phase p(t) as a
 * length with ASD spectra_laser_raw/(2 pi f)^2; a round-trip link of
 * delay d measures p(t - d) - p(t), i.e. transfer e^{-i w d} - 1, whose
 * ASD is spectra_lpn at small f.  The delays are the nominal 2 L / c.
 *
 * Into the fitted series a link noise n enters as n (range) or, in the
 * TDI running sum of sim3d_observe, as (d_other / step) n (sim3d_noise.c):
 * S = (d12 n10 - d10 n12) / step.  For the laser that is
 * p [d12 (e^{-i w d10} - 1) - d10 (e^{-i w d12} - 1)] / step, which
 * vanishes for equal arms (and is second order in w d for unequal ones):
 * the TDI cancellation.  All combinations are linear, so they are formed
 * on the Fourier coefficients and one inverse FFT gives the sum. */
#include "sim3d/sim3d.h"
#include "sim3d_internal.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_fft_halfcomplex.h>
#include <gsl/gsl_fft_real.h>
#include <gsl/gsl_randist.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "model/constants.h"
#include "model/spectra.h"

sim3d_colored *sim3d_colored_alloc(size_t n) {
  if (n < 2) return NULL;
  sim3d_colored *w = calloc(1, sizeof *w);
  if (!w) return NULL;
  w->n = n;
  w->real = gsl_fft_real_wavetable_alloc(n);
  w->hc = gsl_fft_halfcomplex_wavetable_alloc(n);
  w->work = gsl_fft_real_workspace_alloc(n);
  if (!w->real || !w->hc || !w->work) {
    sim3d_colored_free(w);
    return NULL;
  }
  return w;
}

void sim3d_colored_free(sim3d_colored *w) {
  if (!w) return;
  if (w->real) gsl_fft_real_wavetable_free(w->real);
  if (w->hc) gsl_fft_halfcomplex_wavetable_free(w->hc);
  if (w->work) gsl_fft_real_workspace_free(w->work);
  free(w);
}

void sim3d_colored_draw(const sim3d_colored *w, double step, sim3d_asd_fn asd,
                        const void *ctx, gsl_rng *rng, double *hc) {
  size_t n = w->n;
  double df = 1.0 / ((double)n * step);
  hc[0] = 0.0;
  for (size_t k = 1; 2 * k < n; k++) {
    double a = asd((double)k * df, ctx), sigma = a * sqrt(0.25 * df);
    hc[2 * k - 1] = gsl_ran_gaussian(rng, sigma);
    hc[2 * k] = gsl_ran_gaussian(rng, sigma);
  }
  if (n % 2 == 0) hc[n - 1] = gsl_ran_gaussian(rng, asd(0.5 / step, ctx) * sqrt(0.5 * df));
}

int sim3d_colored_series(sim3d_colored *w, double *hc) {
  return gsl_fft_halfcomplex_backward(hc, 1, w->n, w->hc, w->work);
}

int sim3d_colored_periodogram(sim3d_colored *w, double step, double *x,
                              double *psd) {
  size_t n = w->n;
  int status = gsl_fft_real_transform(x, 1, n, w->real, w->work);
  if (status) return status;
  double norm = 2.0 * step / (double)n;
  psd[0] = 0.5 * norm * x[0] * x[0];
  for (size_t k = 1; 2 * k < n; k++)
    psd[k] = norm * (x[2 * k - 1] * x[2 * k - 1] + x[2 * k] * x[2 * k]);
  if (n % 2 == 0) psd[n / 2] = norm * x[n - 1] * x[n - 1];
  return GSL_SUCCESS;
}

static double w2(double f) { return 4.0 * M_PI * M_PI * f * f; }

double sim3d_accel_range_asd(double f, const void *params) {
  return spectra_an_single(f, params) / w2(f);
}

double sim3d_laser_range_asd(double f, const void *params) {
  return spectra_laser_raw(f, params) / w2(f);
}

/* acc += g * hc, real weight, on every bin. */
static void add_scaled(size_t n, double g, const double *hc, double *acc) {
  for (size_t k = 0; k < n; k++) acc[k] += g * hc[k];
}

/* acc += H(f) * hc for a complex transfer H = hr + i hi per bin; the
 * real Nyquist bin takes Re H (a real series cannot carry its phase). */
typedef void (*transfer_fn)(double f, const double d[2], double step, double *hr,
                            double *hi);

static void add_filtered(size_t n, double step, transfer_fn h, const double d[2],
                         const double *hc, double *acc) {
  double df = 1.0 / ((double)n * step), hr, hi;
  for (size_t k = 1; 2 * k < n; k++) {
    h((double)k * df, d, step, &hr, &hi);
    double re = hc[2 * k - 1], im = hc[2 * k];
    acc[2 * k - 1] += hr * re - hi * im;
    acc[2 * k] += hr * im + hi * re;
  }
  if (n % 2 == 0) {
    h(0.5 / step, d, step, &hr, &hi);
    acc[n - 1] += hr * hc[n - 1];
  }
}

/* e^{-i w d} - 1, computed as -2 sin^2(w d / 2) - i sin(w d) so that the
 * tiny w d (~1e-5) does not lose its digits to the 1. */
static void link_transfer(double f, double d, double *hr, double *hi) {
  double x = 2.0 * M_PI * f * d, s = sin(0.5 * x);
  *hr = -2.0 * s * s;
  *hi = -sin(x);
}

/* Two-satellite range: link 1-0 of delay d[0]. */
static void range_laser(double f, const double d[2], double step, double *hr,
                        double *hi) {
  (void)step;
  link_transfer(f, d[0], hr, hi);
}

/* TDI running sum: [d12 (link 1-0) - d10 (link 1-2)] / step. */
static void tdi_laser(double f, const double d[2], double step, double *hr,
                      double *hi) {
  double ar, ai, br, bi;
  link_transfer(f, d[0], &ar, &ai);
  link_transfer(f, d[1], &br, &bi);
  *hr = (d[1] * ar - d[0] * br) / step;
  *hi = (d[1] * ai - d[0] * bi) / step;
}

/* Weights of the satellites' accelerometer noises U0, U1, U2 in the
 * fitted series: n10 = U0 - U1 (range) or (d12 n10 - d10 n12) / step with
 * n12 = U1 - U2 (TDI); d the round-trip delays of links 1-0 and 1-2. */
static void accel_weights(const sim3d_config *c, const double d[2],
                          double g[SIM3D_MAX_SAT]) {
  g[0] = 1.0;
  g[1] = -1.0;
  g[2] = 0.0;
  if (c->obs == SIM3D_OBS_TDI) {
    g[0] = d[1] / c->step;
    g[1] = -(d[1] + d[0]) / c->step;
    g[2] = d[0] / c->step;
  }
}

/* The formations the weights know: two satellites on one link, or three
 * with TDI (g[] has SIM3D_MAX_SAT entries). */
static int flies(const sim3d_config *c) {
  return c->nsat == 2 || (c->nsat == 3 && c->obs == SIM3D_OBS_TDI);
}

static void link_delays(const sim3d_solution *s, double d[2]) {
  d[0] = 2.0 * s->sep12 / GR_C_LIGHT;
  d[1] = 2.0 * s->sep23 / GR_C_LIGHT;
}

int sim3d_colored_add(const sim3d_solution *s, const georeport_params *p,
                      const sim3d_config *c, sim3d_colored *w, gsl_rng *rng,
                      double *hc, double *acc, double *noise) {
  if (!c->accel_noise && !c->laser_noise) return GSL_SUCCESS;
  if (!flies(c)) return GSL_EINVAL;
  if (w->n != s->n) return GSL_EBADLEN;
  size_t n = s->n;
  double d[2], g[SIM3D_MAX_SAT];
  link_delays(s, d);
  memset(acc, 0, n * sizeof *acc);
  if (c->accel_noise) {
    accel_weights(c, d, g);
    for (int i = 0; i < c->nsat; i++) {
      sim3d_colored_draw(w, c->step, sim3d_accel_range_asd, p, rng, hc);
      add_scaled(n, g[i], hc, acc);
    }
  }
  if (c->laser_noise) {
    sim3d_colored_draw(w, c->step, sim3d_laser_range_asd, p, rng, hc);
    add_filtered(n, c->step, c->obs == SIM3D_OBS_TDI ? tdi_laser : range_laser,
                 d, hc, acc);
  }
  int status = sim3d_colored_series(w, acc);
  if (status) return status;
  for (size_t k = 0; k < n; k++) noise[k] += acc[k];
  return GSL_SUCCESS;
}

double sim3d_colored_psd(const sim3d_solution *s, const georeport_params *p,
                         const sim3d_config *c, double f, int nyquist) {
  double d[2], g[SIM3D_MAX_SAT], psd = 0.0;
  if (!flies(c)) return (double)NAN;
  link_delays(s, d);
  if (c->accel_noise) {
    double a = sim3d_accel_range_asd(f, p), sum = 0.0;
    accel_weights(c, d, g);
    for (int i = 0; i < c->nsat; i++) sum += g[i] * g[i];
    psd += sum * a * a;
  }
  if (c->laser_noise) {
    double a = sim3d_laser_range_asd(f, p), hr, hi;
    (c->obs == SIM3D_OBS_TDI ? tdi_laser : range_laser)(f, d, c->step, &hr, &hi);
    /* add_filtered's real Nyquist bin keeps Re H only. */
    psd += (hr * hr + (nyquist ? 0.0 : hi * hi)) * a * a;
  }
  return psd;
}

/* In place: x <- the derivative of the band-limited series x, by
 * multiplying its DFT by i 2 pi f (the DC and the Nyquist bin, which a
 * real derivative cannot carry, set to 0). */
int sim3d_spectral_derivative(sim3d_colored *w, double step, double *x) {
  size_t n = w->n;
  int status = gsl_fft_real_transform(x, 1, n, w->real, w->work);
  if (status) return status;
  double dw = 2.0 * M_PI / ((double)n * step);
  x[0] = 0.0;
  for (size_t k = 1; 2 * k < n; k++) {
    double re = x[2 * k - 1], im = x[2 * k], om = (double)k * dw;
    x[2 * k - 1] = -om * im;
    x[2 * k] = om * re;
  }
  if (n % 2 == 0) x[n - 1] = 0.0;
  return gsl_fft_halfcomplex_inverse(x, 1, n, w->hc, w->work);
}
