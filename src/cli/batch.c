/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* --batch: render a report (src/report) with the command line's mission,
 * formats, theme and figure selection.  GEOREPORT_POINTS_SCALE (0 < s <=
 * 1) thins every swept axis and GEOREPORT_SIM3D_SCALE shortens the
 * simulation arcs, for quick test runs. */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "plot/plot.h"
#include "report/report.h"

/* "pdf,png,svg" -> bit mask of plot formats. */
static int parse_formats(const char *list, unsigned *mask) {
  char buf[128];
  *mask = 0;
  if (!list) {
    *mask = (1u << PLOT_FMT_PDF) | (1u << PLOT_FMT_SVG) | (1u << PLOT_FMT_PNG);
    return 0;
  }
  snprintf(buf, sizeof buf, "%s", list);
  for (char *save = NULL, *tok = strtok_r(buf, ",", &save); tok;
       tok = strtok_r(NULL, ",", &save)) {
    int f;
    if (plot_format_parse(tok, &f)) {
      cli_error("--format: unknown format '%s' (expected pdf, png, svg)", tok);
      return CLI_EXIT_USAGE;
    }
    *mask |= 1u << f;
  }
  if (!*mask) {
    cli_error("--format: expected a list such as pdf,png,svg");
    return CLI_EXIT_USAGE;
  }
  return 0;
}

int cli_cmd_batch(const cli_options *o) {
  report_batch_options b;
  char err[1024];
  memset(&b, 0, sizeof b);
  int rc = parse_formats(o->formats, &b.formats);
  if (rc) return rc;
  if (cli_env_scale("GEOREPORT_POINTS_SCALE", &b.points_scale, err,
                    sizeof err) ||
      cli_env_scale("GEOREPORT_SIM3D_SCALE", &b.sim3d_scale, err,
                    sizeof err)) {
    cli_error("%s", err);
    return CLI_EXIT_USAGE;
  }
  /* --formation-file joins the report's formation files (main.c refuses
   * --formation ID outside --print). */
  const char **files = o->nforms ? calloc((size_t)o->nforms, sizeof *files) : NULL;
  if (o->nforms && !files) {
    cli_error("out of memory");
    return CLI_EXIT_FAILURE;
  }
  for (int i = 0; i < o->nforms; i++) files[i] = o->forms[i].text;
  b.formation_files = files;
  b.nformation_files = o->nforms;
  b.report_path = o->report;
  b.outdir = o->outdir;
  b.theme = o->theme;
  b.dpi = o->dpi;
  b.only = o->only;
  b.nonly = o->nonly;
  b.preset = o->preset;
  b.config = o->config;
  b.sets = o->sets;
  b.nsets = o->nsets;
  rc = report_batch(&b, err, sizeof err);
  free(files);
  if (rc) cli_error("%s", err);
  return rc == REPORT_EINVAL ? CLI_EXIT_USAGE
         : rc             ? CLI_EXIT_FAILURE
                          : CLI_EXIT_OK;
}
