/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The field results of the interactive view (field.h): the quick-look
 * method per formation on a worker thread, the curves the panel draws,
 * Kaula's rule and the pinned baseline. */
#include "config.h"

#include "field.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include <cblas.h>
#include <gsl/gsl_errno.h>

#include "field/field_quick.h"
#include "model/cpu_clock.h"
#include "cache.h"
#include "field_memo.h"
#include "state.h"
#include "sim3d/sim3d.h"

/* The mission the panel assumes: the --field defaults' arcs and sampling
 * over a month (the quick-look method's agreement set, doc/field.md),
 * the formation's own coloured noise. */
#define TUI_FIELD_ARC 86400.0
#define TUI_FIELD_STEP 30.0    /* Nyquist 17 mHz: above degree 60's 11 mHz */
#define TUI_FIELD_DAYS 30.0
#define TUI_FIELD_THRESHOLD 0.01 /* the resolution: cumulative EWH of 1 cm */
#define KAULA 1e-5             /* Kaula's rule: rms_l = 1e-5 / l^2       */

static const struct {
  const char *name, *axis, *unit;
} quantities[TUI_FQ_COUNT] = {
    {"degree rms of the coefficients", "rms_l", "1"},
    {"cumulative rms of the coefficients", "rms_2..l", "1"},
    {"geoid error per degree", "N_l", "m"},
    {"cumulative geoid error", "N_2..l", "m"},
    {"EWH error per degree", "EWH_l", "m"},
    {"cumulative EWH error", "EWH_2..l", "m"},
};

static int quantity_ok(int q) { return q >= 0 && q < TUI_FQ_COUNT; }
const char *tui_field_quantity_name(int q) { return quantity_ok(q) ? quantities[q].name : ""; }
const char *tui_field_quantity_axis(int q) { return quantity_ok(q) ? quantities[q].axis : ""; }
const char *tui_field_quantity_unit(int q) { return quantity_ok(q) ? quantities[q].unit : ""; }

static void curves_clear(tui_field_curves *c, unsigned long gen, int status) {
  c->gen = gen;
  c->status = status;
  c->resolution_km = (double)NAN;
  c->cpu_ms = 0.0;
  for (int q = 0; q < TUI_FQ_COUNT; q++)
    for (int i = 0; i < TUI_FIELD_NL; i++) c->v[q][i] = (double)NAN;
}

/* field_summarise's spectra, and the root-sum-square of rms_l over
 * 2..l that it does not keep (the cumulative geoid and EWH it does). */
static void curves_from(const field_result *r, tui_field_curves *c) {
  double cum = 0.0;
  for (int i = 0; i < TUI_FIELD_NL; i++) {
    cum += r->rms[i] * r->rms[i];
    c->v[2 * TUI_FK_RMS][i] = r->rms[i];
    c->v[2 * TUI_FK_RMS + 1][i] = sqrt(cum);
    c->v[2 * TUI_FK_GEOID][i] = r->geoid[i];
    c->v[2 * TUI_FK_GEOID + 1][i] = r->cumulative_geoid[i];
    c->v[2 * TUI_FK_EWH][i] = r->ewh[i];
    c->v[2 * TUI_FK_EWH + 1][i] = r->cumulative_ewh[i];
  }
  c->resolution_km = r->resolution_km;
  c->status = GSL_SUCCESS;
}

/* Kaula's rule in every quantity: field_summarise of coefficients that
 * each have the error 1e-5 / l^2, so that rms_l is the rule and the
 * geoid and EWH take field_summarise's own per-degree factors.  Only the
 * degree of each unknown and the radius enter. */
static void kaula(tui_field *fd) {
  size_t n = (size_t)(TUI_FIELD_DEGREE + 1) * (TUI_FIELD_DEGREE + 1) - 4, j = 0;
  field_problem pb;
  field_result r;
  memset(&pb, 0, sizeof pb);
  memset(&r, 0, sizeof r);
  curves_clear(&fd->kaula, 0, GSL_ENOMEM);
  pb.s = fd->s;
  pb.nunknowns = n;
  pb.pl = malloc(n * sizeof *pb.pl);
  r.sigma = malloc(n * sizeof *r.sigma);
  if (pb.pl && r.sigma) {
    for (int l = 2; l <= TUI_FIELD_DEGREE; l++)
      for (int k = 0; k < 2 * l + 1; k++, j++) {
        pb.pl[j] = l;
        r.sigma[j] = KAULA / ((double)l * l);
      }
    if (field_summarise(&pb, fd->love, fd->threshold, &r) == GSL_SUCCESS)
      curves_from(&r, &fd->kaula);
  }
  free(pb.pl);
  field_result_free(&r);
}

/* One formation's quick-look curves at p: remembered (field_memo.h), or
 * computed and remembered.  The worker's thread only (or the caller's
 * without one). */
static void compute(tui_field *fd, int row, const georeport_params *p,
                    unsigned long gen, tui_field_curves *out) {
  double c0 = cpu_clock_thread();
  field_problem pb;
  field_result r;
  curves_clear(out, gen, fd->memo && fd->ws ? GSL_EFAILED : GSL_ENOMEM);
  int can = fd->have_love && fd->memo && fd->ws;
  const tui_field_curves *known = can ? tui_field_memo_params(fd->memo, row, &fd->forms[row], p)
                                     : NULL;
  if (known) {
    *out = *known;
  } else if (can) {
    out->status = tui_field_memo_build(fd->memo, row, &fd->forms[row], p, &fd->s, &pb);
    if (out->status != GSL_SUCCESS) return;
    known = tui_field_memo_problem(fd->memo, row, &pb, p);
    if (known) {
      *out = *known;
    } else {
      out->status = field_quick_run_ws(fd->ws, &pb, fd->love, fd->threshold, &r);
      if (out->status == GSL_SUCCESS) curves_from(&r, out);
      field_result_free(&r);
      tui_field_memo_store(fd->memo, row, &pb, p, out);
    }
    field_problem_free(&pb);
  }
  out->gen = gen;
  out->cpu_ms = 1e3 * (cpu_clock_thread() - c0);
}

/* The work the worker owes: a row of the newest parameters (base 0) or
 * of the baseline's (base 1); the selected row and its baseline first.
 * -1 when all is done.  Call with the lock held. */
static int needs(const tui_field *fd, int row, int base) {
  if (!base) return fd->want_gen != TUI_NO_GEN && fd->done[row].gen != fd->want_gen;
  return fd->bwant_gen != TUI_NO_GEN && (fd->bwant_row < 0 || fd->bwant_row == row) &&
         fd->bdone[row].gen != fd->bwant_gen;
}

static int next_task(const tui_field *fd, int *base) {
  int first = fd->want_first >= 0 && fd->want_first < fd->nforms ? fd->want_first : 0;
  int bfirst = fd->bwant_row >= 0 ? fd->bwant_row : first;
  if (needs(fd, first, *base = 0)) return first;
  if (needs(fd, bfirst, *base = 1)) return bfirst;
  for (*base = 0; *base < 2; ++*base)
    for (int k = 0; k < fd->want_norder; k++)
      if (needs(fd, fd->want_order[k], *base)) return fd->want_order[k];
  return -1;
}

static void *run(void *vfd) {
  tui_field *fd = vfd;
  tui_field_curves *out = malloc(sizeof *out);
  pthread_mutex_lock(&fd->lock);
  for (;;) {
    int row, base = 0;
    while (!fd->stop && (row = next_task(fd, &base)) < 0) pthread_cond_wait(&fd->wake, &fd->lock);
    if (fd->stop || !out) break;
    georeport_params p = base ? fd->bwant : fd->want;
    unsigned long gen = base ? fd->bwant_gen : fd->want_gen;
    pthread_mutex_unlock(&fd->lock);
    compute(fd, row, &p, gen, out);
    pthread_mutex_lock(&fd->lock);
    if (gen == (base ? fd->bwant_gen : fd->want_gen)) { /* else stale: drop it */
      (base ? fd->bdone : fd->done)[row] = *out;
      if (fd->wake_fd >= 0) {
        ssize_t w = write(fd->wake_fd, "f", 1);
        (void)w; /* a full pipe already holds a wake-up */
      }
    }
  }
  pthread_mutex_unlock(&fd->lock);
  free(out);
  return NULL;
}

/* Without a worker: everything owed, now. */
static void drain(tui_field *fd) {
  int row, base;
  while ((row = next_task(fd, &base)) >= 0)
    compute(fd, row, base ? &fd->bwant : &fd->want, base ? fd->bwant_gen : fd->want_gen,
            base ? &fd->bdone[row] : &fd->done[row]);
  tui_field_collect(fd);
}

int tui_field_init(tui_field *fd, const engine_formation *forms, int nforms,
                   const double *love, int threaded, int wake_fd) {
  field_settings s = {TUI_FIELD_DEGREE, TUI_FIELD_ARC, TUI_FIELD_STEP, TUI_FIELD_DAYS,
                      0.0, SIM3D_GM, SIM3D_RADIUS, SIM3D_OMEGA};
  memset(fd, 0, sizeof *fd);
  fd->forms = forms;
  fd->nforms = nforms < RESULTS_MAX_FORMATIONS ? nforms : RESULTS_MAX_FORMATIONS;
  fd->s = s;
  fd->threshold = TUI_FIELD_THRESHOLD;
  fd->have_love = love != NULL;
  if (love) memcpy(fd->love, love, sizeof fd->love);
  fd->gen = fd->want_gen = fd->base_gen = fd->bwant_gen = TUI_NO_GEN;
  fd->base_row = fd->bwant_row = -1;
  for (int i = 0; i < fd->nforms; i++) fd->order[i] = i;
  fd->norder = fd->nforms;
  fd->wake_fd = wake_fd;
  for (int i = 0; i < RESULTS_MAX_FORMATIONS; i++) {
    curves_clear(&fd->shown[i], TUI_NO_GEN, TUI_FIELD_PENDING);
    fd->base_shown[i] = fd->done[i] = fd->bdone[i] = fd->shown[i];
  }
  /* one workspace, the worker's: the orbit's lumped coefficients are
   * shared by every formation and kept while h and the inclination stay
   * (planned here: FFTW plans in one thread at a time) */
  fd->memo = calloc(1, sizeof *fd->memo);
  fd->ws = field_quick_alloc(TUI_FIELD_DEGREE);
  if (fd->have_love) kaula(fd);
  else curves_clear(&fd->kaula, 0, GSL_EFAILED);
  if (!threaded) return 0;
  /* The quick look makes many small BLAS calls (blocks of at most
   * 2 (N + 1) unknowns): OpenBLAS's threads cost more than they give
   * (measured 2-3x slower per formation on the shared 2 cores), and the
   * view's two workers already use both cores. */
  openblas_set_num_threads(1);
  pthread_mutex_init(&fd->lock, NULL);
  pthread_cond_init(&fd->wake, NULL);
  if (pthread_create(&fd->thread, NULL, run, fd) != 0) {
    pthread_mutex_destroy(&fd->lock);
    pthread_cond_destroy(&fd->wake);
    return -1;
  }
  fd->started = 1;
  return 0;
}

void tui_field_free(tui_field *fd) {
  if (fd->started) {
    pthread_mutex_lock(&fd->lock);
    fd->stop = 1;
    pthread_cond_signal(&fd->wake);
    pthread_mutex_unlock(&fd->lock);
    pthread_join(fd->thread, NULL);
    pthread_mutex_destroy(&fd->lock);
    pthread_cond_destroy(&fd->wake);
    fd->started = 0;
  }
  if (fd->memo) tui_field_memo_free(fd->memo);
  free(fd->memo);
  fd->memo = NULL;
  if (fd->ws) field_quick_free(fd->ws);
  fd->ws = NULL;
}

/* Hands the newest parameters and the baseline's to the worker. */
static void ask(tui_field *fd, const georeport_params *p, int first) {
  if (fd->started) pthread_mutex_lock(&fd->lock);
  if (p) fd->want = *p;
  fd->want_gen = fd->gen;
  fd->want_first = first;
  memcpy(fd->want_order, fd->order, sizeof fd->order);
  fd->want_norder = fd->norder;
  fd->bwant = fd->base_p;
  fd->bwant_gen = fd->base_kind == TUI_FIELD_BASE_PARAMS ? fd->base_gen : TUI_NO_GEN;
  fd->bwant_row = fd->base_row;
  if (!fd->started) {
    drain(fd);
    return;
  }
  pthread_cond_signal(&fd->wake);
  pthread_mutex_unlock(&fd->lock);
}

void tui_field_request(tui_field *fd, const georeport_params *p, unsigned long gen,
                       int first) {
  fd->gen = gen;
  ask(fd, p, first);
}

void tui_field_order(tui_field *fd, const int *rows, int n) {
  int seen[RESULTS_MAX_FORMATIONS] = {0}, order[RESULTS_MAX_FORMATIONS], k = 0;
  for (int i = 0; i < n; i++)
    if (rows[i] >= 0 && rows[i] < fd->nforms && !seen[rows[i]]) {
      seen[rows[i]] = 1;
      order[k++] = rows[i];
    }
  for (int i = 0; i < fd->nforms; i++)
    if (!seen[i]) order[k++] = i;
  if (k == fd->norder && memcmp(order, fd->order, (size_t)k * sizeof *order) == 0) return;
  memcpy(fd->order, order, (size_t)k * sizeof *order);
  fd->norder = k;
  ask(fd, NULL, fd->want_first);
}

int tui_field_collect(tui_field *fd) {
  int changed = 0;
  if (fd->started) pthread_mutex_lock(&fd->lock);
  for (int i = 0; i < fd->nforms; i++) {
    const tui_field_curves *d = &fd->done[i], *b = &fd->bdone[i];
    if (d->gen == fd->gen && fd->shown[i].gen != fd->gen) {
      fd->shown[i] = *d;
      changed = 1;
    }
    if (b->gen == fd->base_gen && fd->base_shown[i].gen != b->gen) {
      fd->base_shown[i] = *b;
      changed = 1;
    }
  }
  if (fd->started) pthread_mutex_unlock(&fd->lock);
  return changed;
}

const tui_field_curves *tui_field_baseline_of(const tui_field *fd, int row) {
  int src = fd->base_row >= 0 && fd->base_row < fd->nforms ? fd->base_row : row;
  if (row < 0 || row >= fd->nforms) return NULL;
  switch (fd->base_kind) {
  case TUI_FIELD_BASE_PARAMS: return &fd->base_shown[src];
  case TUI_FIELD_BASE_FORMATION: return &fd->shown[src];
  default: return NULL;
  }
}

int tui_field_fresh(const tui_field *fd, int row) {
  if (row >= 0) return row < fd->nforms && fd->shown[row].gen == fd->gen;
  for (int i = 0; i < fd->nforms; i++) {
    const tui_field_curves *b = tui_field_baseline_of(fd, i);
    if (fd->shown[i].gen != fd->gen) return 0;
    if (b && fd->base_kind == TUI_FIELD_BASE_PARAMS && b->gen != fd->base_gen) return 0;
  }
  return 1;
}

void tui_field_baseline(tui_field *fd, int kind, const georeport_params *bp, int row,
                        const char *name) {
  int params = kind == TUI_FIELD_BASE_PARAMS && bp;
  if (kind == fd->base_kind && row == fd->base_row && strcmp(name, fd->base_name) == 0 &&
      (!params || tui_params_equal(bp, &fd->base_p)))
    return;
  fd->base_kind = kind == TUI_FIELD_BASE_FORMATION || params ? kind : TUI_FIELD_BASE_NONE;
  fd->base_row = row >= 0 && row < fd->nforms ? row : -1;
  snprintf(fd->base_name, sizeof fd->base_name, "%s", name);
  if (params) {
    fd->base_p = *bp;
    fd->base_gen = fd->base_gen == TUI_NO_GEN ? 0 : fd->base_gen + 1;
    for (int i = 0; i < RESULTS_MAX_FORMATIONS; i++)
      curves_clear(&fd->base_shown[i], TUI_NO_GEN, TUI_FIELD_PENDING);
  }
  ask(fd, NULL, fd->want_first);
}

int tui_field_wait(tui_field *fd, int row, double timeout_s) {
  double end = tui_now() + timeout_s;
  while (tui_field_collect(fd), !tui_field_fresh(fd, row)) {
    if (tui_now() > end) return -1;
    usleep(200);
  }
  return 0;
}
