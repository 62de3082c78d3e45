/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The results cache (cache.h): quick parts on the loop's thread, change
 * highlights, and the merge of the worker's optima into what is shown. */
#include "config.h"

#include "cache.h"

#include <math.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include <gsl/gsl_errno.h>

#include "model/spectra.h"
#include "worker.h"

#define SPEC_FMIN 1e-5 /* as --spectrum: the lower end of the plot [Hz] */
#define NEVER (-1e30)

double tui_now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int tui_cache_init(tui_cache *c, const engine_formation *forms, int nforms,
                   int threaded) {
  memset(c, 0, sizeof *c);
  c->forms = forms;
  c->nforms = nforms;
  c->pipe_fd[0] = c->pipe_fd[1] = -1;
  c->gen = c->full_gen = c->done_gen = c->want_gen = TUI_NO_GEN;
  for (int i = 0; i < TUI_HL_SLOTS; i++) {
    c->hl_value[i] = (double)NAN;
    c->hl_time[i] = NEVER;
  }
  /* a keystroke changes one parameter: most transfers stay (the memo
   * checks that they do) */
  if (threaded) c->memo = results_memo_new(nforms);
  return threaded ? tui_worker_start(c) : 0;
}

void tui_cache_free(tui_cache *c) {
  tui_worker_stop(c);
  results_memo_free(c->memo);
  c->memo = NULL;
}

int tui_cache_fd(const tui_cache *c) { return c->started ? c->pipe_fd[0] : -1; }

int tui_cache_fresh(const tui_cache *c) { return c->full_gen == c->gen; }

/* A value that differs from the one last shown in its slot lights up. */
static void mark(tui_cache *c, int slot, double v, double now) {
  double old = c->hl_value[slot];
  int same = (isnan(old) && isnan(v)) || old == v ||
             fabs(v - old) <= 1e-12 * fabs(old);
  if (!same && !isnan(old)) c->hl_time[slot] = now;
  c->hl_value[slot] = v;
}

static void mark_all(tui_cache *c, double now) {
  const results_set *r = &c->shown;
  for (int i = 0; i < r->n; i++) {
    int s = i * TUI_HL_ROW;
    mark(c, s + 0, r->f[i].mdm, now);
    mark(c, s + 1, r->f[i].snr, now);
    if (tui_cache_fresh(c)) {
      mark(c, s + 2, r->f[i].optimum.L, now);
      mark(c, s + 3, r->f[i].optimum.mdm, now);
    }
  }
  double head[TUI_HL_HEAD] = {r->tdi_gain, r->tdi_gain_nondestructive,
                              r->snr_ratio, r->link_coherent.received_power,
                              r->link_coherent.delta_qn, r->link.eff_squeezing_db};
  int base = RESULTS_MAX_FORMATIONS * TUI_HL_ROW;
  for (int k = 0; k < TUI_HL_HEAD; k++) mark(c, base + k, head[k], now);
}

/* shown = the quick parts of the current parameters plus the newest
 * optima and requirements (stale until full_gen catches up with gen). */
static void merge(tui_cache *c, const results_set *full) {
  results_set *s = &c->shown;
  *s = c->quick;
  for (int i = 0; i < s->n; i++) {
    s->f[i].optimum = full && i < full->n ? full->f[i].optimum
                                          : (analysis_optimum){(double)NAN, (double)NAN, 0, "computing"};
    s->f[i].req = full && i < full->n ? full->f[i].req
                                      : (analysis_requirements){(double)NAN, (double)NAN, "computing",
                                                                "computing", 0, 0};
  }
}

void tui_cache_update(tui_cache *c, const georeport_params *p,
                      unsigned long gen, double now) {
  double t0 = tui_now();
  c->p = *p;
  c->gen = gen;
  c->quick_status = results_compute(p, c->forms, c->nforms, 0, &c->quick);
  c->quick_ms = 1e3 * (tui_now() - t0);
  if (c->started) {
    results_set *prev = c->full_gen != TUI_NO_GEN ? &c->done : NULL;
    pthread_mutex_lock(&c->lock);
    merge(c, prev);
    tui_worker_request(c);
    pthread_mutex_unlock(&c->lock);
  } else {
    t0 = tui_now();
    results_compute(p, c->forms, c->nforms, RESULTS_ALL, &c->done);
    c->full_ms = 1e3 * (tui_now() - t0);
    c->done_gen = c->full_gen = gen;
    merge(c, &c->done);
  }
  mark_all(c, now);
}

int tui_cache_collect(tui_cache *c, double now) {
  char drain[64];
  if (!c->started) return 0;
  while (read(c->pipe_fd[0], drain, sizeof drain) > 0) continue;
  pthread_mutex_lock(&c->lock);
  int fresh = c->done_gen == c->gen && c->full_gen != c->gen;
  if (fresh) {
    merge(c, &c->done);
    c->full_gen = c->done_gen;
    c->full_ms = c->done_ms;
  }
  pthread_mutex_unlock(&c->lock);
  if (fresh) mark_all(c, now);
  return fresh;
}

int tui_cache_wait_full(tui_cache *c, double timeout_s, double (*clock)(void)) {
  double end = clock() + timeout_s;
  while (!tui_cache_fresh(c)) {
    if (clock() > end) return -1;
    tui_cache_collect(c, clock());
    if (!tui_cache_fresh(c)) usleep(200);
  }
  return 0;
}

void tui_cache_spectrum(tui_cache *c, int row, int npts) {
  tui_spectrum *s = &c->spec;
  engine_bound b;
  s->n = 0;
  s->id[0] = '\0';
  if (row < 0 || row >= c->nforms) return;
  snprintf(s->id, sizeof s->id, "%s", c->forms[row].def.id);
  if (npts < 2) npts = 2;
  if (npts > TUI_SPEC_MAX) npts = TUI_SPEC_MAX;
  s->fmin = SPEC_FMIN;
  s->fmax = spectra_band_fmax(&c->p);
  s->status = GSL_EDOM;
  if (!(s->fmax > s->fmin)) return;
  s->status = engine_bind(&c->forms[row], &c->p, &b);
  if (s->status != GSL_SUCCESS) return;
  for (int i = 0; i < npts; i++) {
    double f = s->fmin * pow(s->fmax / s->fmin, (double)i / (npts - 1));
    engine_point pt;
    double total = engine_eval(&b, f, &pt);
    s->f[i] = f;
    s->v[0][i] = pt.signal;
    for (int k = 0; k < NOISE_COUNT; k++) s->v[1 + k][i] = sqrt(pt.psd[k]);
    s->v[TUI_CURVES - 1][i] = sqrt(total);
  }
  s->n = npts;
  engine_bound_free(&b);
}
