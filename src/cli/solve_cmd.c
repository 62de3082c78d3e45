/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* --solve PARAM --for "RESULT=VALUE" (issue 13): the value of one
 * parameter at which one result, named as --print --json names it,
 * reaches a target (solve.h does the search).  Bad names exit 2 with a
 * suggestion; a target the range cannot reach exits 1 with what the
 * range gives.  The field resolution is the one --field --method quick
 * reports with its default settings. */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "cli.h"
#include "config/cfgdoc.h"
#include "config/field_settings.h"
#include "model/solve.h"
#include "json.h"

typedef struct {
  const registry_param *param;
  solve_result_name rn;
  char name[96];       /* the result as written: "qn_share(O2)" */
  double target;
  solve_field field;   /* the field resolution's settings (rn.q->field) */
  double *love;        /* field.love, owned                            */
} solve_request;

static int bad_param(const char *name) {
  const char *s = registry_suggest(name);
  cli_error("--solve: unknown parameter '%.60s'%s%s%s", name,
            s ? "; did you mean " : "", s ? s : "", s ? "?" : "");
  return CLI_EXIT_USAGE;
}

static int parse_request(const cli_options *o, solve_request *rq) {
  rq->param = registry_find(o->solve_param);
  if (!rq->param) return bad_param(o->solve_param);
  if (rq->param->kind != PARAM_REAL) {
    cli_error("--solve: %s is a choice, not a number to solve for",
              rq->param->name);
    return CLI_EXIT_USAGE;
  }
  char err[256];
  if (solve_parse_goal(o->solve_for, &rq->rn, &rq->target, err, sizeof err)) {
    cli_error("--for: %s", err);
    return CLI_EXIT_USAGE;
  }
  solve_result_label(&rq->rn, rq->name, sizeof rq->name);
  return 0;
}

/* The one formation a per-formation result needs, compiled into f. */
static int compile_formation(const cli_setup *s, const char *id,
                             engine_formation *f) {
  const formation_def *def = cli_setup_find(s, id);
  char err[256];
  if (!def) {
    char known[512];
    cli_known_formations(known, sizeof known);
    cli_error("--for: unknown formation '%.40s' (known: %s)", id, known);
    return CLI_EXIT_USAGE;
  }
  if (engine_compile(def, f, err, sizeof err) != 0) {
    cli_error("%s", err);
    return CLI_EXIT_USAGE;
  }
  return 0;
}

/* A result with digits significant digits, a mass also in tonnes; an
 * undefined field resolution is finer than the degree resolves. */
static void format_result(const solve_request *rq, double v, int digits,
                          char *buf, size_t len) {
  const solve_quantity *q = rq->rn.q;
  if (q->field && isnan(v)) {
    cfg_snprintf(buf, len, "< %.0f km", FIELD_HALF_WAVELENGTH_KM / rq->field.s.degree);
  } else if (strcmp(q->unit, "kg") == 0) {
    char human[48];
    registry_format_mass(v, human, sizeof human);
    cfg_snprintf(buf, len, "%.*g kg (%s)", digits, v, human);
  } else {
    cfg_snprintf(buf, len, "%.*g%s%s", digits, v, q->unit[0] ? " " : "",
                 q->unit);
  }
}

static int render(const cli_options *o, const solve_request *rq,
                  const solve_outcome *so) {
  cli_output out;
  int status = cli_output_open(&out);
  if (status) return status;
  if (o->json) {
    json_writer w;
    json_init(&w, out.fp);
    json_begin_object(&w, NULL);
    json_string(&w, "parameter", rq->param->name);
    json_number(&w, "value", so->value);
    json_number(&w, "achieved", so->achieved);
    json_end_object(&w);
    fputc('\n', out.fp);
  } else {
    char exact[40], human[64], got[96];
    cfg_format_exact(so->value, exact, sizeof exact);
    registry_format(rq->param, so->value, human, sizeof human);
    format_result(rq, so->achieved, 10, got, sizeof got);
    fprintf(out.fp, "%s = %s (%s): %s = %s (target %.10g)\n",
            rq->param->name, exact, human, rq->name, got, rq->target);
  }
  return cli_output_close(&out, !ferror(out.fp));
}

static int unreachable(const solve_request *rq, const solve_outcome *so) {
  char lo[48], hi[48], mn[96], mx[96], alo[96], ahi[96];
  registry_format(rq->param, so->lo, lo, sizeof lo);
  registry_format(rq->param, so->hi, hi, sizeof hi);
  /* an end where the field resolution is undefined is finer than all */
  int finer = rq->rn.q->field && (isnan(so->at_lo) || isnan(so->at_hi));
  format_result(rq, finer ? (double)NAN : so->min, 4, mn, sizeof mn);
  format_result(rq, so->max, 4, mx, sizeof mx);
  format_result(rq, so->at_lo, 4, alo, sizeof alo);
  format_result(rq, so->at_hi, 4, ahi, sizeof ahi);
  cli_error("--solve %s: no value from %s to %s reaches the target %.6g; "
            "the range gives %s to %s (%s at %s, %s at %s)",
            rq->param->name, lo, hi, rq->target, mn, mx, alo, lo, ahi, hi);
  return CLI_EXIT_FAILURE;
}

static int run(const cli_options *o, const solve_request *rq,
               const cli_setup *s, const engine_formation *forms, int n) {
  solve_outcome so;
  int rc = solve_run(&rq->rn, rq->target, rq->param, &s->m.p, forms, n,
                     &rq->field, &so);
  if (rc == GSL_EDOM) return unreachable(rq, &so);
  if (rc) {
    cli_error("--solve %s: the search failed: %s", rq->param->name,
              gsl_strerror(rc));
    return CLI_EXIT_FAILURE;
  }
  return render(o, rq, &so);
}

/* The field resolution's settings: --field's defaults and its Love
 * numbers, as --field --method quick. */
static int field_setup(solve_request *rq) {
  field_config c;
  field_config_default(&c);
  rq->love = malloc((size_t)(c.s.degree + 1) * sizeof *rq->love);
  if (!rq->love) {
    cli_error("--solve: out of memory");
    return CLI_EXIT_FAILURE;
  }
  rq->field = (solve_field){c.s, rq->love, c.threshold};
  return cli_field_love(c.s.degree, rq->love);
}

/* A per-formation result: its one formation, compiled here. */
static int run_formation(const cli_options *o, const solve_request *rq,
                         const cli_setup *s) {
  static engine_formation f; /* tens of kB */
  int status = compile_formation(s, rq->rn.form, &f);
  if (status) return status;
  status = run(o, rq, s, &f, 1);
  engine_formation_free(&f);
  return status;
}

int cli_cmd_solve(const cli_options *o) {
  solve_request rq = {0};
  int status = parse_request(o, &rq);
  if (!status && rq.rn.q->field) status = field_setup(&rq);
  cli_setup s;
  if (!status) status = cli_setup_open(o, &s);
  if (!status) {
    status = rq.rn.q->per_formation
                 ? run_formation(o, &rq, &s)
                 : run(o, &rq, &s, s.nforms ? s.forms : NULL, s.nforms);
    cli_setup_free(&s);
  }
  free(rq.love);
  return status;
}
