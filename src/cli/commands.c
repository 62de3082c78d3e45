/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* --print and --spectrum: build the mission, ask the model, hand the
 * numbers to a view.  Any failure is reported before a byte of the
 * output is written. */
#include "config.h"

#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "cli.h"

static int render_results(const cli_options *o, const georeport_params *p,
                          const results_set *r) {
  cli_output out;
  int status = cli_output_open(&out);
  if (status) return status;
  int rc =
      o->json ? cli_print_json(out.fp, p, r) : cli_print_table(out.fp, p, r);
  if (rc) cli_error("cannot format the output");
  return cli_output_close(&out, rc == 0);
}

int cli_cmd_print(const cli_options *o) {
  static results_set r; /* a few kB: keep it off the stack */
  cli_setup s;
  int status = cli_setup_open(o, &s);
  if (status) return status;
  int rc = results_compute(&s.m.p, s.nforms ? s.forms : NULL, s.nforms,
                           RESULTS_ALL, &r);
  if (rc) {
    cli_error("computing the results failed: %s", gsl_strerror(rc));
    status = CLI_EXIT_FAILURE;
  } else {
    status = render_results(o, &s.m.p, &r);
  }
  cli_setup_free(&s);
  return status;
}

static int render_spectrum(const cli_options *o, const char *id,
                           const engine_bound *b) {
  double fmax;
  char why[400];
  if (cli_spectrum_top(&b->p, &fmax, why, sizeof why)) {
    cli_error("--spectrum: %s", why);
    return CLI_EXIT_USAGE;
  }
  cli_output out;
  int status = cli_output_open(&out);
  if (status) return status;
  int rc = cli_print_spectrum(out.fp, id, b, CLI_SPECTRUM_FMIN, fmax, o->points,
                              o->csv);
  if (rc) cli_error("cannot format the spectrum");
  return cli_output_close(&out, rc == 0);
}

static int spectrum_of(const cli_options *o, const formation_def *def,
                       const georeport_params *p) {
  static engine_formation f; /* tens of kB */
  engine_bound b;
  char err[256];
  if (engine_compile(def, &f, err, sizeof err) != 0) {
    cli_error("formation %s: %s", def->id, err);
    return CLI_EXIT_USAGE;
  }
  int status;
  int rc = engine_bind(&f, p, &b);
  if (rc) {
    cli_error("formation %s: cannot evaluate: %s", def->id, gsl_strerror(rc));
    status = CLI_EXIT_FAILURE;
  } else {
    status = render_spectrum(o, def->id, &b);
    engine_bound_free(&b);
  }
  engine_formation_free(&f);
  return status;
}

int cli_cmd_spectrum(const cli_options *o) {
  cli_setup s;
  int status = cli_setup_open(o, &s);
  if (status) return status;
  const formation_def *def = cli_setup_find(&s, o->spectrum_id);
  if (!def) {
    char known[512];
    cli_known_formations(known, sizeof known);
    cli_error("--spectrum: unknown formation '%.40s' (known: %s)",
              o->spectrum_id, known);
    status = CLI_EXIT_USAGE;
  } else {
    status = spectrum_of(o, def, &s.m.p);
  }
  cli_setup_free(&s);
  return status;
}
