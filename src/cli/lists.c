/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* --list-params, --list-formations, --list-presets: what georeport knows,
 * straight from the registry, the built-in formations and the presets
 * (those through libgeoreport's API).
 * --list-params is pasted into README.md (tests/test_cli.sh compares
 * them), so its output depends on nothing but the registry. */
#include "config.h"

#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "config/registry.h"
#include "georeport/georeport.h"
#include "json.h"

/* A Markdown table cell: '|' would end the cell early. */
static void cell(FILE *out, const char *text) {
  fputs(" ", out);
  for (const char *c = text; *c; c++) {
    if (*c == '|') fputc('\\', out);
    fputc(*c, out);
  }
  fputs(" |", out);
}

static void code_cell(FILE *out, const char *text) {
  char buf[128];
  snprintf(buf, sizeof buf, "`%s`", text);
  cell(out, buf);
}

static void choices_text(const registry_param *r, char *buf, size_t len) {
  size_t used = 0;
  buf[0] = '\0';
  for (int i = 0; r->choices && r->choices[i] && used < len; i++) {
    int w = snprintf(buf + used, len - used, "%s`%s`", i ? ", " : "",
                     r->choices[i]);
    if (w < 0) break;
    used += (size_t)w;
  }
}

static void range_text(const registry_param *r, char *buf, size_t len) {
  char lo[64], hi[64];
  if (r->kind == PARAM_CHOICE) {
    choices_text(r, buf, len);
    return;
  }
  registry_format(r, r->min, lo, sizeof lo);
  registry_format(r, r->max, hi, sizeof hi);
  snprintf(buf, len, "%s .. %s", lo, hi);
}

static void stepping_text(const registry_param *r, char *buf, size_t len) {
  char step[64];
  if (r->kind == PARAM_CHOICE) {
    snprintf(buf, len, "choice");
  } else if (r->step == STEP_LOG) {
    snprintf(buf, len, "log%s", r->zero_ok ? ", 0 allowed" : "");
  } else {
    registry_format(r, r->lin_step, step, sizeof step);
    snprintf(buf, len, "linear, %s", step);
  }
}

static void param_row(FILE *out, const registry_param *r) {
  char def[64], range[256], step[96];
  registry_format(r, r->def, def, sizeof def);
  range_text(r, range, sizeof range);
  stepping_text(r, step, sizeof step);
  fputs("|", out);
  code_cell(out, r->name);
  cell(out, r->ascii);
  /* "1" marks a dimensionless number; a choice has no unit at all. */
  cell(out, r->kind == PARAM_CHOICE ? "-" : r->unit[0] ? r->unit : "1");
  cell(out, def);
  cell(out, range);
  cell(out, step);
  cell(out, r->help);
  fputc('\n', out);
}

int cli_print_params(FILE *out) {
  fputs("| name | symbol | unit | default | range | stepping | help |\n"
        "|---|---|---|---|---|---|---|\n",
        out);
  for (size_t i = 0; i < registry_count(); i++) param_row(out, registry_at(i));
  return ferror(out) ? -1 : 0;
}

/* --json: every field of the registry in SI numbers (the table's
 * formatted text is for people), keyed by name in registry order. */
static void param_json(json_writer *w, const registry_param *r) {
  char def[64];
  json_begin_object(w, r->name);
  json_string(w, "symbol", r->ascii);
  json_string(w, "group", r->group);
  json_string(w, "help", r->help);
  if (r->kind == PARAM_CHOICE) {
    size_t n = 0;
    while (r->choices && r->choices[n]) n++;
    json_string(w, "kind", "choice");
    registry_format(r, r->def, def, sizeof def);
    json_string(w, "default", def);
    json_string_array(w, "choices", r->choices, n);
  } else {
    json_string(w, "kind", "real");
    json_string(w, "unit", r->unit);
    json_number(w, "default", r->def);
    json_number(w, "min", r->min);
    json_number(w, "max", r->max);
    json_string(w, "stepping", r->step == STEP_LOG ? "log" : "linear");
    if (r->step == STEP_LINEAR) json_number(w, "step", r->lin_step);
    json_bool(w, "zero_allowed", r->zero_ok);
  }
  json_end_object(w);
}

static int params_json(FILE *out) {
  json_writer w;
  json_init(&w, out);
  json_begin_object(&w, NULL);
  json_begin_object(&w, "parameters");
  for (size_t i = 0; i < registry_count(); i++) param_json(&w, registry_at(i));
  json_end_object(&w);
  json_end_object(&w);
  fputc('\n', out);
  return ferror(out) ? -1 : 0;
}

static int formations_json(FILE *out) {
  json_writer w;
  json_init(&w, out);
  json_begin_object(&w, NULL);
  json_begin_object(&w, "formations");
  for (int i = 0; i < formation_builtin_count(); i++) {
    const formation_def *f = formation_builtin(i);
    json_begin_object(&w, f->id);
    json_string(&w, "symbol", f->symbol);
    json_string(&w, "name", f->name);
    json_end_object(&w);
  }
  json_end_object(&w);
  json_end_object(&w);
  fputc('\n', out);
  return ferror(out) ? -1 : 0;
}

/* The presets come through libgeoreport's API, as a user lists them. */
static int presets_json(FILE *out) {
  json_writer w;
  json_init(&w, out);
  json_begin_object(&w, NULL);
  json_begin_object(&w, "presets");
  const char *name, *help;
  for (int i = 0; georeport_preset_at(i, &name, &help) == GEOREPORT_OK; i++) {
    json_begin_object(&w, name);
    json_string(&w, "help", help);
    json_end_object(&w);
  }
  json_end_object(&w);
  json_end_object(&w);
  fputc('\n', out);
  return ferror(out) ? -1 : 0;
}

/* The three lists share the all-or-nothing output path. */
static int emit(int (*view)(FILE *)) {
  cli_output out;
  int status = cli_output_open(&out);
  if (status) return status;
  int rc = view(out.fp);
  if (rc) cli_error("cannot format the output");
  return cli_output_close(&out, rc == 0);
}

static int print_formations(FILE *out) {
  fprintf(out, "%-10s %-16s %s\n", "id", "symbol", "name");
  for (int i = 0; i < formation_builtin_count(); i++) {
    const formation_def *f = formation_builtin(i);
    fprintf(out, "%-10s %-16s %s\n", f->id, f->symbol, f->name);
  }
  return ferror(out) ? -1 : 0;
}

static int print_presets(FILE *out) {
  const char *name, *help;
  for (int i = 0; georeport_preset_at(i, &name, &help) == GEOREPORT_OK; i++)
    fprintf(out, "%-16s %s\n", name, help);
  return ferror(out) ? -1 : 0;
}

int cli_cmd_list_params(int json) {
  return emit(json ? params_json : cli_print_params);
}
int cli_cmd_list_formations(int json) {
  return emit(json ? formations_json : print_formations);
}
int cli_cmd_list_presets(int json) {
  return emit(json ? presets_json : print_presets);
}
