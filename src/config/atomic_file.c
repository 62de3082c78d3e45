/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* atomic_file: temporary file, fsync, rename (config/atomic_file.h). */
#define _GNU_SOURCE
#include "config/atomic_file.h"

#include <ctype.h>
#include <dirent.h>
#include <errno.h>
#include <signal.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/utsname.h>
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

/* The host part of temporary names: the node name's letters, digits and
 * dashes, so that a name parses back and a directory shared between
 * hosts (NFS) is only ever cleared of this host's dead writers. */
static void this_host(char host[ATOMIC_HOST_LEN]) {
  struct utsname u;
  size_t n = 0;
  if (uname(&u) == 0)
    for (const char *p = u.nodename; *p && n + 1 < ATOMIC_HOST_LEN; p++)
      if (isalnum((unsigned char)*p) || *p == '-') host[n++] = *p;
  host[n] = '\0';
}

/* A temporary of this host's naming, "NAME.tmp-HOST-PID-XXXXXX": its pid,
 * or 0. */
static long temporary_pid(const char *name, const char *host) {
  size_t n = strlen(name), hl = strlen(host);
  if (n < 7 || name[n - 7] != '-') return 0;
  for (size_t i = n - 6; i < n; i++)
    if (!isalnum((unsigned char)name[i])) return 0;
  size_t end = n - 7, start = end;
  while (start > 0 && isdigit((unsigned char)name[start - 1])) start--;
  if (start == end || start < hl + 6 || name[start - 1] != '-' ||
      memcmp(name + start - 1 - hl, host, hl) != 0 ||
      memcmp(name + start - 1 - hl - 5, ".tmp-", 5) != 0)
    return 0;
  return strtol(name + start, NULL, 10);
}

int atomic_file_clear_stale(const char *dir, char *err, size_t errlen) {
  char host[ATOMIC_HOST_LEN], path[ATOMIC_PATH_MAX + 256];
  this_host(host);
  DIR *d = opendir(dir);
  if (!d) {
    snprintf(err, errlen, "%s: cannot read the directory: %s", dir,
             strerror(errno));
    return -1;
  }
  int removed = 0;
  for (struct dirent *e; (e = readdir(d));) {
    long pid = temporary_pid(e->d_name, host);
    struct stat st;
    /* the writer is gone (a live pid, even a reused one, is left alone) */
    if (pid <= 0 || pid == (long)getpid() || kill((pid_t)pid, 0) == 0 ||
        errno != ESRCH)
      continue;
    snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
    if (lstat(path, &st) == 0 && S_ISREG(st.st_mode) && unlink(path) == 0)
      removed++;
  }
  closedir(d);
  return removed;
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
  char host[ATOMIC_HOST_LEN];
  this_host(host);
  snprintf(a->tmp, sizeof a->tmp, "%s.tmp-%s-%ld-XXXXXX", path, host,
           (long)getpid());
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
