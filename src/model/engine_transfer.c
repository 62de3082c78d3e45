/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Accurate evaluation of the cancelling sums sum_k c_k e^{-i w d_k} that
 * TDI combinations produce (see engine_transfer in engine.h). */
#include <math.h>

#include "model/engine.h"

/* A moment is an exact cancellation when it is below what rounding of
 * its own terms can leave (tens of ulp of their magnitudes). */
#define CANCELLED 1e-12

/* Below w half_span = 0.3 the whole-transfer series needs about a dozen
 * terms; above it the grouped sum loses at most (0.3)^-3 ulp to the
 * cancellation between groups. */
#define SERIES_RANGE 0.3

/* 1/n! for the moments and the tail bound of the series. */
static const double *inverse_factorials(void) {
  static double inv[ENGINE_NMOM + 4];
  static int ready;
  if (!ready) { /* idempotent: a race writes the same values */
    inv[0] = 1.0;
    for (int n = 1; n < ENGINE_NMOM + 4; n++) inv[n] = inv[n - 1] / n;
    ready = 1;
  }
  return inv;
}

/* mom[p] = sum_{n+m=p} (sum_k c B^n l^m) / (n! m!), each (n, m) sum
 * zeroed on its own: the structure of zeros is what carries accuracy. */
static void mixed_moments(engine_transfer *h) {
  double sum[ENGINE_MMAX + 1][ENGINE_NMOM] = {{0}};
  double size[ENGINE_MMAX + 1][ENGINE_NMOM] = {{0}};
  for (int k = 0; k < h->nterms; k++) {
    double lm = h->coef[k];
    /* a term without a small part adds zeros to every m > 0 */
    int mmax = h->small[k] != 0.0 ? ENGINE_MMAX : 0;
    for (int m = 0; m <= mmax; m++, lm *= h->small[k]) {
      double t = lm;
      for (int n = 0; n + m < ENGINE_NMOM; n++, t *= h->big[k]) {
        sum[m][n] += t;
        size[m][n] += fabs(t);
      }
    }
  }
  const double *inv_fact = inverse_factorials();
  for (int p = 0; p < ENGINE_NMOM; p++) h->mom[p] = 0.0;
  for (int m = 0; m <= ENGINE_MMAX; m++)
    for (int n = 0; n + m < ENGINE_NMOM; n++)
      if (fabs(sum[m][n]) > CANCELLED * size[m][n])
        h->mom[n + m] += sum[m][n] * inv_fact[n] * inv_fact[m];
}

/* Per group of equal large delay: sum_k c l^m / m!. */
static void group_moments(engine_transfer *h) {
  for (int g = 0; g < h->ngroups; g++) {
    double sum[ENGINE_NSMALL] = {0}, size[ENGINE_NSMALL] = {0};
    double *mom = h->gmom + g * ENGINE_NSMALL;
    h->gspan[g] = h->gscale[g] = 0.0;
    for (int k = h->gstart[g]; k < h->gstart[g + 1]; k++) {
      double t = h->coef[k];
      h->gscale[g] += fabs(t);
      h->gspan[g] = fmax(h->gspan[g], fabs(h->small[k]));
      int mmax = h->small[k] != 0.0 ? ENGINE_NSMALL : 1; /* else zeros */
      for (int m = 0; m < mmax; m++, t *= h->small[k] / m) {
        sum[m] += t;
        size[m] += fabs(t);
      }
    }
    for (int m = 0; m < ENGINE_NSMALL; m++)
      mom[m] = fabs(sum[m]) <= CANCELLED * size[m] ? 0.0 : sum[m];
  }
}

/* Terms arrive sorted by large delay; groups are its runs. */
void engine_transfer_prepare(engine_transfer *h) {
  double lo = 0.0, hi = 0.0;
  for (int k = 0; k < h->nterms; k++) {
    lo = k ? fmin(lo, h->big[k]) : h->big[k];
    hi = k ? fmax(hi, h->big[k]) : h->big[k];
  }
  h->centre = 0.5 * (lo + hi);
  h->half_span = 0.0;
  h->ngroups = 0;
  for (int k = 0; k < h->nterms; k++) {
    h->big[k] -= h->centre;
    h->half_span = fmax(h->half_span, fabs(h->big[k] + h->small[k]));
    if (k == 0 || h->big[k] != h->big[k - 1]) h->gstart[h->ngroups++] = k;
  }
  h->gstart[h->ngroups] = h->nterms;
  h->scale = 0.0;
  for (int k = 0; k < h->nterms; k++) h->scale += fabs(h->coef[k]);
  mixed_moments(h);
  group_moments(h);
}

/* sum_n mom_n (-i w)^n, four orders at a time ((-i)^n cycles with period
 * four), stopped once the remaining terms, bounded by scale x^n/n! with
 * x = w span, are below 1e-17 of the sum.  n is a multiple of 4. */
static void series(const double *mom, int n, double w, double span,
                   double scale, double *re, double *im) {
  const double *inv = inverse_factorials();
  double r = 0.0, i = 0.0, wn = 1.0, w2 = w * w, x = w * span, xn = 1.0;
  double x4 = x * x * x * x;
  for (int k = 0; k < n; k += 4) {
    r += wn * (mom[k] - w2 * mom[k + 2]);
    i -= wn * w * (mom[k + 1] - w2 * mom[k + 3]);
    wn *= w2 * w2;
    xn *= x4;
    if (scale * xn * inv[k + 4] <= 1e-17 * (fabs(r) + fabs(i))) break;
  }
  *re = r;
  *im = i;
}

static void group_sum(const engine_transfer *h, int g, double w, double *re,
                      double *im) {
  if (w * h->gspan[g] <= 0.5) {
    series(h->gmom + g * ENGINE_NSMALL, ENGINE_NSMALL, w, h->gspan[g],
           h->gscale[g], re, im);
    return;
  }
  *re = *im = 0.0;
  for (int k = h->gstart[g]; k < h->gstart[g + 1]; k++) {
    *re += h->coef[k] * cos(w * h->small[k]);
    *im -= h->coef[k] * sin(w * h->small[k]);
  }
}

/* Above the series' range: sum over groups of e^{-i w B_g} h_g(w), with
 * the phase e^{-i w (B_g + centre)} from the shared table (the common
 * e^{-i w centre} does not change |H|). */
double engine_transfer_norm2(const engine_transfer *h, double w,
                             const double *phase) {
  double re = 0.0, im = 0.0;
  if (w * h->half_span <= SERIES_RANGE) {
    series(h->mom, ENGINE_NMOM, w, h->half_span, h->scale, &re, &im);
    return re * re + im * im;
  }
  for (int g = 0; g < h->ngroups; g++) {
    double gr, gi;
    const double *cs = phase + 2 * h->gphase[g];
    group_sum(h, g, w, &gr, &gi);
    re += gr * cs[0] + gi * cs[1]; /* (gr + i gi) (c - i s) */
    im += gi * cs[0] - gr * cs[1];
  }
  return re * re + im * im;
}
