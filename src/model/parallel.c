/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* parallel_for: a shared counter under a mutex; items are coarse (one MDM
 * or one optimisation each), so contention is negligible. */
#define _GNU_SOURCE /* sched_getaffinity, CPU_COUNT */
#include "parallel.h"

#include <errno.h>
#include <pthread.h>
#include <sched.h>
#include <stdlib.h>
#include <unistd.h>

#include "model/jobs.h"

enum { MAX_THREADS = JOBS_MAX };

int jobs_parse(const char *text, int *jobs) {
  char *end;
  errno = 0;
  long n = text ? strtol(text, &end, 10) : 0;
  if (!text || errno || end == text || *end || n < 1 || n > JOBS_MAX) return -1;
  *jobs = (int)n;
  return 0;
}

/* The CPUs of the affinity mask: what taskset, cgroups' cpusets and Slurm
 * grant, where sysconf counts the whole node. */
static long affinity_cpus(void) {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) return CPU_COUNT(&set);
  return sysconf(_SC_NPROCESSORS_ONLN);
}

int jobs_default(void) {
  int jobs;
  if (jobs_parse(getenv(JOBS_ENV), &jobs) == 0) return jobs;
  long n = affinity_cpus();
  return n < 1 ? 1 : n > JOBS_MAX ? JOBS_MAX : (int)n;
}

typedef struct {
  size_t n, next, done;
  void (*fn)(size_t, void *);
  void *ctx;
  pthread_mutex_t lock;
} work_queue;

static int take(work_queue *q, size_t *i, int finished) {
  pthread_mutex_lock(&q->lock);
  q->done += (size_t)finished;
  int more = q->next < q->n;
  if (more) *i = q->next++;
  pthread_mutex_unlock(&q->lock);
  return more;
}

static void *worker(void *vq) {
  work_queue *q = vq;
  size_t i;
  int finished = 0;
  while (take(q, &i, finished)) {
    q->fn(i, q->ctx);
    finished = 1;
  }
  return NULL;
}

static int thread_count(int threads, size_t n) {
  long cores = threads > 0 ? threads : jobs_default();
  if (cores < 1) cores = 1;
  if (cores > MAX_THREADS) cores = MAX_THREADS;
  if ((size_t)cores > n) cores = (long)(n ? n : 1);
  return (int)cores;
}

void parallel_for(size_t n, int threads, void (*fn)(size_t i, void *ctx),
                  void *ctx, void (*progress)(size_t, size_t, void *),
                  void *pctx) {
  work_queue q = {n, 0, 0, fn, ctx, PTHREAD_MUTEX_INITIALIZER};
  pthread_t tid[MAX_THREADS];
  int nt = thread_count(threads, n), started = 0;
  for (int t = 1; t < nt; t++)
    if (pthread_create(&tid[started], NULL, worker, &q) == 0) started++;
  size_t i;
  int finished = 0;
  while (take(&q, &i, finished)) {
    fn(i, ctx);
    finished = 1;
    if (progress) {
      pthread_mutex_lock(&q.lock);
      size_t done = q.done + 1;
      pthread_mutex_unlock(&q.lock);
      progress(done, n, pctx);
    }
  }
  for (int t = 0; t < started; t++) pthread_join(tid[t], NULL);
  if (progress) progress(n, n, pctx);
}
