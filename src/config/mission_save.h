/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* What mission_save.c and its in-place updater (mission_save_update.c)
 * share: the exact value tokens and the text of one setting. */
#ifndef GEOREPORT_MISSION_SAVE_H
#define GEOREPORT_MISSION_SAVE_H
#include <stdio.h>
#include "config/mission.h"
#include "config/registry.h"

/* The alias "L" is not saved: L12 and L23 say it. */
int mission_save_is_alias(const registry_param *r);
/* v as libconfig reads it back bit for bit: "0.025", "500000.0",
 * "\"thermal\"" for a choice. */
void mission_save_value(const registry_param *r, double v, char *buf,
                        size_t len);
/* The help line and "name = value;", each line after indent. */
void mission_save_param(FILE *f, const char *indent, const registry_param *r,
                        double v);
/* ( "O2", "T3" ) */
void mission_save_formations(FILE *f, const mission *m);

/* The text of the existing mission file path with m's values: the
 * settings whose value differs from what the file gives (over the
 * defaults) get m's value in place, those the file lacks are added at
 * the end of its mission group, every other byte (comments, blank lines,
 * layout, order) is kept.  Returns 0 with *text (malloc'd); 1 when path
 * holds no mission file to update (absent, or not readable as one: it
 * is then written afresh); 2 with the problem in err when the update
 * cannot reproduce m (the file is then left alone). */
int mission_save_update(const char *path, const mission *m, char **text,
                        char *err, size_t errlen);

#endif
