/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The quick-look method (doc/field.md, "The quick-look method"): the
 * time-wise semi-analytical (torus) approach of Sneeuw (2000) on the
 * nominal orbit of field_problem.  Every coefficient's potential along
 * the orbit, with the Earth frame frozen (Lambda = 0), is a trigonometric
 * polynomial in the argument of latitude u; its FFT gives the lumped
 * coefficients V_k, and the line-of-sight gradient difference of a link
 * follows from V_k alone (radial: -(l+1)/a, along track: i k / a, the
 * satellites' lags as phases e^{-i k lag}).  Earth rotation turns term k
 * of order m into the frequency w = k n - m omega.  With frequencies
 * orthogonal over the mission, the normal matrix is block diagonal per
 * order m and parity of l, weighted by T / S(|f|), S the problem's noise
 * PSD.  For m >= 1 the amplitude of C_lm - i S_lm is one complex a_l, so
 * a block is the Hermitian H = sum_f w conj(a) a^T of the complex
 * unknowns (field_hermitian_solve; sigma_C = sigma_S); for m = 0 the
 * real part of it (field_solve). */
#include "field_cmplx.h"
#include "field/field.h"

#include <cblas.h>
#include <complex.h>
#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "field_lumped.h"
#include "field_quick_solve.h"

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* The unknown (l, m, C = 0 / S = 1) in field_problem's order. */
static size_t unknown_index(int l, int m, int s) {
  return (size_t)l * (size_t)l - 4 + (m == 0 ? 0 : (size_t)(2 * m - 1 + s));
}

/* The noise PSD the numerical fit weighs frequency f [Hz] with: f
 * folded into [0, 1/(2 dt)] (the sampled series aliases it there), then
 * linear between the problem's bins; 0 in the DC bin (a bias per arc)
 * and above the last bin. */
static double psd_at(const field_problem *pb, double f) {
  double fs = 1.0 / pb->s.step;
  f = fabs(f - fs * floor(f / fs + 0.5));
  double x = f * (double)pb->nsamples * pb->s.step;
  if (x < 0.5 || x > (double)pb->nbins + 0.5) return 0.0;
  if (x <= 1.0) return pb->psd[1];
  if (x >= (double)pb->nbins) return pb->psd[pb->nbins];
  size_t k = (size_t)x;
  double t = x - (double)k;
  return (1.0 - t) * pb->psd[k] + t * pb->psd[k + 1];
}

/* The formation's observable of term k at angular frequency w, as
 * Gamma(l) = P + (l + 1) Q times V_k: each raw link (at a, from b, b
 * trailing a by delta) gives e.(grad V_b - grad V_a) with the unit
 * vector e = (x_b - x_a)/d in the radial/along-track frames of b and a,
 * each end's phase e^{-i k lag}, and the engine's coefficient and delay
 * e^{-i w tau} of every term. */
static void link_factors(const field_problem *pb, const double complex *lagph, int k,
                         double w, double complex *P, double complex *Q) {
  size_t nk = 2 * (size_t)pb->s.degree + 1, ik = (size_t)(k + pb->s.degree);
  *P = *Q = 0.0;
  for (int t = 0; t < pb->nterms; t++) {
    const field_link *L = &pb->links[pb->terms[t].link];
    double la = pb->lag[L->at], lb = pb->lag[L->from], delta = lb - la;
    double d = 2.0 * fabs(sin(0.5 * delta));
    double complex ea = lagph[(size_t)L->at * nk + ik], eb = lagph[(size_t)L->from * nk + ik];
    double tau = pb->terms[t].delay;
    double complex h = pb->terms[t].coef * (tau != 0.0 ? cexp(CMPLX(0.0, -w * tau)) : 1.0);
    *P += h * CMPLX(0.0, -k * sin(delta)) * (eb - ea) / d;
    *Q += h * (-(1.0 - cos(delta))) * (eb + ea) / d;
  }
  *P /= pb->semi_major;
  *Q /= pb->semi_major;
}

/* One block: order m, degrees l = l0, l0 + 2, ..., N.  Row f of b (ld
 * rows, column-major, complex) is sqrt(T / S(|f|)) times the amplitude at
 * |w| of each degree's C_lm - i S_lm: Re[a e^{i w t}], conjugated for
 * w < 0. */
typedef struct {
  int m, l0, nl;
  double complex *b;
  size_t ld;
  const double complex *lagph; /* e^{-i k lag_s}: [s (2N + 1) + k + N] */
} quick_block;

/* Row row of the block: term k (signed) at angular frequency w. */
static void amplitudes(const field_problem *pb, const field_lumped *fl,
                       const quick_block *qb, int k, double w, double s,
                       int add, size_t row) {
  double complex P, Q;
  link_factors(pb, qb->lagph, k, w, &P, &Q);
  P *= s / fl->M2;
  Q *= s / fl->M2;
  const double complex *v = field_lumped_at(fl, qb->l0, k);
  double complex *dst = qb->b + row;
  for (int i = 0; i < qb->nl; i++, v += 2 * fl->M2, dst += qb->ld) {
    int l = qb->l0 + 2 * i;
    double gr = creal(P) + (l + 1) * creal(Q), gi = cimag(P) + (l + 1) * cimag(Q);
    double ar = gr * creal(*v) - gi * cimag(*v), ai = gr * cimag(*v) + gi * creal(*v);
    if (w < 0) ai = -ai;
    *dst = add ? CMPLX(creal(*dst) + ar, cimag(*dst) + ai) : CMPLX(ar, ai);
  }
}

/* The block's rows: every frequency of its parity, m = 0 pairing k with
 * -k (one real cosine series).  Returns the number of rows. */
static size_t block_design(const field_problem *pb, const field_lumped *fl,
                           quick_block *qb) {
  double T = (double)pb->narcs * (double)pb->nsamples * pb->s.step;
  double n = pb->mean_motion, om = pb->s.omega;
  int K = pb->s.degree, kmin = qb->m == 0 ? 1 : -K;
  size_t row = 0;
  for (int k = kmin; k <= K; k++) {
    if (((k - qb->l0) % 2 + 2) % 2) continue;
    double w = k * n - qb->m * om, S = psd_at(pb, fabs(w) / (2.0 * M_PI));
    if (!(S > 0.0)) continue;
    double s = sqrt(T / S);
    amplitudes(pb, fl, qb, k, w, s, 0, row);
    if (qb->m == 0) amplitudes(pb, fl, qb, -k, -w, s, 1, row);
    row++;
  }
  return row;
}

typedef struct {
  double complex *b, *nmat, *lagph;
  double *br, *bsig;
  size_t ld;
} quick_work;

static int work_alloc(quick_work *qw, const field_problem *pb) {
  int N = pb->s.degree;
  size_t s = (size_t)N + 1, nk = 2 * (size_t)N + 1;
  qw->lagph = malloc((size_t)pb->nsats * nk * sizeof *qw->lagph);
  for (int sat = 0; qw->lagph && sat < pb->nsats; sat++)
    for (int k = -N; k <= N; k++)
      qw->lagph[(size_t)sat * nk + (size_t)(k + N)] = cexp(CMPLX(0.0, -k * pb->lag[sat]));
  qw->ld = 2 * (size_t)N + 1;
  qw->b = malloc(qw->ld * s * sizeof *qw->b);
  qw->nmat = malloc(s * s * sizeof *qw->nmat);
  qw->br = malloc(qw->ld * s * sizeof *qw->br);
  qw->bsig = malloc(s * sizeof *qw->bsig);
  return qw->b && qw->nmat && qw->br && qw->bsig && qw->lagph ? GSL_SUCCESS : GSL_ENOMEM;
}

static void work_free(quick_work *qw) {
  free(qw->b);
  free(qw->nmat);
  free(qw->br);
  free(qw->bsig);
  free(qw->lagph);
}

/* Rows whose amplitudes share one phase per frequency (Gamma_k(l) =
 * P + (l+1) Q with Im(conj(P) Q) = 0, V_lmk real or imaginary for the
 * whole block: every pair or symmetric chain) make H real.  Projects
 * each row onto the phase of its largest entry into the real matrix br
 * (rows x nl, leading dimension ld) and returns 1 when no entry leaves
 * more than FIELD_QUICK_REAL_TOL of the block's largest magnitude
 * imaginary. */
#define FIELD_QUICK_REAL_TOL 1e-6
static double norm2(double complex x) { return creal(x) * creal(x) + cimag(x) * cimag(x); }

static int project_real(const quick_block *qb, size_t rows, double *br) {
  double amax = 0.0, imax = 0.0;
  for (size_t r = 0; r < rows; r++) {
    const double complex *row = qb->b + r;
    double complex ref = 0.0;
    for (int i = 0; i < qb->nl; i++)
      if (norm2(row[(size_t)i * qb->ld]) > norm2(ref)) ref = row[(size_t)i * qb->ld];
    double complex ph = norm2(ref) > 0.0 ? conj(ref) / sqrt(norm2(ref)) : 1.0;
    for (int i = 0; i < qb->nl; i++) {
      double complex x = row[(size_t)i * qb->ld] * ph;
      br[r + (size_t)i * qb->ld] = creal(x);
      double a2 = norm2(x), i2 = cimag(x) * cimag(x);
      if (a2 > amax) amax = a2;
      if (i2 > imax) imax = i2;
    }
  }
  return imax <= FIELD_QUICK_REAL_TOL * FIELD_QUICK_REAL_TOL * amax;
}

/* The block's normals, solved: m = 0, Re(B^H B) from the real view of
 * B's storage (dsyrk); a real block, its projection (dsyrk); else the
 * Hermitian B^H B (zherk).  sigma scattered to the problem's order
 * (sigma_C = sigma_S for m >= 1). */
static int block_solve(const quick_block *qb, size_t rows, quick_work *qw,
                       double *sigma, field_result *r) {
  size_t nl = (size_t)qb->nl;
  double cond = HUGE_VAL, *nm = (double *)(void *)qw->nmat;
  int status = GSL_ESING, n = qb->nl;
  if (rows && qb->m == 0) {
    cblas_dsyrk(CblasColMajor, CblasUpper, CblasTrans, n, (int)(2 * rows), 1.0,
                (const double *)(const void *)qb->b, (int)(2 * qb->ld), 0.0, nm, n);
    status = field_solve(nl, nm, NULL, qw->bsig, &cond);
  } else if (rows && project_real(qb, rows, qw->br)) {
    cblas_dsyrk(CblasColMajor, CblasUpper, CblasTrans, n, (int)rows, 1.0, qw->br,
                (int)qb->ld, 0.0, nm, n);
    status = field_solve(nl, nm, NULL, qw->bsig, &cond);
  } else if (rows) {
    cblas_zherk(CblasColMajor, CblasUpper, CblasConjTrans, n, (int)rows, 1.0, qb->b,
                (int)qb->ld, 0.0, qw->nmat, n);
    status = field_hermitian_solve(nl, qw->nmat, qw->bsig, &cond);
  }
  if (!(cond <= r->condition)) r->condition = cond;
  for (int i = 0; i < qb->nl && !status; i++) {
    int l = qb->l0 + 2 * i;
    sigma[unknown_index(l, qb->m, 0)] = qw->bsig[i];
    if (qb->m > 0) sigma[unknown_index(l, qb->m, 1)] = qw->bsig[i];
  }
  return status;
}

/* Every block (order m, parity of l) built and solved. */
static int solve_blocks(const field_problem *pb, field_lumped *fl,
                        quick_work *qw, field_result *r) {
  int N = pb->s.degree, status = GSL_SUCCESS;
  for (int m = 0; m <= N && !status; m++) {
    double t0 = now();
    status = field_lumped_order(fl, m);
    r->timing.ffts += now() - t0;
    for (int p = 0; p < 2 && !status; p++) {
      int lmin = m < 2 ? 2 : m, l0 = lmin + ((lmin - p) % 2 + 2) % 2;
      if (l0 > N) continue;
      quick_block qb = {m, l0, (N - l0) / 2 + 1, qw->b, qw->ld, qw->lagph};
      double t = now();
      size_t rows = block_design(pb, fl, &qb);
      r->timing.accumulation += now() - t;
      t = now();
      status = block_solve(&qb, rows, qw, r->sigma, r);
      r->timing.solution += now() - t;
    }
  }
  return status;
}

int field_quick_run(const field_problem *pb, const double *love, double threshold,
                    field_result *r) {
  memset(r, 0, sizeof *r);
  r->sigma = malloc(pb->nunknowns * sizeof *r->sigma);
  if (!r->sigma) return GSL_ENOMEM;
  field_lumped fl;
  quick_work qw = {0};
  double t = now();
  int status = field_lumped_init(&fl, pb);
  r->timing.partials = now() - t;
  if (!status) status = work_alloc(&qw, pb);
  if (!status) status = solve_blocks(pb, &fl, &qw, r);
  if (!status) status = field_summarise(pb, love, threshold, r);
  work_free(&qw);
  field_lumped_free(&fl);
  return status;
}
