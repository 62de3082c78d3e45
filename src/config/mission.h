/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Mission files (libconfig): load, validate, save atomically.
 *
 *   version = 1;
 *   mission = { h = 500e3; L = 200e3; a0 = 1e-12; lpn_model = "thermal"; };
 *   formations = ( "O2", "T3" );          # optional: what to report
 *
 * Errors name the file, the line and the setting. */
#ifndef GEOREPORT_MISSION_H
#define GEOREPORT_MISSION_H
#include <stddef.h>
#include "model/formation.h"
#include "model/params.h"

#define MISSION_FORMAT_VERSION 1
#define MISSION_MAX_FORMATIONS 24

typedef struct {
  georeport_params p;
  int nformations;                               /* 0: all built-ins */
  char formations[MISSION_MAX_FORMATIONS][FORMATION_ID_LEN];
} mission;

void mission_defaults(mission *m);
/* Loads path over the values already in m (so a file may set only a few
 * parameters).  Returns 0, or 2 with "file:line: setting: problem" in err. */
int mission_load(const char *path, mission *m, char *err, size_t errlen);
/* Whether formation id exists for the caller: 1 or 0. */
typedef int (*mission_formation_known)(const char *id, const void *ctx);
/* known() for a formation_catalog (ctx; NULL: the built-ins alone). */
int mission_catalog_knows(const char *id, const void *catalog);
/* mission_load, and each id of the file's `formations` list must be
 * known(id, ctx): else "file:line: formations[N]: unknown formation 'ID'
 * (built in: ...)".  mission_load checks ids for form only. */
int mission_load_known(const char *path, mission *m,
                       mission_formation_known known, const void *ctx,
                       char *err, size_t errlen);
/* Same, from a string (used for presets and tests); name labels errors. */
int mission_load_string(const char *text, const char *name, mission *m,
                        char *err, size_t errlen);
/* Writes m to path (temporary file, fsync, rename).  An existing mission
 * file is edited in place: the values that differ from what it gives
 * are rewritten, missing settings added, its comments and layout kept
 * (mission_save_update.c); anything else is written afresh, every
 * parameter with its help line. */
int mission_save(const char *path, const mission *m, char *err,
                 size_t errlen);

/* Presets shipped in presets/NAME.cfg (installed in pkgdatadir). */
size_t mission_preset_count(void);
const char *mission_preset_name(size_t i);
const char *mission_preset_help(size_t i);
int mission_load_preset(const char *name, mission *m, char *err,
                        size_t errlen);

/* A user formation from a libconfig file (see formations/README). */
int formation_load(const char *path, formation_def *out, char *err,
                   size_t errlen);
/* The same for a formation that must be new: an id that known (or the
 * built-ins) already has is refused, "FILE: formation 'ID' is already
 * defined".  Returns 0 or 2. */
int formation_load_new(const char *path, const formation_catalog *known,
                       formation_def *out, char *err, size_t errlen);

#endif
