/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The 3D simulation's settings table (sim3d_settings.h): one row per
 * setting of sim3d_config, read by the command line, the report loader,
 * the help and the docs. */
#include "config/sim3d_settings.h"

#include <errno.h>
#include <stdarg.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define OFF(field) offsetof(sim3d_config, field)
#define BOTH (SIM3D_SET_CLI | SIM3D_SET_REPORT)
#define DAY 86400.0

/* A one-day arc at 5 s is 17281 samples; 1e7 samples (~4 GB of
 * partials with the states) is the most a case may hold. */
#define MAX_SAMPLES 10000000.0
/* At least 10 steps: the shortest arc GEOREPORT_SIM3D_SCALE leaves. */
#define MIN_STEPS 10.0

static const char *const observables[] = {"range", "range-rate", NULL};
static const char *const qn_conventions[] = {"dual", "single", NULL};

static const sim3d_setting table[] = {
    {"coefficient", "--coefficient", "C", SIM3D_SET_COEF, "", 2, SIM3D_MAX_DEGREE,
     OFF(coef), NULL, BOTH,
     "the changed coefficient: Cnm or Snm (one digit each) or C:n:m; n >= 2, S needs "
     "m >= 1"},
    {"degree", "--degree", "N", SIM3D_SET_INT, "", 2, SIM3D_MAX_DEGREE, OFF(degree),
     NULL, BOTH, "degree of the prior and truth fields"},
    {"arc", "--arc", "S", SIM3D_SET_REAL, "s", 0, 30 * DAY, OFF(arc), NULL, BOTH,
     "arc length, at least 10 steps"},
    {"step", "--step", "S", SIM3D_SET_REAL, "s", 0, 600, OFF(step), NULL, BOTH,
     "sampling interval"},
    {"realisations", "--realisations", "K", SIM3D_SET_INT, "", 1, 1000000,
     OFF(realisations), NULL, BOTH, "noise realisations"},
    {"seed", "--seed", "N", SIM3D_SET_SEED, "", 0, 4294967295.0, OFF(seed), NULL, BOTH,
     "seed of the noise (mt19937)"},
    {"estimate_states", "--estimate-states", NULL, SIM3D_SET_BOOL, "", 0, 1,
     OFF(states), NULL, BOTH, "fit the initial states (6 per satellite) with the coefficient"},
    {"linearised", "--linearised", NULL, SIM3D_SET_BOOL, "", 0, 1, OFF(linearised),
     NULL, BOTH, "the noise part only: no truth orbit, no iterations"},
    {"accelerometer_noise", "--accelerometer-noise", NULL, SIM3D_SET_BOOL, "", 0, 1,
     OFF(accel_noise), NULL, BOTH, "add accelerometer noise (a0, fk)"},
    {"laser_noise", "--laser-noise", NULL, SIM3D_SET_BOOL, "", 0, 1, OFF(laser_noise),
     NULL, BOTH, "add laser phase noise (lpn_model, xT, xc)"},
    {"qn_convention", "--qn-convention", "NAME", SIM3D_SET_CHOICE, "", 0, 1,
     OFF(qn_convention), qn_conventions, BOTH,
     "quantum noise on the range: dual, the 1D model's sn_aspec (two measurements of "
     "the round trip: delta_QN/sqrt2), or single (delta_QN)"},
    {"noise_free", "--noise-free", NULL, SIM3D_SET_BOOL, "", 0, 1, OFF(noise_free),
     NULL, SIM3D_SET_CLI, "no noise: the estimator's numerical floor"},
    {"ols", "--ols", NULL, SIM3D_SET_BOOL, "", 0, 1, OFF(ols), NULL, SIM3D_SET_CLI,
     "with coloured noise: ordinary least squares instead of the generalised"},
    {"observable", "--observable", "OBS", SIM3D_SET_CHOICE, "", 0, 1, OFF(obs),
     observables, SIM3D_SET_CLI,
     "range or range-rate (derived from the range); with --tdi the TDI combination"},
};

#define NSET (sizeof table / sizeof table[0])
_Static_assert(NSET <= SIM3D_SETTINGS_MAX, "raise SIM3D_SETTINGS_MAX");

size_t sim3d_setting_count(void) { return NSET; }

const sim3d_setting *sim3d_setting_at(size_t i) { return i < NSET ? &table[i] : NULL; }

const sim3d_setting *sim3d_setting_find(const char *key) {
  for (size_t i = 0; key && i < NSET; i++)
    if (strcmp(table[i].key, key) == 0) return &table[i];
  return NULL;
}

const sim3d_setting *sim3d_setting_by_option(const char *option) {
  for (size_t i = 0; option && i < NSET; i++)
    if (strcmp(table[i].option, option) == 0) return &table[i];
  return NULL;
}

static void *field(sim3d_config *c, const sim3d_setting *s) {
  return (char *)c + s->offset;
}

static const void *cfield(const sim3d_config *c, const sim3d_setting *s) {
  return (const char *)c + s->offset;
}

/* "range, range-rate" */
static void choice_list(const sim3d_setting *s, char *buf, size_t len) {
  buf[0] = '\0';
  for (int i = 0; s->choices[i]; i++) {
    size_t n = strlen(buf);
    snprintf(buf + n, len - n, "%s%s", i ? ", " : "", s->choices[i]);
  }
}

/* What a valid value is, for messages and the docs. */
static void describe(const sim3d_setting *s, char *buf, size_t len) {
  char list[128];
  switch (s->kind) {
    case SIM3D_SET_INT:
    case SIM3D_SET_SEED:
      snprintf(buf, len, "an integer from %.0f to %.0f", s->min, s->max);
      break;
    case SIM3D_SET_REAL:
      snprintf(buf, len, "a number above %g and at most %g %s", s->min, s->max, s->unit);
      break;
    case SIM3D_SET_BOOL: snprintf(buf, len, "a flag; true or false in a report"); break;
    case SIM3D_SET_COEF:
      snprintf(buf, len, "Cnm or Snm (n >= 2, m <= n, S needs m >= 1; C:n:m for n >= 10)");
      break;
    default:
      choice_list(s, list, sizeof list);
      snprintf(buf, len, "one of %s", list);
  }
}

static int refuse(const sim3d_setting *s, const char *got, char *err, size_t errlen) {
  char what[160];
  describe(s, what, sizeof what);
  snprintf(err, errlen, "expected %s, got '%.40s'", what, got);
  return -1;
}

int sim3d_setting_set(const sim3d_setting *s, double v, sim3d_config *c, char *err,
                      size_t errlen) {
  char got[48];
  snprintf(got, sizeof got, "%g", v);
  int integral = v == floor(v) && v >= s->min && v <= s->max;
  switch (s->kind) {
    case SIM3D_SET_INT:
    case SIM3D_SET_BOOL:
    case SIM3D_SET_CHOICE:
      if (!integral) return refuse(s, got, err, errlen);
      *(int *)field(c, s) = (int)v;
      return 0;
    case SIM3D_SET_SEED:
      if (!integral) return refuse(s, got, err, errlen);
      *(unsigned long *)field(c, s) = (unsigned long)v;
      return 0;
    case SIM3D_SET_REAL:
      if (!isfinite(v) || !(v > s->min && v <= s->max)) return refuse(s, got, err, errlen);
      *(double *)field(c, s) = v;
      return 0;
    default: return refuse(s, got, err, errlen); /* a coefficient is text */
  }
}

int sim3d_setting_parse(const sim3d_setting *s, const char *text, sim3d_config *c,
                        char *err, size_t errlen) {
  if (s->kind == SIM3D_SET_COEF) {
    sim3d_coef k;
    if (sim3d_coef_parse(text, &k)) return refuse(s, text, err, errlen);
    *(sim3d_coef *)field(c, s) = k;
    return 0;
  }
  if (s->kind == SIM3D_SET_CHOICE) {
    for (int i = 0; s->choices[i]; i++)
      if (strcmp(text, s->choices[i]) == 0) return sim3d_setting_set(s, i, c, err, errlen);
    return refuse(s, text, err, errlen);
  }
  char *end;
  errno = 0;
  double v = strtod(text, &end);
  if (errno || end == text || *end) return refuse(s, text, err, errlen);
  int rc = sim3d_setting_set(s, v, c, err, errlen);
  if (rc) refuse(s, text, err, errlen); /* quote the text as typed */
  return rc;
}

/* The fitted parameters: the coefficient, 6 states per satellite when
 * estimated, the TDI running sum's offset (sim3d_solve). */
static int parameters(const sim3d_config *c) {
  return 1 + (c->states ? 6 * c->nsat : 0) + (c->obs == SIM3D_OBS_TDI ? 1 : 0);
}

static int blame(const char *key, const sim3d_setting **which, char *err, size_t errlen,
                 const char *fmt, ...) __attribute__((format(printf, 5, 6)));
static int blame(const char *key, const sim3d_setting **which, char *err, size_t errlen,
                 const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(err, errlen, fmt, ap);
  va_end(ap);
  *which = sim3d_setting_find(key);
  return -1;
}

int sim3d_settings_check(const sim3d_config *c, const sim3d_setting **which, char *err,
                         size_t errlen) {
  double steps = c->arc / c->step;
  if (c->coef.n > c->degree)
    return blame("coefficient", which, err, errlen,
                 "degree %d is above the field degree %d (degree)", c->coef.n, c->degree);
  if (!(steps >= MIN_STEPS))
    return blame("arc", which, err, errlen, "expected 10 steps <= arc <= 30 days (%g s at "
                 "step %g s)", c->arc, c->step);
  if (steps > MAX_SAMPLES)
    return blame("step", which, err, errlen, "arc/step: at most %g samples, not %.3g",
                 MAX_SAMPLES, steps + 1);
  if (floor(steps) + 1 <= parameters(c))
    return blame("arc", which, err, errlen,
                 "%.0f samples cannot fit %d parameters: need more than %d", floor(steps) + 1,
                 parameters(c), parameters(c));
  if (c->linearised && c->noise_free)
    return blame("linearised", which, err, errlen,
                 "the linearised fit has no noise-free estimate (noise_free)");
  if (c->obs == SIM3D_OBS_RANGE_RATE && c->ols)
    return blame("ols", which, err, errlen,
                 "the range rate's noise is not white; it is fitted by generalised least "
                 "squares only");
  return 0;
}

void sim3d_setting_format(const sim3d_setting *s, const sim3d_config *c, char *buf,
                          size_t len) {
  const void *p = cfield(c, s);
  switch (s->kind) {
    case SIM3D_SET_INT: snprintf(buf, len, "%d", *(const int *)p); break;
    case SIM3D_SET_SEED: snprintf(buf, len, "%lu", *(const unsigned long *)p); break;
    case SIM3D_SET_REAL: snprintf(buf, len, "%g %s", *(const double *)p, s->unit); break;
    case SIM3D_SET_BOOL: snprintf(buf, len, "%s", *(const int *)p ? "on" : "off"); break;
    case SIM3D_SET_COEF: sim3d_coef_format((const sim3d_coef *)p, buf, len); break;
    default: snprintf(buf, len, "%s", s->choices[*(const int *)p]);
  }
}

/* text word-wrapped to 78 columns, continuation lines indented 26. */
static void wrap(FILE *fp, const char *text, size_t col) {
  while (*text) {
    size_t room = col < 78 ? 78 - col : 1, n = strlen(text);
    if (n > room) {
      n = room;
      while (n > 0 && text[n] != ' ') n--;
      if (n == 0) n = strcspn(text, " ");
    }
    fprintf(fp, "%.*s\n", (int)n, text);
    text += n;
    while (*text == ' ') text++;
    if (*text) fprintf(fp, "%26s", "");
    col = 26;
  }
}

void sim3d_settings_write_help(FILE *fp) {
  sim3d_config d;
  sim3d_config_default(&d);
  for (size_t i = 0; i < NSET; i++) {
    const sim3d_setting *s = &table[i];
    if (!(s->where & SIM3D_SET_CLI)) continue;
    char head[48], def[48] = "", line[512], range[48] = "";
    snprintf(head, sizeof head, "%s%s%s", s->option, s->metavar ? " " : "",
             s->metavar ? s->metavar : "");
    if (s->kind != SIM3D_SET_BOOL) {
      sim3d_setting_format(s, &d, def, sizeof def);
      size_t n = strlen(def);
      if (n && def[n - 1] == ' ') def[n - 1] = '\0'; /* a unitless real */
    }
    if (s->kind == SIM3D_SET_INT || s->kind == SIM3D_SET_SEED)
      snprintf(range, sizeof range, ", %.0f to %.0f", s->min, s->max);
    else if (s->kind == SIM3D_SET_REAL)
      snprintf(range, sizeof range, ", at most %g %s", s->max, s->unit);
    snprintf(line, sizeof line, "%s%s%s%s%s", s->help, range, def[0] ? " (" : "", def,
             def[0] ? ")" : "");
    fprintf(fp, "      %-20s", head);
    if (strlen(head) >= 20) fprintf(fp, "\n%26s", "");
    wrap(fp, line, 26);
  }
}

void sim3d_settings_write_doc(FILE *fp) {
  sim3d_config d;
  sim3d_config_default(&d);
  fputs("| option | report key | default | valid | meaning |\n|---|---|---|---|---|\n", fp);
  for (size_t i = 0; i < NSET; i++) {
    const sim3d_setting *s = &table[i];
    char def[48], valid[160];
    sim3d_setting_format(s, &d, def, sizeof def);
    describe(s, valid, sizeof valid);
    fprintf(fp, "| `%s%s%s` | %s%s%s | %s | %s | %s |\n", s->option, s->metavar ? " " : "",
            s->metavar ? s->metavar : "", s->where & SIM3D_SET_REPORT ? "`" : "",
            s->where & SIM3D_SET_REPORT ? s->key : "-", s->where & SIM3D_SET_REPORT ? "`" : "",
            def, valid, s->help);
  }
}
