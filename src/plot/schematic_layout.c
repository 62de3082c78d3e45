/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The layout of the "formation" drawing (schematic_formation_layout):
 * satellite positions from the formation's definition, through the
 * engine's expressions and symbols (one resolver for every view). */
#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "model/engine.h"
#include "config/registry.h"
#include "plot_internal.h"
#include "schematic_internal.h"

/* Distances behind the leader and masses of f for p. */
static int evaluate(const formation_def *f, const georeport_params *p,
                    schematic_layout *out, char *err, size_t errlen) {
  engine_formation ef;
  char why[256];
  if (engine_compile(f, &ef, why, sizeof why) != GSL_SUCCESS) {
    plot_seterr(err, errlen, "schematic: %s", why);
    return PLOT_EINVAL;
  }
  int st = engine_satellites(&ef, p, out->pos, out->mass);
  engine_formation_free(&ef);
  for (int i = 0; st && i < f->nsats; i++)
    if (!isfinite(out->pos[i]) || !(out->mass[i] > 0) ||
        !isfinite(out->mass[i])) {
      plot_seterr(err, errlen,
                  "schematic: formation %s: satellite %s: %s = %g with "
                  "these parameters", f->id, f->sats[i].id,
                  isfinite(out->pos[i]) ? "mass" : "position",
                  isfinite(out->pos[i]) ? out->mass[i] : out->pos[i]);
      return PLOT_EINVAL;
    }
  if (st) {
    plot_seterr(err, errlen, "schematic: formation %s: %s", f->id,
                gsl_strerror(st));
    return PLOT_EINVAL;
  }
  return PLOT_OK;
}

static int same_place(double a, double b) {
  return fabs(a - b) <= 1e-9 * (1 + fabs(b));
}

int schematic_formation_layout(const formation_def *f,
                               const georeport_params *p, unsigned flags,
                               double x, double y, double w, double h,
                               schematic_layout *out, char *err,
                               size_t errlen) {
  memset(out, 0, sizeof *out);
  if (!f || f->nsats < 1 || f->nsats > FORMATION_MAX_SATS) {
    plot_seterr(err, errlen, "schematic formation: no satellites");
    return PLOT_EINVAL;
  }
  georeport_params defaults;
  if (!p) {
    registry_defaults(&defaults);
    p = &defaults;
  }
  int st = evaluate(f, p, out, err, errlen);
  if (st) return st;
  out->nsats = f->nsats;
  double pmin = out->pos[0], pmax = out->pos[0];
  for (int i = 1; i < f->nsats; i++) {
    pmin = fmin(pmin, out->pos[i]);
    pmax = fmax(pmax, out->pos[i]);
  }
  int ground = !(flags & SCHEMATIC_NO_GROUND);
  int labels = !(flags & SCHEMATIC_NO_LABELS);
  /* room for the formation's symbol at the left (text at page size) */
  out->left = x + (ground ? 128 : labels ? 100 : 30);
  out->right = x + w - 40;
  out->track = y + (ground ? h * 0.50 : h * 0.62);
  out->maxn = 1;
  int k[FORMATION_MAX_SATS], n[FORMATION_MAX_SATS];
  for (int i = 0; i < f->nsats; i++) {
    k[i] = n[i] = 0;
    for (int j = 0; j < f->nsats; j++)
      if (same_place(out->pos[j], out->pos[i])) {
        k[i] += j < i;
        n[i]++;
      }
    if (n[i] > out->maxn) out->maxn = n[i];
  }
  /* close pairs are stacked across track, labels to their right (in
   * compact rows, under them) */
  if (out->maxn > 1 && ground) out->right -= 44;
  for (int i = 0; i < f->nsats; i++) {
    double fr = pmax > pmin ? (out->pos[i] - pmin) / (pmax - pmin) : 0.5;
    /* positions run behind the leader: the leader on the right */
    out->x[i] = out->right - fr * (out->right - out->left);
    out->y[i] = out->track + (n[i] > 1 ? (k[i] - (n[i] - 1) / 2.0) * 22 : 0);
    out->stacked[i] = n[i] > 1;
  }
  return PLOT_OK;
}
