/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* --spectrum: the signal and the noise ASDs of one bound formation on a
 * log-spaced frequency grid, as CSV or as aligned columns.  The model
 * gives PSDs; the square root turns them into the ASDs the paper plots. */
#include "config.h"

#include <math.h>
#include <stdio.h>

#include "cli.h"
#include "config/registry.h"
#include "model/spectra.h"

#define NCOLS (2 + NOISE_COUNT + 1) /* f, signal, noises, total */
#define ASD_UNIT " [m s^-2 Hz^-1/2]"

/* Aligned columns: one word each; CSV: the report CSVs' "name [unit]". */
static const char *const header[NCOLS] = {"f_hz", "signal", "an",   "lpn",
                                          "qn",   "ng",     "total"};
static const char *const csv_header[NCOLS] = {
    "f [Hz]",         "signal [m s^-2 Hz^-1]", "an" ASD_UNIT, "lpn" ASD_UNIT,
    "qn" ASD_UNIT,    "ng" ASD_UNIT,           "total" ASD_UNIT};

/* The column order of the header must follow the noise kinds. */
_Static_assert(NOISE_AN == 0 && NOISE_LPN == 1 && NOISE_QN == 2 &&
                   NOISE_NG == 3 && NOISE_COUNT == 4,
               "spectrum columns follow noise_kind_t");

static void row_values(const engine_bound *b, double f, double v[NCOLS]) {
  engine_point pt;
  double total = engine_eval(b, f, &pt);
  v[0] = f;
  v[1] = pt.signal;
  for (int k = 0; k < NOISE_COUNT; k++) v[2 + k] = sqrt(pt.psd[k]);
  v[NCOLS - 1] = sqrt(total);
}

/* Aligned columns are 17 wide, except the last: no trailing blanks. */
static int width(int c, int csv) { return csv || c == NCOLS - 1 ? 0 : 17; }
static const char *sep(int c, int csv) { return c == 0 ? "" : csv ? "," : " "; }

static void print_header(FILE *out, const char *id, int csv) {
  /* CSV stays bare (one header line, the units in it) so that any CSV
   * reader takes it. */
  if (!csv)
    fprintf(out,
            "# %s: signal |a| in m s^-2 Hz^-1, noise ASDs in "
            "m s^-2 Hz^-1/2\n",
            id);
  for (int c = 0; c < NCOLS; c++)
    fprintf(out, "%s%-*s", sep(c, csv), width(c, csv),
            csv ? csv_header[c] : header[c]);
  fputc('\n', out);
}

static void print_row(FILE *out, const double v[NCOLS], int csv) {
  for (int c = 0; c < NCOLS; c++) {
    if (csv && !isfinite(v[c])) { /* the CSV's one NaN spelling: empty */
      fputs(sep(c, csv), out);
      continue;
    }
    fprintf(out, "%s%-*.10e", sep(c, csv), width(c, csv), v[c]);
  }
  fputc('\n', out);
}

int cli_print_spectrum(FILE *out, const char *id, const engine_bound *b,
                       double fmin, double fmax, long points, int csv) {
  double v[NCOLS];
  print_header(out, id, csv);
  for (long i = 0; i < points; i++) {
    /* Exact end points: the last row is the band edge, not 1 ulp off. */
    double f = i == points - 1
                   ? fmax
                   : fmin * pow(fmax / fmin, (double)i / (double)(points - 1));
    row_values(b, f, v);
    print_row(out, v, csv);
  }
  return ferror(out) ? -1 : 0;
}

static void format_param(const char *name, double v, char *buf, size_t len) {
  registry_format(registry_find(name), v, buf, len);
}

int cli_spectrum_top(const georeport_params *p, double *top, char *err,
                     size_t errlen) {
  *top = spectra_band_fmax(p);
  if (*top > CLI_SPECTRUM_FMIN) return 0;
  char lo[48], hi[48], h[48], v0[48];
  format_param("fmax", CLI_SPECTRUM_FMIN, lo, sizeof lo);
  format_param("fmax", *top, hi, sizeof hi);
  if (p->fmax > 0.0) {
    snprintf(err, errlen, "fmax = %s is not above %s, where the spectrum "
             "starts: raise fmax", hi, lo);
    return -1;
  }
  format_param("h", p->h, h, sizeof h);
  format_param("v0", p->v0, v0, sizeof v0);
  snprintf(err, errlen, "fmax = 0: the band's upper limit 45 v0/(2 pi h) = "
           "%s (h = %s, v0 = %s) is not above %s, where the spectrum "
           "starts: lower h, raise v0 or set fmax", hi, h, v0, lo);
  return -1;
}
