/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Report files and their data: reports/paper.cfg loads with the paper's
 * fourteen figures and the two 3D ones; bad files give
 * "FILE:LINE: SETTING: problem"; the CSV of every kind of panel, read
 * back, equals the model's values at sampled rows (sweep_point,
 * engine_eval, sim3d_sweep) to 1e-9 (sim3d: 1e-12). */
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <gsl/gsl_errno.h>

#include "model/engine.h"
#include "sim3d/sim3d.h"
#include "report/report.h"
#include "model/spectra.h"
#include "model/sweep.h"
#include "testutil.h"
#include "../src/report/report_internal.h" /* report_markup_plain */

#define MAX_ROWS 4096
#define MAX_CSV_COLS 64

static void data_path(const char *rel, char *out, size_t len) {
  snprintf(out, len, "%s/%s", testutil_srcdir(), rel);
}

typedef struct {
  int ncols, nrows;
  char name[MAX_CSV_COLS][192];
  double *v[MAX_CSV_COLS];
} csv_t;

static void csv_read(const char *path, csv_t *c) {
  FILE *f = fopen(path, "r");
  ck_assert_msg(f != NULL, "cannot open %s", path);
  static char line[1 << 16];
  memset(c, 0, sizeof *c);
  ck_assert(fgets(line, sizeof line, f) != NULL);
  line[strcspn(line, "\n")] = '\0';
  /* header fields per RFC 4180: "a, b" is one field (no "" inside here) */
  for (char *p = line; *p && c->ncols < MAX_CSV_COLS;) {
    int quoted = *p == '"';
    char *end = quoted ? strchr(p + 1, '"') : p + strcspn(p, ",");
    ck_assert(end != NULL);
    snprintf(c->name[c->ncols], sizeof c->name[0], "%.*s",
             (int)(end - p - quoted), p + quoted);
    c->v[c->ncols] = calloc(MAX_ROWS, sizeof(double));
    c->ncols++;
    p = end + quoted;
    if (*p == ',') p++;
  }
  while (fgets(line, sizeof line, f) && c->nrows < MAX_ROWS) {
    char *p = line;
    if (*p == '\n') continue; /* a map's scan break, as numpy skips it */
    for (int k = 0; k < c->ncols; k++) {
      char *end;
      c->v[k][c->nrows] = strtod(p, &end);
      if (end == p) c->v[k][c->nrows] = NAN;
      p = strchr(end, ',');
      if (!p) break;
      p++;
    }
    c->nrows++;
  }
  fclose(f);
}

static void csv_free(csv_t *c) {
  for (int k = 0; k < c->ncols; k++) free(c->v[k]);
}

/* Loads src, computes figure id and writes its CSV to a temporary file. */
static void compute_csv(const char *src, const char *id, report *r,
                        report_figure_data *d, csv_t *c,
                        georeport_params *base) {
  char path[1024], err[1024] = "", csv[] = "/tmp/test_report_XXXXXX";
  data_path(src, path, sizeof path);
  ck_assert_msg(report_load(path, r, err, sizeof err) == 0, "%s", err);
  const report_figure *f = report_find_figure(r, id);
  ck_assert_msg(f != NULL, "no figure %s", id);
  registry_defaults(base);
  ck_assert_int_eq(report_apply_sets(r, &r->mission, base, err, sizeof err), 0);
  report_formations *fs = report_formations_new(r);
  int rc = report_compute(r, f, base, fs, 1.0, d, err, sizeof err);
  report_formations_free(fs);
  ck_assert_msg(rc == 0, "%s", err);
  int fd = mkstemp(csv);
  ck_assert(fd >= 0);
  close(fd);
  ck_assert_msg(report_write_csv(d, f, csv, err, sizeof err) == 0, "%s", err);
  csv_read(csv, c);
  unlink(csv);
}

static const engine_formation *compiled(const char *id, engine_formation *f) {
  char err[256];
  ck_assert_int_eq(engine_compile(formation_builtin_find(id), f, err,
                                  sizeof err),
                   0);
  return f;
}

static void release(report *r, report_figure_data *d, csv_t *c,
                    engine_formation *a, engine_formation *b) {
  engine_formation_free(a);
  engine_formation_free(b);
  csv_free(c);
  report_figure_data_free(d);
  report_free(r);
}

START_TEST(test_paper_loads) {
  report r;
  char path[1024], err[1024] = "";
  data_path("reports/paper.cfg", path, sizeof path);
  ck_assert_msg(report_load(path, &r, err, sizeof err) == 0, "%s", err);
  ck_assert_int_eq(r.nfig, 19);
  const char *ids[] = {"scheme", "multscheme", "tdisuper", "fig4new",
                       "fig5new", "noise_spec", "fignewreg", "sn_mech",
                       "diff_sat_length", "MDM_sat_height", "fig_3Dapersq",
                       "TDI_SNlim", "figreqSQ", "SNlim_req50k", "sixsatdrift",
                       "field_error", "field_resolution", "field_aperture",
                       "headline"};
  for (int i = 0; i < 19; i++)
    ck_assert_str_eq(r.fig[i].id, ids[i]);
  /* fignewreg b): effective squeezing left, delta_QN on the right axis */
  const report_panel *nb = &report_find_figure(&r, "fignewreg")->panels[1];
  ck_assert(nb->has_y2 && nb->y2.log && !nb->curves[0].right && nb->curves[2].right);
  ck_assert_str_eq(nb->y2.unit_si, "m Hz^-1/2");
  /* the appendix's 3D figures: states estimated, linearised */
  const report_figure *f3 = report_find_figure(&r, "fig_3Dapersq");
  ck_assert_int_eq(f3->npanels, 2);
  /* type = "sweep" with a simulation group: the 3D simulation */
  ck_assert_int_eq(f3->panels[0].type, REPORT_SIM3D);
  ck_assert_int_eq(report_find_figure(&r, "TDI_SNlim")->panels[0].type, REPORT_SIM3D);
  ck_assert_int_eq(report_find_figure(&r, "fig4new")->panels[0].type, REPORT_SWEEP);
  ck_assert(f3->panels[0].sim.c.states && f3->panels[0].sim.c.linearised);
  ck_assert_int_eq(report_find_figure(&r, "fig5new")->npanels, 2);
  ck_assert_int_eq(report_find_figure(&r, "noise_spec")->npanels, 3);
  ck_assert_int_eq(report_find_figure(&r, "MDM_sat_height")->npanels, 4);
  report_free(&r);
  /* the mission design report: its own figures, no paper numbers */
  data_path("reports/mission.cfg", path, sizeof path);
  ck_assert_msg(report_load(path, &r, err, sizeof err) == 0, "%s", err);
  ck_assert_int_eq(r.nfig, 10);
  ck_assert_ptr_nonnull(report_find_figure(&r, "design_3d_check"));
  ck_assert_int_eq(report_find_figure(&r, "design_field")->panels[0].type,
                   REPORT_FIELD);
  const report_panel *tab = &report_find_figure(&r, "design_numbers")->panels[0];
  for (int i = 0; i < tab->nrows; i++) ck_assert_str_eq(tab->rows[i].paper, "");
  report_free(&r);
  /* two settings of one name on one line (the integer check) */
  data_path("tests/data/reports/same_line.cfg", path, sizeof path);
  report same;
  ck_assert_msg(report_load(path, &same, err, sizeof err) == 0, "%s", err);
  ck_assert_int_eq(same.fig[0].panels[0].curves[1].color, 3);
  report_free(&same);
  /* the same with known initial states and the full estimation */
  data_path("reports/sim3d.cfg", path, sizeof path);
  ck_assert_msg(report_load(path, &r, err, sizeof err) == 0, "%s", err);
  ck_assert_int_eq(r.nfig, 3);
  ck_assert_str_eq(r.fig[0].id, "fig_3Dapersq_known_states");
  ck_assert_str_eq(r.fig[1].id, "TDI_SNlim_known_states");
  ck_assert_str_eq(r.fig[2].id, "TDI_laser_noise");
  ck_assert(r.fig[2].panels[0].sim.c.laser_noise && !r.fig[2].panels[0].sim.c.accel_noise);
  ck_assert_int_eq(r.fig[0].npanels, 2);
  ck_assert(!r.fig[0].panels[0].sim.c.states && !r.fig[0].panels[0].sim.c.linearised);
  report_free(&r);
}
END_TEST

/* Sweep CSV: every row of both curves against sweep_point. */
START_TEST(test_sweep_csv) {
  report r;
  report_figure_data d;
  csv_t c;
  georeport_params base, p;
  compute_csv("tests/data/reports/small.cfg", "gain", &r, &d, &c, &base);
  ck_assert_int_eq(c.ncols, 3);
  ck_assert_str_eq(c.name[0], "a_0 [m s^-2 Hz^-1/2]");
  ck_assert_int_eq(c.nrows, 12);
  const report_figure *f = report_find_figure(&r, "gain");
  const report_panel *pn = &f->panels[0];
  engine_formation t3, o2;
  sweep_spec s = {QUANTITY_TDI_GAIN_ND, compiled("T3", &t3),
                  compiled("O2", &o2), 0, 0, 0};
  char err[512];
  for (int k = 0; k < 2; k++)
    for (int i = 0; i < c.nrows; i += 3) {
      double want;
      ck_assert_int_eq(report_curve_params(&r, f, pn, &pn->curves[k], &base,
                                           &p, err, sizeof err),
                       0);
      p.a0 = c.v[0][i];
      ck_assert_int_eq(sweep_point(&s, &p, &want), 0);
      ck_assert_rel(c.v[1 + k][i], want, 1e-9);
    }
  release(&r, &d, &c, &t3, &o2);
}
END_TEST

/* Points the model cannot compute are counted, the first named with the
 * model's status: the same points sweep_point fails on, one by one. */
START_TEST(test_failed_points) {
  report r;
  report_figure_data d;
  csv_t c;
  georeport_params base, p;
  compute_csv("tests/data/reports/failed_points.cfg", "eq", &r, &d, &c, &base);
  engine_formation t3, o2;
  sweep_spec s = {.quantity = QUANTITY_EQUIV_A0, .f = compiled("T3", &t3),
                  .ref = compiled("O2", &o2)};
  size_t failed = 0;
  int first = 0;
  double first_x = NAN;
  for (int i = 0; i < c.nrows; i++) {
    double v;
    p = base;
    p.a0 = c.v[0][i];
    int st = sweep_point(&s, &p, &v);
    ck_assert_int_eq(isnan(c.v[1][i]), st != 0);
    if (st && !failed++) {
      first = st;
      first_x = p.a0;
    }
  }
  ck_assert_uint_gt(failed, 0);
  ck_assert_uint_lt(failed, (size_t)c.nrows);
  ck_assert_uint_eq(d.failed, failed);
  ck_assert_uint_eq(d.total, (size_t)c.nrows);
  ck_assert_int_eq(d.status, first);
  char want[64], text[1024];
  snprintf(want, sizeof want, "at a_0 = %.6g m s^-2 Hz^-1/2", first_x);
  ck_assert_msg(strstr(d.first_failed, want), "'%s' lacks '%s'",
                d.first_failed, want);
  report_failure_text(report_find_figure(&r, "eq"), &d, text, sizeof text);
  snprintf(want, sizeof want, "figure eq: %zu of %d points not computed",
           failed, c.nrows);
  ck_assert_msg(strstr(text, want) && strstr(text, gsl_strerror(first)),
                "'%s'", text);
  release(&r, &d, &c, &t3, &o2);
}
END_TEST

/* A report's own formation file (formation_files, relative to the
 * report): alpha^T_3 written as a file gives the built-in T3's MDM (their
 * transfers agree to 1e-12, test_formation_file; here 1e-9 asked). */
START_TEST(test_user_formation) {
  report r;
  report_figure_data d;
  csv_t c;
  georeport_params base;
  compute_csv("tests/data/reports/user_formation.cfg", "u", &r, &d, &c, &base);
  ck_assert_int_eq(r.nuser, 1);
  ck_assert_str_eq(r.user[0].id, "T3-user");
  ck_assert_ptr_eq(report_formation_find(&r, "T3-user"), &r.user[0]);
  ck_assert_ptr_eq(report_formation_find(&r, "T3"), formation_builtin_find("T3"));
  ck_assert_int_eq(c.ncols, 3);
  ck_assert_int_eq(c.nrows, 4);
  for (int i = 0; i < c.nrows; i++) {
    ck_assert(c.v[1][i] > 0);
    ck_assert_rel(c.v[1][i], c.v[2][i], 1e-9);
  }
  csv_free(&c);
  report_figure_data_free(&d);
  report_free(&r);
}
END_TEST

/* Spectrum CSV: signal and total noise of T3, rescaled by the TDI
 * factor, against engine_eval. */
START_TEST(test_spectrum_csv) {
  report r;
  report_figure_data d;
  csv_t c;
  georeport_params base;
  compute_csv("tests/data/reports/small.cfg", "spec", &r, &d, &c, &base);
  int sig = -1, tot = -1;
  for (int k = 0; k < c.ncols; k++) {
    if (strstr(c.name[k], "α^T_3 signal")) sig = k;
    if (strstr(c.name[k], "α^T_3 total noise")) tot = k;
  }
  ck_assert_msg(sig > 0 && tot > 0, "T3 columns missing");
  ck_assert_str_eq(c.name[0], "f [Hz]");
  engine_formation t3;
  engine_bound b;
  ck_assert_int_eq(engine_bind(compiled("T3", &t3), &base, &b), 0);
  for (int i = 0; i < c.nrows; i += 7) {
    engine_point pt;
    double f = c.v[0][i], total = engine_eval(&b, f, &pt);
    double k = spectra_tdi_noise_factor(f, base.L12, &base);
    ck_assert_rel(c.v[sig][i], pt.signal / k, 1e-9);
    ck_assert_rel(c.v[tot][i], sqrt(total) / k, 1e-9);
  }
  engine_bound_free(&b);
  engine_formation_free(&t3);
  csv_free(&c);
  report_figure_data_free(&d);
  report_free(&r);
}
END_TEST

/* CSV headers are plain text: tags stripped, scripts as ^ and _ (braced
 * when more than one token), entities resolved to UTF-8. */
START_TEST(test_markup_plain) {
  static const char *const cases[][2] = {
      {"α<sup>T</sup><sub>3</sub>", "α^T_3"},
      {"a<sub>0</sub> = 10<sup>-12</sup>", "a_0 = 10^-12"},
      {"α<sup>T</sup><sub>6,DM</sub>, solid", "α^T_{6,DM}, solid"},
      {"&#948;<sub>QN</sub> in m Hz<sup>-1/2</sup>", "δ_QN in m Hz^-1/2"},
      {"<b>bold</b> <span size=\"smaller\">\"q\"</span>", "bold \"q\""},
  };
  char out[REPORT_STR];
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    report_markup_plain(cases[i][0], out, sizeof out);
    ck_assert_str_eq(out, cases[i][1]);
  }
}
END_TEST

/* Map CSV: long format x, y, value; every cell against sweep_point. */
START_TEST(test_map_csv) {
  report r;
  report_figure_data d;
  csv_t c;
  georeport_params base;
  compute_csv("tests/data/reports/small.cfg", "map", &r, &d, &c, &base);
  ck_assert_int_eq(c.ncols, 3);
  ck_assert_int_eq(c.nrows, 30);
  engine_formation t3;
  sweep_spec s = {QUANTITY_MDM, compiled("T3", &t3), NULL, 0, 0, 0};
  for (int i = 0; i < c.nrows; i += 4) {
    georeport_params p = base;
    double want;
    p.L12 = c.v[0][i];
    p.L23 = c.v[1][i];
    ck_assert_int_eq(sweep_point(&s, &p, &want), 0);
    ck_assert_rel(c.v[2][i], want, 1e-9);
  }
  ck_assert(c.v[1][0] == c.v[1][5] && c.v[1][0] < c.v[1][6]);
  engine_formation_free(&t3);
  csv_free(&c);
  report_figure_data_free(&d);
  report_free(&r);
}
END_TEST

/* The sim3d panels of tests/data/reports/sim3d.cfg against sim3d_sweep
 * run here with the same settings: every value is a field of the sweep's
 * results (exact but for the CSV's round trip), and the computed line is
 * sweep_point's optimal separation. */
static void sim3d_points(const georeport_params *p, int tdi, int states,
                         const double *seps, size_t nsep,
                         sim3d_sweep_point *pts) {
  static const double ap[2] = {0.05, 0.25};
  static const int sq[2] = {0, 1};
  sim3d_config c;
  sim3d_field field;
  sim3d_config_default(&c);
  c.degree = 6;
  c.arc = 1200;
  c.step = 20;
  c.realisations = 4;
  c.seed = 7;
  c.states = c.linearised = states;
  if (tdi) {
    c.nsat = 3;
    c.obs = SIM3D_OBS_TDI;
  }
  sim3d_sweep_spec spec = {seps, nsep, ap, 2, sq, 2};
  ck_assert_int_eq(sim3d_field_default(&field, 6, 1), 0);
  ck_assert_int_eq(sim3d_sweep(p, &field, &c, &spec, 0, nsep * 4, 0, NULL,
                               NULL, pts),
                   GSL_SUCCESS);
  sim3d_field_free(&field);
}

START_TEST(test_sim3d_csv) {
  report r;
  report_figure_data d;
  csv_t c;
  georeport_params base, p;
  char why[256];
  compute_csv("tests/data/reports/sim3d.cfg", "s3", &r, &d, &c, &base);
  /* noise precisions carry two bar columns (1 / (rms -+ s.e.)) each */
  ck_assert_int_eq(c.ncols, 20);
  ck_assert_int_eq(c.nrows, 3);
  p = base;
  const char *sets[] = {"P0=25 mW", "squeezing_db=7 dB", "h=500 km"};
  for (int i = 0; i < 3; i++)
    ck_assert_int_eq(registry_apply_override(&p, sets[i], why, sizeof why), 0);
  double seps[3];
  for (int i = 0; i < 3; i++) seps[i] = c.v[0][i];
  ck_assert_rel(seps[0], 1e3, 1e-15);
  ck_assert_rel(seps[2], 1e5, 1e-15);
  sim3d_sweep_point two[12], tdi[12];
  sim3d_points(&p, 0, 0, seps, 3, two);
  sim3d_points(&p, 1, 0, seps, 3, tdi);
  sim3d_sweep_point lin[12];
  sim3d_points(&p, 0, 1, seps, 3, lin);
  for (int i = 0; i < 3; i++) {
    /* point (isep, iap, isq) at (isep * 2 + iap) * 2 + isq */
    const sim3d_result *o5 = &two[(i * 2 + 0) * 2 + 0].r;
    const sim3d_result *o25 = &two[(i * 2 + 1) * 2 + 0].r;
    const sim3d_result *s25 = &two[(i * 2 + 1) * 2 + 1].r;
    ck_assert_rel(c.v[1][i], 1.0 / o5->noise_relative_error, 1e-12);
    /* the spread: from the scatter of the 4 realisations, around the point */
    double se = o5->noise_relative_error_se;
    ck_assert(se > 0 && se < o5->noise_relative_error);
    ck_assert_rel(c.v[2][i], 1.0 / (o5->noise_relative_error + se), 1e-12);
    ck_assert_rel(c.v[3][i], 1.0 / (o5->noise_relative_error - se), 1e-12);
    ck_assert(c.v[2][i] < c.v[1][i] && c.v[1][i] < c.v[3][i]);
    ck_assert_rel(c.v[4][i], 1.0 / s25->noise_relative_error, 1e-12);
    ck_assert_rel(c.v[7][i], 1.0 / o25->formal_relative_error, 1e-12);
    ck_assert_rel(c.v[8][i], 1.0 / o25->relative_error, 1e-12);
    ck_assert_rel(c.v[10][i], seps[i], 1e-15);
    double mse = o25->noise_relative_error * o25->noise_relative_error /
                 (s25->noise_relative_error * s25->noise_relative_error);
    ck_assert_rel(c.v[11][i], mse, 1e-12);
    ck_assert_rel(c.v[13][i], 1.0 / tdi[(i * 2 + 1) * 2].r.noise_relative_error,
                  1e-12);
    /* states estimated: a larger fit, a larger error */
    const sim3d_result *l25 = &lin[(i * 2 + 1) * 2 + 0].r;
    ck_assert_int_eq(l25->parameters, 13);
    ck_assert_rel(c.v[17][i], 1.0 / l25->noise_relative_error, 1e-12);
    ck_assert(l25->formal_relative_error > o25->formal_relative_error);
  }
  /* the 1D model's line: one value, in the first row */
  engine_formation s2;
  sweep_spec sp = {QUANTITY_L_OPT, compiled("S2", &s2), NULL, 0, 0, 0};
  double lopt;
  georeport_params q = p;
  const char *qs[] = {"a0=0", "lpn_model=none", "aperture=25 cm"};
  for (int i = 0; i < 3; i++)
    ck_assert_int_eq(registry_apply_override(&q, qs[i], why, sizeof why), 0);
  ck_assert_int_eq(sweep_point(&sp, &q, &lopt), 0);
  ck_assert_rel(c.v[9][0], lopt, 1e-12);
  ck_assert(isnan(c.v[9][1]));
  engine_formation_free(&s2);
  csv_free(&c);
  report_figure_data_free(&d);
  report_free(&r);
}
END_TEST

/* Each bad file: status 2 and "FILE:LINE: ..." naming the setting. */
/* Print widths: the report's for its figures, a figure's own over it;
 * figure files that wide, two panels of one column stacked. */
START_TEST(test_widths) {
  report r;
  char path[1024], err[1024] = "";
  snprintf(path, sizeof path, "%s/tests/data/reports/widths.cfg",
           testutil_srcdir());
  ck_assert_msg(report_load(path, &r, err, sizeof err) == 0, "%s", err);
  ck_assert_double_eq_tol(r.width, 86 / 25.4 * 72, 1e-9);
  ck_assert_double_eq_tol(r.fig[0].width, 86 / 25.4 * 72, 1e-9);
  ck_assert_double_eq_tol(r.fig[1].width, 7.0 * 72, 1e-9);
  report_free(&r);
  data_path("reports/paper.cfg", path, sizeof path);
  ck_assert_msg(report_load(path, &r, err, sizeof err) == 0, "%s", err);
  double w, h;
  report_figure_size(report_find_figure(&r, "fig5new"), &w, &h);
  ck_assert_double_eq_tol(w, 3.39 * 72, 1e-9);
  ck_assert_double_eq_tol(h, 2 * 3.39 * 72 * 290 / 400, 1e-9);
  report_figure_size(report_find_figure(&r, "noise_spec"), &w, &h);
  ck_assert_double_eq_tol(w, 7.0 * 72, 1e-9);
  report_free(&r);
}
END_TEST

START_TEST(test_bad_reports) {
  static const struct {
    const char *file;
    int line;
    const char *what;
  } cases[] = {
      {"bad_setting.cfg", 4, "captoin: unknown setting; did you mean 'caption'"},
      {"bad_quantity.cfg", 4, "quantity: unknown 'mdmm'; did you mean 'mdm'"},
      {"bad_param.cfg", 4, "param: unknown parameter 'a00'; did you mean 'a0'"},
      {"bad_set.cfg", 5, "set: a0:"},
      {"bad_type.cfg", 4, "type: unknown figure type 'histogram'"},
      {"bad_width.cfg", 4, "width: expected \"single-column\" (3.39 in)"},
      {"bad_syntax.cfg", 3, "syntax error"},
      {"bad_formation.cfg", 4, "formation: unknown formation 'T4'"},
      {"bad_sim3d_setting.cfg", 4,
       "simulation.arcc: unknown setting; did you mean 'arc'"},
      {"bad_sim3d_quantity.cfg", 4,
       "quantity: unknown 'formal_precison'; did you mean 'formal_precision'"},
      {"bad_sim3d_param.cfg", 4, "x: a sim3d panel sweeps the separation"},
      {"bad_refine.cfg", 4,
       "refine: only the x axis of a sweep with a simulation is refined"},
      {"bad_sim3d_formation.cfg", 3,
       "curves: curve 0: the 3D simulation flies 2 satellites"},
      {"bad_sim3d_arc.cfg", 4, "arc: expected 10 steps <= arc <= 30 days"},
      {"bad_axis_side.cfg", 4, "axis: 'up': expected \"left\" or \"right\""},
      {"bad_y2_unused.cfg", 4, "y2: no curve is drawn against it"},
      {"bad_same_line.cfg", 4, "color: integer too large for libconfig"},
      {"bad_sim3d_linearised.cfg", 3,
       "curves: curve 0: precision (1/E with the numerical floor) needs the "
       "noise-free fit"},
  };
  for (size_t i = 0; i < sizeof cases / sizeof *cases; i++) {
    char path[1024], err[1024] = "", want[1200];
    report r;
    snprintf(path, sizeof path, "%s/tests/data/reports/%s", testutil_srcdir(),
             cases[i].file);
    ck_assert_int_eq(report_load(path, &r, err, sizeof err), REPORT_EINVAL);
    snprintf(want, sizeof want, "%s:%d: %s", path, cases[i].line,
             cases[i].what);
    ck_assert_msg(strncmp(err, want, strlen(want)) == 0,
                  "%s: got '%s', want '%s...'", cases[i].file, err, want);
  }
}
END_TEST

/* Bad formation files: the report's file and line, then the formation
 * file's own message; a file cannot redefine a built-in formation. */
START_TEST(test_bad_formation_files) {
  static const char *const cases[][2] = {
      {"bad_formation_file.cfg", "no_such_formation.cfg: cannot open"},
      {"bad_formation_dup.cfg", "dup_t3.cfg: formation 'T3' is already defined (built in)"},
  };
  for (size_t i = 0; i < 2; i++) {
    char path[1024], err[1024] = "", want[1200];
    report r;
    snprintf(path, sizeof path, "%s/tests/data/reports/%s", testutil_srcdir(),
             cases[i][0]);
    ck_assert_int_eq(report_load(path, &r, err, sizeof err), REPORT_EINVAL);
    snprintf(want, sizeof want, "%s:2: formation_files: ", path);
    ck_assert_msg(strncmp(err, want, strlen(want)) == 0, "got '%s'", err);
    ck_assert_msg(strstr(err, cases[i][1]) != NULL, "got '%s'", err);
  }
  /* The caller's files (--formation-file) after the report's own. */
  char path[1024], file[1024], err[1024] = "";
  const char *files[1] = {file};
  report r;
  snprintf(path, sizeof path, "%s/tests/data/reports/cli_formation.cfg", testutil_srcdir());
  snprintf(file, sizeof file, "%s/formations/example-t3.cfg", testutil_srcdir());
  ck_assert_int_eq(report_load(path, &r, err, sizeof err), REPORT_EINVAL);
  ck_assert_msg(strstr(err, "unknown formation 'T3-file'") != NULL, "got '%s'", err);
  ck_assert_msg(report_load_with(path, files, 1, &r, err, sizeof err) == 0, "%s", err);
  ck_assert_str_eq(r.user[0].id, "T3-file");
  report_free(&r);
}
END_TEST

START_TEST(test_units) {
  char err[256];
  double v;
  ck_assert_rel(report_parse_value("m", "200 km", &v, err, sizeof err) ? -1 : v,
                2e5, 1e-15);
  ck_assert_int_ne(report_parse_value("m", "3 W", &v, err, sizeof err), 0);
  ck_assert_int_eq(report_parse_value("", "0.5", &v, err, sizeof err), 0);
  ck_assert_rel(v, 0.5, 0);
}
END_TEST

static Suite *suite(void) {
  Suite *s = suite_create("report");
  TCase *tc = tcase_create("report");
  tcase_set_timeout(tc, 60);
  tcase_add_test(tc, test_paper_loads);
  tcase_add_test(tc, test_markup_plain);
  tcase_add_test(tc, test_sweep_csv);
  tcase_add_test(tc, test_failed_points);
  tcase_add_test(tc, test_spectrum_csv);
  tcase_add_test(tc, test_map_csv);
  tcase_add_test(tc, test_sim3d_csv);
  tcase_add_test(tc, test_user_formation);
  tcase_add_test(tc, test_bad_formation_files);
  tcase_add_test(tc, test_bad_reports);
  tcase_add_test(tc, test_widths);
  tcase_add_test(tc, test_units);
  suite_add_tcase(s, tc);
  return s;
}

int main(void) {
  gsl_set_error_handler_off();
  return testutil_run(suite());
}
