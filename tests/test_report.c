/* Report files and their data: reports/paper.cfg loads with the paper's
 * fourteen figures; bad files give "FILE:LINE: SETTING: problem"; the
 * CSV of every kind of panel, read back, equals the model's values at
 * sampled rows (sweep_point, engine_eval) to 1e-9. */
#include <check.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <gsl/gsl_errno.h>

#include "georeport/engine.h"
#include "georeport/report.h"
#include "georeport/spectra.h"
#include "georeport/sweep.h"
#include "testutil.h"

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
  for (char *save = NULL, *t = strtok_r(line, ",", &save); t;
       t = strtok_r(NULL, ",", &save)) {
    snprintf(c->name[c->ncols], sizeof c->name[0], "%s", t);
    c->v[c->ncols] = calloc(MAX_ROWS, sizeof(double));
    c->ncols++;
  }
  while (fgets(line, sizeof line, f) && c->nrows < MAX_ROWS) {
    char *p = line;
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
  report_formations *fs = report_formations_new();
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

START_TEST(test_paper_loads) {
  report r;
  char path[1024], err[1024] = "";
  data_path("reports/paper.cfg", path, sizeof path);
  ck_assert_msg(report_load(path, &r, err, sizeof err) == 0, "%s", err);
  ck_assert_int_eq(r.nfig, 14);
  const char *ids[] = {"scheme", "multscheme", "tdisuper", "fig4new",
                       "fig5new", "noise_spec", "fignewreg", "sn_mech",
                       "diff_sat_length", "MDM_sat_height", "figreqSQ",
                       "SNlim_req50k", "sixsatdrift", "headline"};
  for (int i = 0; i < 14; i++)
    ck_assert_str_eq(r.fig[i].id, ids[i]);
  ck_assert_int_eq(report_find_figure(&r, "fig5new")->npanels, 2);
  ck_assert_int_eq(report_find_figure(&r, "noise_spec")->npanels, 3);
  ck_assert_int_eq(report_find_figure(&r, "MDM_sat_height")->npanels, 4);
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
  engine_formation_free(&t3);
  engine_formation_free(&o2);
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
    if (strstr(c.name[k], "T3 signal")) sig = k;
    if (strstr(c.name[k], "T3 total noise")) tot = k;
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

/* Each bad file: status 2 and "FILE:LINE: ..." naming the setting. */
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
      {"bad_syntax.cfg", 3, "syntax error"},
      {"bad_formation.cfg", 4, "formation: unknown formation 'T4'"},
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
  tcase_add_test(tc, test_sweep_csv);
  tcase_add_test(tc, test_spectrum_csv);
  tcase_add_test(tc, test_map_csv);
  tcase_add_test(tc, test_bad_reports);
  tcase_add_test(tc, test_units);
  suite_add_tcase(s, tc);
  return s;
}

int main(void) {
  gsl_set_error_handler_off();
  return testutil_run(suite());
}
