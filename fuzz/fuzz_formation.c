/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* libFuzzer harness: formation files (formation_load, --formation-file),
 * and what georeport does next with one that loads: compile it into the
 * engine.  Any input must load or be refused, without a crash, a leak or
 * a hang. */
#include "fuzz_input.h"
#include "model/engine.h"
#include "config/mission.h"

/* ~70 kB: static rather than on libFuzzer's stack. */
static formation_def def;

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  const char *path = fuzz_input_file(data, size, "cfg");
  if (!path) return 0;
  char err[512];
  if (formation_load(path, &def, err, sizeof err) != 0) return 0;
  engine_formation ef;
  if (engine_compile(&def, &ef, err, sizeof err) == 0)
    engine_formation_free(&ef);
  return 0;
}
