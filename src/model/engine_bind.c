/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Formation engine, second half: bind a compiled formation to parameter
 * values and flatten every measurement into (coefficient, delay) terms per
 * independent source.  See engine.h for the measurement model. */
#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "engine_internal.h"
#include "model/constants.h"
#include "model/optics.h"

/* A growing list of terms for one source slot while flattening. */
typedef struct {
  int kind, shape;
  double level;
  int n, cap;
  double *coef, *big, *small;
} term_list;

/* A delay split into transit (big) and light/drift (small) parts; the
 * noise sources see the light part through tdi_noise (erratum 2). */
typedef struct {
  double big, small, small_noise;
} split_delay;

typedef struct {
  const engine_formation *f;
  engine_bound *b;
  const double *sym;       /* symbol values, true light times        */
  const double *sym_big;   /* light and drift symbols zeroed         */
  const double *sym_small; /* transit symbols zeroed                 */
  const double *sym_small_noise; /* the same, noise light times     */
  double x[FORMATION_MAX_SATS], mass[FORMATION_MAX_SATS];
  double offset[FORMATION_MAX_SATS];
  term_list signal;
  term_list *slot;         /* see slot_* below                       */
  int nslots;
  int failed;              /* a GSL status once something failed    */
} binder;

/* Slot layout: lasers, then per measurement QN, AN and NG residual, then
 * per satellite AN, then the stationary drag. */
static int slot_laser(const binder *bd, int l) { (void)bd; return l; }
static int slot_qn(const binder *bd, int m) { return bd->f->nlasers + m; }
static int slot_an_link(const binder *bd, int m) {
  return bd->f->nlasers + FORMATION_MAX_MEAS + m;
}
static int slot_ng_res(const binder *bd, int m) {
  return bd->f->nlasers + 2 * FORMATION_MAX_MEAS + m;
}
static int slot_an_sat(const binder *bd, int s) {
  return bd->f->nlasers + 3 * FORMATION_MAX_MEAS + s;
}
static int slot_ng_stat(const binder *bd) {
  return bd->f->nlasers + 3 * FORMATION_MAX_MEAS + FORMATION_MAX_SATS;
}

static void push(binder *bd, term_list *t, double coef, double big,
                 double small) {
  /* An expression such as "1/drift1" with drift1 = 0: no result.  A
   * noise level may be infinite (no light received: the quantum noise of
   * a beam that misses the aperture), never NaN. */
  if (!isfinite(coef) || !isfinite(big) || !isfinite(small) ||
      isnan(t->level)) {
    bd->failed = GSL_EDOM;
    return;
  }
  if (t->n == t->cap) {
    int cap = t->cap ? 2 * t->cap : 16;
    double *c = realloc(t->coef, (size_t)cap * sizeof *c);
    if (c) t->coef = c;
    double *B = c ? realloc(t->big, (size_t)cap * sizeof *B) : NULL;
    if (B) t->big = B;
    double *l = B ? realloc(t->small, (size_t)cap * sizeof *l) : NULL;
    if (!l) {
      bd->failed = GSL_ENOMEM;
      return;
    }
    t->small = l;
    t->cap = cap;
  }
  t->coef[t->n] = coef;
  t->big[t->n] = big;
  t->small[t->n] = small;
  t->n++;
}

static term_list *slot(binder *bd, int i, int kind, int shape, double level) {
  term_list *t = &bd->slot[i];
  t->kind = kind;
  t->shape = shape;
  t->level = level;
  return t;
}

static double eval(const binder *bd, int prog, const double *sym) {
  return expr_eval(&bd->f->prog[prog], sym);
}

/* The laser terms of a raw link: round trip C_i(t - 2 tau + o_j) -
 * C_i(t + o_i); one way C_j(t - tau + o_j) - C_i(t + o_i). */
static void raw_laser(binder *bd, int m, double coef, split_delay d) {
  const engine_formation *f = bd->f;
  int i = f->meas_at[m], j = f->meas_from[m];
  int round_trip = f->def.meas[m].kind == MEAS_ROUND_TRIP;
  double path = (round_trip ? 2.0 : 1.0) * bd->b->arm[m] / GR_C_LIGHT;
  int remote = round_trip ? f->sat_laser[i] : f->sat_laser[j];
  push(bd, slot(bd, slot_laser(bd, remote), NOISE_LPN, ENGINE_SHAPE_LASER, 0),
       coef, d.big, d.small + path - bd->offset[j]);
  push(bd, slot(bd, slot_laser(bd, f->sat_laser[i]), NOISE_LPN,
                ENGINE_SHAPE_LASER, 0),
       -coef, d.big, d.small - bd->offset[i]);
}

/* Range acceleration 2 (a_lead - a_trail) (erratum 1), the stationary drag
 * with its 1/mass coupling where no accelerometer removes it, and the
 * accelerometer noise: one term per link (an_aspec, sqrt2 for the two
 * accelerometers) or one source per accelerometer. */
static void raw_accelerations(binder *bd, int m, double coef, split_delay d) {
  const engine_formation *f = bd->f;
  int ends[2] = {f->meas_at[m], f->meas_from[m]};
  int lead = bd->x[ends[0]] <= bd->x[ends[1]] ? 0 : 1;
  int per_sat = bd->b->p.an_model == AN_PER_SATELLITE, nacc = 0;
  for (int e = 0; e < 2; e++) {
    int s = ends[e];
    double sign = e == lead ? 1.0 : -1.0;
    double transit = d.big + bd->x[s] / bd->b->p.v0;
    push(bd, &bd->signal, 2.0 * sign * coef, transit, d.small);
    if (!f->def.sats[s].accelerometer) {
      push(bd, slot(bd, slot_ng_stat(bd), NOISE_NG, ENGINE_SHAPE_NG_STAT, 0),
           2.0 * sign * coef * bd->mass[0] / bd->mass[s], transit, d.small);
    } else if (per_sat) {
      push(bd, slot(bd, slot_an_sat(bd, s), NOISE_AN, ENGINE_SHAPE_AN_SAT, 1),
           sign * coef, d.big, d.small_noise);
    } else {
      nacc++;
    }
  }
  if (nacc > 0)
    push(bd, slot(bd, slot_an_link(bd, m), NOISE_AN, ENGINE_SHAPE_AN_LINK,
                  sqrt(nacc / 2.0)),
         coef, d.big, d.small_noise);
}

static void add_ng_residual(binder *bd, int m, double coef, split_delay d) {
  int ng = bd->f->meas_ng[m];
  if (ng == ENGINE_NG_NONE) return;
  double dist = ng == ENGINE_NG_ARM ? bd->b->arm[m] : eval(bd, ng, bd->sym);
  push(bd, slot(bd, slot_ng_res(bd, m), NOISE_NG, ENGINE_SHAPE_NG_RES, dist),
       coef, d.big, d.small_noise);
}

/* Splits a delay expression into its transit and light/drift parts.  A
 * delay that is not a sum of the two (written with L12/c, say) keeps its
 * whole value in the large part. */
static split_delay split(const binder *bd, int prog) {
  split_delay d = {eval(bd, prog, bd->sym_big), eval(bd, prog, bd->sym_small),
                   eval(bd, prog, bd->sym_small_noise)};
  double full = eval(bd, prog, bd->sym);
  if (fabs(d.big + d.small - full) > 1e-12 * fabs(full) + 1e-18) {
    d.big = full;
    d.small = d.small_noise = 0.0;
  }
  return d;
}

static split_delay add_delays(split_delay a, split_delay b) {
  split_delay d = {a.big + b.big, a.small + b.small,
                   a.small_noise + b.small_noise};
  return d;
}

static void add_meas(binder *bd, int m, double coef, split_delay d) {
  const engine_formation *f = bd->f;
  add_ng_residual(bd, m, coef, d);
  if (f->def.meas[m].kind != MEAS_DERIVED) {
    raw_laser(bd, m, coef, d);
    raw_accelerations(bd, m, coef, d);
    push(bd, slot(bd, slot_qn(bd, m), NOISE_QN, ENGINE_SHAPE_QN,
                  bd->b->delta_qn[m]),
         coef, d.big, d.small_noise);
    return;
  }
  for (int k = 0; k < f->def.meas[m].nterms; k++)
    add_meas(bd, f->sub_meas[m][k], coef * eval(bd, f->sub_coef[m][k], bd->sym),
             add_delays(d, split(bd, f->sub_delay[m][k])));
}

/* Terms with the same delays are summed (exactly cancelling laser terms
 * then vanish); delays within 1e-14 relative (about 50 ulp) are the same
 * delay written as different sums.  The sort moves pointers to the
 * (coefficient, big, small) triples: glibc's merge sort copies an 8-byte
 * element as one word but a 24-byte one byte-wise (a third of a bind). */
static int cmp_term(const void *a, const void *b) {
  const double *x = *(const double *const *)a, *y = *(const double *const *)b;
  if (x[1] != y[1]) return (x[1] > y[1]) - (x[1] < y[1]);
  return (x[2] > y[2]) - (x[2] < y[2]);
}

static int same(double a, double b) {
  return fabs(a - b) <= 1e-14 * fmax(fabs(a), fabs(b)) + 1e-18;
}

/* x before y in the stable sort of triples at positions px < py? */
static int in_order(const double *x, const double *y, int px, int py) {
  if (x[1] != y[1]) return x[1] < y[1];
  if (x[2] != y[2]) return x[2] < y[2];
  return px < py;
}

/* The previous bind's order for this list (at *pos in old), if it still
 * sorts it: n comparisons instead of n log n. */
static int reuse_order(const engine_sort_order *old, int pos,
                       const double *scratch, int n, const double **order) {
  if (!old || pos + 1 + n > old->n || old->idx[pos] != n) return 0;
  const int *idx = old->idx + pos + 1;
  for (int k = 0; k < n; k++) {
    if (idx[k] < 0 || idx[k] >= n) return 0;
    if (k > 0 && !in_order(scratch + 3 * idx[k - 1], scratch + 3 * idx[k],
                           idx[k - 1], idx[k]))
      return 0;
  }
  for (int k = 0; k < n; k++) order[k] = scratch + 3 * idx[k];
  return 1;
}

/* scratch: 3 doubles and a pointer per term; old/pos: see reuse_order;
 * the order used goes to save (its length first), when given. */
static void merge(term_list *t, double *scratch, const engine_sort_order *old,
                  int pos, int *save) {
  const double **order = (const double **)(void *)(scratch + 3 * (size_t)t->n);
  if (save) save[0] = t->n;
  if (t->n == 0) return;
  for (int k = 0; k < t->n; k++) {
    scratch[3 * k] = t->coef[k];
    scratch[3 * k + 1] = t->big[k];
    scratch[3 * k + 2] = t->small[k];
    order[k] = scratch + 3 * k;
  }
  if (!reuse_order(old, pos, scratch, t->n, order))
    qsort(order, (size_t)t->n, sizeof *order, cmp_term);
  if (save)
    for (int k = 0; k < t->n; k++) save[1 + k] = (int)((order[k] - scratch) / 3);
  int n = 0;
  for (int k = 0; k < t->n; k++) {
    double c = order[k][0], B = order[k][1], l = order[k][2];
    if (n > 0 && same(B, t->big[n - 1])) B = t->big[n - 1]; /* one group */
    if (n > 0 && B == t->big[n - 1] && same(l, t->small[n - 1])) {
      t->coef[n - 1] += c;
    } else {
      t->coef[n] = c;
      t->big[n] = B;
      t->small[n++] = l;
    }
  }
  double cmax = 0.0;
  for (int k = 0; k < n; k++) cmax = fmax(cmax, fabs(t->coef[k]));
  int kept = 0;
  for (int k = 0; k < n; k++)
    if (fabs(t->coef[k]) > 1e-12 * cmax) {
      t->coef[kept] = t->coef[k];
      t->big[kept] = t->big[k];
      t->small[kept++] = t->small[k];
    }
  t->n = kept;
}

static void eval_geometry(binder *bd) {
  const engine_formation *f = bd->f;
  engine_bound *b = bd->b;
  for (int s = 0; s < f->def.nsats; s++) {
    bd->x[s] = eval(bd, f->sat_pos[s], bd->sym);
    bd->mass[s] = eval(bd, f->sat_mass[s], bd->sym);
    bd->offset[s] = eval(bd, f->sat_offset[s], bd->sym);
  }
  for (int m = 0; m < f->def.nmeas; m++) {
    b->arm[m] = b->delta_qn[m] = 0.0;
    if (f->def.meas[m].kind == MEAS_DERIVED) continue;
    b->arm[m] = fabs(bd->x[f->meas_at[m]] - bd->x[f->meas_from[m]]);
    b->delta_qn[m] = optics_delta_qn(b->arm[m], f->def.squeezed, &b->p);
  }
}

/* Doubles of storage a transfer of n terms in g groups needs. */
static size_t transfer_size(int n, int g) {
  return 3 * (size_t)n + (size_t)g * (ENGINE_NSMALL + 2) + 1;
}

static int count_groups(const term_list *t) {
  int g = 0;
  for (int k = 0; k < t->n; k++) g += k == 0 || t->big[k] != t->big[k - 1];
  return g;
}

/* Copies a merged list into the pool and prepares its series.  gstart
 * indices are stored in the double pool: they are small integers. */
static double *place(engine_transfer *h, const term_list *t, double *p,
                     int **istore) {
  int g = count_groups(t);
  h->nterms = t->n;
  h->coef = p;
  h->big = p + t->n;
  h->small = p + 2 * t->n;
  memcpy(h->coef, t->coef, (size_t)t->n * sizeof *p);
  memcpy(h->big, t->big, (size_t)t->n * sizeof *p);
  memcpy(h->small, t->small, (size_t)t->n * sizeof *p);
  h->gmom = p + 3 * t->n;
  h->gspan = h->gmom + (size_t)g * ENGINE_NSMALL;
  h->gscale = h->gspan + g;
  h->gstart = *istore;
  h->gphase = *istore + g + 1;
  *istore += 2 * g + 1;
  engine_transfer_prepare(h);
  return p + transfer_size(t->n, g);
}

/* Gives every group of every transfer an entry in one table of distinct
 * delays, so that engine_eval takes each cosine and sine once. */
static int phase_index(engine_bound *b, double d) {
  for (int i = 0; i < b->nphase; i++)
    if (same(b->phase_delay[i], d)) return i;
  if (b->nphase % 32 == 0) {
    double *grown = realloc(b->phase_delay,
                            (size_t)(b->nphase + 32) * sizeof *grown);
    if (!grown) return -1;
    b->phase_delay = grown;
  }
  b->phase_delay[b->nphase] = d;
  return b->nphase++;
}

static int index_groups(engine_bound *b, engine_transfer *h) {
  for (int g = 0; g < h->ngroups; g++)
    if ((h->gphase[g] = phase_index(b, h->centre + h->big[h->gstart[g]])) < 0)
      return GSL_ENOMEM;
  return GSL_SUCCESS;
}

/* Sources entering through the same measurement have the same transfer:
 * engine_eval then computes it once. */
static int same_transfer(const engine_transfer *a, const engine_transfer *b) {
  size_t n = (size_t)a->nterms * sizeof(double);
  return a->nterms == b->nterms && memcmp(a->coef, b->coef, n) == 0 &&
         memcmp(a->big, b->big, n) == 0 && memcmp(a->small, b->small, n) == 0;
}

static void find_shared(engine_bound *b) {
  for (int i = 0; i < b->nsrc; i++) {
    b->src[i].same_as = -1;
    for (int j = 0; j < i && b->src[i].same_as < 0; j++)
      if (b->src[j].same_as < 0 && same_transfer(&b->src[i].h, &b->src[j].h))
        b->src[i].same_as = j;
  }
}

static int phase_table(engine_bound *b) {
  int status = index_groups(b, &b->sig);
  for (int i = 0; i < b->nsrc && status == GSL_SUCCESS; i++)
    status = index_groups(b, &b->src[i].h);
  return status;
}

/* Moves the merged lists into one allocation owned by the bound. */
static int pack(binder *bd) {
  engine_bound *b = bd->b;
  size_t total = transfer_size(bd->signal.n, count_groups(&bd->signal));
  size_t nsrc = 0, nint = 2 * (size_t)count_groups(&bd->signal) + 1;
  for (int i = 0; i < bd->nslots; i++)
    if (bd->slot[i].n > 0) {
      int g = count_groups(&bd->slot[i]);
      total += transfer_size(bd->slot[i].n, g);
      nint += 2 * (size_t)g + 1;
      nsrc++;
    }
  b->pool_bytes = total * sizeof *b->pool + nint * sizeof(int) + 1;
  b->pool = malloc(b->pool_bytes);
  b->src = malloc((nsrc + 1) * sizeof *b->src);
  if (!b->pool || !b->src) return GSL_ENOMEM;
  int *ints = (int *)(void *)(b->pool + total);
  double *p = place(&b->sig, &bd->signal, b->pool, &ints);
  b->longest_delay = 2.0 * b->sig.half_span;
  b->nsrc = 0;
  for (int i = 0; i < bd->nslots; i++) {
    term_list *t = &bd->slot[i];
    if (t->n == 0) continue;
    engine_source *s = &b->src[b->nsrc++];
    s->kind = t->kind;
    s->shape = t->shape;
    b->shapes |= 1u << t->shape;
    s->level = t->level;
    s->meas = t->shape == ENGINE_SHAPE_QN       ? i - slot_qn(bd, 0)
              : t->shape == ENGINE_SHAPE_NG_RES ? i - slot_ng_res(bd, 0)
                                                : -1;
    p = place(&s->h, t, p, &ints);
  }
  find_shared(b);
  return phase_table(b);
}

/* Sorts and merges every list; with order, reusing and then replacing
 * the order of the previous bind (see engine_sort_order). */
static int merge_all(binder *bd, engine_sort_order *order) {
  int most = bd->signal.n;
  size_t total = 1 + (size_t)bd->signal.n;
  for (int i = 0; i < bd->nslots; i++) {
    if (bd->slot[i].n > most) most = bd->slot[i].n;
    total += 1 + (size_t)bd->slot[i].n;
  }
  double *scratch = malloc((size_t)most * (3 * sizeof *scratch + sizeof(double *)) + 1);
  int *save = order ? malloc(total * sizeof *save) : NULL;
  if (!scratch || (order && !save)) {
    free(scratch);
    free(save);
    return GSL_ENOMEM;
  }
  int pos = 0;
  merge(&bd->signal, scratch, order, pos, save);
  pos += 1 + (save ? save[0] : 0);
  for (int i = 0; i < bd->nslots; i++) {
    int here = pos;
    merge(&bd->slot[i], scratch, order, here, save ? save + here : NULL);
    pos += 1 + (save ? save[here] : 0);
  }
  free(scratch);
  if (order) {
    free(order->idx);
    order->idx = save;
    order->n = order->cap = (int)total;
  }
  return GSL_SUCCESS;
}

void engine_sort_order_free(engine_sort_order *order) {
  free(order->idx);
  order->idx = NULL;
  order->n = order->cap = 0;
}

static void flatten(binder *bd) {
  const engine_formation *f = bd->f;
  for (int k = 0; k < f->def.nterms; k++)
    add_meas(bd, f->out_meas[k], eval(bd, f->out_coef[k], bd->sym),
             split(bd, f->out_delay[k]));
}

static void free_list(term_list *t) {
  free(t->coef);
  free(t->big);
  free(t->small);
}

/* The four symbol tables: true, transit only, light/drift only, and
 * light/drift as the noise transfer sees them. */
static double *symbol_tables(const georeport_params *p, int nsym) {
  double *sym = malloc(4 * (size_t)nsym * sizeof *sym);
  if (!sym) return NULL;
  double light_noise = p->tdi_noise == TDI_NOISE_PUBLISHED ? 2.0 : 1.0;
  engine_symbol_values(p, 1.0, 1.0, 1.0, sym);
  engine_symbol_values(p, 0.0, 1.0, 0.0, sym + nsym);
  engine_symbol_values(p, 1.0, 0.0, 1.0, sym + 2 * nsym);
  engine_symbol_values(p, light_noise, 0.0, 1.0, sym + 3 * nsym);
  return sym;
}

int engine_bind(const engine_formation *f, const georeport_params *p,
                engine_bound *out) {
  return engine_bind_ordered(f, p, NULL, out);
}

int engine_bind_ordered(const engine_formation *f, const georeport_params *p,
                        engine_sort_order *order, engine_bound *out) {
  enum { NSLOTS = ENGINE_MAX_SOURCES };
  int nsym = engine_symbol_count();
  term_list slots[NSLOTS];
  memset(out, 0, sizeof *out);
  memset(slots, 0, sizeof slots);
  out->p = *p;
  out->tdi = f->def.tdi;
  double *sym = symbol_tables(p, nsym);
  binder bd = {.f = f, .b = out, .slot = slots, .nslots = NSLOTS};
  int status = GSL_ENOMEM;
  if (sym) {
    bd.sym = sym;
    bd.sym_big = sym + nsym;
    bd.sym_small = sym + 2 * nsym;
    bd.sym_small_noise = sym + 3 * nsym;
    eval_geometry(&bd);
    flatten(&bd);
    if (bd.failed)
      status = bd.failed;
    else if (merge_all(&bd, order) == GSL_SUCCESS)
      status = pack(&bd);
  }
  free_list(&bd.signal);
  for (int i = 0; i < NSLOTS; i++) free_list(&slots[i]);
  free(sym);
  if (status != GSL_SUCCESS) engine_bound_free(out);
  return status;
}

void engine_bound_free(engine_bound *b) {
  free(b->pool);
  free(b->src);
  free(b->phase_delay);
  b->pool = NULL;
  b->src = NULL;
  b->phase_delay = NULL;
  b->nsrc = b->nphase = 0;
  b->sig.nterms = 0;
}
