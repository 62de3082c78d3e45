/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* One arc's normal equations: partials of every link in the time domain,
 * real FFTs (FFTW3), the engine's combination with its delays in the
 * Fourier domain, whitening, and A^T W A by dsyrk (CBLAS). */
#include "field/field.h"

#include <cblas.h>
#include <complex.h>
#include <fftw3.h>
#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "sphharm/sphharm.h"
#include "../model/parallel.h"

#include "field_cmplx.h"

#define FIELD_TIME_BLOCK 32 /* samples computed before their columns are written */

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Column j (unknown j, or the observation at j = nunknowns) holds the
 * arc's time series, padded to ld = 2 (n/2 + 1) for FFTW's in-place
 * real transform. */
typedef struct {
  const field_problem *pb;
  size_t ld, ncols;
} arc_work;

static void work_init(arc_work *aw, const field_problem *pb, int with_obs) {
  aw->pb = pb;
  aw->ld = 2 * (pb->nsamples / 2 + 1);
  aw->ncols = pb->nunknowns + (with_obs ? 1 : 0);
}

/* One thread's share of an arc: FIELD_CHUNK samples, computed
 * FIELD_TIME_BLOCK at a time so that each column is written in runs. */
#define FIELD_CHUNK 512
typedef struct {
  sphharm_ws w;
  double *ga, *gsa, *gb, *gsb; /* gradients at the two ends          */
  double *blk;                 /* FIELD_TIME_BLOCK x ncols            */
} chunk_work;

static int chunk_init(chunk_work *cw, const arc_work *aw) {
  size_t nc = 3 * sphharm_count(aw->pb->s.degree);
  int status = sphharm_alloc(&cw->w, aw->pb->s.degree);
  cw->ga = malloc(4 * nc * sizeof(double));
  cw->blk = malloc(FIELD_TIME_BLOCK * aw->ncols * sizeof(double));
  if (!status && (!cw->ga || !cw->blk)) status = GSL_ENOMEM;
  if (status) return status;
  cw->gsa = cw->ga + nc;
  cw->gb = cw->gsa + nc;
  cw->gsb = cw->gb + nc;
  return GSL_SUCCESS;
}

static void chunk_free(chunk_work *cw) {
  sphharm_free(&cw->w);
  free(cw->ga);
  free(cw->blk);
}

/* The link's line-of-sight acceleration difference per unknown at t, and
 * the observation the truth gives, into row out (ncols values). */
static int sample(const arc_work *aw, chunk_work *cw, const field_link *L,
                  double t, const double *truth, double *out) {
  const field_problem *pb = aw->pb;
  double xa[3], xb[3], e[3];
  field_position(pb, L->at, t, xa);
  field_position(pb, L->from, t, xb);
  double d = sqrt((xb[0] - xa[0]) * (xb[0] - xa[0]) +
                  (xb[1] - xa[1]) * (xb[1] - xa[1]) +
                  (xb[2] - xa[2]) * (xb[2] - xa[2]));
  for (int k = 0; k < 3; k++) e[k] = (xb[k] - xa[k]) / d;
  int status = sphharm_gradient(&cw->w, pb->s.gm, pb->s.radius, xa, 2, cw->ga, cw->gsa);
  if (!status)
    status = sphharm_gradient(&cw->w, pb->s.gm, pb->s.radius, xb, 2, cw->gb, cw->gsb);
  if (status) return status;
  double obs = 0.0;
  for (size_t j = 0; j < pb->nunknowns; j++) {
    size_t i = 3 * sphharm_index(pb->pl[j], pb->pm[j]);
    const double *a = (pb->ps[j] ? cw->gsa : cw->ga) + i;
    const double *b = (pb->ps[j] ? cw->gsb : cw->gb) + i;
    out[j] = e[0] * (b[0] - a[0]) + e[1] * (b[1] - a[1]) + e[2] * (b[2] - a[2]);
    if (truth) obs += out[j] * truth[j];
  }
  if (aw->ncols > pb->nunknowns) out[pb->nunknowns] = obs;
  return GSL_SUCCESS;
}

typedef struct {
  const arc_work *aw;
  const field_link *L;
  double t0;
  const double *truth;
  double *buf;
  int *status;                 /* per chunk                           */
} fill_ctx;

/* Chunks write disjoint rows of buf: no two threads share a cache line
 * but at the chunk edges, where each writes its own doubles. */
static void fill_chunk(size_t c, void *vctx) {
  const fill_ctx *fc = vctx;
  const arc_work *aw = fc->aw;
  size_t n = aw->pb->nsamples, end = (c + 1) * FIELD_CHUNK;
  chunk_work cw;
  int status = chunk_init(&cw, aw);
  for (size_t k0 = c * FIELD_CHUNK; k0 < n && k0 < end && !status;
       k0 += FIELD_TIME_BLOCK) {
    size_t nb = n - k0 < FIELD_TIME_BLOCK ? n - k0 : FIELD_TIME_BLOCK;
    for (size_t b = 0; b < nb && !status; b++)
      status = sample(aw, &cw, fc->L, fc->t0 + (double)(k0 + b) * aw->pb->s.step,
                      fc->truth, cw.blk + b * aw->ncols);
    for (size_t j = 0; j < aw->ncols && !status; j++)
      for (size_t b = 0; b < nb; b++)
        fc->buf[j * aw->ld + k0 + b] = cw.blk[b * aw->ncols + j];
  }
  chunk_free(&cw);
  fc->status[c] = status;
}

/* Fills buf with link L's series over the arc, the chunks shared among
 * the cores. */
static int fill_link(const arc_work *aw, const field_link *L, int arc,
                     const double *truth, double *buf) {
  size_t nchunks = (aw->pb->nsamples + FIELD_CHUNK - 1) / FIELD_CHUNK;
  int *status = calloc(nchunks, sizeof *status);
  if (!status) return GSL_ENOMEM;
  fill_ctx fc = {aw, L, arc * aw->pb->s.arc, truth, buf, status};
  parallel_for(nchunks, 0, fill_chunk, &fc, NULL, NULL);
  int st = GSL_SUCCESS;
  for (size_t c = 0; c < nchunks && !st; c++) st = status[c];
  free(status);
  return st;
}

/* sum over the link's terms of coef e^{-i w delay} at bin k. */
static double complex link_transfer(const field_problem *pb, int link,
                                    size_t k) {
  double w = 2.0 * M_PI * (double)k / ((double)pb->nsamples * pb->s.step);
  double complex h = 0.0;
  for (int i = 0; i < pb->nterms; i++)
    if (pb->terms[i].link == link)
      h += pb->terms[i].coef * cexp(CMPLX(0.0, -w * pb->terms[i].delay));
  return h;
}

/* comb = H buf (first link, comb == buf) or comb += H buf. */
static int combine(const arc_work *aw, int link, const double *buf,
                   double *comb, int first) {
  size_t nk = aw->ld / 2;
  double complex *h = malloc(nk * sizeof *h);
  if (!h) return GSL_ENOMEM;
  for (size_t k = 0; k < nk; k++) h[k] = link_transfer(aw->pb, link, k);
  for (size_t j = 0; j < aw->ncols; j++) {
    const double *x = buf + j * aw->ld;
    double *y = comb + j * aw->ld;
    for (size_t k = 0; k < nk; k++) {
      double complex v = h[k] * CMPLX(x[2 * k], x[2 * k + 1]);
      y[2 * k] = (first ? 0.0 : y[2 * k]) + creal(v);
      y[2 * k + 1] = (first ? 0.0 : y[2 * k + 1]) + cimag(v);
    }
  }
  free(h);
  return GSL_SUCCESS;
}

static int transform(double *buf, size_t ld, size_t ncols, size_t n) {
  int nn = (int)n, dist = (int)ld;
  fftw_plan plan = fftw_plan_many_dft_r2c(1, &nn, (int)ncols, buf, NULL, 1,
                                          dist, (fftw_complex *)(void *)buf,
                                          NULL, 1, dist / 2, FFTW_ESTIMATE);
  if (!plan) return GSL_ENOMEM;
  fftw_execute(plan);
  fftw_destroy_plan(plan);
  return GSL_SUCCESS;
}

/* The observable's noise, already the formation's, enters the
 * observation column after the combination. */
static int add_noise(const arc_work *aw, const double *noise, double *comb) {
  double *col = comb + aw->pb->nunknowns * aw->ld;
  double *tmp = fftw_malloc(aw->ld * sizeof *tmp);
  if (!tmp) return GSL_ENOMEM;
  memcpy(tmp, noise, aw->pb->nsamples * sizeof *tmp);
  int status = transform(tmp, aw->ld, 1, aw->pb->nsamples);
  for (size_t i = 0; i < aw->ld && !status; i++) col[i] += tmp[i];
  fftw_free(tmp);
  return status;
}

/* Rows 2k, 2k+1 (real, imaginary part of bin k) times sqrt(4 dt / (n
 * S_k)) for k = 1..nbins; the DC and Nyquist rows are zeroed. */
static void whiten(const arc_work *aw, double *comb) {
  const field_problem *pb = aw->pb;
  double c = 4.0 * pb->s.step / (double)pb->nsamples;
  for (size_t j = 0; j < aw->ncols; j++) {
    double *col = comb + j * aw->ld;
    for (size_t r = 0; r < aw->ld; r++) {
      size_t k = r / 2;
      col[r] *= (k >= 1 && k <= pb->nbins) ? sqrt(c / pb->psd[k]) : 0.0;
    }
  }
}

static int build_design(const arc_work *aw, int arc, const double *truth,
                        double *comb, double *buf, field_timing *tm) {
  const field_problem *pb = aw->pb;
  for (int li = 0; li < pb->nlinks; li++) {
    double *dst = li == 0 ? comb : buf;
    double t = now();
    int status = fill_link(aw, &pb->links[li], arc, truth, dst);
    tm->partials += now() - t;
    t = now();
    if (!status) status = transform(dst, aw->ld, aw->ncols, pb->nsamples);
    if (!status) status = combine(aw, li, dst, comb, li == 0);
    tm->ffts += now() - t;
    if (status) return status;
  }
  return GSL_SUCCESS;
}

int field_arc_accumulate(const field_problem *pb, int arc, double *nmat,
                         double *rhs, const double *truth,
                         const double *noise, field_timing *tm) {
  arc_work aw;
  int with_obs = truth || noise, status = GSL_SUCCESS;
  work_init(&aw, pb, with_obs);
  size_t size = aw.ld * aw.ncols * sizeof(double);
  double *comb = fftw_malloc(size);
  double *buf = comb && pb->nlinks > 1 ? fftw_malloc(size) : NULL;
  if (!comb || (pb->nlinks > 1 && !buf)) status = GSL_ENOMEM;
  if (!status) status = build_design(&aw, arc, truth, comb, buf, tm);
  double t = now();
  if (!status && noise) status = add_noise(&aw, noise, comb);
  if (!status) whiten(&aw, comb);
  tm->ffts += now() - t;
  if (!status) {
    t = now();
    int u = (int)pb->nunknowns, ld = (int)aw.ld;
    cblas_dsyrk(CblasColMajor, CblasUpper, CblasTrans, u, ld, 1.0, comb, ld,
                1.0, nmat, u);
    if (with_obs)
      cblas_dgemv(CblasColMajor, CblasTrans, ld, u, 1.0, comb, ld,
                  comb + (size_t)u * aw.ld, 1, 1.0, rhs, 1);
    tm->accumulation += now() - t;
  }
  fftw_free(comb);
  fftw_free(buf);
  return status;
}
