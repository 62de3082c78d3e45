/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Appendix sec:loss: Gaussian beam, aperture, pointing, squeezing and the
 * quantum-noise level of one link. */
#include "model/optics.h"

#include <gsl/gsl_math.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_sf_gamma.h>
#include <math.h>

#include "model/constants.h"

double optics_rayleigh_range(double w0, double wavelength) {
  return M_PI * w0 * w0 / wavelength;
}

double optics_beam_radius(double L, double w0, double wavelength) {
  return w0 * hypot(1.0, L / optics_rayleigh_range(w0, wavelength));
}

/* expm1 keeps the tiny transmissions of long arms exact. */
double optics_transmission_centred(double a, double w) {
  return -expm1(-2.0 * a * a / (w * w));
}

/* eta = sum_k Poisson(k; y) P(k+1, x), y = 2 d^2/w^2, x = 2 a^2/w^2.  Each
 * bracket of the printed series, 1 - e^{-x} sum_{i<=k} x^i/i!, is the
 * regularised lower incomplete gamma P(k+1, x), which GSL evaluates
 * without the cancellation of the literal form.  The terms are log-concave
 * in k (both factors are), so once their ratio t_{k+1}/t_k = y/(k+1)
 * P(k+2,x)/P(k+1,x) is below 1/2 the rest sums to less than the last
 * term: the sum stops there when that term is below 1e-17 of the sum, or
 * when the Poisson tail is (the original rule).  A beam far off the
 * aperture (y = 10^6 at 100 mrad) then costs a few terms, not 10^6. */
double optics_transmission_offset(double a, double w, double d) {
  double x = 2.0 * a * a / (w * w), y = 2.0 * d * d / (w * w);
  if (y == 0.0) return optics_transmission_centred(a, w);
  unsigned kmax = (unsigned)fmin(y + 12.0 * sqrt(y) + 40.0, 4e9);
  double sum = 0.0, mass = 0.0, pnext = gsl_sf_gamma_inc_P(1.0, x);
  for (unsigned k = 0; k <= kmax; k++) {
    double pk = gsl_ran_poisson_pdf(k, y), pinc = pnext, t = pk * pinc;
    pnext = gsl_sf_gamma_inc_P(k + 2.0, x);
    mass += pk;
    sum += t;
    if (k > y && 1.0 - mass < 1e-17) break;
    double ratio = pinc > 0.0 ? y / (k + 1.0) * pnext / pinc : 0.0;
    if (ratio < 0.5 && t <= 1e-17 * sum) break;
  }
  return sum;
}

double optics_delta_qn_from_power(double power, double wavelength) {
  double rate = power * wavelength / (GR_PLANCK * GR_C_LIGHT);
  return wavelength / (2.0 * M_PI) / sqrt(4.0 * rate);
}

/* eq:SNspec with N = eta P0 / (h nu) (erratum 6) and e^{-2 r_eff} =
 * eta e^{-2r} + 1 - eta; ranging noise is the phase times lambda/2pi. */
void optics_link_eval(double L, int squeezed, const georeport_params *p,
                      optics_link *o) {
  o->beam_radius = optics_beam_radius(L, p->w0, p->wavelength);
  o->offset = L * tan(p->pointing);
  o->eta = optics_transmission_offset(p->aperture, o->beam_radius, o->offset);
  o->received_power = o->eta * p->P0;
  o->photon_rate = o->received_power * p->wavelength /
                   (GR_PLANCK * GR_C_LIGHT);
  double r = squeezed ? p->squeezing_db * M_LN10 / 20.0 : 0.0;
  o->sq_variance = o->eta * exp(-2.0 * r) + (1.0 - o->eta);
  o->eff_squeezing_db = -10.0 * log10(o->sq_variance);
  o->delta_qn = p->wavelength / (2.0 * M_PI) * sqrt(o->sq_variance) /
                sqrt(4.0 * o->photon_rate);
}

double optics_delta_qn(double L, int squeezed, const georeport_params *p) {
  optics_link o;
  optics_link_eval(L, squeezed, p, &o);
  return o.delta_qn;
}
