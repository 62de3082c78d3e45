/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Locale-independent formatting for the plot layer: the config layer's
 * "C"-locale printf (config/cfgdoc.h), under the plot layer's names. */
#include <stdarg.h>
#include <stdio.h>

#include "config/cfgdoc.h"
#include "plot_internal.h"

int plot_cfmt(char *buf, size_t len, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  int n = cfg_vsnprintf(buf, len, fmt, ap);
  va_end(ap);
  return n;
}

void plot_seterr(char *err, size_t errlen, const char *fmt, ...) {
  if (!err || errlen == 0) return;
  va_list ap;
  va_start(ap, fmt);
  cfg_vsnprintf(err, errlen, fmt, ap);
  va_end(ap);
}
