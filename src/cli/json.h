/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* A minimal streaming JSON writer for georeport's one output object:
 * nested objects of numbers and strings, two-space indentation.
 * Numbers print with up to 17 significant digits, as many as they need to
 * read back exactly; NaN and Inf become null, which is all JSON allows. */
#ifndef GEOREPORT_CLI_JSON_H
#define GEOREPORT_CLI_JSON_H
#include <stddef.h>
#include <stdio.h>
#include "model/params.h"

#define JSON_MAX_DEPTH 8

typedef struct {
  FILE *out;
  int depth;
  int count[JSON_MAX_DEPTH];  /* members written at each open level */
} json_writer;

void json_init(json_writer *w, FILE *out);
/* key is NULL for the outermost object. */
void json_begin_object(json_writer *w, const char *key);
void json_end_object(json_writer *w);
void json_number(json_writer *w, const char *key, double v);
void json_string(json_writer *w, const char *key, const char *s);
void json_null(json_writer *w, const char *key);
void json_bool(json_writer *w, const char *key, int v);
/* An array of numbers on one line (issue 10's degree curves). */
void json_number_array(json_writer *w, const char *key, const double *v,
                       size_t n);

void json_string_array(json_writer *w, const char *key,
                       const char *const *v, size_t n);

/* print_json.c: the "parameters" and "conventions" members of --print
 * --json, shared by every JSON output that states its mission. */
void cli_json_params(json_writer *w, const georeport_params *p);
#endif
