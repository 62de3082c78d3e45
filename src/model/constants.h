/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Physical constants and the reference values that appear inside the
 * paper's formulas (not mission parameters: a user never edits them). */
#ifndef GEOREPORT_CONSTANTS_H
#define GEOREPORT_CONSTANTS_H
#include <math.h>

#define GR_C_LIGHT 299792458.0        /* m/s, exact                      */
#define GR_PLANCK 6.62607015e-34      /* J s, exact                      */

#define GR_LPN_REQ_LREF 220.0e3       /* lpn_aspec: L12 / 220 km          */
#define GR_LPN_REQ_F1 3.0e-3          /* lpn_aspec corner 3 mHz           */
#define GR_LPN_REQ_F2 10.0e-3         /* lpn_aspec corner 10 mHz          */
#define GR_NG_LREF 200.0e3            /* NGfreqspec reference separation  */

/* K0(x) ~ sqrt(pi/2x) e^-x: at x = 45 it is 1e-21 of its value at x = 1,
 * far below any relative tolerance we ask of the MDM integral. */
#define GR_K0_CUTOFF 45.0

/* NAN is a float; this keeps -Wdouble-promotion quiet. */
#define GR_NAN ((double)NAN)

#endif
