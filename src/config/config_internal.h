/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Helpers shared by the sources in src/config beyond the public
 * config/cfgdoc.h.  Everything is locale-independent: mission files and
 * --set values must mean the same under de_DE (decimal comma) as under C. */
#ifndef GEOREPORT_CONFIG_INTERNAL_H
#define GEOREPORT_CONFIG_INTERNAL_H
#include <stddef.h>

#include "config/cfgdoc.h"
#include "config/registry.h"

/* ---- choices (units.c) ---- */
/* "thermal, requirement, none" */
void cfg_choice_list(const registry_param *r, char *buf, size_t len);

/* ---- the text before libconfig reads it (cfgscan.c) ---- */
/* Far above any georeport file (the paper's report has ~300 settings),
 * and low enough that libconfig's O(n^2) per group stays well under a
 * second: 20 groups of 500 settings parse in ~0.2 s. */
#define CFG_MAX_SETTINGS 10000
#define CFG_MAX_GROUP 500
#define CFG_STR_(x) #x
#define CFG_STR(x) CFG_STR_(x)
/* Refuses, as "label:line: problem" (status 2), a NUL byte, a string or
 * block comment that does not end, and more settings than the caps. */
int cfg_scan_text(const char *text, size_t n, const char *label, char *err,
                  size_t errlen);

#endif
