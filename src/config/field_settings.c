/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* --field's settings table (field_settings.h). */
#include "config/field_settings.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "config/cfgdoc.h"
#include "sim3d/sim3d.h"

#define OFF(member) offsetof(field_config, member)
#define DAY 86400.0
/* Samples per arc: field_run holds an arc's design in memory. */
#define FIELD_MAX_SAMPLES 10000000.0

static const char *const methods[] = {"numerical", "quick", NULL};

static const field_setting table[] = {
    {"--degree", "N", FIELD_SET_INT, "", FIELD_MIN_DEGREE, FIELD_MAX_DEGREE,
     OFF(s.degree), NULL, "maximum degree, 2..360"},
    {"--arc", "S", FIELD_SET_REAL, "s", 0, 366 * DAY, OFF(s.arc), NULL,
     "arc length (periodic, a bias each)"},
    {"--step", "S", FIELD_SET_REAL, "s", 0, DAY, OFF(s.step), NULL,
     "sampling interval (10 to 1e7 per arc)"},
    {"--days", "D", FIELD_SET_REAL, "days", 0, 36600, OFF(s.days), NULL,
     "span of the arcs (whole arcs)"},
    {"--noise", "white:ASD", FIELD_SET_NOISE, "m s^-2 Hz^-1/2", 0, 1e3,
     OFF(s.white_asd), NULL,
     "white noise of this ASD, not the formation's"},
    {"--ewh-threshold", "M", FIELD_SET_REAL, "m", 0, 1e3, OFF(threshold), NULL,
     "cumulative EWH error of the resolution"},
    {"--method", "NAME", FIELD_SET_CHOICE, "", 0, 1, OFF(method), methods,
     "numerical (every arc's normals) or quick (torus)"},
};

#define NSET (sizeof table / sizeof table[0])
_Static_assert(NSET <= FIELD_SETTINGS_MAX, "raise FIELD_SETTINGS_MAX");

void field_config_default(field_config *c) {
  field_config d = {{30, DAY, 30.0, 3.0, 0.0, SIM3D_GM, SIM3D_RADIUS, SIM3D_OMEGA},
                    0.01,
                    FIELD_METHOD_NUMERICAL};
  *c = d;
}

size_t field_setting_count(void) { return NSET; }

const field_setting *field_setting_at(size_t i) { return i < NSET ? &table[i] : NULL; }

const field_setting *field_setting_by_option(const char *option) {
  for (size_t i = 0; option && i < NSET; i++)
    if (strcmp(table[i].option, option) == 0) return &table[i];
  return NULL;
}

static void *member(field_config *c, const field_setting *s) {
  return (char *)c + s->offset;
}

static void describe(const field_setting *s, char *buf, size_t len) {
  switch (s->kind) {
    case FIELD_SET_INT:
      snprintf(buf, len, "an integer from %.0f to %.0f", s->min, s->max);
      break;
    case FIELD_SET_REAL:
      snprintf(buf, len, "a number above %g and at most %g %s", s->min, s->max, s->unit);
      break;
    case FIELD_SET_NOISE:
      snprintf(buf, len, "white:ASD, ASD above %g and at most %g %s", s->min, s->max,
               s->unit);
      break;
    default: {
      size_t n = (size_t)snprintf(buf, len, "one of");
      for (int i = 0; s->choices[i] && n < len; i++)
        n += (size_t)snprintf(buf + n, len - n, "%s %s", i ? "," : "", s->choices[i]);
    }
  }
}

static int refuse(const field_setting *s, const char *got, char *err, size_t errlen) {
  char what[160];
  describe(s, what, sizeof what);
  snprintf(err, errlen, "expected %s, got '%.40s'", what, got);
  return -1;
}

/* All of text one finite number, in the "C" locale as every number
 * georeport reads (cfg_strtod). */
static int number(const char *text, double *v) {
  char *end;
  errno = 0;
  *v = cfg_strtod(text, &end);
  return !errno && end != text && !*end && isfinite(*v);
}

/* Within s's range: an integer's closed, a real's open below. */
static int in_range(const field_setting *s, double v) {
  if (s->kind == FIELD_SET_INT || s->kind == FIELD_SET_CHOICE)
    return v == floor(v) && v >= s->min && v <= s->max;
  return v > s->min && v <= s->max;
}

int field_setting_parse(const field_setting *s, const char *text, field_config *c,
                        char *err, size_t errlen) {
  double v;
  if (s->kind == FIELD_SET_CHOICE) {
    for (int i = 0; s->choices[i]; i++)
      if (strcmp(text, s->choices[i]) == 0) return *(int *)member(c, s) = i, 0;
    return refuse(s, text, err, errlen);
  }
  const char *num = text;
  if (s->kind == FIELD_SET_NOISE) {
    if (strncmp(text, "white:", 6) != 0) return refuse(s, text, err, errlen);
    num = text + 6;
  }
  if (!number(num, &v)) return refuse(s, text, err, errlen);
  if (!in_range(s, v)) return refuse(s, text, err, errlen);
  if (s->kind == FIELD_SET_INT) *(int *)member(c, s) = (int)v;
  else *(double *)member(c, s) = v;
  return 0;
}

int field_setting_check(const field_setting *s, const field_config *c, char *err,
                        size_t errlen) {
  const void *p = (const char *)c + s->offset;
  int whole = s->kind == FIELD_SET_INT || s->kind == FIELD_SET_CHOICE;
  double v = whole ? *(const int *)p : *(const double *)p;
  if (s->kind == FIELD_SET_NOISE && v == 0) return 0; /* the formation's own */
  if (in_range(s, v)) return 0;
  char got[32];
  snprintf(got, sizeof got, "%.15g", v);
  return refuse(s, got, err, errlen);
}

int field_settings_check(const field_config *c, const field_setting **which,
                         char *err, size_t errlen) {
  double n = floor(c->s.arc / c->s.step + 1e-9);
  if (n < FIELD_MIN_SAMPLES || n > FIELD_MAX_SAMPLES) {
    snprintf(err, errlen, "%.0f samples per --arc; need %d to %.0f", n,
             FIELD_MIN_SAMPLES, FIELD_MAX_SAMPLES);
    *which = field_setting_by_option("--step");
    return -1;
  }
  if (c->s.days * DAY < c->s.arc * (1 - 1e-9)) {
    snprintf(err, errlen, "%g days hold no whole --arc of %g s", c->s.days, c->s.arc);
    *which = field_setting_by_option("--days");
    return -1;
  }
  return 0;
}

void field_setting_format(const field_setting *s, const field_config *c, char *buf,
                          size_t len) {
  const void *p = (const char *)c + s->offset;
  switch (s->kind) {
    case FIELD_SET_INT: snprintf(buf, len, "%d", *(const int *)p); break;
    case FIELD_SET_REAL: snprintf(buf, len, "%g %s", *(const double *)p, s->unit); break;
    case FIELD_SET_NOISE:
      if (*(const double *)p > 0) snprintf(buf, len, "white:%g", *(const double *)p);
      else snprintf(buf, len, "own");
      break;
    default: snprintf(buf, len, "%s", s->choices[*(const int *)p]);
  }
}

void field_settings_write_help(FILE *fp) {
  field_config d;
  field_config_default(&d);
  for (size_t i = 0; i < NSET; i++) {
    char head[48], def[64];
    snprintf(head, sizeof head, "%s %s", table[i].option, table[i].metavar);
    field_setting_format(&table[i], &d, def, sizeof def);
    fprintf(fp, "      %-20s%s%s (%s)\n", head, strlen(head) >= 20 ? "\n" : "",
            table[i].help, def);
  }
}

void field_settings_write_doc(FILE *fp) {
  field_config d;
  field_config_default(&d);
  fputs("| option | default | valid | meaning |\n|---|---|---|---|\n", fp);
  for (size_t i = 0; i < NSET; i++) {
    char def[64], valid[160];
    field_setting_format(&table[i], &d, def, sizeof def);
    describe(&table[i], valid, sizeof valid);
    fprintf(fp, "| `%s %s` | %s | %s | %s |\n", table[i].option, table[i].metavar, def,
            valid, table[i].help);
  }
}
