/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* "Nice" tick positions and labels for linear and log axes.  Every axis
 * gets PLOT_MIN_LABELS to PLOT_MAX_LABELS labelled ticks, whatever its
 * range (issue 12: a 1e-185..1e-3 axis had no labels above 1e-95, the
 * decade ticks having filled the tick table before the labelled ones). */
#include <math.h>
#include <string.h>

#include "plot_internal.h"

static void add(plot_ticks *out, double v, int major, const char *label) {
  if (out->n >= PLOT_MAX_TICKS) return;
  plot_tick *t = &out->t[out->n++];
  t->value = v;
  t->major = major;
  snprintf(t->label, sizeof t->label, "%s", label ? label : "");
}

/* Sorts ticks by value (insertion sort: few ticks). */
static void sort_ticks(plot_ticks *out) {
  for (int i = 1; i < out->n; i++) {
    plot_tick t = out->t[i];
    int j = i - 1;
    while (j >= 0 && out->t[j].value > t.value) {
      out->t[j + 1] = out->t[j];
      j--;
    }
    out->t[j + 1] = t;
  }
}

static int clamp_target(int target) {
  if (target <= 0) return 6;
  if (target < PLOT_MIN_LABELS) return PLOT_MIN_LABELS;
  return target > PLOT_MAX_LABELS ? PLOT_MAX_LABELS : target;
}

/* Multiples of step inside [lo, hi] (with a relative slack). */
static double multiples(double lo, double hi, double step, double *k0) {
  double eps = step * 1e-9;
  *k0 = ceil((lo - eps) / step);
  return floor((hi + eps) / step) - *k0 + 1;
}

/* The 1-2-5 x 10^k step whose count of multiples in [lo, hi] is allowed
 * and nearest the target (ties: the larger step).  One always exists:
 * consecutive steps differ by at most 2.5, so one has range/step in
 * [4, 10), hence 4 to 10 multiples. */
static double nice_step(double lo, double hi, int target, int *mant) {
  static const int cands[] = {1, 2, 5};
  int e = (int)floor(log10(hi - lo));
  double best = 0, bestd = HUGE_VAL, k0;
  for (int k = e - 2; k <= e + 1; k++)
    for (int i = 0; i < 3; i++) {
      double st = cands[i] * pow(10.0, k);
      double n = multiples(lo, hi, st, &k0);
      if (n < PLOT_MIN_LABELS || n > PLOT_MAX_LABELS) continue;
      double d = fabs(n - target);
      if (d <= bestd) {
        bestd = d;
        best = st;
        *mant = cands[i];
      }
    }
  return best;
}

int plot_ticks_linear(double min, double max, int target, plot_ticks *out) {
  memset(out, 0, sizeof *out);
  if (!isfinite(min) || !isfinite(max)) return PLOT_EINVAL;
  double lo = fmin(min, max), hi = fmax(min, max);
  if (hi - lo <= fabs(hi) * 1e-12 || hi == lo) {
    double d = lo != 0 ? fabs(lo) / 10 : 1.0;
    lo -= d;
    hi += d;
  }
  int mant = 1;
  double step = nice_step(lo, hi, clamp_target(target), &mant);
  out->step = step;
  double eps = step * 1e-9, k0;
  double nmaj = multiples(lo, hi, step, &k0);
  for (double k = k0; k < k0 + nmaj; k++) {
    double v = k * step;
    if (fabs(v) < eps) v = 0.0;
    char lab[PLOT_TICK_LABEL_LEN];
    plot_format_tick(v, step, 0, lab, sizeof lab);
    add(out, v, 1, lab);
  }
  int nsub = mant == 2 ? 4 : 5;
  double sub = step / nsub;
  /* minors from the major before lo to the one after hi */
  for (double k = k0 - 1; k < k0 + nmaj; k++)
    for (int j = 1; j < nsub; j++) {
      double v = k * step + j * sub;
      if (v >= lo - eps && v <= hi + eps) add(out, v, 0, "");
    }
  sort_ticks(out);
  return PLOT_OK;
}

/* Labelled mantissas of the short log axes, tried in order. */
static const unsigned mantissa_sets[] = {
    1u << 1 | 1u << 2 | 1u << 5, 1u << 1 | 1u << 2 | 1u << 3 | 1u << 5,
    0x3feu, 1u << 1 | 1u << 3};

/* Ticks at m x 10^e in [lo, hi], labelled where set has bit m; returns the
 * number labelled. */
static int log_mantissas(double lo, double hi, unsigned set, plot_ticks *out) {
  int e0 = (int)floor(log10(lo)) - 1, e1 = (int)ceil(log10(hi)) + 1;
  double tol = 1e-9;
  int nmaj = 0;
  out->n = 0;
  for (int e = e0; e <= e1; e++)
    for (int m = 1; m <= 9; m++) {
      double v = m * pow(10.0, e);
      if (v < lo * (1 - tol) || v > hi * (1 + tol)) continue;
      int is_major = (set >> m) & 1u;
      char lab[PLOT_TICK_LABEL_LEN] = "";
      if (is_major) {
        plot_format_number(v, 3, 1, lab, sizeof lab);
        nmaj++;
      }
      add(out, v, is_major, lab);
    }
  return nmaj;
}

/* One format an axis: when some label needs a power of ten ("5×10<sup>5</sup>"),
 * all are written so ("5×10<sup>4</sup>", not "50000"; fignewreg a) mixed
 * them). */
static void one_format(plot_ticks *out) {
  int power = 0;
  for (int i = 0; i < out->n; i++)
    if (strstr(out->t[i].label, "<sup>")) power = 1;
  for (int i = 0; power && i < out->n; i++)
    if (out->t[i].label[0])
      plot_format_power(out->t[i].value, 3, out->t[i].label,
                        sizeof out->t[i].label);
}

/* Under four decades: 1-2-5 (then 1-2-3-5, 1..9, 1-3) mantissas, else
 * linear ticks. */
static int log_short(double lo, double hi, int target, plot_ticks *out) {
  for (size_t i = 0; i < sizeof mantissa_sets / sizeof mantissa_sets[0];
       i++) {
    int n = log_mantissas(lo, hi, mantissa_sets[i], out);
    if (n >= PLOT_MIN_LABELS && n <= PLOT_MAX_LABELS) {
      out->step = 0;
      one_format(out);
      return PLOT_OK;
    }
  }
  /* much less than a decade: linear ticks, all > 0 as lo > 0 and the
   * step is below the range */
  plot_ticks_linear(lo, hi, target, out);
  out->step = 0;
  int k = 0;
  for (int i = 0; i < out->n; i++)
    if (out->t[i].value > 0) out->t[k++] = out->t[i];
  out->n = k;
  return PLOT_OK;
}

/* Decades per label: the smallest stride giving at most target + 3
 * labels, and at least PLOT_MIN_LABELS. */
static int log_stride(int e0, int e1, int target) {
  static const int strides[] = {1, 2, 3, 5, 10, 20, 50, 100, 200};
  int fallback = 0;
  for (size_t i = 0; i < sizeof strides / sizeof strides[0]; i++) {
    double k0, n = multiples(e0, e1, strides[i], &k0);
    if (n < PLOT_MIN_LABELS || n > PLOT_MAX_LABELS) continue;
    if (n <= target + 3) return strides[i];
    if (!fallback) fallback = strides[i];
  }
  return fallback ? fallback : 1;
}

int plot_ticks_log(double min, double max, int target, plot_ticks *out) {
  memset(out, 0, sizeof *out);
  if (!isfinite(min) || !isfinite(max) || !(min > 0) || !(max > 0))
    return PLOT_EINVAL;
  double lo = fmin(min, max), hi = fmax(min, max);
  if (hi / lo < 1 + 1e-12) {
    lo /= sqrt(10.0);
    hi *= sqrt(10.0);
  }
  target = clamp_target(target);
  double d0 = log10(lo), d1 = log10(hi);
  int e0 = (int)ceil(d0 - 1e-9), e1 = (int)floor(d1 + 1e-9);
  if (e1 - e0 + 1 < PLOT_MIN_LABELS) return log_short(lo, hi, target, out);
  int stride = log_stride(e0, e1, target);
  out->step = stride;
  /* unlabelled decades between the labels, thinned on huge ranges */
  int sub = stride >= 10 ? stride / 5 : 1;
  for (int e = e0; e <= e1; e++) {
    int labelled = ((e % stride) + stride) % stride == 0;
    if (!labelled && ((e % sub) + sub) % sub != 0) continue;
    char lab[PLOT_TICK_LABEL_LEN] = "";
    if (labelled) plot_format_tick(pow(10.0, e), 1, 1, lab, sizeof lab);
    add(out, pow(10.0, e), labelled, lab);
  }
  if (d1 - d0 <= 10.5)
    for (int e = e0 - 1; e <= e1; e++)
      for (int m = 2; m <= 9; m++) {
        double v = m * pow(10.0, e);
        if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) add(out, v, 0, "");
      }
  sort_ticks(out);
  return PLOT_OK;
}

void plot_ticks_thin_log(plot_ticks *t, double min, double max, double len) {
  double decades = fabs(log10(max / min));
  if (!(decades > 0) || len / decades >= PLOT_LOG_MINOR_DECADE_PT) return;
  int k = 0;
  for (int i = 0; i < t->n; i++) {
    double e = log10(t->t[i].value);
    int decade = fabs(e - nearbyint(e)) < 1e-9;
    if (t->t[i].major || decade) t->t[k++] = t->t[i];
  }
  t->n = k;
}
