/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The one table of the 3D simulation's settings (sim3d_config): name,
 * command-line option, unit, valid range, help.  `--sim3d`'s options,
 * a report's `simulation` group, `georeport --help` and the table of
 * doc/sim3d.md all read it, as the mission's parameters read
 * registry.h; no other file lists these settings or their limits.
 * Defaults are sim3d_config_default's. */
#ifndef GEOREPORT_SIM3D_SETTINGS_H
#define GEOREPORT_SIM3D_SETTINGS_H
#include <stddef.h>
#include <stdio.h>
#include "sim3d/sim3d.h"

typedef enum {
  SIM3D_SET_INT = 0,   /* int, integer in [min, max]             */
  SIM3D_SET_SEED,      /* unsigned long, integer in [min, max]   */
  SIM3D_SET_REAL,      /* double [unit], (min, max]              */
  SIM3D_SET_BOOL,      /* int 0/1; a command-line flag           */
  SIM3D_SET_COEF,      /* sim3d_coef, "C55" / "C:12:3"           */
  SIM3D_SET_CHOICE     /* int, index into choices               */
} sim3d_setting_kind;

/* Room for the table's rows (an array per setting, as in cli_options). */
#define SIM3D_SETTINGS_MAX 24

/* Where a setting is offered. */
#define SIM3D_SET_CLI 1
#define SIM3D_SET_REPORT 2

typedef struct {
  const char *key;       /* report key: "realisations"             */
  const char *option;    /* command line: "--realisations"         */
  const char *metavar;   /* "K"; NULL for a flag                   */
  int kind;              /* sim3d_setting_kind                     */
  const char *unit;      /* SI unit of a real ("s"), else ""       */
  double min, max;       /* inclusive; a real's min is exclusive   */
  size_t offset;         /* into sim3d_config                      */
  const char *const *choices; /* SIM3D_SET_CHOICE: NULL-terminated */
  int where;             /* SIM3D_SET_CLI | SIM3D_SET_REPORT       */
  const char *help;      /* one line                               */
} sim3d_setting;

size_t sim3d_setting_count(void);
const sim3d_setting *sim3d_setting_at(size_t i);
/* By report key or by option ("--arc"); NULL if none. */
const sim3d_setting *sim3d_setting_find(const char *key);
const sim3d_setting *sim3d_setting_by_option(const char *option);

/* Checks and stores a value: text as typed on the command line (a
 * number, a coefficient name, a choice name; flags take "1"), or a
 * number v (integers, reals in the unit, booleans 0/1, choice index).
 * 0, or -1 with "expected ..., got ..." in err (no setting name: the
 * caller prefixes its own, "--arc" or "FILE:LINE: simulation.arc"). */
int sim3d_setting_parse(const sim3d_setting *s, const char *text,
                        sim3d_config *c, char *err, size_t errlen);
int sim3d_setting_set(const sim3d_setting *s, double v, sim3d_config *c,
                      char *err, size_t errlen);

/* The constraints between settings (coefficient within the degree,
 * enough samples for the fitted parameters, ...) on a config whose
 * nsat and obs are final.  0, or -1 with the setting to blame in
 * *which and the problem in err. */
int sim3d_settings_check(const sim3d_config *c, const sim3d_setting **which,
                         char *err, size_t errlen);

/* The value of setting s in c as text ("86400 s", "C55", "on"). */
void sim3d_setting_format(const sim3d_setting *s, const sim3d_config *c,
                          char *buf, size_t len);
/* "  --realisations K    ..." lines of `georeport --help` for the
 * command-line settings, and the Markdown table of doc/sim3d.md (between
 * its sim3d-settings markers). */
void sim3d_settings_write_help(FILE *fp);
void sim3d_settings_write_doc(FILE *fp);

#endif
