/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Reference formulas for the physics tests, derived by hand from the
 * paper (../shared/seeds/000_7873053f3b9de30e.txt) and its errata as listed
 * in issue 2.  Nothing here calls the model library: these are the
 * independent values the implementation is compared against.
 *
 * Conventions (issue 2, erratum 1): satellite k at distance x_k behind the
 * leader sees the single-satellite acceleration a(f) e^{-2 pi i f x_k/v0}
 * (acc_0, a(f) = 4 pi i f G M / v0^2 K0(2 pi f h / v0)); a link measures
 * 2 (a_lead - a_trail).  All transfers below multiply a(f) and include
 * that factor 2.  E(t) = e^{-2 pi i f t}, d(t) = 1 - E(t).
 *
 * Every reference that integrates, minimises, solves or sums a series
 * fails the calling check test (ck_abort_msg, with GSL's reason and the
 * estimate) when it did not converge: no unconverged value is returned,
 * so these functions are for use inside check tests only. */
#ifndef GEOREPORT_TESTS_PAPER_CLOSED_FORMS_H
#define GEOREPORT_TESTS_PAPER_CLOSED_FORMS_H
#include "model/params.h"

/* (<complex.h> is not included here so that tests may use the name I.) */

/* The parameter set of the test brief (not registry_defaults). */
void pcf_params(georeport_params *p);

/* n log-spaced frequencies in [lo, hi]. */
void pcf_logspace(double lo, double hi, int n, double *out);

_Complex double pcf_E(double f, double t);
/* 1 - e^{-2 pi i f t} without cancellation: 2 sin^2(x/2) + i sin x. */
_Complex double pcf_d(double f, double t);

/* Light and satellite travel times of a parameter set. */
typedef struct {
  double T12, T23, T13;  /* L/c  */
  double S12, S23, S13;  /* L/v0 */
  double D1, D2, D3;     /* drift_i / v0 (or / c with DRIFT_DELAY_C) */
} pcf_times;
void pcf_times_of(const georeport_params *p, pcf_times *t);

/* acc_0: |a(f)| [m s^-2 Hz^-1]. */
double pcf_acc0(double f, const georeport_params *p);
/* |a(f)| by direct numerical Fourier transform of the time-domain
 * a(t) = -G M t v0 / (h^2 + t^2 v0^2)^{3/2} (GSL QAWF), independent of K0. */
double pcf_acc0_fourier(double f, const georeport_params *p);

/* eq:acc_twosat and eq:acc_TDIsat written exactly as printed (16 pi, 64 pi). */
double pcf_eq_acc_twosat(double f, double L, const georeport_params *p);
double pcf_eq_acc_tdisat(double f, double L, const georeport_params *p);

/* Signal transfers H(f) (signal = a(f) H(f)), factor 2 included. */
_Complex double pcf_H_O2(double f, const pcf_times *t);
_Complex double pcf_H_T3(double f, const pcf_times *t);   /* 2 a_2, erratum 7 */
_Complex double pcf_H_T3L1(double f, const pcf_times *t); /* 2 a_1 */
_Complex double pcf_H_T3L3(double f, const pcf_times *t); /* 2 a_3 */
/* 2 a_2 summed literally from the printed bracket with the sign erratum
 * applied (for equal-arm / moderate-f cross checks of the factored form). */
_Complex double pcf_H_T3_literal(double f, const pcf_times *t);
/* a_6,TDI: 2 a_R [bracket], general arms with drift delays D1..D3. */
_Complex double pcf_H_T6(double f, const pcf_times *t);
/* The same, summed literally from the printed equal-arm formula
 * (uses T12 and S12 only). */
_Complex double pcf_H_T6_printed(double f, const pcf_times *t);
/* alpha_sig, gamma_sig as printed; beta: the full expression derived from
 * beta(t) (beta_full) and the printed four-term form with the last delay
 * 2 tau12 + tau23 (beta_printed; equal to beta_full for equal arms). */
_Complex double pcf_H_alpha(double f, const pcf_times *t);
_Complex double pcf_H_beta_full(double f, const pcf_times *t);
_Complex double pcf_H_beta_printed(double f, const pcf_times *t);
_Complex double pcf_H_beta_uncorrected(double f, const pcf_times *t);
_Complex double pcf_H_gamma(double f, const pcf_times *t);
/* Com_1, Com_2 (sign of the isolated (M1/M3) L_3(t - 2 tau_S) term
 * corrected so that the stationary drag cancels) and Com_3, equal arms
 * (uses T12, S12), masses m1, m2, m3 of satellites 1..3.
 * which = 1, 2, 3. Derived closed form. */
_Complex double pcf_H_com(int which, double f, const pcf_times *t, double m1,
                         double m2, double m3);
/* The same by literal expansion of the printed combination over the
 * L_i; stationary = 1 evaluates the response to a stationary drag (each
 * satellite sees the same along-track field with a 1/mass coupling)
 * instead of gravity. */
_Complex double pcf_H_com_literal(int which, double f, const pcf_times *t,
                                 double m1, double m2, double m3,
                                 int stationary);

/* Noise spectra (ASD). */
double pcf_an(double f, const georeport_params *p);         /* an_aspec   */
double pcf_lpn(double f, double L, const georeport_params *p); /* by model */
double pcf_qn(double f, double delta_qn);                   /* sn_aspec   */
double pcf_ng(double f, double d, const georeport_params *p); /* NGfreqspec */
double pcf_leftover(double f, const georeport_params *p);   /* erratum 4  */

/* Optics of sec:loss. */
double pcf_rayleigh(double w0, double lambda);
double pcf_beam_radius(double L, double w0, double lambda);
double pcf_eta_centred(double a, double w);
/* Off-centre transmissivity: literal series in long double (cancels for
 * small a/w), tail form in long double (all positive terms, stable), and
 * direct quadrature of the Gaussian over the displaced disc (GSL). */
long double pcf_eta_offset_literal(double a, double w, double d);
long double pcf_eta_offset_tail(double a, double w, double d);
double pcf_eta_offset_quad(double a, double w, double d);
/* Plain 2D quadrature (r, theta) of the Gaussian intensity, GSL QAG. */
double pcf_eta_offset_quad2d(double a, double w, double d);
/* delta_QN of a link of length L; squeezed selects squeezing_db.  Uses the
 * quadrature transmissivity. */
double pcf_delta_qn(double L, int squeezed, const georeport_params *p);
double pcf_delta_qn_power(double P, double lambda);

/* An independent reference model of the MDM for a few formations. */
typedef enum {
  PCF_O2 = 0,  /* two satellites, coherent light                  */
  PCF_S2 = 1,  /* two satellites, squeezed light                  */
  PCF_T3 = 2,  /* three satellites, laser on 2, general arms      */
  PCF_T6 = 3,  /* six-satellite DM, drifts 0, general arms        */
  PCF_T3L1 = 4, /* three satellites, laser on 1                   */
  PCF_T3L3 = 5  /* three satellites, laser on 3                   */
} pcf_form;
/* |signal| and the PSDs [AN, LPN, QN, NG] at f (per-link noise model,
 * tdi_noise and leftover_lpn conventions honoured). */
double pcf_ref_eval(int form, double f, const georeport_params *p,
                    double psd[4]);
/* Integral of |a/M|^2 / S_T over [fmin, fmax band] in log f. */
double pcf_ref_integral(int form, const georeport_params *p);
double pcf_ref_mdm(int form, const georeport_params *p);
/* Integral of sqrt(S_kind) |a_R| (eq:req1, eq:req2); kind 0..3. */
double pcf_ref_weighted(int form, int kind, const georeport_params *p);
/* The separation L = L12 = L23 in [lo, hi] that minimises pcf_ref_mdm
 * (a log grid, then GSL's Brent minimiser in log L); *mdm gets the MDM
 * there, *at_bound 1 when the minimum is an end of [lo, hi]. */
double pcf_ref_optimal_L(int form, const georeport_params *p, double lo,
                         double hi, double *mdm, int *at_bound);
/* The a0 at which T3 has the MDM of T6-DM at p (GSL's Brent root finder
 * in log a0, bracket [1e-20, 1e-8]). */
double pcf_ref_equivalent_a0(const georeport_params *p);
/* Upper end of the band: 2 pi f h / v0 = 45, or p->fmax. */
double pcf_band_fmax(const georeport_params *p);

#endif
