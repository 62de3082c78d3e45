/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Units and labels of the views: display units through the registry's
 * own unit parser, unit strings as Pango markup, plain text for CSV. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <pango/pango.h>

#include "report_internal.h"
#include "model/sweep.h"

/* A registry parameter measured in si, whose parser knows its units. */
static const registry_param *param_with_unit(const char *si) {
  for (size_t i = 0; i < registry_count(); i++) {
    const registry_param *r = registry_at(i);
    if (r->kind == PARAM_REAL && strcmp(r->unit, si) == 0) return r;
  }
  return NULL;
}

int report_parse_value(const char *si, const char *text, double *out,
                       char *err, size_t errlen) {
  const registry_param *r = param_with_unit(si);
  if (r) return registry_parse(r, text, out, err, errlen) ? 2 : 0;
  char *end;
  double v = cfg_strtod(text, &end);
  while (*end == ' ') end++;
  if (end == text || *end || !isfinite(v)) {
    snprintf(err, errlen, "'%s' is not a number%s%s", text,
             si[0] ? " in " : "", si);
    return 2;
  }
  *out = v;
  return 0;
}

double report_unit_factor(const char *si, const char *display) {
  char text[64], why[200];
  double v;
  snprintf(text, sizeof text, "1 %s", display);
  if (strcmp(si, display) == 0) return 1.0;
  if (report_parse_value(si, text, &v, why, sizeof why)) return (double)NAN;
  return v;
}

void report_unit_markup(const char *unit, char *out, size_t len) {
  size_t n = 0;
  int sup = 0;
  out[0] = '\0';
  for (const char *p = unit; *p && n + 12 < len; p++) {
    if (*p == '^') {
      n += (size_t)snprintf(out + n, len - n, "<sup>");
      sup = 1;
      continue;
    }
    if (sup && *p == ' ') {
      n += (size_t)snprintf(out + n, len - n, "</sup>");
      sup = 0;
    }
    if (*p == '&' || *p == '<' || *p == '>') {
      n += (size_t)snprintf(out + n, len - n, "%s",
                            *p == '&' ? "&amp;" : *p == '<' ? "&lt;" : "&gt;");
      continue;
    }
    out[n++] = *p;
    out[n] = '\0';
  }
  if (sup) snprintf(out + n, len - n, "</sup>");
}

void report_format_value(double v, char *out, size_t len) {
  double e = v != 0 && isfinite(v) ? floor(log10(fabs(v))) : 0;
  if (e >= -2 && e < 4) {
    plot_format_number(v, 3, 1, out, len);
    return;
  }
  char mant[32];
  double m = v / pow(10.0, e);
  if (fabs(m) >= 9.995) { /* 9.996e4 rounds to 10.0 */
    m /= 10;
    e += 1;
  }
  cfg_snprintf(mant, sizeof mant, "%.3g", m);
  cfg_snprintf(out, len, "%s×10<sup>%d</sup>", mant, (int)e);
}

/* Private-use code points stand for <sup>, </sup>, <sub>, </sub> while
 * Pango strips the other tags and resolves the entities. */
static const char *const script_tag[4] = {"<sup>", "</sup>", "<sub>",
                                          "</sub>"};
static const char *const script_mark[4] = {"\xee\x80\x80", "\xee\x80\x81",
                                           "\xee\x80\x82", "\xee\x80\x83"};

static void mark_scripts(const char *in, char *out, size_t len) {
  size_t n = 0;
  while (*in && n + 4 < len) {
    int k = 0;
    while (k < 4 && strncmp(in, script_tag[k], strlen(script_tag[k])) != 0) k++;
    if (k < 4) {
      memcpy(out + n, script_mark[k], 3);
      n += 3;
      in += strlen(script_tag[k]);
    } else {
      out[n++] = *in++;
    }
  }
  out[n] = '\0';
}

/* A script that is one token ("-12", "T", "-1/2") needs no braces. */
static int script_is_token(const char *s, size_t n) {
  for (size_t i = 0; i < n; i++) {
    unsigned char ch = (unsigned char)s[i];
    if (!(ch >= 0x80 || (ch >= '0' && ch <= '9') || (ch >= 'a' && ch <= 'z') ||
          (ch >= 'A' && ch <= 'Z') || ch == '-' || ch == '.' || ch == '/'))
      return 0;
  }
  return n > 0;
}

/* "10\ue000-12\ue001" -> "10^-12", "\ue002T6,DM\ue003" -> "_{T6,DM}". */
static void unmark_scripts(const char *s, char *out, size_t len) {
  size_t n = 0;
  out[0] = '\0';
  while (*s && n + 1 < len) {
    int k = 0;
    while (k < 4 && strncmp(s, script_mark[k], 3) != 0) k++;
    if (k == 1 || k == 3) { /* a stray close */
      s += 3;
      continue;
    }
    if (k == 4) {
      out[n++] = *s++;
      out[n] = '\0';
      continue;
    }
    const char *body = s + 3, *end = strstr(body, script_mark[k + 1]);
    size_t bl = end ? (size_t)(end - body) : strlen(body);
    int braces = !script_is_token(body, bl);
    n += (size_t)snprintf(out + n, len - n, "%c%s%.*s%s", k == 0 ? '^' : '_',
                          braces ? "{" : "", (int)bl, body, braces ? "}" : "");
    if (n >= len) n = len - 1;
    s = end ? end + 3 : body + bl;
  }
}

void report_markup_plain(const char *markup, char *out, size_t len) {
  char marked[1024], *text = NULL;
  mark_scripts(markup, marked, sizeof marked);
  if (pango_parse_markup(marked, -1, 0, NULL, &text, NULL, NULL) && text) {
    unmark_scripts(text, out, len);
    g_free(text);
  } else {
    unmark_scripts(marked, out, len);
  }
  for (char *p = out; *p; p++) /* one line: a header is one CSV record */
    if (*p == '\n' || *p == '\r' || *p == '\t') *p = ' ';
}

static const char *const quantity_labels[QUANTITY_COUNT] = {
    [QUANTITY_MDM] = "Minimum detectable mass",
    [QUANTITY_SNR] = "SNR",
    [QUANTITY_MDM_OPT] = "MDM at the optimal separation",
    [QUANTITY_L_OPT] = "Optimal separation",
    [QUANTITY_TDI_GAIN] = "TDI gain",
    [QUANTITY_TDI_GAIN_OPT] = "TDI gain at the optimal separations",
    [QUANTITY_TDI_GAIN_ND] = "TDI gain",
    [QUANTITY_SNR_RATIO] = "SNR ratio",
    [QUANTITY_DELTA_QN] = "Quantum noise level &#948;<sub>QN</sub>",
    [QUANTITY_EFF_SQUEEZING] = "Effective squeezing",
    [QUANTITY_RECEIVED_POWER] = "Received power",
    [QUANTITY_REQ_XT] = "x<sub>T</sub> at the quantum-noise limit",
    [QUANTITY_REQ_A0] = "a<sub>0</sub> at the quantum-noise limit",
    [QUANTITY_REQ_XT_GAIN] = "Necessary x<sub>T</sub> improvement",
    [QUANTITY_REQ_A0_GAIN] = "Necessary a<sub>0</sub> improvement",
    [QUANTITY_EQUIV_A0] = "Equivalent a<sub>0</sub>",
    [QUANTITY_FIELD_RESOLUTION] = "Field resolution (half wavelength)",
    [QUANTITY_FIELD_RMS] = "Degree RMS of the coefficients",
    [QUANTITY_FIELD_EWH] = "EWH error",
};

const char *report_quantity_label(int q) {
  return q >= 0 && q < QUANTITY_COUNT ? quantity_labels[q] : "";
}

static const struct {
  const char *name, *label;
} fq[REPORT_FQ_COUNT] = {
    [REPORT_FQ_SNR_RATIO] = {"snr_ratio", "SNR with TDI / SNR without"},
    [REPORT_FQ_SIGNAL_TRANSFER] = {"signal_transfer",
                                   "|H(f)| of the signal combination"},
    [REPORT_FQ_TDI_NOISE_FACTOR] = {"tdi_noise_factor",
                                    "TDI noise transfer"},
};

const char *report_fq_name(int q) {
  return q >= 0 && q < REPORT_FQ_COUNT ? fq[q].name : NULL;
}

const char *report_fq_label(int q) {
  return q >= 0 && q < REPORT_FQ_COUNT ? fq[q].label : "";
}

int report_fq_find(const char *name) {
  for (int q = 0; q < REPORT_FQ_COUNT; q++)
    if (strcmp(fq[q].name, name) == 0) return q;
  return -1;
}

void report_formation_markup(const report *r, const char *id, char *out,
                             size_t len) {
  const formation_def *d = report_formation_find(r, id);
  if (d && d->symbol[0])
    plot_markup_from_ascii(d->symbol, out, len);
  else
    plot_markup_escape(id, out, len);
}
