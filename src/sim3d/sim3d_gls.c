/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Generalised least squares for the coloured noise (sim3d_colored.c).
 *
 * The noise of the fitted series is white (the quantum noise, variance
 * white_var per sample) plus the coloured noise, which is drawn on the
 * DFT grid of the arc: stationary and periodic over it.  Its covariance
 * is therefore circulant, diagonal in the real DFT.  With the forward
 * transform X_k = sum_j x_j e^{-2 pi i j k / n} (GSL's halfcomplex
 * layout) the components are independent with variances
 *   DC:            n white_var                 (no coloured power at 0),
 *   Re, Im X_k:    n white_var / 2 + n S_c(f_k) / (4 dt),
 *   Nyquist:       n white_var + n S_c(f_N) / (2 dt),
 * S_c the coloured PSD of the series (sim3d_colored_psd).  Dividing each
 * component by its standard deviation whitens data and Jacobian alike;
 * ordinary least squares on the whitened problem is the GLS estimate, and
 * its gain row g_w has the formal error |g_w| (the whitened noise has unit
 * variance): the Cramer-Rao bound for this Gaussian noise.  The gain is
 * brought back to the time domain, g = F^T (g_w / sigma), so that each
 * realisation stays one dot product with the noise.  The range rate's
 * noise is the spectral derivative of all that, which the component
 * variances take as the factor (2 pi f)^2.
 *
 * The DC component is dropped (its variance taken as infinite): the
 * coloured range spectra diverge at f -> 0 and the simulation draws no
 * power below 1/arc, so the mean of the series would carry the
 * coefficient with the quantum noise alone, a gift of the arc's cut that
 * no real noise makes.  Dropping it is estimating a range bias, as a real
 * analysis does; a TDI fit's offset column, which is all DC, then leaves
 * the whitened problem (it would be rounding noise there). */
#include "sim3d/sim3d.h"
#include "sim3d_internal.h"

#include <gsl/gsl_errno.h>
#include <stdlib.h>
#include <string.h>

/* Standard deviations of the halfcomplex components.  Range rate: the
 * spectral derivative of the range noise (sim3d_spectral_derivative), so
 * every component is scaled by w = 2 pi f and the Nyquist bin, which a
 * real series' derivative cannot carry, is dropped like the DC. */
static int component_sigmas(const sim3d_solution *s, const georeport_params *p,
                            const sim3d_config *c, double white_var,
                            double *sig) {
  size_t n = s->n;
  int rate = c->obs == SIM3D_OBS_RANGE_RATE;
  double df = 1.0 / ((double)n * c->step), nn = (double)n;
  sig[0] = HUGE_VAL;
  for (size_t k = 1; 2 * k < n; k++) {
    double f = (double)k * df, d = rate ? 2.0 * M_PI * f : 1.0;
    double v = 0.5 * nn * white_var +
               nn * sim3d_colored_psd(s, p, c, f, 0) / (4.0 * c->step);
    sig[2 * k - 1] = sig[2 * k] = d * sqrt(v);
  }
  if (n % 2 == 0)
    sig[n - 1] = rate ? HUGE_VAL
                      : sqrt(nn * white_var +
                             nn * sim3d_colored_psd(s, p, c, 0.5 / c->step, 1) /
                                 (2.0 * c->step));
  for (size_t i = 1; i < n; i++)
    if (!(sig[i] > 0) || isnan(sig[i]) || (!rate && !isfinite(sig[i])))
      return GSL_EDOM;
  return GSL_SUCCESS;
}

/* The whitened Jacobian (n x np, row-major) of the columns other than the
 * offset: each transformed and divided by the component sigmas. */
static int whiten_jacobian(const sim3d_solution *s, sim3d_colored *w,
                           const double *sig, double *col, double *jw,
                           size_t *np_out) {
  size_t n = s->n, np = (size_t)s->npar, m = 0;
  size_t kept = np - (s->offset >= 0 ? 1 : 0);
  for (size_t j = 0; j < np; j++) {
    if ((int)j == s->offset) continue;
    for (size_t k = 0; k < n; k++) col[k] = s->jac[k * np + j];
    int status = gsl_fft_real_transform(col, 1, n, w->real, w->work);
    if (status) return status;
    for (size_t k = 0; k < n; k++) jw[k * kept + m] = col[k] / sig[k];
    m++;
  }
  *np_out = m;
  return GSL_SUCCESS;
}

/* g = F^T v for halfcomplex v: GSL's backward transform counts the
 * interior bins twice (conjugate pairs), F^T once. */
static int transpose_transform(sim3d_colored *w, double *v) {
  size_t n = w->n;
  for (size_t i = 1; i + (n % 2 == 0 ? 1 : 0) < n; i++) v[i] *= 0.5;
  return gsl_fft_halfcomplex_backward(v, 1, n, w->hc, w->work);
}

int sim3d_gls_gain(const sim3d_solution *s, const georeport_params *p,
                   const sim3d_config *c, double white_var, sim3d_colored *w,
                   double *gain, double *formal) {
  size_t n = s->n, np = (size_t)s->npar;
  if (w->n != n) return GSL_EBADLEN;
  double *sig = malloc(n * sizeof *sig), *col = malloc(n * sizeof *col);
  double *jw = malloc(n * np * sizeof *jw);
  int status = sig && col && jw ? GSL_SUCCESS : GSL_ENOMEM;
  if (!status) status = component_sigmas(s, p, c, white_var, sig);
  size_t m = 0;
  if (!status) status = whiten_jacobian(s, w, sig, col, jw, &m);
  sim3d_lsq q = {0};
  if (!status) status = sim3d_lsq_factor(&q, jw, n, m);
  if (!status) status = sim3d_lsq_gain(&q, gain);
  sim3d_lsq_free(&q);
  if (!status) {
    double gg = 0;
    for (size_t k = 0; k < n; k++) {
      gg += gain[k] * gain[k];
      gain[k] /= sig[k];
    }
    *formal = sqrt(gg);
    status = transpose_transform(w, gain);
  }
  free(sig);
  free(col);
  free(jw);
  return status;
}
