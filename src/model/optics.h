/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Optics of appendix sec:loss: Gaussian beam, aperture, pointing error,
 * squeezing and the quantum-noise level delta_QN. */
#ifndef GEOREPORT_OPTICS_H
#define GEOREPORT_OPTICS_H
#include "model/params.h"

double optics_rayleigh_range(double w0, double wavelength);
double optics_beam_radius(double L, double w0, double wavelength);
/* Centred aperture: 1 - exp(-2 a^2 / w^2), without cancellation. */
double optics_transmission_centred(double a, double w);
/* Off-centre aperture (khwaja2019low series): the Poisson-weighted sum of
 * regularised incomplete gamma functions P(k+1, 2a^2/w^2) with weights
 * Poisson(k; 2 d^2/w^2). */
double optics_transmission_offset(double a, double w, double d);

typedef struct {
  double beam_radius;     /* w(L) [m]                         */
  double offset;          /* d(L) = L tan(theta) [m]          */
  double eta;             /* transmissivity [1]               */
  double received_power;  /* eta P0 [W]                       */
  double photon_rate;     /* N = eta P0 / (h nu) [1/s] (erratum 6) */
  double sq_variance;     /* e^{-2 r_eff} = eta e^{-2r} + 1 - eta */
  double eff_squeezing_db;/* -10 log10(e^{-2 r_eff}) [dB]     */
  double delta_qn;        /* [m Hz^-1/2]                      */
} optics_link;

/* Everything about a link of length L; squeezed selects whether the
 * injected squeezing_db applies. */
void optics_link_eval(double L, int squeezed, const georeport_params *p,
                      optics_link *out);
double optics_delta_qn(double L, int squeezed, const georeport_params *p);
/* delta_QN from a received power alone (no squeezing). */
double optics_delta_qn_from_power(double power, double wavelength);

#endif
