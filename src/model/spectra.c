/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Signal and noise spectra of the 1D model ("Measurement noise"). */
#include "model/spectra.h"

#include <gsl/gsl_math.h>
#include <gsl/gsl_sf_bessel.h>
#include <math.h>

#include "model/constants.h"

/* K0 as gsl_sf_bessel_K0 computes it: above 2 it is K0_scaled(x) e^-x,
 * which gsl_sf_bessel_K0_e multiplies with error propagation
 * (gsl_sf_exp_mult_err_e) that costs more than the exponential; the
 * value is the same to rounding. */
static double bessel_k0(double x) {
  if (x <= 2.0) return gsl_sf_bessel_K0(x);
  return gsl_sf_bessel_K0_scaled(x) * exp(-x);
}

/* acc_0: a(f) = 4 pi i f G M / v0^2 K0(2 pi f / f_h), f_h = v0 / h. */
double spectra_single_signal(double f, const georeport_params *p) {
  double x = 2.0 * M_PI * f * p->h / p->v0;
  if (f <= 0.0 || x > 700.0) return 0.0; /* K0 underflows */
  return 4.0 * M_PI * f * p->G * p->M / (p->v0 * p->v0) * bessel_k0(x);
}

/* eq:acc_twosat (16 pi: the main text's "twice the phase", erratum 1). */
double spectra_pair_signal(double f, double L, const georeport_params *p) {
  return 2.0 * spectra_single_signal(f, p) *
         fabs(2.0 * sin(M_PI * f * L / p->v0));
}

/* eq:acc_TDIsat: 64 pi f G M/v0^2 K0 sin^2(2 pi f/f_L) |sin(pi f/f_c)|. */
double spectra_tdi_signal(double f, double L, const georeport_params *p) {
  double s = sin(M_PI * f * L / p->v0);
  return 16.0 * spectra_single_signal(f, p) * s * s *
         fabs(sin(2.0 * M_PI * f * L / GR_C_LIGHT));
}

double spectra_an_single(double f, const georeport_params *p) {
  double r = p->fk / f;
  return p->a0 * sqrt(1.0 + r * r);
}

/* an_aspec: the sqrt 2 counts the two accelerometers of a link. */
double spectra_an(double f, const georeport_params *p) {
  return M_SQRT2 * spectra_an_single(f, p);
}

/* lpn_aspec (requirement) and lpn_aspec2 (thermal), both linear in L. */
double spectra_lpn(double f, double L, const georeport_params *p) {
  double w2 = 4.0 * M_PI * M_PI * f * f;
  if (p->lpn_model == LPN_THERMAL) return w2 * p->xT * L / sqrt(f);
  if (p->lpn_model == LPN_REQUIREMENT) {
    double r1 = GR_LPN_REQ_F1 / f, r2 = GR_LPN_REQ_F2 / f;
    return p->xc * sqrt(1.0 + r1 * r1) * sqrt(1.0 + r2 * r2) *
           (L / GR_LPN_REQ_LREF) * w2;
  }
  return 0.0;
}

/* lpnScaleLin: the link sees |1 - e^{-i 4 pi f tau}| ~ 4 pi f L / c times
 * the laser's own noise, so the laser alone is S_LPN c / (4 pi f L). */
double spectra_laser_raw(double f, const georeport_params *p) {
  const double L = 1.0; /* any length: S_LPN is linear in L */
  return spectra_lpn(f, L, p) * GR_C_LIGHT / (4.0 * M_PI * f * L);
}

/* sn_aspec: the sqrt 2 counts the two measurements of a link. */
double spectra_qn(double f, double delta_qn) {
  return M_SQRT2 * 4.0 * M_PI * M_PI * f * f * delta_qn;
}

/* NGfreqspec, assumed linear in the distance d (main text). */
double spectra_ng(double f, double d, const georeport_params *p) {
  double r = f / p->ng_fn, q = 1.0 + r * r;
  return p->ng_an / (q * q * q) * (d / GR_NG_LREF) * p->drag_factor;
}

/* Erratum 4: the three readings of the left-over laser noise. */
double spectra_lpn_leftover(double f, const georeport_params *p) {
  switch (p->leftover_lpn) {
    case LEFTOVER_PESSIMISTIC: /* the model at an arm of 8 delta_pos */
      return spectra_lpn(f, 8.0 * p->delta_pos, p);
    case LEFTOVER_RAW:         /* first order in the raw laser noise */
      return 2.0 * p->delta_pos / p->L12 * spectra_lpn(f, p->L12, p);
    default:                   /* the main text: 8 pi delta f S_LPN^1/2 */
      return 8.0 * M_PI * (p->delta_pos / GR_C_LIGHT) * f *
             spectra_lpn(f, p->L12, p);
  }
}

double spectra_tdi_noise_factor(double f, double L, const georeport_params *p) {
  double k = p->tdi_noise == TDI_NOISE_PUBLISHED ? 2.0 : 1.0;
  return 2.0 * M_SQRT2 * fabs(sin(k * 2.0 * M_PI * f * L / GR_C_LIGHT));
}

double spectra_band_fmax(const georeport_params *p) {
  if (p->fmax > 0.0) return p->fmax;
  return GR_K0_CUTOFF * p->v0 / (2.0 * M_PI * p->h);
}
