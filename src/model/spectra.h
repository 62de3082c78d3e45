/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Signal and noise spectra of the paper's 1D model (section "Measurement
 * noise").  Pure functions of frequency and parameters; SI units.  ASDs of
 * noise are in m s^-2 Hz^-1/2, signals in m s^-2 Hz^-1. */
#ifndef GEOREPORT_SPECTRA_H
#define GEOREPORT_SPECTRA_H
#include "model/params.h"

/* acc_0: |a(f)| of one satellite passing the point mass M. */
double spectra_single_signal(double f, const georeport_params *p);
/* eq:acc_twosat: range acceleration of an equal-mass pair at L (main-text
 * factor 16 pi, erratum 1). */
double spectra_pair_signal(double f, double L, const georeport_params *p);
/* eq:acc_TDIsat: T3 signal with equal arms L. */
double spectra_tdi_signal(double f, double L, const georeport_params *p);

/* an_aspec: sqrt2 a0 sqrt(1 + (fk/f)^2) (both accelerometers of a link). */
double spectra_an(double f, const georeport_params *p);
/* one accelerometer: a0 sqrt(1 + (fk/f)^2). */
double spectra_an_single(double f, const georeport_params *p);
/* lpn_aspec / lpn_aspec2 of a two-satellite link of length L (0 for
 * lpn_model = none). */
double spectra_lpn(double f, double L, const georeport_params *p);
/* Phase noise of one laser expressed in the same units: the ASD that,
 * through the round-trip transfer |1 - e^{-i 4 pi f L/c}|, gives
 * spectra_lpn at small f.  Independent of L. */
double spectra_laser_raw(double f, const georeport_params *p);
/* sn_aspec: sqrt2 (2 pi f)^2 delta_qn. */
double spectra_qn(double f, double delta_qn);
/* NGfreqspec scaled linearly to distance d and by the drag factor. */
double spectra_ng(double f, double d, const georeport_params *p);
/* Left-over laser phase noise after TDI (convention leftover_lpn). */
double spectra_lpn_leftover(double f, const georeport_params *p);

/* The TDI noise transfer of equal arms L, 2 sqrt2 |sin(pi f/f_c)| (or
 * sin(2 pi f/f_c) under tdi_noise = published), f_c = c/2L: the factor
 * fig:noise_spec divides TDI spectra by. */
double spectra_tdi_noise_factor(double f, double L, const georeport_params *p);

/* Upper end of the band where the signal lives: 2 pi f h / v0 = 45, or
 * p->fmax when that is set. */
double spectra_band_fmax(const georeport_params *p);

#endif
