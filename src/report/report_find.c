/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The default report: the shared data directories (datadir.h), then the
 * executable's ../reports, so that ./src/georeport --batch run from a
 * build tree finds the source tree's report. */
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "config/datadir.h"
#include "report/report.h"

static int from_executable(const char *file, char *path, size_t len) {
  char exe[4096];
  ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n <= 0) return 0;
  exe[n] = '\0';
  char *slash = strrchr(exe, '/');
  if (!slash) return 0;
  *slash = '\0';
  int w = snprintf(path, len, "%s/../reports/%s", exe, file);
  return w > 0 && (size_t)w < len && access(path, R_OK) == 0;
}

int report_find_default(const char *file, char *path, size_t len) {
  if (datadir_find("reports", file, path, len)) return 1;
  if (from_executable(file, path, len)) return 1;
  char dirs[2048];
  datadir_describe("reports", dirs, sizeof dirs);
  snprintf(path, len, "%s and the executable's ../reports", dirs);
  return 0;
}
