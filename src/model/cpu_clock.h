/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The calling thread's CPU time [s] (CLOCK_THREAD_CPUTIME_ID): what a
 * computation costs on one core however busy the machine is.  One clock
 * for the benchmarks and the interactive view's field worker. */
#ifndef GEOREPORT_CPU_CLOCK_H
#define GEOREPORT_CPU_CLOCK_H

#include <time.h>

static inline double cpu_clock_thread(void) {
  struct timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

#endif
