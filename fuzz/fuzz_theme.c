/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* libFuzzer harness: theme files (theme_load on a path, --theme FILE).
 * Any input must load or be refused, without a crash, a leak or a hang. */
#include "fuzz_input.h"
#include "plot/theme.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  const char *path = fuzz_input_file(data, size, "theme");
  if (!path) return 0;
  theme t;
  char err[512];
  theme_load(path, &t, err, sizeof err);
  return 0;
}
