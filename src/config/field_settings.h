/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The one table of `--field`'s settings (issue 11): option, unit, valid
 * range, default, help.  field_cmd.c parses the command line through it,
 * `georeport --help` and doc/field.md's table (between its
 * field-settings markers) are written from it; no other file lists these
 * settings or their limits. */
#ifndef GEOREPORT_FIELD_SETTINGS_H
#define GEOREPORT_FIELD_SETTINGS_H
#include <stddef.h>
#include <stdio.h>
#include "field/field.h"

enum { FIELD_METHOD_NUMERICAL = 0, FIELD_METHOD_QUICK = 1 };

/* Everything --field is told besides the mission and the formations. */
typedef struct {
  field_settings s;    /* degree, arc, step, days, white ASD; Earth    */
  double threshold;    /* --ewh-threshold [m]                          */
  int method;          /* FIELD_METHOD_*                               */
} field_config;

typedef enum {
  FIELD_SET_INT = 0,   /* int in [min, max]                            */
  FIELD_SET_REAL,      /* double (min, max] [unit]                     */
  FIELD_SET_NOISE,     /* "white:ASD", ASD (min, max]: white_asd       */
  FIELD_SET_CHOICE     /* int, index into choices                      */
} field_setting_kind;

#define FIELD_SETTINGS_MAX 12

typedef struct {
  const char *option;  /* "--days"                                     */
  const char *metavar; /* "D"                                          */
  int kind;            /* field_setting_kind                           */
  const char *unit;    /* SI unit of a real, else ""                   */
  double min, max;     /* a real's min is exclusive                    */
  size_t offset;       /* into field_config                            */
  const char *const *choices; /* FIELD_SET_CHOICE: NULL-terminated     */
  const char *help;    /* one line                                     */
} field_setting;

/* The defaults (doc/field.md): degree 30, one-day arcs at 30 s, 3 days,
 * the formation's own noise, 1 cm, the numerical method; the Earth
 * constants of --sim3d. */
void field_config_default(field_config *c);

size_t field_setting_count(void);
const field_setting *field_setting_at(size_t i);
const field_setting *field_setting_by_option(const char *option);

/* Checks and stores text as typed.  0, or -1 with "expected ..., got
 * ..." in err (the caller prefixes the option). */
int field_setting_parse(const field_setting *s, const char *text, field_config *c,
                        char *err, size_t errlen);
/* Checks the value c holds for s as field_setting_parse checks text (a
 * white_asd of 0 is the formation's own noise): 0, or -1 with "expected
 * ..., got ..." in err.  For callers that fill a field_config in
 * themselves (libgeoreport's georeport_field). */
int field_setting_check(const field_setting *s, const field_config *c, char *err,
                        size_t errlen);
/* The constraints between settings (samples per arc, a whole arc in the
 * days).  0, or -1 with the setting to blame in *which and the problem
 * in err. */
int field_settings_check(const field_config *c, const field_setting **which,
                         char *err, size_t errlen);
/* The value of s in c as text ("86400 s", "quick", "own"). */
void field_setting_format(const field_setting *s, const field_config *c, char *buf,
                          size_t len);
/* The "--field options" lines of `georeport --help`, and the Markdown
 * table of doc/field.md. */
void field_settings_write_help(FILE *fp);
void field_settings_write_doc(FILE *fp);

#endif
