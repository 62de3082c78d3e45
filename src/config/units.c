/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Values as users type and read them: "200 km", "25 mW", "7 dB",
 * "1.0e-12 m s^-2 Hz^-1/2", "thermal".  Numbers go through the "C"
 * locale (cnum.c), so a decimal comma locale changes nothing. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

#include "config_internal.h"
#include "config/registry.h"

#define MICRO "\xc2\xb5"       /* U+00B5 MICRO SIGN         */
#define GREEK_MU "\xce\xbc"    /* U+03BC GREEK SMALL MU     */
#define UNIT_LEN 64

/* SI prefixes as powers of ten, so scaling is one exact operation. */
static const struct {
  const char *sym;
  int exp10;
} prefixes[] = {
    {"Y", 24}, {"Z", 21}, {"E", 18},  {"P", 15},  {"T", 12},
    {"G", 9},  {"M", 6},  {"k", 3},   {"c", -2},  {"m", -3},
    {"u", -6}, {MICRO, -6}, {GREEK_MU, -6}, {"n", -9}, {"p", -12},
    {"f", -15}, {"a", -18}, {"z", -21}, {"y", -24},
};

/* Spellings of a registry unit other than the unit itself: the kilogram
 * takes its prefixes on the gram, and a few common alternatives. */
static const struct {
  const char *unit, *spelling;
  int exp10;
  double factor;
  int prefix_ok;
} spellings[] = {
    {"kg", "g", -3, 1.0, 1},
    {"kg", "kg", 0, 1.0, 0},
    /* tonnes as the mass budgets of hydrology are quoted: 0.3 Gt */
    {"kg", "t", 3, 1.0, 0},
    {"kg", "kt", 6, 1.0, 0},
    {"kg", "Mt", 9, 1.0, 0},
    {"kg", "Gt", 12, 1.0, 0},
    {"m/s", "m s^-1", 0, 1.0, 1},
    {"rad", "deg", 0, 3.14159265358979323846 / 180.0, 0},
    {"dB", "dB", 0, 1.0, 0},
};

#define COUNT(a) (sizeof(a) / sizeof((a)[0]))

/* v * 10^e with a single rounding (10^k is exact for k <= 22). */
static double scale10(double v, int e) {
  return e >= 0 ? v * pow(10.0, e) : v / pow(10.0, -e);
}

/* Copies s without spaces: "m s^-2" and "ms^-2" are the same unit. */
static void compact(const char *s, char *out, size_t len) {
  size_t n = 0;
  for (; *s && n + 1 < len; s++)
    if (*s != ' ' && *s != '\t') out[n++] = *s;
  out[n] = '\0';
}

/* Matches suffix against one spelling, bare or with an SI prefix. */
static int match_spelling(const char *suffix, const char *spelling,
                          int prefix_ok, int *exp10) {
  char sp[UNIT_LEN];
  compact(spelling, sp, sizeof sp);
  if (strcmp(suffix, sp) == 0) {
    *exp10 = 0;
    return 1;
  }
  if (!prefix_ok) return 0;
  for (size_t i = 0; i < COUNT(prefixes); i++) {
    size_t n = strlen(prefixes[i].sym);
    if (strncmp(suffix, prefixes[i].sym, n) == 0 &&
        strcmp(suffix + n, sp) == 0) {
      *exp10 = prefixes[i].exp10;
      return 1;
    }
  }
  return 0;
}

/* Scales v by the unit suffix; 0 on success. */
static int apply_unit(const registry_param *r, const char *suffix, double *v) {
  int e;
  int own_listed = 0;
  for (size_t i = 0; i < COUNT(spellings); i++) {
    if (strcmp(spellings[i].unit, r->unit) != 0) continue;
    own_listed |= strcmp(spellings[i].spelling, r->unit) == 0;
    if (match_spelling(suffix, spellings[i].spelling, spellings[i].prefix_ok,
                       &e)) {
      *v = scale10(*v, e + spellings[i].exp10) * spellings[i].factor;
      return 0;
    }
  }
  if (!own_listed && r->unit[0] && match_spelling(suffix, r->unit, 1, &e)) {
    *v = scale10(*v, e);
    return 0;
  }
  return -1;
}

static void unit_error(const registry_param *r, const char *suffix,
                       char *err, size_t errlen) {
  char example[48];
  registry_format(r, r->def, example, sizeof example);
  if (!r->unit[0])
    snprintf(err, errlen,
             "unit '%s' does not fit: %s is dimensionless, give a plain "
             "number",
             suffix, r->name);
  else
    snprintf(err, errlen,
             "unit '%s' does not fit: expected %s (or a plain number in %s), "
             "e.g. '%s'",
             suffix, r->unit, r->unit, example);
}

void cfg_choice_list(const registry_param *r, char *buf, size_t len) {
  buf[0] = '\0';
  for (int i = 0; r->choices[i]; i++) {
    size_t n = strlen(buf);
    snprintf(buf + n, len - n, "%s%s", i ? ", " : "", r->choices[i]);
  }
}

static int parse_choice(const registry_param *r, const char *text,
                        double *out, char *err, size_t errlen) {
  char word[UNIT_LEN];
  compact(text, word, sizeof word);
  for (int i = 0; r->choices[i]; i++)
    if (strcasecmp(word, r->choices[i]) == 0) {
      *out = i;
      return 0;
    }
  char list[160];
  cfg_choice_list(r, list, sizeof list);
  snprintf(err, errlen, "unknown choice '%s' (expected one of: %s)", word,
           list);
  return -1;
}

int registry_parse(const registry_param *r, const char *text, double *out,
                   char *err, size_t errlen) {
  if (r->kind == PARAM_CHOICE) return parse_choice(r, text, out, err, errlen);
  char *end;
  double v = cfg_strtod(text, &end);
  if (end == text) {
    snprintf(err, errlen, "'%s' is not a number", text);
    return -1;
  }
  if (isnan(v) || isinf(v)) {
    snprintf(err, errlen, "'%s' is not a finite number", text);
    return -1;
  }
  char suffix[UNIT_LEN];
  compact(end, suffix, sizeof suffix);
  if (suffix[0] && apply_unit(r, suffix, &v) != 0) {
    unit_error(r, suffix, err, errlen);
    return -1;
  }
  *out = v;
  return 0;
}

/* ---- formatting ---- */

/* Units printed with an SI prefix, and the prefixes that read naturally
 * for them (nobody writes "2 Mm" for an orbital height). */
static const struct {
  const char *unit;
  int emin, emax;
} eng_units[] = {
    {"m", -15, 3}, {"m/s", 0, 3}, {"W", -15, 3}, {"Hz", -15, 9},
    {"rad", -9, 0},
};

static const char *prefix_symbol(int e) {
  static const char *const syms[] = {"f", "p", "n", MICRO, "m", "", "k",
                                     "M", "G"};
  return syms[(e + 15) / 3];
}

static const char *space_unit(const char *unit) { return unit[0] ? " " : ""; }

/* "1.0e-12": six significant digits, trailing zeros dropped, at least one
 * decimal so the reader sees it is a mantissa. */
static void format_sci(double v, const char *unit, char *buf, size_t len) {
  char tmp[40];
  cfg_snprintf(tmp, sizeof tmp, "%.5e", v);
  char *e = strchr(tmp, 'e');
  if (!e) {
    snprintf(buf, len, "%s%s%s", tmp, space_unit(unit), unit);
    return;
  }
  int exponent = (int)cfg_strtod(e + 1, NULL);
  *e = '\0';
  char *last = e - 1;
  while (*last == '0' && last[-1] != '.') *last-- = '\0';
  snprintf(buf, len, "%se%d%s%s", tmp, exponent, space_unit(unit), unit);
}

static void format_plain(double v, const char *unit, char *buf, size_t len) {
  char tmp[40];
  cfg_snprintf(tmp, sizeof tmp, "%.6g", v);
  snprintf(buf, len, "%s%s%s", tmp, space_unit(unit), unit);
}

static void format_eng(double v, const char *unit, int emin, int emax,
                       char *buf, size_t len) {
  if (v == 0.0) {
    format_plain(v, unit, buf, len);
    return;
  }
  int e = 3 * (int)floor(log10(fabs(v)) / 3.0);
  if (e < emin) e = emin;
  if (e > emax) e = emax;
  char tmp[40];
  cfg_snprintf(tmp, sizeof tmp, "%.6g", scale10(v, -e));
  /* Rounding can carry into the next prefix: 999999.9 m -> "1000 km". */
  if (fabs(cfg_strtod(tmp, NULL)) >= 1000.0 && e + 3 <= emax) {
    e += 3;
    cfg_snprintf(tmp, sizeof tmp, "%.6g", scale10(v, -e));
  }
  double mant = fabs(cfg_strtod(tmp, NULL));
  if (mant >= 1e6 || mant < 1e-3 || strchr(tmp, 'e')) {
    format_sci(v, unit, buf, len);
    return;
  }
  snprintf(buf, len, "%s %s%s", tmp, prefix_symbol(e), unit);
}

void registry_format(const registry_param *r, double v, char *buf,
                     size_t len) {
  if (r->kind == PARAM_CHOICE) {
    int valid = v == floor(v) && v >= 0.0 && v <= r->max;
    const char *name = valid ? registry_choice_name(r, (int)v) : NULL;
    if (name)
      snprintf(buf, len, "%s", name);
    else
      cfg_snprintf(buf, len, "(invalid %g)", v);
    return;
  }
  if (isnan(v) || isinf(v)) {
    format_plain(v, r->unit, buf, len);
    return;
  }
  for (size_t i = 0; i < COUNT(eng_units); i++)
    if (strcmp(r->unit, eng_units[i].unit) == 0) {
      format_eng(v, r->unit, eng_units[i].emin, eng_units[i].emax, buf, len);
      return;
    }
  double a = fabs(v);
  if (strcmp(r->unit, "dB") == 0 || v == 0.0 || (a >= 1e-3 && a < 1e4))
    format_plain(v, r->unit, buf, len);
  else
    format_sci(v, r->unit, buf, len);
}

/* Tonnes up to gigatonnes, the unit chosen so that the mantissa lies in
 * [1, 1000): "333 Mt"; below a tonne, or above 1000 Gt, plain kg. */
void registry_format_mass(double kg, char *buf, size_t len) {
  static const char *const names[] = {"t", "kt", "Mt", "Gt"};
  double a = fabs(kg);
  if (!isfinite(kg) || a < 1e3 || a >= 1e15) {
    format_sci(kg, "kg", buf, len);
    return;
  }
  int k = (int)floor(log10(a) / 3.0) - 1; /* 0: t .. 3: Gt */
  if (k > 3) k = 3;
  char tmp[40];
  cfg_snprintf(tmp, sizeof tmp, "%.4g", scale10(kg, -3 * (k + 1)));
  if (fabs(cfg_strtod(tmp, NULL)) >= 1000.0 && k < 3)
    cfg_snprintf(tmp, sizeof tmp, "%.4g", scale10(kg, -3 * (++k + 1)));
  snprintf(buf, len, "%s %s", tmp, names[k]);
}
