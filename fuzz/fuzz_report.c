/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* libFuzzer harness: report files (report_load, --batch -r FILE).  Any
 * input must load or be refused, without a crash, a leak or a hang. */
#include "fuzz_input.h"
#include "report/report.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  const char *path = fuzz_input_file(data, size, "cfg");
  if (!path) return 0;
  report r;
  char err[512];
  if (report_load(path, &r, err, sizeof err) == 0) report_free(&r);
  return 0;
}
