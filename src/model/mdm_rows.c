/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Transfers remembered across the integrals of one search (mdm_rows.h). */
#include "model/mdm_rows.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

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

typedef struct {
  double xa, xb; /* the panel's ends in x                  */
  size_t nodes;
  double *h2;    /* nodes rows of width values              */
} panel;

struct mdm_rows {
  int have_ref, nsrc, width;      /* width: nsrc + 1               */
  double T;                       /* the first bound's longest delay */
  int *meta;                      /* per source kind, shape, same_as */
  int *nterms;                    /* per transfer (signal first)     */
  double *terms;                  /* coef, big, small of each        */
  double *span;                   /* per transfer half_span          */
  panel *p;
  int n, cap;
};

mdm_rows *mdm_rows_new(void) { return calloc(1, sizeof(mdm_rows)); }

static void drop_panels(mdm_rows *r) {
  for (int i = 0; i < r->n; i++) free(r->p[i].h2);
  r->n = 0;
}

void mdm_rows_clear(mdm_rows *r) {
  if (!r) return;
  drop_panels(r);
  free(r->meta);
  free(r->nterms);
  free(r->terms);
  free(r->span);
  r->meta = r->nterms = NULL;
  r->terms = r->span = NULL;
  r->have_ref = 0;
}

void mdm_rows_free(mdm_rows *r) {
  if (!r) return;
  mdm_rows_clear(r);
  free(r->p);
  free(r);
}

static const engine_transfer *transfer(const engine_bound *b, int i) {
  return i == 0 ? &b->sig : &b->src[i - 1].h;
}

static size_t total_terms(const engine_bound *b) {
  size_t n = 0;
  for (int i = 0; i <= b->nsrc; i++) n += (size_t)transfer(b, i)->nterms;
  return n;
}

/* The first bound: the one every later one is compared with. */
static int keep_reference(mdm_rows *r, const engine_bound *b) {
  size_t n = total_terms(b);
  r->meta = malloc(3 * (size_t)b->nsrc * sizeof *r->meta + 1);
  r->nterms = malloc(((size_t)b->nsrc + 1) * sizeof *r->nterms);
  r->terms = malloc(3 * n * sizeof *r->terms + 1);
  r->span = malloc(((size_t)b->nsrc + 1) * sizeof *r->span);
  if (!r->meta || !r->nterms || !r->terms || !r->span) return 0;
  for (int i = 0; i < b->nsrc; i++) {
    r->meta[3 * i] = b->src[i].kind;
    r->meta[3 * i + 1] = b->src[i].shape;
    r->meta[3 * i + 2] = b->src[i].same_as;
  }
  double *t = r->terms;
  for (int i = 0; i <= b->nsrc; i++) {
    const engine_transfer *h = transfer(b, i);
    size_t m = (size_t)h->nterms;
    r->nterms[i] = h->nterms;
    r->span[i] = h->half_span;
    memcpy(t, h->coef, m * sizeof *t);
    memcpy(t + m, h->big, m * sizeof *t);
    memcpy(t + 2 * m, h->small, m * sizeof *t);
    t += 3 * m;
  }
  r->nsrc = b->nsrc;
  r->width = b->nsrc + 1;
  r->T = b->longest_delay;
  r->have_ref = 1;
  return 1;
}

static int same_delay(double d, double ref, double s, double span) {
  return fabs(d - s * ref) <= SAME_DELAY * (fabs(s * ref) + 1e-2 * s * span);
}

static int same_transfer(const engine_transfer *h, const double *t, int n,
                         double s, double span) {
  if (h->nterms != n) return 0;
  double scale = 0.0;
  for (int k = 0; k < n; k++) scale += fabs(t[k]);
  for (int k = 0; k < n; k++)
    if (fabs(h->coef[k] - t[k]) > SAME_DELAY * scale ||
        !same_delay(h->big[k], t[n + k], s, span) ||
        !same_delay(h->small[k], t[2 * n + k], s, span))
      return 0;
  return 1;
}

int mdm_rows_fit(mdm_rows *r, const engine_bound *b) {
  if (!r || !(b->longest_delay > 0.0) || !isfinite(b->longest_delay)) return 0;
  if (!r->have_ref) return keep_reference(r, b);
  if (b->nsrc != r->nsrc) return 0;
  for (int i = 0; i < b->nsrc; i++)
    if (b->src[i].kind != r->meta[3 * i] || b->src[i].shape != r->meta[3 * i + 1] ||
        b->src[i].same_as != r->meta[3 * i + 2])
      return 0;
  double s = b->longest_delay / r->T;
  const double *t = r->terms;
  for (int i = 0; i <= b->nsrc; i++) {
    if (!same_transfer(transfer(b, i), t, r->nterms[i], s, r->span[i])) return 0;
    t += 3 * (size_t)r->nterms[i];
  }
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
