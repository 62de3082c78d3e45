/* Appendix sec:loss: Gaussian beam, aperture, pointing, squeezing and the
 * quantum-noise level of one link. */
#include "georeport/optics.h"

#include <gsl/gsl_math.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_sf_gamma.h>
#include <math.h>

#include "georeport/constants.h"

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
 * without the cancellation of the literal form.  The sum runs over the
 * Poisson mass around its mode until the tail is below 1e-17. */
double optics_transmission_offset(double a, double w, double d) {
  double x = 2.0 * a * a / (w * w), y = 2.0 * d * d / (w * w);
  if (y == 0.0) return optics_transmission_centred(a, w);
  unsigned kmax = (unsigned)(y + 12.0 * sqrt(y) + 40.0);
  double sum = 0.0, mass = 0.0;
  for (unsigned k = 0; k <= kmax; k++) {
    double pk = gsl_ran_poisson_pdf(k, y);
    mass += pk;
    if (pk > 0.0) sum += pk * gsl_sf_gamma_inc_P(k + 1.0, x);
    if (k > y && 1.0 - mass < 1e-17) break;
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
