/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The batch: check every input first (report, --only, theme, mission,
 * output directory), then compute and write figure by figure with a
 * progress line each, then the report PDF and the mission file. */
#define _POSIX_C_SOURCE 200809L /* clock_gettime, mkdir */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "config/atomic_file.h"
#include "report_render.h"

typedef struct {
  const report_batch_options *o;
  report r;
  theme t;
  mission m;
  char dir[4096];
  int n;
  int *which;
  report_figure_data *data;
} batch;

/* sim3d_scale (0 < s <= 1; the CLI reads GEOREPORT_SIM3D_SCALE) shortens
 * the simulation arcs of sim3d figures, as points_scale thins swept axes:
 * for the tests, which render every figure three times per CI run. */
static double sim3d_scale(const report_batch_options *o) {
  return o->sim3d_scale > 0 ? o->sim3d_scale : 1.0;
}

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* -r takes a file, or the name of a shipped report (paper, sim3d) the way
 * --theme takes a theme's name. */
static int shipped_name(const char *s) {
  size_t n = strlen(s);
  return !strchr(s, '/') && !(n > 4 && strcmp(s + n - 4, ".cfg") == 0) &&
         access(s, R_OK) != 0;
}

static int load_report(batch *b, char *err, size_t errlen) {
  char path[4096], file[256];
  const char *p = b->o->report_path;
  if (!p || shipped_name(p)) {
    snprintf(file, sizeof file, "%s.cfg", p ? p : "paper");
    if (!report_find_default(file, path, sizeof path)) {
      snprintf(err, errlen, "report %s not found in %s", file, path);
      return REPORT_EINVAL;
    }
    p = path;
  }
  return report_load_with(p, b->o->formation_files, b->o->nformation_files,
                          &b->r, err, errlen);
}

static int unknown_only(const batch *b, const char *id, char *err,
                        size_t errlen) {
  cfg_suggestion s;
  char known[1024] = "";
  cfg_suggest_init(&s);
  for (int i = 0; i < b->r.nfig; i++) {
    size_t n = strlen(known);
    cfg_suggest_try(&s, id, b->r.fig[i].id);
    snprintf(known + n, sizeof known - n, "%s%s", i ? ", " : "",
             b->r.fig[i].id);
  }
  const char *best = cfg_suggest_result(&s, id);
  if (best)
    snprintf(err, errlen, "--only: %s has no figure '%s'; did you mean '%s'?",
             b->r.path, id, best);
  else
    snprintf(err, errlen, "--only: %s has no figure '%s' (figures: %s)",
             b->r.path, id, known);
  return REPORT_EINVAL;
}

static int select_figures(batch *b, char *err, size_t errlen) {
  b->which = calloc((size_t)(b->r.nfig ? b->r.nfig : 1), sizeof *b->which);
  b->data = calloc((size_t)(b->r.nfig ? b->r.nfig : 1), sizeof *b->data);
  if (!b->which || !b->data) {
    snprintf(err, errlen, "out of memory");
    return REPORT_EFAIL;
  }
  for (int k = 0; k < b->o->nonly; k++)
    if (!report_find_figure(&b->r, b->o->only[k]))
      return unknown_only(b, b->o->only[k], err, errlen);
  for (int i = 0; i < b->r.nfig; i++) {
    int take = b->o->nonly == 0;
    for (int k = 0; k < b->o->nonly && !take; k++)
      take = strcmp(b->o->only[k], b->r.fig[i].id) == 0;
    if (take) b->which[b->n++] = i;
  }
  return 0;
}

/* "preset grace-next, file m.cfg and 2 --set overrides", for the title
 * page: a reader sees which mission the figures are of. */
static void describe_mission(batch *b) {
  char *s = b->r.mission_source, esc[4200];
  size_t len = sizeof b->r.mission_source, n = 0;
  s[0] = '\0';
  if (b->o->preset) {
    plot_markup_escape(b->o->preset, esc, sizeof esc);
    n += (size_t)snprintf(s + n, len - n, "the preset <tt>%s</tt>", esc);
  }
  if (b->o->config && n < len) {
    plot_markup_escape(b->o->config, esc, sizeof esc);
    if (strcmp(b->o->config, "-") == 0)
      n += (size_t)snprintf(s + n, len - n, "%sa file on standard input",
                            n ? ", " : "");
    else
      n += (size_t)snprintf(s + n, len - n, "%sthe file <tt>%s</tt>",
                            n ? ", " : "", esc);
  }
  if (b->o->nsets && n < len)
    snprintf(s + n, len - n, "%s%d --set override%s", n ? ", " : "",
             b->o->nsets, b->o->nsets > 1 ? "s" : "");
}

static int build_mission(batch *b, char *err, size_t errlen) {
  mission_defaults(&b->m);
  int rc = report_apply_sets(&b->r, &b->r.mission, &b->m.p, err, errlen);
  if (!rc && b->o->preset &&
      mission_load_preset(b->o->preset, &b->m, err, errlen))
    rc = REPORT_EINVAL;
  if (!rc && b->o->config && mission_load(b->o->config, &b->m, err, errlen))
    rc = REPORT_EINVAL;
  if (!rc && registry_apply_overrides(&b->m.p, b->o->sets, b->o->nsets, err,
                                      errlen))
    rc = REPORT_EINVAL;
  if (!rc) describe_mission(b);
  return rc;
}

static int load_theme(batch *b, char *err, size_t errlen) {
  if (!b->o->theme) {
    theme_default(&b->t);
    return 0;
  }
  char why[512];
  if (theme_load(b->o->theme, &b->t, why, sizeof why) == THEME_OK) return 0;
  snprintf(err, errlen, "--theme: %s", why);
  return REPORT_EINVAL;
}

static int make_dir(const char *path, char *err, size_t errlen) {
  struct stat st;
  if (mkdir(path, 0777) != 0 && errno != EEXIST) {
    snprintf(err, errlen, "cannot create the output directory %s: %s", path,
             strerror(errno));
    return REPORT_EINVAL;
  }
  if (stat(path, &st) != 0 || !S_ISDIR(st.st_mode) ||
      access(path, W_OK | X_OK) != 0) {
    snprintf(err, errlen, "cannot write to the output directory %s: %s", path,
             errno ? strerror(errno) : "not a directory");
    return REPORT_EINVAL;
  }
  return 0;
}

/* An output directory, cleared of the temporaries a killed run left
 * (kill -9 during a write): only atomic_file's own, of dead processes. */
static int output_dir(const char *path, char *err, size_t errlen) {
  int rc = make_dir(path, err, errlen);
  if (rc) return rc;
  int n = atomic_file_clear_stale(path, err, errlen);
  if (n < 0) return REPORT_EINVAL;
  if (n > 0)
    fprintf(stderr, "removed %d temporary file%s of an interrupted run in %s\n",
            n, n > 1 ? "s" : "", path);
  return 0;
}

static int prepare_dirs(batch *b, char *err, size_t errlen) {
  char sub[4200];
  snprintf(b->dir, sizeof b->dir, "%s", b->o->outdir ? b->o->outdir
                                                     : "georeport-out");
  int rc = output_dir(b->dir, err, errlen);
  snprintf(sub, sizeof sub, "%s/figures", b->dir);
  if (!rc) rc = output_dir(sub, err, errlen);
  snprintf(sub, sizeof sub, "%s/data", b->dir);
  if (!rc) rc = output_dir(sub, err, errlen);
  return rc;
}

static int one_figure(batch *b, report_formations *fs, int k, char *err,
                      size_t errlen) {
  const report_figure *f = &b->r.fig[b->which[k]];
  char path[4400];
  int rc = report_compute_scaled(&b->r, f, &b->m.p, fs, b->o->points_scale,
                                 sim3d_scale(b->o), &b->data[k], err, errlen);
  snprintf(path, sizeof path, "%s/data/%s.csv", b->dir, f->id);
  if (!rc && report_data_columns(&b->data[k]) > 0) { /* schematics: none */
    rc = report_write_csv(&b->data[k], f, path, err, errlen);
    snprintf(path, sizeof path, "%s/data/%s.json", b->dir, f->id);
    if (!rc)
      rc = report_write_csv_meta(&b->r, f, b->o->points_scale,
                                 sim3d_scale(b->o), path, err, errlen);
  }
  report_draw_ctx c = {&b->r, f, &b->data[k], &b->m.p, &b->t, NULL};
  for (int fmt = 0; !rc && fmt < 3; fmt++) {
    if (!(b->o->formats & (1u << fmt))) continue;
    snprintf(path, sizeof path, "%s/figures/%s.%s", b->dir, f->id,
             plot_format_ext(fmt));
    rc = report_render_figure(&c, path, fmt, b->o->dpi, err, errlen);
  }
  return rc;
}

/* On a terminal, the figure's line counts the points of the sweep under
 * way, at most ten times a second; elsewhere the line stays one line. */
typedef struct {
  char prefix[128];
  double last;
} live_line;

static void live_progress(size_t done, size_t total, void *vctx) {
  live_line *l = vctx;
  double t = now();
  if (done < total && t - l->last < 0.1) return;
  l->last = t;
  fprintf(stderr, "\r%s%zu/%zu\033[K", l->prefix, done, total);
  fflush(stderr);
}

static int run_figures(batch *b, char *err, size_t errlen) {
  report_formations *fs = report_formations_new(&b->r);
  if (!fs) {
    snprintf(err, errlen, "out of memory");
    return REPORT_EFAIL;
  }
  live_line live = {"", 0};
  int tty = isatty(STDERR_FILENO);
  if (tty) report_formations_set_progress(fs, live_progress, &live);
  int rc = 0;
  for (int k = 0; k < b->n && !rc; k++) {
    double t0 = now();
    snprintf(live.prefix, sizeof live.prefix, "[%d/%d] %s ... ", k + 1, b->n,
             b->r.fig[b->which[k]].id);
    live.last = t0;
    fputs(live.prefix, stderr);
    fflush(stderr);
    rc = one_figure(b, fs, k, err, errlen);
    if (tty) fprintf(stderr, "\r%s\033[K", live.prefix);
    if (rc)
      fputs("failed\n", stderr);
    else if (b->data[k].failed)
      fprintf(stderr, "%.2f s (%zu point%s not computed: gaps)\n",
              now() - t0, b->data[k].failed, b->data[k].failed > 1 ? "s" : "");
    else
      fprintf(stderr, "%.2f s\n", now() - t0);
  }
  report_formations_free(fs);
  return rc;
}

static int write_pdf_and_mission(batch *b, char *err, size_t errlen) {
  char path[4400];
  int rc = 0;
  if (b->o->formats & (1u << PLOT_FMT_PDF)) {
    double t0 = now();
    report_doc doc = {{&b->r, NULL, NULL, &b->m.p, &b->t, NULL},
                      &b->m, b->n, b->which, b->data};
    snprintf(path, sizeof path, "%s/%s.pdf", b->dir, b->r.name);
    rc = report_render_pdf(&doc, path, err, errlen);
    if (!rc)
      fprintf(stderr, "report: %s (%d pages) %.2f s\n", path, b->n + 2,
              now() - t0);
  }
  snprintf(path, sizeof path, "%s/mission.cfg", b->dir);
  if (!rc && mission_save(path, &b->m, err, errlen)) rc = REPORT_EFAIL;
  return rc;
}

static void where(const batch *b, double seconds) {
  const char *ext[3] = {"pdf", "svg", "png"};
  char list[32] = "";
  for (int f = 0; f < 3; f++)
    if (b->o->formats & (1u << f)) {
      size_t n = strlen(list);
      snprintf(list + n, sizeof list - n, "%s%s", n ? "," : "", ext[f]);
    }
  fprintf(stderr, "figures: %s/figures/<id>.{%s} (%d figures)\n", b->dir, list,
          b->n);
  fprintf(stderr, "data:    %s/data/<id>.csv (provenance: <id>.json)\n",
          b->dir);
  fprintf(stderr, "mission: %s/mission.cfg\n", b->dir);
  fprintf(stderr, "done in %.2f s\n", seconds);
}

/* Figures drawn with gaps are written, but the run failed: one line
 * naming each such figure and its first point not computed. */
static int gaps(const batch *b, char *err, size_t errlen) {
  size_t n = 0;
  err[0] = '\0';
  for (int k = 0; k < b->n && n + 1 < errlen; k++) {
    char one[512];
    report_failure_text(&b->r.fig[b->which[k]], &b->data[k], one, sizeof one);
    if (one[0])
      n += (size_t)snprintf(err + n, errlen - n, "%s%s", n ? "; " : "", one);
  }
  return n ? REPORT_EFAIL : 0;
}

int report_batch(const report_batch_options *o, char *err, size_t errlen) {
  batch b;
  double t0 = now();
  memset(&b, 0, sizeof b);
  b.o = o;
  err[0] = '\0';
  int rc = load_report(&b, err, errlen);
  if (rc) return rc;
  rc = select_figures(&b, err, errlen);
  if (!rc) rc = load_theme(&b, err, errlen);
  if (!rc) rc = build_mission(&b, err, errlen);
  for (int k = 0; !rc && k < b.n; k++)
    rc = report_check_figure(&b.r, &b.r.fig[b.which[k]], &b.m.p, err, errlen);
  if (!rc) rc = prepare_dirs(&b, err, errlen);
  if (!rc) rc = run_figures(&b, err, errlen);
  if (!rc) rc = write_pdf_and_mission(&b, err, errlen);
  if (!rc) where(&b, now() - t0);
  if (!rc) rc = gaps(&b, err, errlen);
  for (int k = 0; k < b.n && b.data; k++) report_figure_data_free(&b.data[k]);
  free(b.data);
  free(b.which);
  report_free(&b.r);
  return rc;
}
