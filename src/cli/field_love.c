/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The shipped load Love numbers for --field (love_file.h): a malformed
 * file is bad input (exit 2), a missing one a failure (exit 1). */
#include "config.h"

#include <gsl/gsl_errno.h>

#include "cli.h"
#include "config/love_file.h"

int cli_field_love(int degree, double *love) {
  char err[1200];
  int st = love_file_load(degree, love, err, sizeof err);
  if (!st) return 0;
  cli_error("%s", err);
  return st == GSL_EINVAL ? CLI_EXIT_USAGE : CLI_EXIT_FAILURE;
}
