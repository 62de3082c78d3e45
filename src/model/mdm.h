/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Minimum detectable mass (minmass), SNR (SNR) and the noise budget. */
#ifndef GEOREPORT_MDM_H
#define GEOREPORT_MDM_H
#include "model/engine.h"

/* rho'^2/4: integral of |a_R(f)/M|^2 / S_T(f) over [fmin, band fmax], in
 * log f with the signal nulls as break points.  Relative tolerance only:
 * the integrand is ~1e-40 in SI units. */
int mdm_integral(const engine_bound *b, double rel_tol, double *out);
/* The same with the relative accuracy reached (an estimate, 0 when the
 * goal was met): above rel_tol where rounding stopped the adaptive rule
 * short or the oscillations were too many to resolve one by one. */
int mdm_integral_acc(const engine_bound *b, double rel_tol, double *out,
                     double *rel_err);
/* mdm_integral without the tail cut (mdm.c, in_tail): the adaptive rule
 * on every interval up to the band's top, the reference the tests hold
 * mdm_integral to over the registry's ranges. */
int mdm_integral_full_band(const engine_bound *b, double rel_tol, double *out);
/* Top of the band: fmax, capped at the K0 cutoff (GR_K0_CUTOFF). */
double mdm_band_top(const georeport_params *p);
/* Tolerances from here up take a fixed rule instead (a few digits). */
#define MDM_QUICK_TOL 1e-4

/* minmass: 3 / sqrt(4 I). */
int mdm_minimum_mass(const engine_bound *b, double rel_tol, double *mdm);
int mdm_minimum_mass_acc(const engine_bound *b, double rel_tol, double *mdm,
                         double *rel_err);

/* The quick rule (rel_tol >= MDM_QUICK_TOL) with the transfers a search
 * remembers (mdm_rows.h; NULL: none): the same value as
 * mdm_minimum_mass / mdm_weighted_noise_tol to rounding. */
struct mdm_rows;
int mdm_minimum_mass_rows(const engine_bound *b, double rel_tol,
                          struct mdm_rows *rows, double *mdm);
int mdm_weighted_noise_rows(const engine_bound *b, int kind, double rel_tol,
                            struct mdm_rows *rows, double *out);

/* SNR of the mass p.M: sqrt(4 int |a_R|^2/S_T df) = 3 M / M_min.  The
 * paper's eq. SNR omits the square root; see doc/model.md. */
int mdm_snr(const engine_bound *b, double rel_tol, double *snr);

/* The MDM as equivalent water height [m]: mass spread evenly over a disc
 * of radius [m] of water (FIELD_RHO_W), EWH = M / (rho_w pi r^2).  An
 * infinite mass gives an infinite height. */
double mdm_ewh(double mass, double radius);

/* Share of the SNR loss due to each noise kind: integral of
 * (|a|^2/S_T)(S_k/S_T) over the band, normalised to sum to 1. */
int mdm_noise_budget(const engine_bound *b, double share[NOISE_COUNT]);

/* eq:req1 / eq:req2: integral of sqrt(S_k) |a_R| df for one noise kind. */
int mdm_weighted_noise(const engine_bound *b, int kind, double *out);
int mdm_weighted_noise_tol(const engine_bound *b, int kind, double rel_tol,
                           double *out);

#endif
