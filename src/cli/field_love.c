/* The shipped load Love numbers (data/love_numbers.txt): "degree k'_l"
 * per line, '#' comments.  A malformed file is refused with FILE:LINE. */
#include "config.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "georeport/datadir.h"
#include "georeport/field.h"

#define LOVE_MAX_ROWS 512

static int parse_rows(FILE *fp, const char *path, int *deg, double *k, int *n) {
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
      cli_error("%s:%d: expected 'degree k_l'", path, lineno);
      return CLI_EXIT_USAGE;
    }
    (*n)++;
  }
  return 0;
}

int cli_field_love(int degree, double *love) {
  char path[1024];
  if (!datadir_find("data", "love_numbers.txt", path, sizeof path)) {
    char where[1024];
    datadir_describe("data", where, sizeof where);
    cli_error("love_numbers.txt not found in %s", where);
    return CLI_EXIT_FAILURE;
  }
  FILE *fp = fopen(path, "r");
  if (!fp) {
    cli_error("%s: cannot open", path);
    return CLI_EXIT_FAILURE;
  }
  int deg[LOVE_MAX_ROWS], n;
  double k[LOVE_MAX_ROWS];
  int status = parse_rows(fp, path, deg, k, &n);
  fclose(fp);
  if (!status && field_love_interpolate(deg, k, n, degree, love) != 0) {
    cli_error("%s: degrees must start at 0 and ascend", path);
    status = CLI_EXIT_USAGE;
  }
  return status;
}
