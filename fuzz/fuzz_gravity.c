/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* libFuzzer harness: gravity-field files (--gravity-file), each input read
 * by both parsers, ICGEM .gfc and CSV.  Any input must load or be refused,
 * without a crash, a leak or a hang. */
#include "fuzz_input.h"
#include "config/gravity_file.h"

/* The degree --sim3d asks for by default is far lower; 60 lets the
 * fuzzer reach the skipping of coefficients above it and the allocation
 * of a sizeable field, while keeping one run fast. */
#define FUZZ_NMAX 60

static void load(int (*loader)(const char *, int, sim3d_field *, char *,
                               size_t),
                 const uint8_t *data, size_t size, const char *ext) {
  const char *path = fuzz_input_file(data, size, ext);
  if (!path) return;
  sim3d_field f;
  char err[512];
  if (loader(path, FUZZ_NMAX, &f, err, sizeof err) == 0) sim3d_field_free(&f);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  load(gravity_file_load_gfc, data, size, "gfc");
  load(gravity_file_load_csv, data, size, "csv");
  return 0;
}
