/* parallel_for: a shared counter under a mutex; items are coarse (one MDM
 * or one optimisation each), so contention is negligible. */
#include "parallel.h"

#include <pthread.h>
#include <unistd.h>

enum { MAX_THREADS = 16 };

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
  long cores = threads > 0 ? threads : sysconf(_SC_NPROCESSORS_ONLN);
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
