/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Mission parameters: the one struct every layer reads.
 *
 * The struct holds values only.  Names, units, ranges, defaults and help
 * lines live in the parameter registry (registry.h); nothing else may
 * restate that list.  All values are SI. */
#ifndef GEOREPORT_PARAMS_H
#define GEOREPORT_PARAMS_H

/* Laser phase noise model of the two-satellite link. */
typedef enum {
  LPN_THERMAL = 0,     /* lpn_aspec2: cavity thermal noise, x_T          */
  LPN_REQUIREMENT = 1, /* lpn_aspec: GRACE-FO requirement, x_c           */
  LPN_NONE = 2         /* idealised: no laser phase noise                 */
} lpn_model_t;

/* Erratum 2: TDI noise transfer 2*sqrt2*|sin(pi f/f_c)| (derivation) or
 * the appendix's sin(2 pi f/f_c) that the published numbers follow. */
typedef enum { TDI_NOISE_DERIVATION = 0, TDI_NOISE_PUBLISHED = 1 } tdi_noise_t;

/* Erratum 4: left-over laser phase noise after TDI. */
typedef enum {
  LEFTOVER_PAPER = 0,       /* 8 pi delta f sqrt(S_LPN)                    */
  LEFTOVER_PESSIMISTIC = 1, /* (2 pi f)^2 x_T 8 delta_pos / sqrt f         */
  LEFTOVER_RAW = 2          /* 2 (delta_pos / L12) sqrt(S_LPN)              */
} leftover_lpn_t;

/* Erratum 7: six-satellite drift delays Delta/v0 (paper) or Delta/c. */
typedef enum { DRIFT_DELAY_V0 = 0, DRIFT_DELAY_C = 1 } drift_delay_t;

/* Accelerometer noise: one independent term per link measurement (the
 * paper) or one source per accelerometer shared by its links. */
typedef enum { AN_PER_LINK = 0, AN_PER_SATELLITE = 1 } an_model_t;

typedef struct {
  /* orbit and signal */
  double h;    /* orbital height [m]                                  */
  double v0;   /* along-track velocity [m/s]                          */
  double inclination; /* orbit inclination (--field) [rad]              */
  double L12;  /* separation of satellites 1-2 [m]                    */
  double L23;  /* separation of satellites 2-3 [m]                    */
  double M;    /* point mass [kg]                                     */
  double disc_radius; /* disc the MDM is spread over as EWH [m]        */
  double G;    /* gravitational constant [m^3 kg^-1 s^-2]             */
  /* accelerometer */
  double a0;   /* white acceleration noise [m s^-2 Hz^-1/2]           */
  double fk;   /* accelerometer corner frequency [Hz]                 */
  /* laser */
  int lpn_model;   /* lpn_model_t */
  double xT;       /* laser thermal noise [1]                         */
  double xc;       /* laser white noise (requirement) [m Hz^-1/2]     */
  /* optics and quantum noise */
  double P0;           /* transmitted power [W]                       */
  double aperture;     /* receiving aperture radius [m]               */
  double w0;           /* beam waist [m]                              */
  double wavelength;   /* [m]                                         */
  double pointing;     /* pointing error angle [rad]                  */
  double squeezing_db; /* injected squeezing (squeezed formations) [dB] */
  /* TDI */
  double delta_pos;    /* arm-length knowledge [m]                    */
  /* non-gravitational acceleration */
  double ng_an;        /* NGfreqspec level a_n at 200 km [m s^-2 Hz^-1/2] */
  double ng_fn;        /* NGfreqspec corner f_n [Hz]                  */
  double pair_sep;     /* separation within a close pair [m]          */
  double drag_factor;  /* drag relative to GRACE [1]                  */
  double mass_ratio;   /* heavy/light satellite mass ratio [1]        */
  double drift1, drift2, drift3; /* pair drifts Delta_1..3 [m]        */
  /* integration band */
  double fmin;         /* lower limit of the MDM integral [Hz]        */
  double fmax;         /* upper limit [Hz]; 0 = where K0 has decayed  */
  /* conventions */
  int tdi_noise;       /* tdi_noise_t    */
  int leftover_lpn;    /* leftover_lpn_t */
  int drift_delay;     /* drift_delay_t  */
  int an_model;        /* an_model_t     */
} georeport_params;

#endif
