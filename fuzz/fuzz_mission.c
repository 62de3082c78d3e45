/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* libFuzzer harness: mission files (mission_load_string, the parser of
 * -c FILE and of the presets).  Any input must load or be refused with a
 * message, without a crash, a leak or a hang. */
#include <stdlib.h>

#include "fuzz_input.h"
#include "config/mission.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  char *text = fuzz_input_string(data, size);
  if (!text) return 0;
  mission m;
  mission_defaults(&m);
  char err[512];
  mission_load_string(text, "fuzz.cfg", &m, err, sizeof err);
  free(text);
  return 0;
}
