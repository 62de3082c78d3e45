/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Reading georeport's libconfig files (missions, formations, reports,
 * themes) with errors that name the file, the line and the setting;
 * locale-independent numbers; "did you mean" suggestions.  Shared by every
 * layer that reads or writes such files. */
#ifndef GEOREPORT_CFGDOC_H
#define GEOREPORT_CFGDOC_H
#include <stdarg.h>
#include <stddef.h>
#include <libconfig.h>

/* ---- numbers in the "C" locale (cnum.c) ---- */
double cfg_strtod(const char *s, char **end);
int cfg_snprintf(char *buf, size_t len, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
int cfg_vsnprintf(char *buf, size_t len, const char *fmt, va_list ap)
    __attribute__((format(printf, 3, 0)));
/* Shortest "%.Ng" (N = 15..17) that reads back to exactly v. */
void cfg_format_exact(double v, char *buf, size_t len);

/* ---- "did you mean" (suggest.c) ---- */
typedef struct {
  const char *best;
  size_t dist;
} cfg_suggestion;
void cfg_suggest_init(cfg_suggestion *s);
void cfg_suggest_try(cfg_suggestion *s, const char *word, const char *cand);
/* The best candidate if it is close enough to be a typo, else NULL. */
const char *cfg_suggest_result(const cfg_suggestion *s, const char *word);

/* ---- libconfig documents with file:line errors (cfgdoc.c) ---- */
typedef struct {
  config_t cfg;
  const char *label; /* file name shown in messages */
  char *text;        /* the source, to re-read integer literals      */
  int loaded;        /* config_init done: cfg_doc_close destroys     */
} cfg_doc;

/* Parses text (copied) or the file at path; status 2 with
 * "label:line: problem" on failure.  cfg_doc_close in every case. */
int cfg_doc_open_string(cfg_doc *d, const char *text, const char *label,
                        char *err, size_t errlen);
/* How errors name standard input, the file "-". */
#define CFG_STDIN_LABEL "<stdin>"
int cfg_doc_open_file(cfg_doc *d, const char *path, char *err,
                      size_t errlen);
void cfg_doc_close(cfg_doc *d);

/* Writes "label:line: what: problem" and returns 2. */
int cfg_fail(const cfg_doc *d, const config_setting_t *s, const char *what,
             char *err, size_t errlen, const char *fmt, ...)
    __attribute__((format(printf, 6, 7)));
const char *cfg_type_name(int type);
/* int, int64 or float; rejects libconfig 1.5's silent int wrap-around. */
int cfg_get_number(const cfg_doc *d, const config_setting_t *s,
                   const char *what, double *out, char *err, size_t errlen);
/* Checks `version = VERSION;` (absent is fine) and that every top-level
 * setting is one of known (NULL-terminated). */
int cfg_check_top(const cfg_doc *d, const char *const *known, int version,
                  char *err, size_t errlen);
/* Every member of group must be named in known (NULL-terminated); any
 * other is an error with a "did you mean".  what prefixes member names
 * in messages ("satellites[2]"), or NULL. */
int cfg_check_members(const cfg_doc *d, const config_setting_t *group,
                      const char *what, const char *const *known, char *err,
                      size_t errlen);
/* Copies a string setting into dst; too long or wrong type is an error. */
int cfg_get_string(const cfg_doc *d, const config_setting_t *s,
                   const char *what, char *dst, size_t dstlen, char *err,
                   size_t errlen);

#endif
