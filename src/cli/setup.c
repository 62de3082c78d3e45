/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* From options to a mission and compiled formations: the one place that
 * fixes the order in which settings apply (defaults, --preset, -c FILE,
 * each --set) and which formations a run reports. */
#include "config.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "config/cfgdoc.h"
#include "config/registry.h"

/* A mission file's `formations` must name formations of known (the
 * built-ins and the --formation-file ones), with the file's line. */
static int build_mission(const cli_options *o, const formation_catalog *known,
                         mission *m, char *err, size_t errlen) {
  mission_defaults(m);
  if (o->preset && mission_load_preset(o->preset, m, err, errlen) != 0)
    return CLI_EXIT_USAGE;
  if (o->config && mission_load_known(o->config, m, mission_catalog_knows,
                                      known, err, errlen) != 0)
    return CLI_EXIT_USAGE;
  /* The registry words the problem (unknown name with the nearest known
   * one, bad unit, out of range, a broken constraint) and names the
   * --set it comes from. */
  if (registry_apply_overrides(&m->p, (const char *const *)o->sets, o->nsets,
                               err, errlen) != 0)
    return CLI_EXIT_USAGE;
  return 0;
}

int cli_mission_build(const cli_options *o, mission *m, char *err,
                      size_t errlen) {
  return build_mission(o, NULL, m, err, errlen);
}

int cli_env_scale(const char *name, double *out, char *err, size_t errlen) {
  const char *s = getenv(name);
  *out = 1.0;
  if (!s || !*s) return 0;
  char *end;
  double v = cfg_strtod(s, &end);
  while (*end == ' ' || *end == '\t') end++;
  if (end != s && *end == '\0' && v > 0.0 && v <= 1.0) {
    *out = v;
    return 0;
  }
  snprintf(err, errlen, "%s='%.40s': expected a number in (0, 1], e.g. 0.25",
           name, s);
  return CLI_EXIT_USAGE;
}

void cli_known_formations(char *buf, size_t len) {
  size_t used = 0;
  buf[0] = '\0';
  for (int i = 0; i < formation_builtin_count() && used < len; i++) {
    int w = snprintf(buf + used, len - used, "%s%s", i ? ", " : "",
                     formation_builtin(i)->id);
    if (w < 0) break;
    used += (size_t)w;
  }
}

const formation_def *cli_setup_find(const cli_setup *s, const char *id) {
  formation_catalog c = {s->user, s->nuser};
  return formation_catalog_find(&c, id);
}

static int unknown_formation(const char *where, const char *id, char *err,
                             size_t errlen) {
  char known[512];
  cli_known_formations(known, sizeof known);
  snprintf(err, errlen, "%s: unknown formation '%.40s' (known: %s)", where, id,
           known);
  return CLI_EXIT_USAGE;
}

static int compile_one(cli_setup *s, const formation_def *def, char *err,
                       size_t errlen) {
  if (s->nforms >= RESULTS_MAX_FORMATIONS) {
    snprintf(err, errlen, "more than %d formations requested",
             RESULTS_MAX_FORMATIONS);
    return CLI_EXIT_USAGE;
  }
  /* Ids key the JSON output: each may appear once. */
  for (int i = 0; i < s->nforms; i++)
    if (strcmp(s->forms[i].def.id, def->id) == 0) {
      snprintf(err, errlen, "formation %s is requested twice", def->id);
      return CLI_EXIT_USAGE;
    }
  /* The engine's message names the formation already. */
  if (engine_compile(def, &s->forms[s->nforms], err, errlen) != 0)
    return CLI_EXIT_USAGE;
  s->nforms++;
  return 0;
}

/* --formation-file definitions are loaded up front so that --spectrum
 * and --formation can name them too. */
static int load_user_files(const cli_options *o, cli_setup *s, char *err,
                           size_t errlen) {
  for (int i = 0; i < o->nforms; i++) {
    if (!o->forms[i].is_file) continue;
    /* As in reports: a file cannot redefine a formation that exists. */
    formation_catalog known = {s->user, s->nuser};
    if (formation_load_new(o->forms[i].text, &known, &s->user[s->nuser], err,
                           errlen) != 0)
      return CLI_EXIT_USAGE;
    s->nuser++;
  }
  return 0;
}

static int is_user_def(const cli_setup *s, const formation_def *def) {
  for (int i = 0; i < s->nuser; i++)
    if (def == &s->user[i]) return 1;
  return 0;
}

static int is_compiled(const cli_setup *s, const formation_def *def) {
  for (int i = 0; i < s->nforms; i++)
    if (strcmp(s->forms[i].def.id, def->id) == 0) return 1;
  return 0;
}

static int compile_options_list(const cli_options *o, cli_setup *s, char *err,
                                size_t errlen) {
  int user = 0;
  for (int i = 0; i < o->nforms; i++) {
    const formation_def *def = o->forms[i].is_file
                                   ? &s->user[user++]
                                   : cli_setup_find(s, o->forms[i].text);
    if (!def)
      return unknown_formation("--formation", o->forms[i].text, err, errlen);
    /* --formation-file F already requests F's formation: --formation
     * naming it as well is the same request, not a second one. */
    if (is_user_def(s, def) && is_compiled(s, def)) continue;
    int r = compile_one(s, def, err, errlen);
    if (r) return r;
  }
  return 0;
}

static int compile_mission_list(cli_setup *s, char *err, size_t errlen) {
  for (int i = 0; i < s->m.nformations; i++) {
    const formation_def *def = cli_setup_find(s, s->m.formations[i]);
    if (!def)
      return unknown_formation("mission formations", s->m.formations[i], err,
                               errlen);
    int r = compile_one(s, def, err, errlen);
    if (r) return r;
  }
  return 0;
}

static int alloc_setup(const cli_options *o, cli_setup *s, char *err,
                       size_t errlen) {
  s->forms = calloc(RESULTS_MAX_FORMATIONS, sizeof *s->forms);
  s->user = o->nforms ? calloc((size_t)o->nforms, sizeof *s->user) : NULL;
  if (!s->forms || (o->nforms && !s->user)) {
    snprintf(err, errlen, "out of memory");
    return CLI_EXIT_FAILURE;
  }
  return 0;
}

int cli_setup_init(const cli_options *o, cli_setup *s, char *err,
                   size_t errlen) {
  memset(s, 0, sizeof *s);
  int r = alloc_setup(o, s, err, errlen);
  if (!r) r = load_user_files(o, s, err, errlen);
  formation_catalog known = {s->user, s->nuser};
  if (!r) r = build_mission(o, &known, &s->m, err, errlen);
  if (!r && o->nforms)
    r = compile_options_list(o, s, err, errlen);
  else if (!r)
    r = compile_mission_list(s, err, errlen);
  if (r) cli_setup_free(s);
  return r;
}

int cli_setup_open(const cli_options *o, cli_setup *s) {
  char err[512];
  int status = cli_setup_init(o, s, err, sizeof err);
  if (status) cli_error("%s", err);
  return status;
}

void cli_setup_free(cli_setup *s) {
  for (int i = 0; i < s->nforms; i++) engine_formation_free(&s->forms[i]);
  free(s->forms);
  free(s->user);
  s->forms = NULL;
  s->user = NULL;
  s->nforms = s->nuser = 0;
}
