/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* How many threads the model's parallel loops start (src/model/parallel.c):
 * the GEOREPORT_JOBS environment variable when set (the CLI's --jobs N
 * sets it), else the CPUs this process may run on (its affinity mask, so
 * a 2-CPU batch job on a large node starts 2, not one per core). */
#ifndef GEOREPORT_JOBS_H
#define GEOREPORT_JOBS_H

#define JOBS_ENV "GEOREPORT_JOBS"
#define JOBS_MAX 64 /* threads one loop starts at most */

/* 0 with *jobs set when text is an integer from 1 to JOBS_MAX, else -1. */
int jobs_parse(const char *text, int *jobs);

/* GEOREPORT_JOBS when it parses, else the affinity mask's CPU count
 * (sysconf's online count where the mask cannot be read); at least 1 and
 * at most JOBS_MAX. */
int jobs_default(void);

#endif
