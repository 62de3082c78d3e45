/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Transfers remembered across the integrals of one search (mdm_rows.h). */
#include "model/mdm_rows.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

/* Panel ends in x = f T that are the same break point (k / T, a rung of
 * the ladder) computed at another T: they differ by rounding only. */
#define SAME_X 1e-12
/* A delay s times the first bound's: rounding of a product of L, tens of
 * ulp, where a TDI sum that cancels to w^3 needs its delays to agree. */
#define SAME_DELAY 1e-13
/* Rows kept from call to call (results_memo) gain a first panel at each
 * new separation (it starts at fmin, not at a break point): at this many
 * they start afresh.  A panel is about 2 kB (T3-DM: 12 nodes, 21 values). */
#define MAX_PANELS 1024
/* The adaptive rule's nodes, one by one (mdm_rows_point): a hash table of
 * x rounded to 40 bits of mantissa (the same node computed at another T
 * differs by rounding, 1e-16; two nodes 1e-12 apart give transfers that
 * differ by less), grown by doubling while at most half full; at
 * MAX_POINTS (1.4 MB for T3-DM) it starts afresh. */
#define MIN_SLOTS 256
#define MAX_POINTS 8192

typedef struct {
  double xa, xb; /* the panel's ends in x                  */
  size_t nodes;
  double *h2;    /* nodes rows of width values              */
} panel;

struct mdm_rows {
  int have_ref, width;            /* width: the ref's nsrc + 1       */
  engine_bound ref;               /* the first bound, a copy         */
  panel *p;
  int n, cap;
  uint64_t *pkey;                 /* nslots keys, 0 a free slot      */
  double *pval;                   /* their rows, width values each   */
  size_t nslots, npoints;
  int points;                     /* mdm_rows_keep_points was called */
};

mdm_rows *mdm_rows_new(void) { return calloc(1, sizeof(mdm_rows)); }

static void drop_points(mdm_rows *r) {
  free(r->pkey);
  free(r->pval);
  r->pkey = NULL;
  r->pval = NULL;
  r->nslots = r->npoints = 0;
}

static void drop_panels(mdm_rows *r) {
  for (int i = 0; i < r->n; i++) free(r->p[i].h2);
  r->n = 0;
  drop_points(r);
}

void mdm_rows_clear(mdm_rows *r) {
  if (!r) return;
  drop_panels(r);
  if (r->have_ref) engine_bound_free(&r->ref);
  r->have_ref = 0;
}

void mdm_rows_free(mdm_rows *r) {
  if (!r) return;
  mdm_rows_clear(r);
  free(r->p);
  free(r);
}

int mdm_rows_fit(mdm_rows *r, const engine_bound *b) {
  if (!r || !(b->longest_delay > 0.0) || !isfinite(b->longest_delay)) return 0;
  if (r->have_ref) return engine_transfers_scaled(&r->ref, b, SAME_DELAY);
  if (engine_bound_copy(b, &r->ref) != GSL_SUCCESS) return 0;
  r->width = b->nsrc + 1;
  r->have_ref = 1;
  return 1;
}

static int same_x(double a, double b) {
  return fabs(a - b) <= SAME_X * fmax(fabs(a), fabs(b));
}

/* The first panel with xa not below x (within SAME_X): where it is or
 * goes. */
static int find(const mdm_rows *r, double x) {
  int lo = 0, hi = r->n;
  while (lo < hi) {
    int mid = (lo + hi) / 2;
    if (r->p[mid].xa < x && !same_x(r->p[mid].xa, x)) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}

static double *compute(const engine_bound *b, double ua, double ub,
                       const gsl_integration_glfixed_table *t, int width) {
  double *h2 = malloc(t->n * (size_t)width * sizeof *h2);
  if (!h2) return NULL;
  for (size_t j = 0; j < t->n; j++) {
    double u, w;
    gsl_integration_glfixed_point(ua, ub, j, &u, &w, t);
    engine_transfers(b, exp(u), h2 + j * (size_t)width);
  }
  return h2;
}

const double *mdm_rows_panel(mdm_rows *r, const engine_bound *b, double ua,
                             double ub, const gsl_integration_glfixed_table *t) {
  double xa = exp(ua) * b->longest_delay, xb = exp(ub) * b->longest_delay;
  int i = find(r, xa);
  for (int k = i; k < r->n && same_x(r->p[k].xa, xa); k++)
    if (same_x(r->p[k].xb, xb) && r->p[k].nodes == t->n) return r->p[k].h2;
  if (r->n >= MAX_PANELS) {
    drop_panels(r);
    i = 0;
  }
  if (r->n == r->cap) {
    int cap = r->cap ? 2 * r->cap : 64;
    panel *grown = realloc(r->p, (size_t)cap * sizeof *grown);
    if (!grown) return NULL;
    r->p = grown;
    r->cap = cap;
  }
  double *h2 = compute(b, ua, ub, t, r->width);
  if (!h2) return NULL;
  memmove(r->p + i + 1, r->p + i, (size_t)(r->n - i) * sizeof *r->p);
  r->p[i] = (panel){xa, xb, t->n, h2};
  r->n++;
  return h2;
}

/* x's bits with the last 12 of the mantissa rounded off; never 0 for
 * x > 0 (0 marks a free slot). */
static uint64_t point_key(double x) {
  uint64_t k;
  memcpy(&k, &x, sizeof k);
  return ((k + (1u << 11)) >> 12) | 1u;
}

static size_t slot_of(const uint64_t *keys, size_t nslots, uint64_t key) {
  size_t i = (size_t)(key * 0x9E3779B97F4A7C15u) & (nslots - 1);
  while (keys[i] && keys[i] != key) i = (i + 1) & (nslots - 1);
  return i;
}

/* The table with room for one more point: twice the slots, rehashed. */
static int point_room(mdm_rows *r) {
  if (r->npoints >= MAX_POINTS) drop_points(r);
  if (r->nslots && 2 * (r->npoints + 1) <= r->nslots) return 1;
  size_t n = r->nslots ? 2 * r->nslots : MIN_SLOTS, w = (size_t)r->width;
  uint64_t *keys = calloc(n, sizeof *keys);
  double *vals = malloc(n * w * sizeof *vals);
  if (!keys || !vals) {
    free(keys);
    free(vals);
    return 0;
  }
  for (size_t i = 0; i < r->nslots; i++)
    if (r->pkey[i]) {
      size_t j = slot_of(keys, n, r->pkey[i]);
      keys[j] = r->pkey[i];
      memcpy(vals + j * w, r->pval + i * w, w * sizeof *vals);
    }
  free(r->pkey);
  free(r->pval);
  r->pkey = keys;
  r->pval = vals;
  r->nslots = n;
  return 1;
}

void mdm_rows_keep_points(mdm_rows *r) {
  if (r) r->points = 1;
}

const double *mdm_rows_point(mdm_rows *r, const engine_bound *b, double u) {
  if (!r->points) return NULL;
  double x = exp(u) * b->longest_delay;
  if (!(x > 0.0) || !isfinite(x)) return NULL;
  uint64_t key = point_key(x);
  if (r->nslots) {
    size_t i = slot_of(r->pkey, r->nslots, key);
    if (r->pkey[i] == key) return r->pval + i * (size_t)r->width;
  }
  if (!point_room(r)) return NULL;
  size_t i = slot_of(r->pkey, r->nslots, key);
  double *h2 = r->pval + i * (size_t)r->width;
  engine_transfers(b, exp(u), h2);
  r->pkey[i] = key;
  r->npoints++;
  return h2;
}
