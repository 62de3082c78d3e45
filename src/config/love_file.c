/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The shipped load Love numbers: read and interpolate; a malformed file
 * is refused with FILE:LINE.  Shared by --field and libgeoreport. */
#include "config.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "config/datadir.h"
#include "field/field.h"
#include "config/love_file.h"

#define LOVE_MAX_ROWS 512

static int parse_rows(FILE *fp, const char *path, int *deg, double *k, int *n,
                      char *err, size_t errlen) {
  char line[256];
  int lineno = 0;
  *n = 0;
  while (fgets(line, sizeof line, fp)) {
    lineno++;
    char *hash = strchr(line, '#');
    if (hash) *hash = '\0';
    if (strspn(line, " \t\r\n") == strlen(line)) continue;
    char extra;
    if (*n == LOVE_MAX_ROWS ||
        sscanf(line, "%d %lf %c", &deg[*n], &k[*n], &extra) != 2) {
      snprintf(err, errlen, "%s:%d: expected 'degree k_l'", path, lineno);
      return GSL_EINVAL;
    }
    (*n)++;
  }
  return 0;
}

int love_file_load(int degree, double *love, char *err, size_t errlen) {
  char path[1024];
  if (!datadir_find("data", "love_numbers.txt", path, sizeof path)) {
    char where[1024];
    datadir_describe("data", where, sizeof where);
    snprintf(err, errlen, "love_numbers.txt not found in %s", where);
    return GSL_EFAILED;
  }
  FILE *fp = fopen(path, "r");
  if (!fp) {
    snprintf(err, errlen, "%s: cannot open", path);
    return GSL_EFAILED;
  }
  int deg[LOVE_MAX_ROWS], n;
  double k[LOVE_MAX_ROWS];
  int status = parse_rows(fp, path, deg, k, &n, err, errlen);
  fclose(fp);
  if (!status && field_love_interpolate(deg, k, n, degree, love) != 0) {
    snprintf(err, errlen, "%s: degrees must start at 0 and ascend", path);
    status = GSL_EINVAL;
  }
  return status;
}
