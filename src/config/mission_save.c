/* Saving missions: every parameter, exactly, atomically.
 *
 * libconfig 1.5's writer prints floats with too few digits (0.1+0.2 comes
 * back as 0.3), so the file is written here: the shortest "%.Ng" that
 * reads back bit for bit, in the "C" locale.  The text goes to a
 * temporary file in the target's directory, is fsynced and renamed over
 * the target, so a crash or a full disk never leaves half a mission. */
#define _GNU_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "config_internal.h"
#include "georeport/mission.h"
#include "georeport/registry.h"

/* The alias "L" is not saved: L12 and L23 say it. */
static int is_alias(const registry_param *r) {
  return r->offset2 != REGISTRY_NO_OFFSET;
}

static int validate(const mission *m, char *err, size_t errlen) {
  georeport_params scratch = m->p;
  for (size_t i = 0; i < registry_count(); i++) {
    const registry_param *r = registry_at(i);
    char why[256];
    if (is_alias(r) ||
        registry_set(&scratch, r, registry_get(&m->p, r), why, sizeof why) ==
            0)
      continue;
    snprintf(err, errlen, "cannot save: %s: %s", r->name, why);
    return 1;
  }
  return 0;
}

/* A libconfig float token: "500000" would read back as an integer. */
static void float_token(double v, char *buf, size_t len) {
  cfg_format_exact(v, buf, len);
  if (!strpbrk(buf, ".eE")) strncat(buf, ".0", len - strlen(buf) - 1);
}

static void write_quoted(FILE *f, const char *s) {
  fputc('"', f);
  for (; *s; s++) {
    if (*s == '"' || *s == '\\') fputc('\\', f);
    fputc(*s, f);
  }
  fputc('"', f);
}

/* The help line above each value, so the file documents itself. */
static void write_param(FILE *f, const registry_param *r, double v) {
  char value[64];
  if (r->kind == PARAM_CHOICE) {
    cfg_choice_list(r, value, sizeof value);
    fprintf(f, "  # %s (%s)\n  %s = \"%s\";\n", r->help, value, r->name,
            registry_choice_name(r, (int)v));
    return;
  }
  float_token(v, value, sizeof value);
  fprintf(f, "  # %s [%s]\n  %s = %s;\n", r->help,
          r->unit[0] ? r->unit : "1", r->name, value);
}

static void write_mission(FILE *f, const mission *m) {
  fprintf(f, "# georeport mission (format version %d).  Values are SI; see\n"
             "# georeport --list-params for units, ranges and help.\n"
             "version = %d;\n\nmission = {\n",
          MISSION_FORMAT_VERSION, MISSION_FORMAT_VERSION);
  const char *group = NULL;
  for (size_t i = 0; i < registry_count(); i++) {
    const registry_param *r = registry_at(i);
    if (is_alias(r)) continue;
    if (!group || strcmp(group, r->group) != 0)
      fprintf(f, "%s  # ---- %s ----\n", group ? "\n" : "", r->group);
    group = r->group;
    write_param(f, r, registry_get(&m->p, r));
  }
  fprintf(f, "};\n");
  if (m->nformations <= 0) return;
  fprintf(f, "\nformations = (");
  for (int i = 0; i < m->nformations; i++) {
    fprintf(f, "%s", i ? ", " : " ");
    write_quoted(f, m->formations[i]);
  }
  fprintf(f, " );\n");
}

/* The mode a new file would get (umask applied), or the target's own. */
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

static int save_failed(const char *tmp, const char *what, const char *path,
                       char *err, size_t errlen) {
  snprintf(err, errlen, "%s: cannot save (%s): %s", path, what,
           strerror(errno));
  if (tmp) unlink(tmp);
  return 1;
}

/* Writes, flushes and syncs m into the open temporary file. */
static int write_temp(int fd, const char *tmp, const char *path,
                      const mission *m, char *err, size_t errlen) {
  FILE *f = fdopen(fd, "w");
  if (!f) {
    int e = errno;
    close(fd);
    errno = e;
    return save_failed(tmp, "fdopen", path, err, errlen);
  }
  write_mission(f, m);
  if (ferror(f) || fflush(f) != 0 || fsync(fileno(f)) != 0) {
    int e = errno ? errno : EIO;
    fclose(f);
    errno = e;
    return save_failed(tmp, "write", path, err, errlen);
  }
  if (fclose(f) != 0) return save_failed(tmp, "close", path, err, errlen);
  return 0;
}

int mission_save(const char *path, const mission *m, char *err,
                 size_t errlen) {
  if (validate(m, err, errlen)) return 1;
  size_t n = strlen(path) + sizeof ".tmp-XXXXXX";
  char *tmp = malloc(n);
  if (!tmp) return save_failed(NULL, "memory", path, err, errlen);
  snprintf(tmp, n, "%s.tmp-XXXXXX", path);
  int fd = mkstemp(tmp);
  int rc;
  if (fd < 0)
    rc = save_failed(NULL, "temporary file", path, err, errlen);
  else if (fchmod(fd, target_mode(path)) != 0) {
    rc = save_failed(tmp, "chmod", path, err, errlen);
    close(fd);
  } else
    rc = write_temp(fd, tmp, path, m, err, errlen);
  if (rc == 0 && rename(tmp, path) != 0)
    rc = save_failed(tmp, "rename", path, err, errlen);
  if (rc == 0) sync_directory(path);
  free(tmp);
  return rc;
}
