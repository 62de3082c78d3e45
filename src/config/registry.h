/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The one parameter registry: name, symbol, unit, default, valid range,
 * stepping, group and help line of every mission parameter.  The config
 * loader, --set, the TUI editor, figure labels and the docs all read it;
 * no other file lists parameters. */
#ifndef GEOREPORT_REGISTRY_H
#define GEOREPORT_REGISTRY_H
#include <stddef.h>
#include "model/params.h"

typedef enum { PARAM_REAL = 0, PARAM_CHOICE = 1 } param_kind_t;
typedef enum { STEP_LOG = 0, STEP_LINEAR = 1 } param_step_t;

typedef struct {
  const char *name;     /* "a0"                                        */
  const char *symbol;   /* Pango markup: "a<sub>0</sub>"                */
  const char *ascii;    /* plain text: "a_0"                            */
  const char *unit;     /* "m s^-2 Hz^-1/2" ("" for dimensionless)      */
  const char *group;    /* "orbit", "accelerometer", "laser", "optics",
                           "tdi", "non-gravitational", "band",
                           "conventions"                                */
  const char *help;     /* one line                                     */
  int kind;             /* param_kind_t                                 */
  size_t offset;        /* into georeport_params                        */
  size_t offset2;       /* second field set together ("L"), or
                           REGISTRY_NO_OFFSET                           */
  double def, min, max; /* valid range, inclusive                      */
  int step;             /* param_step_t                                 */
  double lin_step;      /* linear step; log parameters step by quarter
                           decades                                      */
  int zero_ok;          /* a log parameter that may be exactly 0        */
  const char *const *choices; /* PARAM_CHOICE: NULL-terminated names,
                                 index = stored int value             */
} registry_param;

#define REGISTRY_NO_OFFSET ((size_t)-1)

size_t registry_count(void);
const registry_param *registry_at(size_t i);
const registry_param *registry_find(const char *name);
/* Nearest known name (edit distance), for "did you mean" messages. */
const char *registry_suggest(const char *name);

void registry_defaults(georeport_params *p);
double registry_get(const georeport_params *p, const registry_param *r);
/* Validates (range, NaN, Inf) and stores; message in err on failure. */
int registry_set(georeport_params *p, const registry_param *r, double v,
                 char *err, size_t errlen);

/* Parses a value as typed by a user: "200 km", "25mW", "7 dB", "1e-12",
 * "5 mm", "0.3 Gt", "thermal" (choices).  Locale-independent.  The unit suffix must
 * match the parameter's dimension. */
int registry_parse(const registry_param *r, const char *text, double *out,
                   char *err, size_t errlen);
/* Formats a value in engineering notation with its unit: "200 km",
 * "25 mW", "1.0e-12 m s^-2 Hz^-1/2", or the choice name. */
void registry_format(const registry_param *r, double v, char *buf,
                     size_t len);
/* A mass in the unit a reader pictures: "333 Mt", "1.44 Gt", "950 t"
 * (four significant digits; kg below a tonne and above 1000 Gt). */
void registry_format_mass(double kg, char *buf, size_t len);
/* Constraints between parameters that are each valid alone (the band
 * fmin .. fmax of the MDM integral).  Returns 0, or -1 with the problem
 * in err and the names of the parameters involved in names (NULL after
 * the last). */
#define REGISTRY_MAX_INVOLVED 4
int registry_check(const georeport_params *p,
                   const char *names[REGISTRY_MAX_INVOLVED + 1], char *err,
                   size_t errlen);
/* Whether the parameter name (an alias such as L included) is among
 * names, as registry_check fills them. */
int registry_involves(const char *const *names, const char *name);
/* The same for the name of a "name=value" assignment (--set syntax). */
int registry_assignment_involves(const char *const *names,
                                 const char *assignment);
/* Applies each "name=value" of sets in order, then registry_check;
 * "--set NAME=VALUE: NAME: problem" names the last assignment that takes
 * part in a broken constraint.  0 or -1. */
int registry_apply_overrides(georeport_params *p, const char *const *sets,
                             int n, char *err, size_t errlen);
/* "name=value" override (the --set syntax). */
int registry_apply_override(georeport_params *p, const char *assignment,
                            char *err, size_t errlen);

/* Name of choice value v of r, or NULL. */
const char *registry_choice_name(const registry_param *r, int v);

#endif
