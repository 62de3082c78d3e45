/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Gravity-field coefficient files (config layer: the only sim3d code that
 * reads files).  Two formats:
 *   ICGEM .gfc: header keywords (earth_gravity_constant, radius,
 *     max_degree, norm) up to end_of_head, then "gfc n m C S [sC sS]";
 *   CSV (GGM03S_deg10.csv layout): "R, GM, omega, nmax, mmax, normalised
 *     flag, 0, 0", then "n, m, C, S, sigma_C, sigma_S" per line.
 * Only fully normalised coefficients are accepted.  Coefficients above
 * nmax_wanted are checked and skipped; the field's degree is the smaller
 * of nmax_wanted and the file's highest degree.  Missing coefficients are
 * zero.  Only regular files are read (not directories, devices or
 * FIFOs).  Physical ranges, checked at load (a body from a km-sized
 * asteroid to Jupiter): GM, radius, omega and every |C|, |S| within the
 * limits below.  Errors: "FILE:LINE: problem" (naming the field) in err
 * and status 2. */
#ifndef GEOREPORT_GRAVITY_FILE_H
#define GEOREPORT_GRAVITY_FILE_H
#include <stddef.h>
#include "sim3d/sim3d.h"

#define GRAVITY_FILE_EBADINPUT 2

#define GRAVITY_FILE_GM_MIN 1e6      /* m^3 s^-2 (Earth 3.986e14) */
#define GRAVITY_FILE_GM_MAX 1e18
#define GRAVITY_FILE_RADIUS_MIN 1e3  /* m (Earth 6.378e6)         */
#define GRAVITY_FILE_RADIUS_MAX 1e8
#define GRAVITY_FILE_OMEGA_MAX 1e-2  /* rad/s, from 0 (Earth 7.29e-5) */
#define GRAVITY_FILE_COEF_MAX 1.0    /* fully normalised: C00 = 1 */

/* By extension: ".csv" is CSV, anything else ICGEM. */
int gravity_file_load(const char *path, int nmax_wanted, sim3d_field *f,
                      char *err, size_t errlen);
int gravity_file_load_gfc(const char *path, int nmax_wanted, sim3d_field *f,
                          char *err, size_t errlen);
int gravity_file_load_csv(const char *path, int nmax_wanted, sim3d_field *f,
                          char *err, size_t errlen);

#endif
