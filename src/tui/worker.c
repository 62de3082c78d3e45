/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The worker thread (worker.h). */
#include "config.h"

#include "worker.h"

#include <fcntl.h>
#include <gsl/gsl_errno.h>
#include <unistd.h>

static void *run(void *vc) {
  tui_cache *c = vc;
  static results_set out; /* one worker per process; kB off the stack */
  pthread_mutex_lock(&c->lock);
  for (;;) {
    while (!c->stop && c->want_gen == c->done_gen) pthread_cond_wait(&c->wake, &c->lock);
    if (c->stop) break;
    georeport_params p = c->want;
    unsigned long gen = c->want_gen;
    int rows = c->want_rows_ok;
    if (rows) out = c->want_rows;
    pthread_mutex_unlock(&c->lock);
    double t0 = tui_now();
    /* The loop has the rows' MDMs of p already: only the searches are
     * left (the MDMs and budgets were a tenth of the work, done twice). */
    if (rows)
      results_add_searches_memo(&p, c->forms, c->nforms, RESULTS_ALL, &out, c->memo);
    else results_compute(&p, c->forms, c->nforms, RESULTS_ALL, &out);
    double ms = 1e3 * (tui_now() - t0);
    pthread_mutex_lock(&c->lock);
    /* A newer request has arrived meanwhile: this one is already stale,
     * drop it and start on the newer one. */
    if (gen == c->want_gen) {
      c->done = out;
      c->done_gen = gen;
      c->done_ms = ms;
      ssize_t w = write(c->pipe_fd[1], "r", 1);
      (void)w; /* a full pipe already holds a wake-up */
    }
  }
  pthread_mutex_unlock(&c->lock);
  return NULL;
}

int tui_worker_start(tui_cache *c) {
  if (pipe(c->pipe_fd) != 0) return -1;
  for (int i = 0; i < 2; i++) {
    fcntl(c->pipe_fd[i], F_SETFL, fcntl(c->pipe_fd[i], F_GETFL) | O_NONBLOCK);
    fcntl(c->pipe_fd[i], F_SETFD, FD_CLOEXEC);
  }
  pthread_mutex_init(&c->lock, NULL);
  pthread_cond_init(&c->wake, NULL);
  if (pthread_create(&c->thread, NULL, run, c) != 0) {
    close(c->pipe_fd[0]);
    close(c->pipe_fd[1]);
    c->pipe_fd[0] = c->pipe_fd[1] = -1;
    return -1;
  }
  c->started = 1;
  return 0;
}

void tui_worker_stop(tui_cache *c) {
  if (!c->started) return;
  pthread_mutex_lock(&c->lock);
  c->stop = 1;
  pthread_cond_signal(&c->wake);
  pthread_mutex_unlock(&c->lock);
  pthread_join(c->thread, NULL);
  close(c->pipe_fd[0]);
  close(c->pipe_fd[1]);
  pthread_mutex_destroy(&c->lock);
  pthread_cond_destroy(&c->wake);
  c->started = 0;
}

void tui_worker_request(tui_cache *c) {
  c->want = c->p;
  c->want_gen = c->gen;
  c->want_rows_ok = c->quick_status == GSL_SUCCESS;
  if (c->want_rows_ok) c->want_rows = c->quick;
  pthread_cond_signal(&c->wake);
}
