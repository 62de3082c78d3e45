/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Presets: mission files shipped in presets/ and installed in
 * $(pkgdatadir)/presets.  Names and help lines are compiled in so that
 * --list-presets works without the files; a test keeps this table and
 * the files' "# help:" lines in step. */
#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "config_internal.h"
#include "config/datadir.h"
#include "config/mission.h"

static const struct {
  const char *name, *help;
} presets[] = {
    {"grace-fo",
     "GRACE-FO today: 500 km orbit, 200 km arms, a0 = 1e-10 (the default)"},
    {"grace-next", "next-generation GRACE accelerometer: a0 = 1e-12"},
    {"lisa-grade", "LISA-grade accelerometer: a0 = 1e-15"},
    {"quantum-limited",
     "quantum-noise limited: 25 cm apertures, 7 dB squeezing, 2 km arms, "
     "no AN or LPN"},
    {"low-orbit",
     "low orbit of apen:SNLreq: 50 km, 10 m separation, free-falling test "
     "masses (a0 = 0)"},
};

#define NPRESETS (sizeof presets / sizeof presets[0])

size_t mission_preset_count(void) { return NPRESETS; }

const char *mission_preset_name(size_t i) {
  return i < NPRESETS ? presets[i].name : NULL;
}

const char *mission_preset_help(size_t i) {
  return i < NPRESETS ? presets[i].help : NULL;
}

/* A preset name is a file name stem, never a path. */
static int valid_name(const char *name) {
  if (!name[0]) return 0;
  for (const char *p = name; *p; p++)
    if (!isalnum((unsigned char)*p) && *p != '-' && *p != '_') return 0;
  return 1;
}

static int find_preset(const char *name, char *path, size_t len) {
  char file[96];
  snprintf(file, sizeof file, "%s.cfg", name);
  return datadir_find("presets", file, path, len);
}

static int not_found(const char *name, char *err, size_t errlen) {
  cfg_suggestion s;
  cfg_suggest_init(&s);
  char known[256] = "";
  for (size_t i = 0; i < NPRESETS; i++) {
    cfg_suggest_try(&s, name, presets[i].name);
    size_t n = strlen(known);
    snprintf(known + n, sizeof known - n, "%s%s", i ? ", " : "",
             presets[i].name);
  }
  const char *best = cfg_suggest_result(&s, name);
  snprintf(err, errlen, "unknown preset '%s'%s%s%s (known: %s)", name,
           best ? "; did you mean '" : "", best ? best : "", best ? "'?" : "",
           known);
  return 2;
}

static int builtin_missing(const char *name, char *err, size_t errlen) {
  char where[512];
  datadir_describe("presets", where, sizeof where);
  snprintf(err, errlen,
           "preset '%s' is not installed (looked in %s; set "
           "GEOREPORT_DATADIR)",
           name, where);
  return 2;
}

/* A preset is a complete mission: it starts from the defaults (grace-fo)
 * and the file states what differs, so the result never depends on what
 * m held before. */
int mission_load_preset(const char *name, mission *m, char *err,
                        size_t errlen) {
  char path[1024];
  if (!valid_name(name) || !find_preset(name, path, sizeof path)) {
    for (size_t i = 0; i < NPRESETS; i++)
      if (strcmp(name, presets[i].name) == 0)
        return builtin_missing(name, err, errlen);
    return not_found(name, err, errlen);
  }
  mission fresh;
  mission_defaults(&fresh);
  int rc = mission_load(path, &fresh, err, errlen);
  if (rc == 0) *m = fresh;
  return rc;
}
