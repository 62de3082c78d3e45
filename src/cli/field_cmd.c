/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* --field (issues 10, 11): gravity-field error spectra of formations,
 * by the numerical method (field_run) or the quick-look one
 * (field_quick_run, --method quick).  Option values arrive as text from
 * main.c and are checked here through the settings table
 * (field_settings.h; bad input: one line, exit 2, nothing written); the
 * model is src/field; the views (table, CSV, JSON) only format its
 * results. */
#include "config.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <gsl/gsl_errno.h>

#include "cli.h"
#include "config/cfgdoc.h"
#include "field/field.h"
#include "sim3d/sim3d.h"
#include "json.h"

static const char *const default_formations[] = {"O2", "T3"};

/* The text of row's option: --degree, --arc and --step share their
 * slots with --sim3d (its settings table's), the others are --field's. */
static const char *option_text(const cli_options *o, const field_setting *row) {
  const sim3d_setting *shared = sim3d_setting_by_option(row->option);
  return shared ? o->sim3d_value[shared - sim3d_setting_at(0)]
                : o->field_value[row - field_setting_at(0)];
}

/* Every row of the settings table parsed, then their constraints. */
static int build_settings(const cli_options *o, field_config *c) {
  char err[256];
  field_config_default(c);
  for (size_t i = 0; i < field_setting_count(); i++) {
    const field_setting *row = field_setting_at(i);
    const char *text = option_text(o, row);
    if (text && field_setting_parse(row, text, c, err, sizeof err)) {
      cli_error("%s: %s", row->option, err);
      return CLI_EXIT_USAGE;
    }
  }
  const field_setting *which = NULL;
  if (field_settings_check(c, &which, err, sizeof err)) {
    cli_error("%s: %s", which->option, err);
    return CLI_EXIT_USAGE;
  }
  return 0;
}

/* The formations: --formation/--formation-file, the mission's list, or
 * O2 and T3; a problem is said on stderr. */
static int select_formations(const cli_options *o, cli_setup *su) {
  int st = cli_setup_open(o, su);
  if (st || su->nforms > 0) return st;
  for (size_t i = 0; i < sizeof default_formations / sizeof *default_formations; i++) {
    char err[512];
    if (engine_compile(formation_builtin_find(default_formations[i]),
                       &su->forms[su->nforms], err, sizeof err) != 0) {
      cli_error("%s", err);
      return CLI_EXIT_FAILURE;
    }
    su->nforms++;
  }
  return 0;
}

void cli_field_progress(int done, int total, void *pr) {
  cli_progress_update(pr, (size_t)done, (size_t)total);
}

static int init_problem(const engine_formation *f, const georeport_params *p,
                        const field_settings *s, field_problem *pb) {
  int st = field_problem_init(pb, f, p, s);
  if (st == GSL_EINVAL) {
    cli_error("--formation %s: a link joins two satellites at the same place "
              "on the orbit (no line of sight) or its combination is empty",
              f->def.id);
    return CLI_EXIT_USAGE;
  }
  if (st) {
    cli_error("--formation %s: %s", f->def.id,
              st == GSL_EDOM ? "the noise PSD is not positive at every bin"
                             : gsl_strerror(st));
    return CLI_EXIT_FAILURE;
  }
  return 0;
}

/* The command line's status for field_run/field_finish's. */
int cli_field_status(const char *id, int degree, int st, const field_result *r) {
  if (st == GSL_ESING) {
    cli_error("--formation %s: singular normal matrix (condition number %.3g): "
              "the arcs do not resolve degree %d; use more --days or a lower "
              "--degree",
              id, r->condition, degree);
    return CLI_EXIT_FAILURE;
  }
  if (st) {
    cli_error("--formation %s: %s", id, gsl_strerror(st));
    return CLI_EXIT_FAILURE;
  }
  return 0;
}

static int run_one(const cli_field_run *fr, int i, field_result *r) {
  cli_progress pr;
  char label[64];
  snprintf(label, sizeof label, "--field %s", fr->ids[i]);
  cli_progress_init(&pr, label, "arc");
  int st = fr->method == FIELD_METHOD_QUICK
               ? field_quick_run(&fr->pb[i], fr->love, fr->threshold, r)
               : field_run(&fr->pb[i], fr->love, fr->threshold,
                           pr.tty ? cli_field_progress : NULL, &pr, r);
  return cli_field_status(fr->ids[i], fr->s.degree, st, r);
}

static int print_results(const cli_options *o, const cli_field_run *fr,
                         const field_result *res) {
  cli_output out;
  if (cli_output_open(&out)) return CLI_EXIT_FAILURE;
  const field_setting *row = field_setting_by_option("--method");
  cli_field_view v = {&fr->s,         &fr->su.m.p, fr->threshold,
                      row->choices[fr->method], fr->su.forms, res,
                      fr->su.nforms};
  int ok = (o->json ? cli_print_field_json(out.fp, &v)
            : o->csv ? cli_print_field_csv(out.fp, &v)
                     : cli_print_field_table(out.fp, &v)) == 0;
  return cli_output_close(&out, ok);
}

/* Settings, formations, Love numbers and every formation's problem. */
static int setup_run(const cli_options *o, cli_field_run *fr) {
  memset(fr, 0, sizeof *fr);
  field_config c;
  int st = build_settings(o, &c);
  if (st) return st;
  fr->s = c.s;
  fr->threshold = c.threshold;
  fr->method = c.method;
  if ((st = select_formations(o, &fr->su))) return st;
  if (fr->su.nforms > FIELD_SHARD_MAX_FORMS) {
    cli_error("--formation: at most %d formations a run", FIELD_SHARD_MAX_FORMS);
    return CLI_EXIT_USAGE;
  }
  fr->love = malloc((size_t)(fr->s.degree + 1) * sizeof *fr->love);
  fr->pb = calloc((size_t)fr->su.nforms, sizeof *fr->pb);
  if (!fr->love || !fr->pb) return CLI_EXIT_FAILURE;
  st = cli_field_love(fr->s.degree, fr->love);
  for (int i = 0; i < fr->su.nforms && !st; i++) {
    fr->ids[i] = fr->su.forms[i].def.id;
    st = init_problem(&fr->su.forms[i], &fr->su.m.p, &fr->s, &fr->pb[i]);
  }
  return st;
}

static void free_run(cli_field_run *fr) {
  for (int i = 0; fr->pb && i < fr->su.nforms; i++) field_problem_free(&fr->pb[i]);
  free(fr->pb);
  free(fr->love);
  cli_setup_free(&fr->su);
}

int cli_cmd_field(const cli_options *o) {
  cli_field_run fr;
  int st = setup_run(o, &fr);
  if (!st && o->sim3d_shard && o->sim3d_merge) {
    cli_error("--shard and --merge cannot be combined");
    st = CLI_EXIT_USAGE;
  }
  if (!st && !!o->sim3d_shard != !!o->outdir) {
    cli_error(o->outdir ? "-o FILE applies to --field with --shard only"
                        : "--shard K/N needs -o FILE (the shard file)");
    st = CLI_EXIT_USAGE;
  }
  if (!st && fr.method == FIELD_METHOD_QUICK && (o->sim3d_shard || o->sim3d_merge)) {
    cli_error("--method quick: %s works on the numerical method's normal equations",
              o->sim3d_shard ? "--shard" : "--merge");
    st = CLI_EXIT_USAGE;
  }
  if (!st && o->sim3d_shard) {
    st = cli_field_shard(o, &fr);
    free_run(&fr);
    return st;
  }
  field_result *res = st ? NULL : calloc((size_t)fr.su.nforms, sizeof *res);
  if (!st && !res) st = CLI_EXIT_FAILURE;
  if (!st && o->sim3d_merge) st = cli_field_merge(o, &fr, res);
  for (int i = 0; !o->sim3d_merge && i < fr.su.nforms && !st; i++)
    st = run_one(&fr, i, &res[i]);
  if (!st) st = print_results(o, &fr, res);
  for (int i = 0; res && i < fr.su.nforms; i++) field_result_free(&res[i]);
  free(res);
  free_run(&fr);
  return st;
}
