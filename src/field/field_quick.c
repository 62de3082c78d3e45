/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The quick-look method (doc/field.md, "The quick-look method"): the
 * time-wise semi-analytical (torus) approach of Sneeuw (2000) on the
 * nominal orbit of field_problem.  Every coefficient's potential along
 * the orbit, with the Earth frame frozen (Lambda = 0), is a trigonometric
 * polynomial in the argument of latitude u; its FFT gives the lumped
 * coefficients V_k (field_lumped.h), and the line-of-sight gradient
 * difference of a link follows from V_k alone (radial: -(l+1)/a, along
 * track: i k / a, the satellites' lags as phases e^{-i k lag}).  Earth
 * rotation turns term k of order m into the frequency w = k n - m omega.
 * With frequencies orthogonal over the mission, the normal matrix is
 * block diagonal per order m and parity of l, weighted by T / S(|f|), S
 * the problem's noise PSD.  For m >= 1 the amplitude of C_lm - i S_lm is
 * one complex a_l, so a block is the Hermitian H = sum_f w conj(a) a^T of
 * the complex unknowns (sigma_C = sigma_S); for m = 0 the real part of
 * it.  Rows are only defined up to a unit phase each (it cancels in H),
 * and V_lmk is i^((l+m) mod 2) times a real number: the phase is
 * dropped, and a block whose rows' link factors share one phase is real. */
#include "field_cmplx.h"
#include "field_quick.h"

#include <cblas.h>
#include <complex.h>
#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "field_lumped.h"
#include "field_spd.h"

/* Link factors whose phases differ by less than this (radians) make a
 * real row (the imaginary part dropped is below it relative). */
#define FIELD_QUICK_REAL_TOL 1e-6

struct field_quick_ws {
  int degree;
  field_lumped fl;
  double complex *lagph;   /* e^{-i k lag_s}: [s nk + k + N]               */
  int ngroups, capgroups;  /* terms of one delay, summed                   */
  double gtau[ENGINE_LINKS_MAX_TERMS];
  double complex *gp, *gq; /* [g nk + k + N]: P, Q of the group, delay at
                              k n folded in                                */
  double complex *P, *Q;   /* of the order: [k + N]                        */
  int *krow;               /* a block's rows: term k                       */
  double complex *pr, *qr, *pr2, *qr2; /* Gamma(l) = pr + (l+1) qr (+ the
                              -k term's, m = 0), weight included           */
  double complex *b;       /* design (rows x nl), complex or real          */
  double complex *nmat;
  double *bsig, *work;
  size_t *pbin;            /* psd_map: [m nk + k + N]                      */
  double *pt;
  double mkey[5];          /* the orbit and sampling of the map            */
  int mapped;
  double complex *gdel;    /* [g nk + k + N]: the group's e^{-i k n tau}    */
};

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

field_quick_ws *field_quick_alloc(int degree) {
  if (degree < FIELD_MIN_DEGREE || degree > FIELD_MAX_DEGREE) return NULL;
  field_quick_ws *w = calloc(1, sizeof *w);
  if (!w) return NULL;
  w->degree = degree;
  size_t s = (size_t)degree + 1, nk = 2 * s - 1;
  int status = field_lumped_alloc(&w->fl, degree);
  w->lagph = malloc(FORMATION_MAX_SATS * nk * sizeof *w->lagph);
  w->P = malloc(nk * sizeof *w->P);
  w->Q = malloc(nk * sizeof *w->Q);
  w->krow = malloc(s * sizeof *w->krow);
  w->pr = malloc(4 * s * sizeof *w->pr);
  w->b = malloc(s * s * sizeof *w->b);
  w->nmat = malloc(s * s * sizeof *w->nmat);
  w->bsig = malloc(s * sizeof *w->bsig);
  w->work = malloc(field_spd_work(s) * sizeof *w->work);
  w->pbin = malloc(s * nk * sizeof *w->pbin);
  w->pt = malloc(s * nk * sizeof *w->pt);
  if (!w->pbin || !w->pt) status = GSL_ENOMEM;
  if (status || !w->lagph || !w->P || !w->Q || !w->krow || !w->pr || !w->b ||
      !w->nmat || !w->bsig || !w->work) {
    field_quick_free(w);
    return NULL;
  }
  w->qr = w->pr + s;
  w->pr2 = w->pr + 2 * s;
  w->qr2 = w->pr + 3 * s;
  return w;
}

void field_quick_free(field_quick_ws *w) {
  if (!w) return;
  field_lumped_free(&w->fl);
  free(w->lagph);
  free(w->gp);
  free(w->gq);
  free(w->P);
  free(w->Q);
  free(w->krow);
  free(w->pr);
  free(w->b);
  free(w->nmat);
  free(w->bsig);
  free(w->work);
  free(w->pbin);
  free(w->pt);
  free(w->gdel);
  free(w);
}

/* The unknown (l, m, C = 0 / S = 1) in field_problem's order. */
static size_t unknown_index(int l, int m, int s) {
  return (size_t)l * (size_t)l - 4 + (m == 0 ? 0 : (size_t)(2 * m - 1 + s));
}

/* Where the noise PSD the numerical fit weighs frequency f [Hz] with is
 * read: f folded into [0, 1/(2 dt)] (the sampled series aliases it
 * there), then linear between the problem's bins, bin + t; bin 0 (none)
 * in the DC bin (a bias per arc) and above the last bin. */
static void psd_point(const field_problem *pb, double f, size_t *bin, double *t) {
  double fs = 1.0 / pb->s.step;
  f = fabs(f - fs * floor(f / fs + 0.5));
  double x = f * (double)pb->nsamples * pb->s.step;
  *t = 0.0;
  if (x < 0.5 || x > (double)pb->nbins + 0.5) *bin = 0;
  else if (x <= 1.0) *bin = 1;
  else if (x >= (double)pb->nbins) *bin = pb->nbins;
  else *t = x - (double)(*bin = (size_t)x);
}

/* psd_point of every term k of every order m, at |k n - m omega| / 2 pi:
 * the orbit's and the sampling's alone, so kept while they stay. */
static void psd_map(field_quick_ws *w, const field_problem *pb) {
  double key[5] = {pb->mean_motion, pb->s.omega, pb->s.step, (double)pb->nsamples,
                   (double)pb->nbins};
  if (w->mapped && !memcmp(key, w->mkey, sizeof key)) return;
  int K = w->degree;
  size_t nk = 2 * (size_t)K + 1;
  for (int m = 0; m <= K; m++)
    for (int k = -K; k <= K; k++) {
      size_t i = (size_t)m * nk + (size_t)(k + K);
      double wk = k * pb->mean_motion - m * pb->s.omega;
      psd_point(pb, fabs(wk) / (2.0 * M_PI), &w->pbin[i], &w->pt[i]);
    }
  memcpy(w->mkey, key, sizeof key);
  w->mapped = 1;
}

/* The PSD at term k of order m (psd_map's point i). */
static double psd_of(const field_quick_ws *w, const field_problem *pb, size_t i) {
  size_t k = w->pbin[i];
  double t = w->pt[i];
  if (k == 0) return 0.0;
  if (t == 0.0) return pb->psd[k];
  return (1.0 - t) * pb->psd[k] + t * pb->psd[k + 1];
}

/* The terms grouped by delay, so that an order needs one phase e^{i m
 * omega tau} per group.  Returns 0 or GSL_ENOMEM. */
static int group_terms(field_quick_ws *w, const field_problem *pb, int *group) {
  w->ngroups = 0;
  for (int t = 0; t < pb->nterms; t++) {
    int g = 0;
    while (g < w->ngroups && w->gtau[g] != pb->terms[t].delay) g++;
    if (g == w->ngroups) w->gtau[w->ngroups++] = pb->terms[t].delay;
    group[t] = g;
  }
  if (w->ngroups <= w->capgroups) return GSL_SUCCESS;
  size_t n = (size_t)w->ngroups * (2 * (size_t)w->degree + 1);
  free(w->gp);
  free(w->gq);
  free(w->gdel);
  w->gp = malloc(n * sizeof *w->gp);
  w->gq = malloc(n * sizeof *w->gq);
  w->gdel = malloc(n * sizeof *w->gdel);
  w->capgroups = w->gp && w->gq && w->gdel ? w->ngroups : 0;
  return w->capgroups ? GSL_SUCCESS : GSL_ENOMEM;
}

/* The formation's observable of term k, as Gamma(l) = P + (l + 1) Q
 * times V_k, per delay group: each raw link (at a, from b, b trailing a
 * by delta) gives e.(grad V_b - grad V_a) with the unit vector e = (x_b
 * - x_a)/d in the radial/along-track frames of b and a, each end's phase
 * e^{-i k lag}, and the engine's coefficient and the delay's e^{-i k n
 * tau} of every term (e^{i m omega tau} follows per order). */
static int link_factors(field_quick_ws *w, const field_problem *pb) {
  int N = w->degree, group[ENGINE_LINKS_MAX_TERMS];
  size_t nk = 2 * (size_t)N + 1;
  int status = group_terms(w, pb, group);
  if (status) return status;
  for (int s = 0; s < pb->nsats; s++)
    for (int k = -N; k <= N; k++)
      w->lagph[(size_t)s * nk + (size_t)(k + N)] = cexp(CMPLX(0.0, -k * pb->lag[s]));
  for (int g = 0; g < w->ngroups; g++)
    for (int k = -N; k <= N; k++)
      w->gdel[(size_t)g * nk + (size_t)(k + N)] =
          w->gtau[g] != 0.0 ? cexp(CMPLX(0.0, -k * pb->mean_motion * w->gtau[g])) : 1.0;
  memset(w->gp, 0, (size_t)w->ngroups * nk * sizeof *w->gp);
  memset(w->gq, 0, (size_t)w->ngroups * nk * sizeof *w->gq);
  for (int t = 0; t < pb->nterms; t++) {
    const field_link *L = &pb->links[pb->terms[t].link];
    double la = pb->lag[L->at], lb = pb->lag[L->from], delta = lb - la;
    double d = 2.0 * fabs(sin(0.5 * delta)), sd = sin(delta), cd = 1.0 - cos(delta);
    double c = pb->terms[t].coef / (d * pb->semi_major);
    const double complex *ea = w->lagph + (size_t)L->at * nk;
    const double complex *eb = w->lagph + (size_t)L->from * nk;
    double complex *gp = w->gp + (size_t)group[t] * nk, *gq = w->gq + (size_t)group[t] * nk;
    const double complex *del = w->gdel + (size_t)group[t] * nk;
    for (int k = -N; k <= N; k++) {
      size_t i = (size_t)(k + N);
      double complex h = c * del[i];
      gp[i] += h * CMPLX(0.0, -k * sd) * (eb[i] - ea[i]);
      gq[i] += h * (-cd) * (eb[i] + ea[i]);
    }
  }
  return GSL_SUCCESS;
}

/* P and Q of order m at every k.  The products written out in reals:
 * the same operations as the complex ones (no contraction into FMAs at
 * -O2 on x86-64), without C99's NaN checks, so that the loop
 * vectorises. */
static void order_factors(field_quick_ws *w, const field_problem *pb, int m) {
  size_t nk2 = 2 * (2 * (size_t)w->degree + 1);
  double *restrict P = (double *)(void *)w->P, *restrict Q = (double *)(void *)w->Q;
  for (size_t i = 0; i < nk2; i++) P[i] = Q[i] = 0.0;
  for (int g = 0; g < w->ngroups; g++) {
    double tau = w->gtau[g];
    double complex ph = tau != 0.0 ? cexp(CMPLX(0.0, m * pb->s.omega * tau)) : 1.0;
    double a = creal(ph), b = cimag(ph);
    const double *restrict gp = (const double *)(const void *)(w->gp + (size_t)g * nk2 / 2);
    const double *restrict gq = (const double *)(const void *)(w->gq + (size_t)g * nk2 / 2);
    for (size_t i = 0; i < nk2; i += 2) {
      P[i] += a * gp[i] - b * gp[i + 1];
      P[i + 1] += a * gp[i + 1] + b * gp[i];
      Q[i] += a * gq[i] - b * gq[i + 1];
      Q[i + 1] += a * gq[i + 1] + b * gq[i];
    }
  }
}

/* One block: order m, degrees l = l0, l0 + 2, ..., N, rows the
 * frequencies of the parity with a positive PSD. */
typedef struct {
  int m, l0, nl;
  size_t rows;
  int real;  /* every row's P and Q share one phase: a real design */
} quick_block;

static double norm2(double complex x) { return creal(x) * creal(x) + cimag(x) * cimag(x); }

static int cophased(double complex P, double complex Q) {
  double x = creal(P) * cimag(Q) - cimag(P) * creal(Q);
  return x * x <= FIELD_QUICK_REAL_TOL * FIELD_QUICK_REAL_TOL * norm2(P) * norm2(Q);
}

/* The block's rows: sqrt(T / S(|f|)) times the link factors of term k at
 * |w| (conjugated for w < 0); m = 0 pairs k with -k (one real cosine
 * series), whose factors carry (-1)^l from V_l0,-k's phase. */
static void block_rows(field_quick_ws *w, const field_problem *pb, quick_block *qb) {
  double T = (double)pb->narcs * (double)pb->nsamples * pb->s.step;
  double n = pb->mean_motion, om = pb->s.omega;
  int K = w->degree, m = qb->m, kmin = m == 0 ? 1 : -K;
  double par = qb->l0 % 2 ? -1.0 : 1.0;
  qb->rows = 0;
  qb->real = m > 0;
  for (int k = kmin; k <= K; k++) {
    if (((k - qb->l0) % 2 + 2) % 2) continue;
    double wk = k * n - m * om;
    double S = psd_of(w, pb, (size_t)m * (2 * (size_t)K + 1) + (size_t)(k + K));
    if (!(S > 0.0)) continue;
    double s = sqrt(T / S);
    double complex P = w->P[k + K], Q = w->Q[k + K];
    size_t r = qb->rows++;
    w->krow[r] = k;
    w->pr[r] = s * (wk < 0 ? conj(P) : P);
    w->qr[r] = s * (wk < 0 ? conj(Q) : Q);
    if (m == 0) {
      w->pr2[r] = par * s * conj(w->P[K - k]);
      w->qr2[r] = par * s * conj(w->Q[K - k]);
    } else if (!cophased(P, Q)) {
      qb->real = 0;
    }
  }
}

/* The rows of column l (degree l0 + 2 i), |k| <= l: [*lo, *hi), widening
 * with l (rows ascend in k). */
static void column_rows(const field_quick_ws *w, const quick_block *qb, int l, size_t *lo,
                        size_t *hi) {
  while (*lo > 0 && w->krow[*lo - 1] >= -l) (*lo)--;
  while (*hi < qb->rows && w->krow[*hi] <= l) (*hi)++;
}

/* The first row of the block's first column, where column_rows starts. */
static void first_rows(const field_quick_ws *w, const quick_block *qb, size_t *lo,
                       size_t *hi) {
  size_t r = 0;
  while (r < qb->rows && w->krow[r] < -qb->l0) r++;
  *lo = *hi = r;
}

/* The design of a real block: each row rotated onto its factors' phase
 * (p, q real, over pr2's and qr2's storage); zero where |k| > l. */
static void design_real(field_quick_ws *w, const quick_block *qb) {
  double *restrict br = (double *)(void *)w->b, *restrict p = (double *)(void *)w->pr2;
  double *restrict q = (double *)(void *)w->qr2;
  for (size_t r = 0; r < qb->rows; r++) {
    double complex P = w->pr[r], Q = w->qr[r], ref = norm2(P) >= norm2(Q) ? P : Q;
    double complex e = norm2(ref) > 0.0 ? conj(ref) / sqrt(norm2(ref)) : 1.0;
    p[r] = creal(P * e);
    q[r] = creal(Q * e);
  }
  size_t lo, hi;
  first_rows(w, qb, &lo, &hi);
  for (int i = 0; i < qb->nl; i++) {
    int l = qb->l0 + 2 * i;
    const double *v = field_lumped_v(&w->fl, l, qb->m) + l / 2;
    double *restrict col = br + (size_t)i * qb->rows;
    column_rows(w, qb, l, &lo, &hi);
    for (size_t r = 0; r < lo; r++) col[r] = 0.0;
    /* rows of consecutive k (no PSD zero between) read v contiguously */
    if (hi > lo && w->krow[hi - 1] - w->krow[lo] == 2 * (int)(hi - lo - 1)) {
      const double *restrict vr = v + (w->krow[lo] + l % 2) / 2 - (ptrdiff_t)lo;
      for (size_t r = lo; r < hi; r++) col[r] = (p[r] + (l + 1) * q[r]) * vr[r];
    } else {
      for (size_t r = lo; r < hi; r++)
        col[r] = (p[r] + (l + 1) * q[r]) * v[(w->krow[r] + l % 2) / 2];
    }
    for (size_t r = hi; r < qb->rows; r++) col[r] = 0.0;
  }
}

/* The complex design: Gamma(l) v_lk, and for m = 0 the -k term's too. */
static void design_complex(field_quick_ws *w, const quick_block *qb) {
  size_t lo, hi;
  first_rows(w, qb, &lo, &hi);
  for (int i = 0; i < qb->nl; i++) {
    int l = qb->l0 + 2 * i;
    const double *v = field_lumped_v(&w->fl, l, qb->m);
    double complex *col = w->b + (size_t)i * qb->rows;
    column_rows(w, qb, l, &lo, &hi);
    for (size_t r = 0; r < lo; r++) col[r] = 0.0;
    for (size_t r = lo; r < hi; r++) {
      int k = w->krow[r];
      double complex x = (w->pr[r] + (l + 1) * w->qr[r]) * v[(k + l) / 2];
      if (qb->m == 0) x += (w->pr2[r] + (l + 1) * w->qr2[r]) * v[(l - k) / 2];
      col[r] = x;
    }
    for (size_t r = hi; r < qb->rows; r++) col[r] = 0.0;
  }
}

/* The block's normals: m = 0, Re(B^H B) from the real view of B's
 * storage (dsyrk); a real block, B^T B (dsyrk); else the Hermitian B^H B
 * (zherk).  Returns the solver's kind. */
static int block_normals(field_quick_ws *w, const quick_block *qb) {
  int n = qb->nl, rows = (int)qb->rows;
  double *nm = (double *)(void *)w->nmat;
  if (qb->real) {
    design_real(w, qb);
    cblas_dsyrk(CblasColMajor, CblasUpper, CblasTrans, n, rows, 1.0,
                (const double *)(const void *)w->b, rows, 0.0, nm, n);
    return FIELD_SPD_REAL;
  }
  design_complex(w, qb);
  if (qb->m == 0) {
    cblas_dsyrk(CblasColMajor, CblasUpper, CblasTrans, n, 2 * rows, 1.0,
                (const double *)(const void *)w->b, 2 * rows, 0.0, nm, n);
    return FIELD_SPD_REAL;
  }
  cblas_zherk(CblasColMajor, CblasUpper, CblasConjTrans, n, rows, 1.0, w->b, rows, 0.0,
              w->nmat, n);
  return FIELD_SPD_COMPLEX;
}

/* The block solved, sigma scattered to the problem's order (sigma_C =
 * sigma_S for m >= 1). */
static int block_solve(field_quick_ws *w, const quick_block *qb, int kind,
                       field_result *r) {
  double cond = HUGE_VAL;
  int status = qb->rows ? field_spd_solve(kind, (size_t)qb->nl, (double *)(void *)w->nmat,
                                          NULL, w->bsig, &cond, r->condition, w->work)
                        : GSL_ESING;
  if (!(cond <= r->condition)) r->condition = cond;
  for (int i = 0; i < qb->nl && !status; i++) {
    int l = qb->l0 + 2 * i;
    r->sigma[unknown_index(l, qb->m, 0)] = w->bsig[i];
    if (qb->m > 0) r->sigma[unknown_index(l, qb->m, 1)] = w->bsig[i];
  }
  return status;
}

/* Every block (order m, parity of l) built and solved. */
static int solve_blocks(field_quick_ws *w, const field_problem *pb, field_result *r) {
  int N = w->degree, status = GSL_SUCCESS;
  for (int m = 0; m <= N && !status; m++) {
    double t = now();
    order_factors(w, pb, m);
    for (int p = 0; p < 2 && !status; p++) {
      int lmin = m < 2 ? 2 : m, l0 = lmin + ((lmin - p) % 2 + 2) % 2;
      if (l0 > N) continue;
      quick_block qb = {m, l0, (N - l0) / 2 + 1, 0, 0};
      block_rows(w, pb, &qb);
      int kind = qb.rows ? block_normals(w, &qb) : FIELD_SPD_REAL;
      double t1 = now();
      r->timing.accumulation += t1 - t;
      status = block_solve(w, &qb, kind, r);
      t = now();
      r->timing.solution += t - t1;
    }
  }
  return status;
}

int field_quick_run_ws(field_quick_ws *w, const field_problem *pb, const double *love,
                       double threshold, field_result *r) {
  memset(r, 0, sizeof *r);
  if (pb->s.degree != w->degree) return GSL_EBADLEN;
  r->sigma = malloc(pb->nunknowns * sizeof *r->sigma);
  if (!r->sigma) return GSL_ENOMEM;
  double t = now();
  field_lumped_build(&w->fl, pb);
  r->timing.partials = now() - t;
  psd_map(w, pb);
  int status = link_factors(w, pb);
  if (!status) status = solve_blocks(w, pb, r);
  if (!status) status = field_summarise(pb, love, threshold, r);
  return status;
}

int field_quick_run(const field_problem *pb, const double *love, double threshold,
                    field_result *r) {
  field_quick_ws *w = field_quick_alloc(pb->s.degree);
  if (!w) {
    memset(r, 0, sizeof *r);
    return GSL_ENOMEM;
  }
  int status = field_quick_run_ws(w, pb, love, threshold, r);
  field_quick_free(w);
  return status;
}
