/* atomic_file: temporary file, fsync, rename (georeport/atomic_file.h). */
#define _GNU_SOURCE
#include "georeport/atomic_file.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* The mode a new file would get (umask applied), or the target's own:
 * mkstemp alone would make every output 0600. */
static mode_t target_mode(const char *path) {
  struct stat st;
  if (stat(path, &st) == 0) return st.st_mode & 07777;
  mode_t mask = umask(0);
  umask(mask);
  return 0666 & ~mask;
}

/* Best effort: makes the rename itself durable. */
static void sync_directory(const char *path) {
  const char *slash = strrchr(path, '/');
  char *dir = slash ? strndup(path, (size_t)(slash - path) + 1) : strdup(".");
  if (!dir) return;
  int fd = open(dir, O_RDONLY | O_DIRECTORY);
  if (fd >= 0) {
    fsync(fd);
    close(fd);
  }
  free(dir);
}

static int fail(atomic_file *a, const char *what, char *err, size_t errlen) {
  snprintf(err, errlen, "%s: %s: %s", a->path, what,
           strerror(errno ? errno : EIO));
  atomic_file_abort(a);
  return -1;
}

int atomic_file_open(atomic_file *a, const char *path, char *err,
                     size_t errlen) {
  memset(a, 0, sizeof *a);
  if (snprintf(a->path, sizeof a->path, "%s", path) >= (int)sizeof a->path) {
    snprintf(err, errlen, "%.200s...: path too long", path);
    return -1;
  }
  snprintf(a->tmp, sizeof a->tmp, "%s.tmpXXXXXX", path);
  int fd = mkstemp(a->tmp);
  if (fd < 0) {
    a->tmp[0] = '\0';
    return fail(a, "cannot create a file there", err, errlen);
  }
  if (fchmod(fd, target_mode(path)) != 0 || !(a->fp = fdopen(fd, "wb"))) {
    int e = errno;
    close(fd);
    errno = e;
    return fail(a, "cannot open a temporary file", err, errlen);
  }
  return 0;
}

int atomic_file_commit(atomic_file *a, char *err, size_t errlen) {
  errno = 0;
  FILE *fp = a->fp;
  a->fp = NULL;
  int bad = ferror(fp) || fflush(fp) != 0 || fsync(fileno(fp)) != 0;
  int e = errno;
  if (fclose(fp) != 0 && !bad) {
    bad = 1;
    e = errno;
  }
  errno = e;
  if (bad) return fail(a, "write error", err, errlen);
  if (rename(a->tmp, a->path) != 0) return fail(a, "cannot rename", err, errlen);
  a->tmp[0] = '\0';
  sync_directory(a->path);
  return 0;
}

void atomic_file_abort(atomic_file *a) {
  if (a->fp) fclose(a->fp);
  a->fp = NULL;
  if (a->tmp[0]) unlink(a->tmp);
  a->tmp[0] = '\0';
}
