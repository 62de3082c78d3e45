/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* A bound at another separation without binding again (engine.h,
 * engine_bound_rescaled).  In a homogeneous formation every delay is a
 * multiple of L12 = L23, so the bound at L' is the bound at L with each
 * delay times s = L'/L: every moment of order p (the series' sums of
 * c B^n l^m, n + m = p, and each group's c l^m) times s^p, the phase
 * table times s.  What is not a delay is evaluated afresh: the arms and
 * quantum noise of each link, the NG distances, the parameter copy.
 * Flattening, sorting, merging and the moments are two thirds of an
 * optimum search's binds (T3-DM: 21 us each); this is a copy and a few
 * multiplications. */
#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "engine_internal.h"
#include "model/optics.h"

/* A pointer into a's pool, moved to the same place in b's. */
#define REBASE(ptr, from, to) \
  ((ptr) = (void *)((char *)(to) + ((const char *)(ptr) - (const char *)(from))))

static void rebase_transfer(engine_transfer *h, const double *from, double *to) {
  REBASE(h->coef, from, to);
  REBASE(h->big, from, to);
  REBASE(h->small, from, to);
  REBASE(h->gmom, from, to);
  REBASE(h->gspan, from, to);
  REBASE(h->gscale, from, to);
  REBASE(h->gstart, from, to);
  REBASE(h->gphase, from, to);
}

int engine_bound_copy(const engine_bound *a, engine_bound *out) {
  *out = *a;
  out->pool = malloc(a->pool_bytes);
  out->src = malloc(((size_t)a->nsrc + 1) * sizeof *out->src);
  out->phase_delay = malloc(((size_t)a->nphase + 1) * sizeof *out->phase_delay);
  if (!out->pool || !out->src || !out->phase_delay) {
    engine_bound_free(out);
    return GSL_ENOMEM;
  }
  memcpy(out->pool, a->pool, a->pool_bytes);
  memcpy(out->src, a->src, (size_t)a->nsrc * sizeof *out->src);
  memcpy(out->phase_delay, a->phase_delay, (size_t)a->nphase * sizeof *out->phase_delay);
  rebase_transfer(&out->sig, a->pool, out->pool);
  for (int i = 0; i < a->nsrc; i++) rebase_transfer(&out->src[i].h, a->pool, out->pool);
  return GSL_SUCCESS;
}

static void scale_transfer(engine_transfer *h, double s) {
  for (int k = 0; k < h->nterms; k++) {
    h->big[k] *= s;
    h->small[k] *= s;
  }
  h->centre *= s;
  h->half_span *= s;
  double sp = 1.0;
  for (int p = 0; p < ENGINE_NMOM; p++, sp *= s) h->mom[p] *= sp;
  for (int g = 0; g < h->ngroups; g++) {
    double *mom = h->gmom + (size_t)g * ENGINE_NSMALL;
    sp = 1.0;
    for (int m = 0; m < ENGINE_NSMALL; m++, sp *= s) mom[m] *= sp;
    h->gspan[g] *= s;
  }
}

/* The arms, their quantum noise and the levels that follow them, as
 * engine_bind's eval_geometry and add_meas set them. */
static int levels(const engine_formation *f, engine_bound *b) {
  double pos[FORMATION_MAX_SATS], mass[FORMATION_MAX_SATS];
  double *sym = malloc((size_t)engine_symbol_count() * sizeof *sym);
  int status = sym ? engine_satellites(f, &b->p, pos, mass) : GSL_ENOMEM;
  if (status != GSL_SUCCESS) {
    free(sym);
    return status;
  }
  engine_symbol_values(&b->p, 1.0, 1.0, 1.0, sym);
  for (int m = 0; m < f->def.nmeas; m++) {
    b->arm[m] = b->delta_qn[m] = 0.0;
    if (f->def.meas[m].kind == MEAS_DERIVED) continue;
    b->arm[m] = fabs(pos[f->meas_at[m]] - pos[f->meas_from[m]]);
    b->delta_qn[m] = optics_delta_qn(b->arm[m], f->def.squeezed, &b->p);
  }
  for (int i = 0; i < b->nsrc; i++) {
    engine_source *s = &b->src[i];
    int m = s->meas;
    if (m < 0 || m >= f->def.nmeas) continue; /* a level of its own */
    int ng = f->meas_ng[m];
    if (s->shape == ENGINE_SHAPE_QN) s->level = b->delta_qn[m];
    if (s->shape == ENGINE_SHAPE_NG_RES && ng != ENGINE_NG_NONE)
      s->level = ng == ENGINE_NG_ARM ? b->arm[m] : expr_eval(&f->prog[ng], sym);
    if (isnan(s->level)) status = GSL_EDOM;
  }
  free(sym);
  return status;
}

/* p is ref's parameters with both arms times one factor. */
static int arms_scaled(const georeport_params *ref, const georeport_params *p,
                       double *s) {
  georeport_params q = *p;
  q.L12 = ref->L12;
  q.L23 = ref->L23;
  *s = p->L12 / ref->L12;
  return *s > 0.0 && isfinite(*s) && fabs(p->L23 / ref->L23 - *s) <= 1e-14 * *s &&
         memcmp(&q, ref, sizeof q) == 0;
}

int engine_bound_rescaled(const engine_formation *f, const engine_bound *ref,
                          const georeport_params *p, engine_bound *out) {
  double s;
  if (!arms_scaled(&ref->p, p, &s)) {
    memset(out, 0, sizeof *out);
    return GSL_EINVAL;
  }
  int status = engine_bound_copy(ref, out);
  if (status != GSL_SUCCESS) return status;
  out->p = *p;
  scale_transfer(&out->sig, s);
  for (int i = 0; i < out->nsrc; i++) scale_transfer(&out->src[i].h, s);
  for (int i = 0; i < out->nphase; i++) out->phase_delay[i] *= s;
  out->longest_delay *= s;
  status = levels(f, out);
  if (status != GSL_SUCCESS) engine_bound_free(out);
  return status;
}

static int near(double a, double b, double tol) {
  if (a == b) return 1; /* infinities too */
  return fabs(a - b) <= tol * fmax(fabs(a), fabs(b));
}

/* b = s a, element by element, to tol. */
static int close_all(const double *a, const double *b, int n, double s, double tol) {
  for (int k = 0; k < n; k++)
    if (!near(s * a[k], b[k], tol)) return 0;
  return 1;
}

/* b's terms are a's, every delay s times. */
static int same_terms(const engine_transfer *a, const engine_transfer *b,
                      double s, double tol) {
  return a->nterms == b->nterms && close_all(a->coef, b->coef, a->nterms, 1.0, tol) &&
         close_all(a->big, b->big, a->nterms, s, tol) &&
         close_all(a->small, b->small, a->nterms, s, tol);
}

int engine_transfers_scaled(const engine_bound *a, const engine_bound *b, double tol) {
  double s = b->longest_delay / a->longest_delay;
  if (a->nsrc != b->nsrc || !(s > 0.0) || !isfinite(s) ||
      !same_terms(&a->sig, &b->sig, s, tol))
    return 0;
  for (int i = 0; i < a->nsrc; i++) {
    const engine_source *x = &a->src[i], *y = &b->src[i];
    if (x->kind != y->kind || x->shape != y->shape || x->same_as != y->same_as ||
        !same_terms(&x->h, &y->h, s, tol))
      return 0;
  }
  return 1;
}

/* A moment that one bound zeroed as cancelled and the other did not is
 * below tol of the scale in both: either way it adds nothing. */
static int close_moments(const double *a, const double *b, int n, double size,
                         double tol) {
  for (int k = 0; k < n; k++)
    if (!near(a[k], b[k], tol) && fabs(a[k] - b[k]) > 1e-12 * size) return 0;
  return 1;
}

/* What engine_transfers_scaled left: the series and the groups. */
static int same_series(const engine_transfer *a, const engine_transfer *b,
                       double tol) {
  if (a->ngroups != b->ngroups || !near(a->half_span, b->half_span, tol)) return 0;
  double span = a->half_span, size = a->scale;
  for (int p = 0; p < ENGINE_NMOM; p++, size *= span)
    if (!close_moments(a->mom + p, b->mom + p, 1, size, tol)) return 0;
  for (int g = 0; g < a->ngroups; g++) {
    if (a->gstart[g] != b->gstart[g] || a->gphase[g] != b->gphase[g]) return 0;
    double gsize = a->gscale[g];
    for (int m = 0; m < ENGINE_NSMALL; m++, gsize *= a->gspan[g])
      if (!close_moments(a->gmom + (size_t)g * ENGINE_NSMALL + m,
                         b->gmom + (size_t)g * ENGINE_NSMALL + m, 1, gsize, tol))
        return 0;
  }
  return 1;
}

int engine_bound_same(const engine_bound *a, const engine_bound *b, double tol) {
  if (a->nphase != b->nphase || a->tdi != b->tdi ||
      !near(a->longest_delay, b->longest_delay, tol) ||
      !engine_transfers_scaled(a, b, tol) || !same_series(&a->sig, &b->sig, tol) ||
      !close_all(a->phase_delay, b->phase_delay, a->nphase, 1.0, tol) ||
      !close_all(a->arm, b->arm, FORMATION_MAX_MEAS, 1.0, tol) ||
      !close_all(a->delta_qn, b->delta_qn, FORMATION_MAX_MEAS, 1.0, tol))
    return 0;
  for (int i = 0; i < a->nsrc; i++) {
    const engine_source *x = &a->src[i], *y = &b->src[i];
    if (!near(x->level, y->level, tol) ||
        (x->same_as < 0 && !same_series(&x->h, &y->h, tol)))
      return 0;
  }
  return 1;
}
