/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Loaders of gravity-field coefficient files (gravity_file.h).
 *
 * Both formats go through the same coefficient pass: the file is read
 * twice (the header fixes the degree range, the second pass fills the
 * field), so that a field is only allocated once its size is known and a
 * bad line anywhere is reported before anything is returned. */
#define _GNU_SOURCE /* strcasecmp */
#include "config/gravity_file.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <unistd.h>

#define LINE_MAX_LEN 4096

typedef struct {
  const char *path;
  FILE *fp;
  long line;
  char buf[LINE_MAX_LEN];
  char *err;
  size_t errlen;
} reader;

static int fail(reader *r, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static int fail(reader *r, const char *fmt, ...) {
  char msg[512];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  snprintf(r->err, r->errlen, "%s:%ld: %s", r->path, r->line, msg);
  return GRAVITY_FILE_EBADINPUT;
}

/* Next line into r->buf (0), end of file (1), or an error (-1, *status
 * set).  Read by bytes, so that a NUL byte is seen as what it is (a
 * binary file) and no line can grow without bound. */
static int next_line(reader *r, int *status) {
  size_t n = 0;
  int c = EOF;
  while (n < LINE_MAX_LEN - 1 && (c = getc(r->fp)) != EOF) {
    if (c == '\0') {
      r->line++;
      *status = fail(r, "NUL byte at column %zu: not a text file", n + 1);
      return -1;
    }
    r->buf[n++] = (char)c;
    if (c == '\n') break;
  }
  if (n == 0 && c == EOF) return 1;
  r->line++;
  r->buf[n] = '\0';
  if (n == LINE_MAX_LEN - 1 && r->buf[n - 1] != '\n') {
    *status = fail(r, "line longer than %d characters", LINE_MAX_LEN - 2);
    return -1;
  }
  return 0;
}

/* Opens path for reading if it is a regular file: a directory, a device
 * (/dev/zero never ends) or a FIFO (which would block until a writer
 * comes) is refused before a byte is read. */
static FILE *open_regular(const char *path, char *err, size_t errlen) {
  int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    snprintf(err, errlen, "%s: %s", path, strerror(errno));
    return NULL;
  }
  struct stat st;
  if (fstat(fd, &st) != 0) {
    snprintf(err, errlen, "%s: %s", path, strerror(errno));
    close(fd);
    return NULL;
  }
  if (!S_ISREG(st.st_mode)) {
    snprintf(err, errlen, "%s: not a regular file (%s)", path,
             S_ISDIR(st.st_mode)    ? "a directory"
             : S_ISFIFO(st.st_mode) ? "a FIFO"
             : S_ISCHR(st.st_mode)  ? "a character device"
             : S_ISBLK(st.st_mode)  ? "a block device"
             : S_ISSOCK(st.st_mode) ? "a socket"
                                    : "of another kind");
    close(fd);
    return NULL;
  }
  FILE *fp = fdopen(fd, "r");
  if (!fp) {
    snprintf(err, errlen, "%s: %s", path, strerror(errno));
    close(fd);
  }
  return fp;
}

/* Fortran 'D' exponents appear in older .gfc files. */
static int parse_real(char *tok, double *v) {
  if (!tok) return 0;
  for (char *p = tok; *p; p++)
    if (*p == 'D' || *p == 'd') *p = 'e';
  char *end;
  errno = 0;
  *v = strtod(tok, &end);
  return end != tok && !*end && !errno && isfinite(*v);
}

static int parse_int(const char *tok, long *v) {
  if (!tok) return 0;
  char *end;
  errno = 0;
  *v = strtol(tok, &end, 10);
  return end != tok && !*end && !errno;
}

/* A header value inside the physical range the simulation accepts
 * (gravity_file.h): a GM of 1e-300 or a radius of 1e300 parses as a
 * number but flies no orbit. */
static int check_range(reader *r, const char *field, const char *unit, double v,
                       double lo, double hi) {
  if (v >= lo && v <= hi) return 0;
  return fail(r, "%s %g %s is outside the accepted range %g to %g %s", field, v, unit,
              lo, hi, unit);
}

typedef struct {
  double gm, radius, omega;
  long nmax, mmax;
} header;

/* One coefficient line already split: checks and stores. seen marks
 * duplicates over the whole file (degrees up to h->nmax). */
static int store(reader *r, const header *h, char **tok, sim3d_field *f,
                 unsigned char *seen) {
  long n, m;
  double c, s;
  if (!tok[0] || !tok[1] || !tok[2] || !tok[3])
    return fail(r, "truncated line: expected n, m, C and S");
  if (!parse_int(tok[0], &n) || !parse_int(tok[1], &m))
    return fail(r, "degree and order must be integers");
  if (n < 0 || n > h->nmax || m < 0 || m > n || m > h->mmax)
    return fail(r, "degree %ld order %ld out of range (max degree %ld, order %ld)",
                n, m, h->nmax, h->mmax);
  if (!parse_real(tok[2], &c) || !parse_real(tok[3], &s))
    return fail(r, "C and S must be finite numbers");
  if (fabs(c) > GRAVITY_FILE_COEF_MAX || fabs(s) > GRAVITY_FILE_COEF_MAX)
    return fail(r, "%s = %g (n = %ld, m = %ld): a fully normalised coefficient "
                "lies within +-%g",
                fabs(c) > GRAVITY_FILE_COEF_MAX ? "C" : "S",
                fabs(c) > GRAVITY_FILE_COEF_MAX ? c : s, n, m, GRAVITY_FILE_COEF_MAX);
  size_t i = sim3d_index((int)n, (int)m);
  if (seen[i]) return fail(r, "duplicate coefficient n = %ld, m = %ld", n, m);
  seen[i] = 1;
  if (f && n <= f->nmax) {
    f->c[i] = c;
    f->s[i] = s;
  }
  return 0;
}

/* Splits on commas and white space, at most max tokens. */
static int split(char *line, char **tok, int max) {
  int n = 0;
  for (char *p = strtok(line, ", \t\r\n"); p && n < max; p = strtok(NULL, ", \t\r\n"))
    tok[n++] = p;
  for (int i = n; i < max; i++) tok[i] = NULL;
  return n;
}

/* ICGEM header: keywords up to end_of_head. */
static int read_gfc_header(reader *r, header *h) {
  int status = 0, have_gm = 0, have_r = 0, have_n = 0;
  h->omega = SIM3D_OMEGA;
  for (;;) {
    int e = next_line(r, &status);
    if (e < 0) return status;
    if (e > 0) return fail(r, "no end_of_head line");
    char *tok[3];
    if (split(r->buf, tok, 3) == 0) continue;
    if (strcmp(tok[0], "end_of_head") == 0) break;
    if (strcmp(tok[0], "earth_gravity_constant") == 0) {
      if (!parse_real(tok[1], &h->gm))
        return fail(r, "earth_gravity_constant: expected a number");
      int st = check_range(r, "earth_gravity_constant", "m^3 s^-2", h->gm,
                           GRAVITY_FILE_GM_MIN, GRAVITY_FILE_GM_MAX);
      if (st) return st;
      have_gm = 1;
    } else if (strcmp(tok[0], "radius") == 0) {
      if (!parse_real(tok[1], &h->radius))
        return fail(r, "radius: expected a number");
      int st = check_range(r, "radius", "m", h->radius, GRAVITY_FILE_RADIUS_MIN,
                           GRAVITY_FILE_RADIUS_MAX);
      if (st) return st;
      have_r = 1;
    } else if (strcmp(tok[0], "max_degree") == 0) {
      if (!parse_int(tok[1], &h->nmax) || h->nmax < 0 || h->nmax > SIM3D_MAX_DEGREE)
        return fail(r, "max_degree: expected an integer from 0 to %d", SIM3D_MAX_DEGREE);
      have_n = 1;
    } else if (strcmp(tok[0], "norm") == 0) {
      if (!tok[1] || strcmp(tok[1], "fully_normalized") != 0)
        return fail(r, "norm '%s': only fully_normalized coefficients are supported",
                    tok[1] ? tok[1] : "");
    }
  }
  if (!have_gm || !have_r || !have_n)
    return fail(r, "header lacks %s", !have_gm ? "earth_gravity_constant"
                                      : !have_r ? "radius" : "max_degree");
  h->mmax = h->nmax;
  return 0;
}

static int read_csv_header(reader *r, header *h) {
  int status = 0;
  int e = next_line(r, &status);
  if (e < 0) return status;
  if (e > 0) return fail(r, "empty file: expected the header line");
  char *tok[8];
  long flag;
  if (split(r->buf, tok, 8) < 6)
    return fail(r, "truncated header: expected R, GM, omega, nmax, mmax, normalised flag");
  if (!parse_real(tok[0], &h->radius) || !parse_real(tok[1], &h->gm) ||
      !parse_real(tok[2], &h->omega))
    return fail(r, "header: R, GM and omega must be numbers");
  int st = check_range(r, "R", "m", h->radius, GRAVITY_FILE_RADIUS_MIN,
                       GRAVITY_FILE_RADIUS_MAX);
  if (!st) st = check_range(r, "GM", "m^3 s^-2", h->gm, GRAVITY_FILE_GM_MIN,
                            GRAVITY_FILE_GM_MAX);
  if (!st) st = check_range(r, "omega", "rad/s", h->omega, 0.0, GRAVITY_FILE_OMEGA_MAX);
  if (st) return st;
  if (!parse_int(tok[3], &h->nmax) || !parse_int(tok[4], &h->mmax) ||
      h->nmax < 0 || h->nmax > SIM3D_MAX_DEGREE || h->mmax < 0 || h->mmax > h->nmax)
    return fail(r, "header: nmax and mmax must be integers, mmax <= nmax <= %d",
                SIM3D_MAX_DEGREE);
  if (!parse_int(tok[5], &flag) || flag != 1)
    return fail(r, "header: normalised flag must be 1 (fully normalised), got '%s'",
                tok[5]);
  return 0;
}

/* Coefficient lines to the end of the file. */
static int read_coefficients(reader *r, const header *h, int gfc, int nmax_wanted,
                             sim3d_field *f) {
  int want = nmax_wanted < h->nmax ? nmax_wanted : (int)h->nmax;
  unsigned char *seen = calloc(sim3d_ncoef((int)h->nmax), 1);
  sim3d_field full;
  int status = seen ? sim3d_field_init(&full, want) : 1;
  if (status) {
    free(seen);
    snprintf(r->err, r->errlen, "%s: out of memory", r->path);
    return 1;
  }
  full.c[0] = 0.0; /* C00 comes from the file like every other one */
  full.gm = h->gm;
  full.radius = h->radius;
  full.omega = h->omega;
  long top = -1;
  for (;;) {
    int e = next_line(r, &status);
    if (e) break;
    char *tok[7];
    int nt = split(r->buf, tok, 7);
    if (nt == 0 || tok[0][0] == '#') continue;
    char **ct = tok;
    if (gfc) {
      if (strcmp(tok[0], "gfc") != 0) {
        status = fail(r, "unsupported key '%s' (only gfc lines)", tok[0]);
        break;
      }
      ct = tok + 1;
    }
    status = store(r, h, ct, &full, seen);
    if (status) break;
    long n = strtol(ct[0], NULL, 10);
    if (n > top) top = n;
  }
  if (!status && top < 0) status = fail(r, "no coefficients");
  if (!status) {
    status = sim3d_field_copy(f, &full, top < want ? (int)top : want);
    if (status) {
      snprintf(r->err, r->errlen, "%s: out of memory", r->path);
      status = 1;
    }
  }
  sim3d_field_free(&full);
  free(seen);
  return status;
}

static int load(const char *path, int gfc, int nmax_wanted, sim3d_field *f,
                char *err, size_t errlen) {
  reader r = {.path = path, .err = err, .errlen = errlen};
  memset(f, 0, sizeof *f);
  if (nmax_wanted < 0) nmax_wanted = SIM3D_MAX_DEGREE;
  r.fp = open_regular(path, err, errlen);
  if (!r.fp) return GRAVITY_FILE_EBADINPUT;
  header h;
  int status = gfc ? read_gfc_header(&r, &h) : read_csv_header(&r, &h);
  if (!status) status = read_coefficients(&r, &h, gfc, nmax_wanted, f);
  if (!status && ferror(r.fp)) {
    snprintf(err, errlen, "%s: read error", path);
    status = GRAVITY_FILE_EBADINPUT;
  }
  fclose(r.fp);
  return status;
}

int gravity_file_load_gfc(const char *path, int nmax_wanted, sim3d_field *f,
                          char *err, size_t errlen) {
  return load(path, 1, nmax_wanted, f, err, errlen);
}

int gravity_file_load_csv(const char *path, int nmax_wanted, sim3d_field *f,
                          char *err, size_t errlen) {
  return load(path, 0, nmax_wanted, f, err, errlen);
}

int gravity_file_load(const char *path, int nmax_wanted, sim3d_field *f,
                      char *err, size_t errlen) {
  size_t n = strlen(path);
  int csv = n >= 4 && strcasecmp(path + n - 4, ".csv") == 0;
  return load(path, !csv, nmax_wanted, f, err, errlen);
}
