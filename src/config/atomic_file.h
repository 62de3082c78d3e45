/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Writing an output file so that it is never seen half-written: the data
 * goes to a temporary file in the target's directory, which is flushed,
 * fsynced and renamed over the target on commit, and removed on abort.
 * Used for missions, figures, reports and CSV data alike. */
#ifndef GEOREPORT_ATOMIC_FILE_H
#define GEOREPORT_ATOMIC_FILE_H
#include <stddef.h>
#include <stdio.h>

#define ATOMIC_PATH_MAX 4096
#define ATOMIC_HOST_LEN 33

typedef struct {
  FILE *fp;                          /* write here                     */
  char path[ATOMIC_PATH_MAX];        /* the target                     */
  char tmp[ATOMIC_PATH_MAX + 80];    /* PATH.tmp-HOST-PID-XXXXXX       */
} atomic_file;

/* Creates the temporary file with the mode the target has (an existing
 * one) or would get (the umask).  0, or -1 with "PATH: problem" in err. */
int atomic_file_open(atomic_file *a, const char *path, char *err,
                     size_t errlen);
/* Flush, fsync, close, rename, and sync the directory.  0, or -1 with
 * "PATH: problem" in err; the temporary file is removed on failure. */
int atomic_file_commit(atomic_file *a, char *err, size_t errlen);
/* Closes and removes the temporary file; the target is untouched. */
void atomic_file_abort(atomic_file *a);
/* Removes from dir the temporaries a killed writer left: regular files
 * of this naming, of this host, whose process no longer exists (a
 * concurrent writer's are kept).  The number removed, or -1 with
 * "DIR: problem" in err. */
int atomic_file_clear_stale(const char *dir, char *err, size_t errlen);

#endif
