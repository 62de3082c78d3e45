/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Thread count of the model's loops (jobs.h): the affinity mask, as
 * taskset, cpusets and Slurm set it, and GEOREPORT_JOBS over it; the
 * loop starts exactly that many threads. */
#define _GNU_SOURCE /* sched_setaffinity */
#include <pthread.h>
#include <sched.h>
#include <stdlib.h>
#include <time.h>

#include "model/jobs.h"
#include "../src/model/parallel.h"
#include "testutil.h"

/* Restricts the process to its first allowed CPU (taskset -c N). */
static void one_cpu(void) {
  cpu_set_t all, one;
  ck_assert_int_eq(sched_getaffinity(0, sizeof all, &all), 0);
  CPU_ZERO(&one);
  for (int c = 0; c < CPU_SETSIZE; c++)
    if (CPU_ISSET(c, &all)) {
      CPU_SET(c, &one);
      break;
    }
  ck_assert_int_eq(sched_setaffinity(0, sizeof one, &one), 0);
}

typedef struct {
  pthread_mutex_t lock;
  pthread_t seen[JOBS_MAX + 1];
  int nseen;
} seen_threads;

/* Each item takes 2 ms, so every thread started gets one. */
static void note_thread(size_t i, void *vs) {
  seen_threads *s = vs;
  struct timespec d = {0, 2000000};
  (void)i;
  nanosleep(&d, NULL);
  pthread_mutex_lock(&s->lock);
  int known = 0;
  for (int k = 0; k < s->nseen; k++) known |= pthread_equal(s->seen[k], pthread_self());
  if (!known && s->nseen <= JOBS_MAX) s->seen[s->nseen++] = pthread_self();
  pthread_mutex_unlock(&s->lock);
}

static int threads_started(void) {
  seen_threads s = {PTHREAD_MUTEX_INITIALIZER, {0}, 0};
  parallel_for(48, 0, note_thread, &s, NULL, NULL);
  return s.nseen;
}

START_TEST(test_affinity) {
  unsetenv(JOBS_ENV);
  one_cpu();
  ck_assert_int_eq(jobs_default(), 1);
  ck_assert_int_eq(threads_started(), 1);
}
END_TEST

/* GEOREPORT_JOBS wins over the mask (oversubscribing one CPU is asked
 * for, not guessed). */
START_TEST(test_env) {
  one_cpu();
  setenv(JOBS_ENV, "3", 1);
  ck_assert_int_eq(jobs_default(), 3);
  ck_assert_int_eq(threads_started(), 3);
  setenv(JOBS_ENV, "junk", 1); /* the CLI refuses it; the model ignores it */
  ck_assert_int_eq(jobs_default(), 1);
}
END_TEST

START_TEST(test_parse) {
  int j = -7;
  ck_assert_int_eq(jobs_parse("1", &j), 0);
  ck_assert_int_eq(j, 1);
  ck_assert_int_eq(jobs_parse("64", &j), 0);
  ck_assert_int_eq(j, JOBS_MAX);
  const char *bad[] = {"0", "-2", "65", "2x", "", " ", "1e3", "99999999999999999999"};
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++)
    ck_assert_msg(jobs_parse(bad[i], &j) != 0, "'%s' accepted", bad[i]);
  ck_assert_int_ne(jobs_parse(NULL, &j), 0);
}
END_TEST

int main(void) {
  Suite *s = suite_create("jobs");
  TCase *tc = tcase_create("core");
  tcase_add_test(tc, test_affinity);
  tcase_add_test(tc, test_env);
  tcase_add_test(tc, test_parse);
  suite_add_tcase(s, tc);
  return testutil_run(s);
}
