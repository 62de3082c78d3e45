/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* F5: the batch report of the current mission, rendered by a child
 * `georeport --batch -c TMP -o DIR` so that the view stays responsive.
 * The child's output lines become the status line's progress. */
#ifndef GEOREPORT_TUI_BATCH_H
#define GEOREPORT_TUI_BATCH_H
#include <stddef.h>
#include <sys/types.h>

#include "config/mission.h"

typedef struct {
  pid_t pid;            /* 0: no job                        */
  int fd;               /* the child's stdout+stderr, or -1 */
  char dir[512];        /* output directory                 */
  char tmpdir[512];     /* holds the temporary mission file */
  char line[256];       /* the last complete output line    */
  char partial[256];
  size_t npartial;
  double started;       /* tui_now() at start               */
  int status;           /* exit status once finished, -1 while running */
} tui_batch;

void tui_batch_init(tui_batch *b);
/* Starts a job for m; the report goes to a new directory under the
 * current one.  Returns 0 or -1 with a message in err. */
int tui_batch_start(tui_batch *b, const mission *m, char *err, size_t errlen);
/* Reads what the child wrote; returns 1 when the job just finished. */
int tui_batch_poll(tui_batch *b);
/* The status line text of a running or just finished job. */
void tui_batch_describe(const tui_batch *b, double now, char *buf, size_t len);
/* Stops a running job (on quit). */
void tui_batch_stop(tui_batch *b);

#endif
