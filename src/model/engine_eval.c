/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Formation engine, evaluation: transfer functions at one frequency and
 * the sum of independent sources in power. */
#include <math.h>
#include <stdlib.h>

#include "model/constants.h"

#include "engine_internal.h"
#include "model/spectra.h"

static const char *const noise_names[NOISE_COUNT] = {"an", "lpn", "qn", "ng"};

const char *engine_noise_name(int kind) {
  return kind >= 0 && kind < NOISE_COUNT ? noise_names[kind] : "?";
}

/* A source's ASD is its shape's at unit level times a factor: the shapes
 * are few (six) and the sources many (T3-DM: 20), so each shape is
 * evaluated once per frequency.  spectra_qn and spectra_ng are linear in
 * their level; AN_LINK multiplies spectra_an by it. */
static double shape_unit(int shape, double f, const georeport_params *p) {
  switch (shape) {
    case ENGINE_SHAPE_LASER: return spectra_laser_raw(f, p);
    case ENGINE_SHAPE_QN: return spectra_qn(f, 1.0);
    case ENGINE_SHAPE_AN_LINK: return spectra_an(f, p);
    case ENGINE_SHAPE_AN_SAT: return spectra_an_single(f, p);
    case ENGINE_SHAPE_NG_STAT: return spectra_ng(f, GR_NG_STAT_DISTANCE, p);
    default: return spectra_ng(f, 1.0, p);
  }
}

/* The shapes a source's level multiplies (the others' is 1 or unused). */
static const unsigned char by_level[ENGINE_SHAPES] = {
    [ENGINE_SHAPE_QN] = 1, [ENGINE_SHAPE_AN_LINK] = 1, [ENGINE_SHAPE_NG_RES] = 1};

/* The phase in a local: out might alias phase_delay for all the compiler
 * knows, and only one argument feeding both cos and sin lets it make them
 * one sincos call (they were 16 % of --print as two). */
void engine_phases(const engine_bound *b, double w, double *out) {
  for (int i = 0; i < b->nphase; i++) {
    double x = w * b->phase_delay[i];
    out[2 * i] = cos(x);
    out[2 * i + 1] = sin(x);
  }
}

/* Phase tables are small (a few dozen delays); larger ones use the heap. */
#define PHASE_STACK 128

double engine_signal_transfer(const engine_bound *b, double f) {
  double w = 2.0 * M_PI * f, stack[2 * PHASE_STACK];
  double *ph = b->nphase <= PHASE_STACK ? stack
                                        : malloc(2 * (size_t)b->nphase * sizeof *ph);
  if (!ph) return GR_NAN;
  engine_phases(b, w, ph);
  double h2 = engine_transfer_norm2(&b->sig, w, ph);
  if (ph != stack) free(ph);
  return sqrt(h2);
}

/* The two halves of engine_eval, inlined into it and into the public
 * halves. */
static inline __attribute__((always_inline)) void
transfers(const engine_bound *b, double f, double *h2) {
  double w = 2.0 * M_PI * f, stack[2 * PHASE_STACK];
  double *ph = b->nphase <= PHASE_STACK ? stack
                                        : malloc(2 * (size_t)b->nphase * sizeof *ph);
  if (!ph) {
    for (int i = 0; i <= b->nsrc; i++) h2[i] = GR_NAN;
    return;
  }
  engine_phases(b, w, ph);
  h2[0] = engine_transfer_norm2(&b->sig, w, ph);
  for (int i = 0; i < b->nsrc; i++) {
    int same = b->src[i].same_as;
    h2[1 + i] = same >= 0 ? h2[1 + same] : engine_transfer_norm2(&b->src[i].h, w, ph);
  }
  if (ph != stack) free(ph);
}

static inline __attribute__((always_inline)) double
spectra_of(const engine_bound *b, double f, const double *h2, engine_point *out) {
  double unit[ENGINE_SHAPES], psd[NOISE_COUNT] = {0};
  for (unsigned m = b->shapes; m; m &= m - 1) {
    int sh = __builtin_ctz(m);
    unit[sh] = shape_unit(sh, f, &b->p);
  }
  for (int i = 0; i < b->nsrc; i++) {
    const engine_source *s = &b->src[i];
    double asd = unit[s->shape] * (by_level[s->shape] ? s->level : 1.0);
    psd[s->kind] += h2[1 + i] * asd * asd;
  }
  if (b->tdi) {
    double lo = spectra_lpn_leftover(f, &b->p);
    psd[NOISE_LPN] += lo * lo;
  }
  out->signal = spectra_single_signal(f, &b->p) * sqrt(h2[0]);
  out->total = 0.0;
  for (int k = 0; k < NOISE_COUNT; k++) out->total += (out->psd[k] = psd[k]);
  return out->total;
}

void engine_transfers(const engine_bound *b, double f, double *h2) {
  transfers(b, f, h2);
}

double engine_eval_transfers(const engine_bound *b, double f, const double *h2,
                             engine_point *out) {
  return spectra_of(b, f, h2, out);
}

double engine_eval(const engine_bound *b, double f, engine_point *out) {
  double h2[ENGINE_MAX_SOURCES + 1];
  transfers(b, f, h2);
  return spectra_of(b, f, h2, out);
}
