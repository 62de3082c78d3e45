/* One search path for every kind of shipped data file. */
#include "georeport/datadir.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

int datadir_list(const char *dirs[DATADIR_MAX]) {
  const char *all[DATADIR_MAX] = {getenv("GEOREPORT_DATADIR"),
#ifdef PKGDATADIR
                                  PKGDATADIR,
#else
                                  NULL,
#endif
                                  getenv("srcdir"),
#ifdef GEOREPORT_SRCDIR
                                  GEOREPORT_SRCDIR,
#else
                                  NULL,
#endif
                                  "."};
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
