/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Gravity-field coefficient sets: allocation, truncation, the built-in
 * Kaula-rule field and coefficient names. */
#include "sim3d/sim3d.h"
#include "sim3d_internal.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int sim3d_field_init(sim3d_field *f, int nmax) {
  memset(f, 0, sizeof *f);
  if (nmax < 0 || nmax > SIM3D_MAX_DEGREE) return GSL_EINVAL;
  size_t n = sim3d_ncoef(nmax);
  f->c = calloc(n, sizeof *f->c);
  f->s = calloc(n, sizeof *f->s);
  if (!f->c || !f->s) {
    sim3d_field_free(f);
    return GSL_ENOMEM;
  }
  f->nmax = nmax;
  f->gm = SIM3D_GM;
  f->radius = SIM3D_RADIUS;
  f->omega = SIM3D_OMEGA;
  f->c[0] = 1.0;
  return GSL_SUCCESS;
}

void sim3d_field_free(sim3d_field *f) {
  free(f->c);
  free(f->s);
  f->c = f->s = NULL;
  f->nmax = -1;
}

int sim3d_field_copy(sim3d_field *dst, const sim3d_field *src, int nmax) {
  int status = sim3d_field_init(dst, nmax);
  if (status) return status;
  dst->gm = src->gm;
  dst->radius = src->radius;
  dst->omega = src->omega;
  size_t n = sim3d_ncoef(nmax < src->nmax ? nmax : src->nmax);
  memcpy(dst->c, src->c, n * sizeof *dst->c);
  memcpy(dst->s, src->s, n * sizeof *dst->s);
  return GSL_SUCCESS;
}

int sim3d_field_default(sim3d_field *f, int nmax, unsigned long seed) {
  int status = sim3d_field_init(f, nmax);
  if (status) return status;
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  if (!rng) {
    sim3d_field_free(f);
    return GSL_ENOMEM;
  }
  gsl_rng_set(rng, seed);
  for (int n = 2; n <= nmax; n++) {
    double sigma = SIM3D_KAULA / ((double)n * n);
    for (int m = 0; m <= n; m++) {
      size_t i = sim3d_index(n, m);
      /* Both draws are made even where they are overwritten, so that the
       * sequence (and every coefficient) is the same for any nmax. */
      double c = gsl_ran_gaussian(rng, sigma);
      double s = gsl_ran_gaussian(rng, sigma);
      f->c[i] = (n == 2 && m == 0) ? SIM3D_C20 : c;
      f->s[i] = m == 0 ? 0.0 : s;
    }
  }
  gsl_rng_free(rng);
  return GSL_SUCCESS;
}

static int parse_uint(const char **p, int *out) {
  const char *s = *p;
  long v = 0;
  if (*s < '0' || *s > '9') return 0;
  while (*s >= '0' && *s <= '9' && v <= SIM3D_MAX_DEGREE) v = v * 10 + (*s++ - '0');
  *out = (int)v;
  *p = s;
  return v <= SIM3D_MAX_DEGREE;
}

int sim3d_coef_parse(const char *text, sim3d_coef *out) {
  if (!text || (text[0] != 'C' && text[0] != 'S' && text[0] != 'c' &&
                text[0] != 's'))
    return GSL_EINVAL;
  sim3d_coef k = {.is_s = text[0] == 'S' || text[0] == 's'};
  const char *p = text + 1;
  if (*p == ':') {
    p++;
    if (!parse_uint(&p, &k.n) || *p++ != ':' || !parse_uint(&p, &k.m) || *p)
      return GSL_EINVAL;
  } else {
    /* Two digits: degree then order (single-digit degrees only). */
    if (p[0] < '0' || p[0] > '9' || p[1] < '0' || p[1] > '9' || p[2])
      return GSL_EINVAL;
    k.n = p[0] - '0';
    k.m = p[1] - '0';
  }
  /* n < 2 is not estimable here: C00 is GM's, degree 1 is the centre. */
  if (k.n < 2 || k.m > k.n || (k.is_s && k.m == 0)) return GSL_EINVAL;
  *out = k;
  return GSL_SUCCESS;
}

void sim3d_coef_format(const sim3d_coef *k, char *buf, size_t len) {
  char t = k->is_s ? 'S' : 'C';
  if (k->n < 10)
    snprintf(buf, len, "%c%d%d", t, k->n, k->m);
  else
    snprintf(buf, len, "%c:%d:%d", t, k->n, k->m);
}

double *sim3d_coef_slot(sim3d_field *f, const sim3d_coef *k) {
  if (k->n > f->nmax) return NULL;
  size_t i = sim3d_index(k->n, k->m);
  return k->is_s ? &f->s[i] : &f->c[i];
}

int sim3d_split_field(const sim3d_field *prior, const sim3d_coef *k,
                       sim3d_field *f0, sim3d_field *unit) {
  int status = sim3d_field_copy(f0, prior, prior->nmax);
  if (status) return status;
  status = sim3d_field_init(unit, k->n);
  if (status) {
    sim3d_field_free(f0);
    return status;
  }
  f0->c[0] = 0.0;
  unit->c[0] = 0.0;
  unit->gm = prior->gm;
  unit->radius = prior->radius;
  /* unit has degree k->n, so the slot exists. */
  size_t i = sim3d_index(k->n, k->m);
  (k->is_s ? unit->s : unit->c)[i] = 1.0;
  return GSL_SUCCESS;
}

int sim3d_propagation_fields(const sim3d_field *prior, const sim3d_coef *k,
                             int nsat, double arc, double step,
                             sim3d_field *f0, sim3d_field *unit) {
  if (nsat < 1 || nsat > SIM3D_MAX_SAT || !(step > 0) || !(arc >= 0) ||
      arc / step > 1e8 || k->n > prior->nmax)
    return GSL_EINVAL;
  return sim3d_split_field(prior, k, f0, unit);
}
