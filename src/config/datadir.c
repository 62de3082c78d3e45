/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* One search path for every kind of shipped data file.
 *
 * No path of the build is compiled in (reproducible builds: the same
 * sources give the same binary wherever they are built).  A program run
 * from its build tree finds that tree's sources through the file
 * DATADIR_BUILD_MARK that the build writes beside it (src/ of the build
 * tree); an installed program has none and uses $(pkgdatadir). */
#include "config/datadir.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* The directory of the running executable, or "" (not Linux, too long). */
static void exe_dir(char *dir, size_t len) {
  ssize_t n = readlink("/proc/self/exe", dir, len - 1);
  dir[n > 0 ? n : 0] = '\0';
  char *slash = strrchr(dir, '/');
  if (slash) *slash = '\0';
  else dir[0] = '\0';
}

/* The source tree named by DATADIR_BUILD_MARK in the executable's
 * directory or its parent (libtool runs the real binary from .libs/). */
static const char *build_tree(void) {
  static char tree[4096];
  char dir[4096], mark[4200];
  exe_dir(dir, sizeof dir);
  for (int up = 0; up < 2 && dir[0]; up++) {
    snprintf(mark, sizeof mark, "%s/%s", dir, DATADIR_BUILD_MARK);
    FILE *f = fopen(mark, "r");
    if (f) {
      int ok = fgets(tree, sizeof tree, f) != NULL;
      fclose(f);
      tree[strcspn(tree, "\n")] = '\0';
      if (ok && tree[0]) return tree;
    }
    char *slash = strrchr(dir, '/');
    if (!slash) break;
    *slash = '\0';
  }
  return NULL;
}

int datadir_list(const char *dirs[DATADIR_MAX]) {
  const char *all[DATADIR_MAX] = {getenv("GEOREPORT_DATADIR"), build_tree(),
#ifdef PKGDATADIR
                                  PKGDATADIR,
#else
                                  NULL,
#endif
                                  getenv("srcdir"), "."};
  int n = 0;
  for (int i = 0; i < DATADIR_MAX; i++)
    if (all[i] && all[i][0]) dirs[n++] = all[i];
  return n;
}

int datadir_find(const char *subdir, const char *file, char *path,
                 size_t len) {
  const char *dirs[DATADIR_MAX];
  int n = datadir_list(dirs);
  for (int i = 0; i < n; i++) {
    int w = snprintf(path, len, "%s/%s/%s", dirs[i], subdir, file);
    if (w > 0 && (size_t)w < len && access(path, R_OK) == 0) return 1;
  }
  return 0;
}

void datadir_describe(const char *subdir, char *buf, size_t len) {
  const char *dirs[DATADIR_MAX];
  int n = datadir_list(dirs);
  buf[0] = '\0';
  for (int i = 0; i < n; i++) {
    size_t used = strlen(buf);
    snprintf(buf + used, len - used, "%s%s/%s", i ? ", " : "", dirs[i], subdir);
  }
}
