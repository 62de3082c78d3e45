/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* --sim3d: one case of the 3D simulation, a sweep (whole or one shard),
 * and --merge of shard files.  Option values arrive as text from main.c
 * and are checked here; bad input exits 2 with one line. */
#include "config.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <gsl/gsl_errno.h>

#include "cli.h"
#include "config/gravity_file.h"
#include "sim3d/sim3d.h"

/* The built-in field's seed: fixed, so the default prior never changes
 * (--seed is the noise's). */
#define SIM3D_FIELD_SEED 1UL

/* The simulation settings of the command line over the defaults, each
 * checked by its row of the settings table, then the constraints between
 * them (sim3d_settings_check). */
static int build_config(const cli_options *o, sim3d_config *c) {
  char err[512];
  sim3d_config_default(c);
  for (size_t i = 0; i < sim3d_setting_count(); i++) {
    const sim3d_setting *s = sim3d_setting_at(i);
    if (o->sim3d_value[i] && sim3d_setting_parse(s, o->sim3d_value[i], c, err, sizeof err)) {
      cli_error("%s: %s", s->option, err);
      return CLI_EXIT_USAGE;
    }
  }
  int tdi = o->sim3d_tdi || (o->sim3d_sweep && strcmp(o->sim3d_sweep, "tdi") == 0);
  const sim3d_setting *obs = sim3d_setting_find("observable");
  if (tdi && o->sim3d_value[obs - sim3d_setting_at(0)]) {
    cli_error("--observable: none with TDI, which fits its combination");
    return CLI_EXIT_USAGE;
  }
  if (tdi) {
    c->nsat = 3;
    c->obs = SIM3D_OBS_TDI;
  }
  const sim3d_setting *which;
  if (sim3d_settings_check(c, &which, err, sizeof err)) {
    cli_error("%s: %s", which->option, err);
    return CLI_EXIT_USAGE;
  }
  return 0;
}

static int build_field(const cli_options *o, int degree, sim3d_field *f) {
  char err[1024];
  if (o->sim3d_gravity_file) {
    if (gravity_file_load(o->sim3d_gravity_file, degree, f, err, sizeof err)) {
      cli_error("%s", err);
      return CLI_EXIT_USAGE;
    }
    return 0;
  }
  if (sim3d_field_default(f, degree, SIM3D_FIELD_SEED)) {
    cli_error("out of memory");
    return CLI_EXIT_FAILURE;
  }
  return 0;
}

/* A chord longer than the orbit's diameter has no satellites to fly it:
 * refused as input, naming the setting, before anything is integrated.
 * A sweep flies its own separations (one for both arms). */
static int check_geometry(const georeport_params *p, const sim3d_field *f,
                          const sim3d_config *c, const char *sweep,
                          const double *seps, size_t nsep) {
  double top = sim3d_max_chord(f, p->h);
  const char *names[2] = {"L12 (or L)", "L23 (or L)"};
  double v[2] = {p->L12, p->L23};
  for (size_t i = 0; i < nsep; i++)
    if (!(seps[i] <= top)) {
      cli_error("--sweep %s: separation %g km exceeds the orbit's diameter "
                "2 (R + h) = %g km (h = %g km): no circular orbit has that chord",
                sweep, seps[i] / 1e3, top / 1e3, p->h / 1e3);
      return CLI_EXIT_USAGE;
    }
  double period = sim3d_orbit_period(f, p->h), h = sim3d_integration_step(c);
  if (!(period >= SIM3D_STEPS_PER_ORBIT * h)) {
    cli_error("--step: the orbit's period %.3g s (GM %g m^3 s^-2, R + h = %g km) spans "
              "fewer than %d integration steps of %g s: use a step below %.3g s",
              period, f->gm, (f->radius + p->h) / 1e3, SIM3D_STEPS_PER_ORBIT, h,
              period / SIM3D_STEPS_PER_ORBIT);
    return CLI_EXIT_USAGE;
  }
  for (int i = 0; !sweep && i < (c->nsat == 3 ? 2 : 1); i++)
    if (!(v[i] <= top)) {
      cli_error("%s: %g km exceeds the orbit's diameter 2 (R + h) = %g km "
                "(h = %g km): no circular orbit has that chord",
                names[i], v[i] / 1e3, top / 1e3, p->h / 1e3);
      return CLI_EXIT_USAGE;
    }
  return 0;
}

/* "sim3d failed (L12 = 100 km, h = 500 km, C55): STEP: GSL reason". */
static void report_failure(const georeport_params *p, const sim3d_config *c,
                           double sep, const char *failure, int status) {
  char coef[32];
  sim3d_coef_format(&c->coef, coef, sizeof coef);
  cli_error("sim3d failed (L12 = %g km%s, h = %g km, %s, arc %g s, step %g s): %s: %s",
            sep / 1e3, c->nsat == 3 ? " = L23" : "", p->h / 1e3, coef, c->arc,
            c->step, failure ? failure : "the computation", gsl_strerror(status));
}

static void progress(size_t done, size_t total, void *ctx) {
  cli_progress_update(ctx, done, total);
}

int cli_parse_shard(const char *text, size_t *k, size_t *n) {
  unsigned long a, b;
  char tail;
  if (!text) {
    *k = *n = 1;
    return 0;
  }
  if (sscanf(text, "%lu/%lu%c", &a, &b, &tail) != 2 || b < 1 || a < 1 || a > b ||
      b > 100000) {
    cli_error("--shard: expected K/N with 1 <= K <= N, got '%.40s'", text);
    return CLI_EXIT_USAGE;
  }
  *k = a;
  *n = b;
  return 0;
}

static int run_sweep(const cli_options *o, const georeport_params *p,
                     const sim3d_field *f, const sim3d_config *c) {
  sim3d_sweep_spec spec;
  if (strcmp(o->sim3d_sweep, "aperture") == 0) {
    sim3d_sweep_aperture_spec(&spec);
  } else if (strcmp(o->sim3d_sweep, "tdi") == 0) {
    sim3d_sweep_tdi_spec(&spec);
  } else {
    cli_error("--sweep: expected aperture or tdi, got '%.40s'", o->sim3d_sweep);
    return CLI_EXIT_USAGE;
  }
  size_t k, nparts, first, count, total = sim3d_sweep_count(&spec);
  int st = cli_parse_shard(o->sim3d_shard, &k, &nparts);
  if (st) return st;
  sim3d_sweep_shard(&spec, k - 1, nparts, &first, &count);
  sim3d_sweep_point *pts = calloc(count ? count : 1, sizeof *pts);
  if (!pts) {
    cli_error("out of memory");
    return CLI_EXIT_FAILURE;
  }
  st = check_geometry(p, f, c, o->sim3d_sweep, spec.separations, spec.nsep);
  if (st) {
    free(pts);
    return st;
  }
  cli_progress pr;
  cli_progress_init(&pr, "sim3d sweep", "separations");
  int status = sim3d_sweep(p, f, c, &spec, first, count, 0, pr.tty ? progress : NULL,
                           &pr, pts);
  if (status) {
    for (size_t i = 0; i < count; i++)
      if (pts[i].status) {
        report_failure(p, c, pts[i].separation, pts[i].r.failure, pts[i].status);
        break;
      }
    free(pts);
    return CLI_EXIT_FAILURE;
  }
  cli_output out;
  if (cli_output_open(&out)) {
    free(pts);
    return CLI_EXIT_FAILURE;
  }
  int ok = cli_print_sim3d_csv_header(out.fp) == 0;
  for (size_t i = 0; ok && i < count; i++)
    ok = cli_print_sim3d_csv_row(out.fp, first + i, &pts[i], o->sim3d_sweep, total) == 0;
  free(pts);
  return cli_output_close(&out, ok);
}

/* --merge: shard files of one sweep, in any order, into the whole
 * sweep.  Every point must appear exactly once. */
typedef struct {
  char sweep[32];
  size_t total;
  char **rows;              /* by index */
  char header[2048];
} merge_state;

static int merge_fail(const char *path, long line, const char *what) {
  cli_error("%s:%ld: %s", path, line, what);
  return CLI_EXIT_USAGE;
}

/* The row's index (first field) and its sweep and points (the last two);
 * 0, or what is wrong. */
static const char *row_fields(const char *line, size_t *idx, char *sweep, size_t len,
                              size_t *total) {
  char *end;
  errno = 0;
  unsigned long i = strtoul(line, &end, 10);
  if (end == line || *end != ',' || errno) return "row does not start with an index";
  const char *pts = strrchr(line, ',');
  const char *sw = pts;
  while (sw > line && sw[-1] != ',') sw--;
  if (sw <= end + 1 || (size_t)(pts - sw) >= len) return "row lacks the sweep and points";
  memcpy(sweep, sw, (size_t)(pts - sw));
  sweep[pts - sw] = 0;
  errno = 0;
  unsigned long n = strtoul(pts + 1, &end, 10);
  if (end == pts + 1 || (*end && *end != '\n') || errno) return "row lacks the points";
  *idx = i;
  *total = n;
  return NULL;
}

static int merge_row(const char *path, long no, const char *line, merge_state *ms) {
  char sweep[32];
  size_t idx, total;
  const char *why = row_fields(line, &idx, sweep, sizeof sweep, &total);
  if (why) return merge_fail(path, no, why);
  if (!ms->rows) {
    snprintf(ms->sweep, sizeof ms->sweep, "%s", sweep);
    ms->total = total;
    ms->rows = calloc(total ? total : 1, sizeof *ms->rows);
    if (!ms->rows) return merge_fail(path, no, "out of memory");
  } else if (strcmp(sweep, ms->sweep) != 0 || total != ms->total) {
    return merge_fail(path, no, "shard of a different sweep");
  }
  if (idx >= ms->total) return merge_fail(path, no, "index beyond the sweep's points");
  if (ms->rows[idx]) return merge_fail(path, no, "point given twice (overlapping shards?)");
  if (!(ms->rows[idx] = strdup(line))) return merge_fail(path, no, "out of memory");
  return 0;
}

static int merge_file(const char *path, merge_state *ms) {
  FILE *fp = fopen(path, "r");
  if (!fp) {
    cli_error("%s: %s", path, strerror(errno));
    return CLI_EXIT_USAGE;
  }
  char line[2048];
  long no = 1;
  int st = 0;
  size_t n;
  if (!fgets(line, sizeof line, fp) || strncmp(line, "index,", 6) != 0 ||
      (n = strlen(line)) < 15 || strcmp(line + n - 14, ",sweep,points\n") != 0)
    st = merge_fail(path, 1, "not a georeport --sim3d --sweep file (no CSV header)");
  else if (ms->header[0] && strcmp(line, ms->header) != 0)
    st = merge_fail(path, 1, "CSV header differs from the first file's");
  else
    snprintf(ms->header, sizeof ms->header, "%s", line);
  while (!st && fgets(line, sizeof line, fp)) st = merge_row(path, ++no, line, ms);
  fclose(fp);
  return st;
}

static int cli_cmd_sim3d_merge(const cli_options *o) {
  if (o->noperands < 1) {
    cli_error("--merge: give the shard files; try 'georeport --help'");
    return CLI_EXIT_USAGE;
  }
  merge_state ms;
  memset(&ms, 0, sizeof ms);
  int st = 0;
  for (int i = 0; !st && i < o->noperands; i++) st = merge_file(o->operands[i], &ms);
  for (size_t i = 0; !st && i < ms.total; i++)
    if (!ms.rows[i]) {
      cli_error("--merge: point %zu of %zu is in none of the files (missing shard?)", i,
                ms.total);
      st = CLI_EXIT_USAGE;
    }
  cli_output out;
  if (!st && !(st = cli_output_open(&out))) {
    fputs(ms.header, out.fp);
    for (size_t i = 0; i < ms.total; i++) fputs(ms.rows[i], out.fp);
    st = cli_output_close(&out, !ferror(out.fp));
  }
  for (size_t i = 0; ms.rows && i < ms.total; i++) free(ms.rows[i]);
  free(ms.rows);
  return st;
}

int cli_cmd_sim3d(const cli_options *o) {
  if (o->sim3d_merge) return cli_cmd_sim3d_merge(o);
  char err[1024];
  mission m;
  if (cli_mission_build(o, &m, err, sizeof err)) {
    cli_error("%s", err);
    return CLI_EXIT_USAGE;
  }
  sim3d_config c;
  int st = build_config(o, &c);
  if (st) return st;
  if (o->sim3d_shard && !o->sim3d_sweep) {
    cli_error("--shard applies to --sweep only; try 'georeport --help'");
    return CLI_EXIT_USAGE;
  }
  if (o->sim3d_sweep && o->json) {
    cli_error("--json applies to one --sim3d case, not to --sweep (CSV)");
    return CLI_EXIT_USAGE;
  }
  sim3d_field f;
  if ((st = build_field(o, c.degree, &f))) return st;
  if (c.coef.n > f.nmax) {
    cli_error("--coefficient: degree %d is above the file's degree %d", c.coef.n, f.nmax);
    sim3d_field_free(&f);
    return CLI_EXIT_USAGE;
  }
  if (!o->sim3d_sweep && (st = check_geometry(&m.p, &f, &c, NULL, NULL, 0))) {
    sim3d_field_free(&f);
    return st;
  }
  if (o->sim3d_sweep) {
    st = run_sweep(o, &m.p, &f, &c);
    sim3d_field_free(&f);
    return st;
  }
  sim3d_result r;
  int status = sim3d_run(&m.p, &f, &c, &r);
  sim3d_field_free(&f);
  if (status == GSL_EDOM) {
    cli_error("--coefficient: the prior value is 0, so E = |C - C^|/C is undefined");
    return CLI_EXIT_USAGE;
  }
  if (status) {
    report_failure(&m.p, &c, m.p.L12, r.failure, status);
    return CLI_EXIT_FAILURE;
  }
  cli_output out;
  if (cli_output_open(&out)) return CLI_EXIT_FAILURE;
  return cli_output_close(&out, cli_print_sim3d(out.fp, &c, &r, o->json) == 0);
}
