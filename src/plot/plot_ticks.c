/* "Nice" tick positions and labels for linear and log axes. */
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

static double nice_step(double range, int target, int *mant) {
  double raw = range / target;
  double mag = pow(10.0, floor(log10(raw)));
  static const int cands[] = {1, 2, 5, 10};
  double best = mag;
  int bm = 1;
  double bestd = HUGE_VAL;
  for (int i = 0; i < 4; i++) {
    double st = cands[i] * mag;
    double cnt = range / st;
    double d = fabs(cnt - target);
    if (d <= bestd + 1e-9) {
      /* ties go to the larger step */
      bestd = d;
      best = st;
      bm = cands[i] == 10 ? 1 : cands[i];
    }
  }
  *mant = bm;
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
  if (target <= 0) target = 6;
  if (target > 20) target = 20;
  int mant;
  double step = nice_step(hi - lo, target, &mant);
  out->step = step;
  double eps = step * 1e-9;
  double k0 = ceil((lo - eps) / step), k1 = floor((hi + eps) / step);
  int nsub = mant == 2 ? 4 : 5;
  double sub = step / nsub;
  /* minors from the major before lo to the one after hi */
  for (double k = k0 - 1; k <= k1; k++) {
    for (int j = 1; j < nsub; j++) {
      double v = k * step + j * sub;
      if (v >= lo - eps && v <= hi + eps) add(out, v, 0, "");
    }
  }
  for (double k = k0; k <= k1; k++) {
    double v = k * step;
    if (fabs(v) < eps) v = 0.0;
    char lab[PLOT_TICK_LABEL_LEN];
    plot_format_tick(v, step, 0, lab, sizeof lab);
    add(out, v, 1, lab);
  }
  sort_ticks(out);
  return PLOT_OK;
}

/* Under about a decade: 1-2-5 (then 1-2-3-5, then 1..9) mantissas, else
 * linear ticks. */
static int log_short(double lo, double hi, int target, plot_ticks *out) {
  static const unsigned sets[3] = {
      1u << 1 | 1u << 2 | 1u << 5, 1u << 1 | 1u << 2 | 1u << 3 | 1u << 5,
      0x3feu};
  int e0 = (int)floor(log10(lo)) - 1, e1 = (int)ceil(log10(hi)) + 1;
  double tol = 1e-9;
  for (int pass = 0; pass < 3; pass++) {
    out->n = 0;
    int nmaj = 0;
    for (int e = e0; e <= e1; e++)
      for (int m = 1; m <= 9; m++) {
        double v = m * pow(10.0, e);
        if (v < lo * (1 - tol) || v > hi * (1 + tol)) continue;
        int is_major = (sets[pass] >> m) & 1u;
        char lab[PLOT_TICK_LABEL_LEN] = "";
        if (is_major) {
          plot_format_number(v, 3, 1, lab, sizeof lab);
          nmaj++;
        }
        add(out, v, is_major, lab);
      }
    if (nmaj >= 3) {
      out->step = 0;
      return PLOT_OK;
    }
  }
  /* much less than a decade: linear ticks */
  plot_ticks lin;
  plot_ticks_linear(lo, hi, target > 0 ? (target < 5 ? target : 5) : 5, &lin);
  *out = lin;
  out->step = 0;
  /* the linear labels stay; values are all > 0 since lo > 0 and the step
   * is below the range */
  int k = 0;
  for (int i = 0; i < out->n; i++)
    if (out->t[i].value > 0) out->t[k++] = out->t[i];
  out->n = k;
  return PLOT_OK;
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
  if (target <= 0) target = 6;
  double d0 = log10(lo), d1 = log10(hi);
  int e0 = (int)ceil(d0 - 1e-9), e1 = (int)floor(d1 + 1e-9);
  int ndec = e1 - e0 + 1; /* decade ticks inside */
  if (ndec < 3) return log_short(lo, hi, target, out);
  int stride = 1;
  static const int strides[] = {1, 2, 3, 4, 5, 10, 20, 50, 100};
  for (int i = 0; i < 9; i++) {
    stride = strides[i];
    if ((ndec - 1) / stride + 1 <= target + 3) break;
  }
  out->step = stride;
  int minors = (d1 - d0) <= 10.5;
  for (int e = e0 - 1; e <= e1; e++) {
    if (e >= e0) {
      double v = pow(10.0, e);
      int labelled = ((e % stride) + stride) % stride == 0;
      char lab[PLOT_TICK_LABEL_LEN] = "";
      if (labelled) plot_format_tick(v, 1, 1, lab, sizeof lab);
      add(out, v, labelled, lab);
    }
    if (!minors) continue;
    for (int m = 2; m <= 9; m++) {
      double v = m * pow(10.0, e);
      if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) add(out, v, 0, "");
    }
  }
  sort_ticks(out);
  return PLOT_OK;
}
