/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The registry walk of the accuracy tests: every parameter at its minimum,
 * its maximum and its middle (log-middle where it steps in log), every
 * choice of a choice. */
#ifndef GEOREPORT_TESTWALK_H
#define GEOREPORT_TESTWALK_H
#include <math.h>

#include "config/registry.h"

static inline double testwalk_value_at(const registry_param *r, int k) {
  if (r->kind == PARAM_CHOICE) return k;
  if (k == 0) return r->min;
  if (k == 2) return r->max;
  if (r->step == STEP_LOG && r->min > 0.0) return sqrt(r->min * r->max);
  return 0.5 * (r->min + r->max);
}

static inline int testwalk_values_of(const registry_param *r) {
  int n = 0;
  if (r->kind != PARAM_CHOICE) return 3;
  while (r->choices[n]) n++;
  return n;
}

/* p: the defaults with both arms at L (0: the default's) and r at its
 * k-th value; -1 where the registry refuses that value. */
static inline int testwalk_set(georeport_params *p, const registry_param *r,
                               int k, double L) {
  char why[200];
  registry_defaults(p);
  if (L > 0.0) p->L12 = p->L23 = L;
  int rc = registry_set(p, r, testwalk_value_at(r, k), why, sizeof why);
  return rc == 0 ? 0 : -1;
}

#endif
