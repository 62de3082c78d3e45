/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The quick-look method (issue 11): agreement with the numerical
 * method on a small case of the documented set (doc/field.md, "The
 * quick-look method"), its white-noise scaling laws, and its order of
 * unknowns and C/S symmetry. */
#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "field/field.h"
#include "field/field_quick.h"
#include "field/field_spd.h"
#include "config/field_settings.h"
#include "config/registry.h"
#include "sim3d/sim3d.h"
#include "testutil.h"

/* The factors the issue states for 5 <= l <= N and for the resolution. */
#define QUICK_RMS_FACTOR 1.5
#define QUICK_RESOLUTION_TOL 0.10

static double inclination = 89.0 * M_PI / 180; /* the registry's default */

static field_problem problem(const char *id, int degree, double step, double days,
                             double asd, double h, double L) {
  georeport_params p;
  registry_defaults(&p);
  p.inclination = inclination;
  p.h = h;
  p.L12 = p.L23 = L;
  engine_formation f;
  char err[200];
  ck_assert_int_eq(engine_compile(formation_builtin_find(id), &f, err, sizeof err), 0);
  field_settings s = {degree, 86400, step, days, asd, SIM3D_GM, SIM3D_RADIUS, SIM3D_OMEGA};
  field_problem pb;
  ck_assert_int_eq(field_problem_init(&pb, &f, &p, &s), 0);
  engine_formation_free(&f);
  return pb;
}

/* Degree 15 over 8 days at 60 s, h = 400 km, 100 km arms (a small case
 * of the set): quick rms_l within the stated factor of the numerical
 * one for 5 <= l <= N, and the resolution, at the threshold the
 * numerical cumulative EWH reaches at degree 10, within 10 %.  Measured:
 * ratios 0.98 to 1.01. */
static void agree(const char *id, double asd) {
  field_problem pb = problem(id, 15, 60, 8, asd, 400e3, 100e3);
  double love[16] = {0};
  field_result num, quick;
  ck_assert_int_eq(field_run(&pb, love, 1.0, NULL, NULL, &num), 0);
  double thr = num.cumulative_ewh[10 - 2];
  ck_assert_int_eq(field_summarise(&pb, love, thr, &num), 0);
  ck_assert_int_eq(field_quick_run(&pb, love, thr, &quick), 0);
  for (int l = 5; l <= 15; l++) {
    double r = quick.rms[l - 2] / num.rms[l - 2];
    ck_assert_msg(r < QUICK_RMS_FACTOR && r > 1 / QUICK_RMS_FACTOR,
                  "%s, white %g: l = %d quick/numerical %.3f", id, asd, l, r);
  }
  ck_assert_msg(fabs(quick.resolution_km / num.resolution_km - 1) < QUICK_RESOLUTION_TOL,
                "%s: resolution %.1f km against %.1f km", id, quick.resolution_km,
                num.resolution_km);
  field_result_free(&num);
  field_result_free(&quick);
  field_problem_free(&pb);
}

START_TEST(agrees_with_numerical_o2) { agree("O2", 0); agree("O2", 1e-10); }
END_TEST

START_TEST(agrees_with_numerical_t3) { agree("T3", 0); }
END_TEST

/* At 70 degrees the Earth's rotation against the orbit's direction
 * matters (near 90 degrees prograde and retrograde look alike): the sign
 * of m omega in the frequencies is checked here. */
START_TEST(agrees_at_low_inclination) {
  inclination = 70.0 * M_PI / 180;
  agree("O2", 0);
  inclination = 89.0 * M_PI / 180;
}
END_TEST

/* White noise: sigma = ASD sqrt(1/(T w)) per block, so the errors scale
 * with the ASD and with 1/sqrt(mission length) exactly (1e-12). */
START_TEST(white_noise_scaling_laws) {
  double love[31] = {0};
  field_problem a = problem("T3", 30, 30, 8, 1e-11, 500e3, 200e3);
  field_problem b = problem("T3", 30, 30, 8, 3e-11, 500e3, 200e3);
  field_problem c = problem("T3", 30, 30, 32, 1e-11, 500e3, 200e3);
  field_result ra, rb, rc;
  ck_assert_int_eq(field_quick_run(&a, love, 0.01, &ra), 0);
  ck_assert_int_eq(field_quick_run(&b, love, 0.01, &rb), 0);
  ck_assert_int_eq(field_quick_run(&c, love, 0.01, &rc), 0);
  for (size_t j = 0; j < a.nunknowns; j++) {
    ck_assert_rel(rb.sigma[j], 3 * ra.sigma[j], 1e-12);
    ck_assert_rel(rc.sigma[j], 0.5 * ra.sigma[j], 1e-12);
  }
  field_result_free(&ra);
  field_result_free(&rb);
  field_result_free(&rc);
  field_problem_free(&a);
  field_problem_free(&b);
  field_problem_free(&c);
}
END_TEST

/* Every unknown gets a finite positive sigma in field_problem's order
 * (degree 120, the speed target's size): sigma_C = sigma_S for m >= 1
 * (a long mission sees every longitude alike), and the degree RMS
 * follows from them as field_summarise defines it. */
START_TEST(fills_every_unknown) {
  field_problem pb = problem("O2", 120, 30, 30, 0, 500e3, 200e3);
  double *love = calloc(121, sizeof *love);
  field_result r;
  ck_assert_int_eq(field_quick_run(&pb, love, 0.01, &r), 0);
  ck_assert_uint_eq(r.nunknowns, 14637);
  for (size_t j = 0; j < pb.nunknowns; j++) {
    ck_assert(isfinite(r.sigma[j]) && r.sigma[j] > 0);
    if (pb.ps[j]) ck_assert_rel(r.sigma[j], r.sigma[j - 1], 1e-15);
  }
  ck_assert(r.condition >= 1 && isfinite(r.condition));
  field_result_free(&r);
  free(love);
  field_problem_free(&pb);
}
END_TEST

/* The speed work of issue 11 changed how the results are computed, not
 * what they are: the sigmas and the condition number of a degree-120 case
 * (the speed target's) and a degree-60 white-noise case equal, to 1e-10,
 * the values the code before it gave (tests/data/field_quick, a sample of
 * the unknowns; measured 6e-13 and 2e-14).  Formations with delayed terms
 * are not among them: their combination cancels at low frequencies, so
 * that rounding alone moves their low-degree errors (doc/field.md,
 * "Speed"). */
#define QUICK_REF_TOL 1e-10
static void matches(const char *file, const char *id, int degree, double asd) {
  char path[1024], line[256];
  snprintf(path, sizeof path, "%s/tests/data/field_quick/%s", testutil_srcdir(), file);
  FILE *fp = fopen(path, "r");
  ck_assert_msg(fp != NULL, "%s", path);
  field_problem pb = problem(id, degree, 30, 30, asd, 500e3, 200e3);
  double *love = calloc((size_t)degree + 1, sizeof *love);
  field_result r;
  ck_assert_int_eq(field_quick_run(&pb, love, 0.01, &r), 0);
  size_t n = 0, j;
  double x;
  while (fgets(line, sizeof line, fp)) {
    if (sscanf(line, "condition %lf", &x) == 1) {
      ck_assert_rel(r.condition, x, QUICK_REF_TOL);
    } else if (sscanf(line, "%zu %lf", &j, &x) == 2) {
      ck_assert_uint_lt(j, pb.nunknowns);
      ck_assert_msg(fabs(r.sigma[j] / x - 1) <= QUICK_REF_TOL, "%s: unknown %zu: %.17g, was %.17g",
                    file, j, r.sigma[j], x);
      n++;
    }
  }
  fclose(fp);
  ck_assert_uint_gt(n, pb.nunknowns / 8);
  field_result_free(&r);
  free(love);
  field_problem_free(&pb);
}

START_TEST(matches_reference) {
  matches("o2_120.txt", "O2", 120, 0);
  matches("s2_60_white.txt", "S2", 60, 1e-11);
}
END_TEST

/* One workspace over formations, noise and orbits, as the interactive
 * view uses it: every run equals a fresh field_quick_run (1e-14: the
 * same operations), the lumped table rebuilt when the orbit changes
 * (h) and kept when only the formation or the noise does; a problem of
 * another degree is refused. */
START_TEST(workspace_reuse) {
  double love[31] = {0};
  field_problem pbs[4] = {problem("O2", 30, 30, 8, 0, 500e3, 200e3),
                          problem("T3", 30, 30, 8, 0, 500e3, 200e3),
                          problem("O2", 30, 30, 8, 0, 400e3, 200e3),
                          problem("O2", 30, 30, 8, 1e-11, 500e3, 100e3)};
  field_quick_ws *w = field_quick_alloc(30);
  ck_assert_ptr_nonnull(w);
  for (int pass = 0; pass < 2; pass++)
    for (int i = 0; i < 4; i++) {
      field_result a, b;
      ck_assert_int_eq(field_quick_run_ws(w, &pbs[i], love, 0.01, &a), 0);
      ck_assert_int_eq(field_quick_run(&pbs[i], love, 0.01, &b), 0);
      for (size_t j = 0; j < pbs[i].nunknowns; j++) ck_assert_rel(a.sigma[j], b.sigma[j], 1e-14);
      ck_assert_rel(a.condition, b.condition, 1e-14);
      field_result_free(&a);
      field_result_free(&b);
    }
  field_problem other = problem("O2", 20, 30, 8, 0, 500e3, 200e3);
  field_result r;
  ck_assert_int_eq(field_quick_run_ws(w, &other, love, 0.01, &r), GSL_EBADLEN);
  field_result_free(&r);
  ck_assert_ptr_null(field_quick_alloc(FIELD_MAX_DEGREE + 1));
  field_quick_free(w);
  field_quick_free(NULL);
  field_problem_free(&other);
  for (int i = 0; i < 4; i++) field_problem_free(&pbs[i]);
}
END_TEST

/* field_spd_solve's skip of the condition estimate (field_spd.h): the
 * bound it returns instead is never below the estimate, for real and
 * Hermitian matrices from well to badly conditioned, and the sigmas are
 * the same bits either way; a known below the bound still estimates. */
START_TEST(condition_bound_covers_estimate) {
  enum { NMAX = 24 };
  static double a[2 * NMAX * NMAX], b[2 * NMAX * NMAX], s1[NMAX], s2[NMAX];
  static double work[7 * NMAX];
  unsigned long seed = 12345;
  for (int kind = FIELD_SPD_REAL; kind <= FIELD_SPD_COMPLEX; kind++)
    for (int n = 1; n <= NMAX; n += 3)
      for (int spread = 0; spread < 3; spread++) {
        /* a = sum over 2n random rows, columns scaled by 10^(spread * j / n) */
        int w = kind;
        memset(a, 0, sizeof a);
        for (int r = 0; r < 2 * n; r++) {
          double x[2 * NMAX];
          for (int j = 0; j < w * n; j++) {
            seed = seed * 6364136223846793005UL + 1442695040888963407UL;
            x[j] = ((double)(seed >> 11) / 9007199254740992.0 - 0.5) *
                   pow(10.0, 2.0 * spread * (j / w) / n);
          }
          for (int j = 0; j < n; j++)
            for (int i = 0; i <= j; i++) {
              double *e = a + w * (i + j * n);
              if (w == 1) {
                e[0] += x[i] * x[j];
              } else { /* conj(x_i) x_j */
                e[0] += x[2 * i] * x[2 * j] + x[2 * i + 1] * x[2 * j + 1];
                e[1] += x[2 * i] * x[2 * j + 1] - x[2 * i + 1] * x[2 * j];
              }
            }
        }
        double est, bound, again;
        memcpy(b, a, sizeof a);
        ck_assert_int_eq(field_spd_solve(kind, (size_t)n, b, NULL, s1, &est, 0.0, work), 0);
        memcpy(b, a, sizeof a);
        ck_assert_int_eq(field_spd_solve(kind, (size_t)n, b, NULL, s2, &bound, HUGE_VAL, work),
                         0);
        ck_assert_msg(bound >= est && isfinite(bound), "kind %d n %d: bound %g < estimate %g",
                      kind, n, bound, est);
        ck_assert_mem_eq(s1, s2, (size_t)n * sizeof *s1);
        memcpy(b, a, sizeof a);
        ck_assert_int_eq(field_spd_solve(kind, (size_t)n, b, NULL, s2, &again, 0.5 * bound, work),
                         0);
        ck_assert(again == est);
      }
}
END_TEST

/* doc/field.md's settings table is the table's (regenerate it with
 * field_settings_write_doc when a row changes). */
START_TEST(doc_table_current) {
  char path[1024];
  snprintf(path, sizeof path, "%s/doc/field.md", testutil_srcdir());
  FILE *fp = fopen(path, "r");
  ck_assert_ptr_nonnull(fp);
  static char doc[1 << 16], line[4096];
  size_t n = 0;
  int in = 0;
  while (fgets(line, sizeof line, fp)) {
    if (strstr(line, "<!-- field-settings:end -->")) in = 0;
    if (in) n += (size_t)snprintf(doc + n, sizeof doc - n, "%s", line);
    if (strstr(line, "<!-- field-settings:begin -->")) in = 1;
  }
  fclose(fp);
  char *gen = NULL;
  size_t len = 0;
  FILE *mem = open_memstream(&gen, &len);
  field_settings_write_doc(mem);
  fclose(mem);
  ck_assert_msg(strcmp(doc, gen) == 0, "doc/field.md's settings table differs; it should be:\n%s", gen);
  free(gen);
}
END_TEST

int main(void) {
  gsl_set_error_handler_off();
  Suite *s = suite_create("field_quick");
  TCase *tc = tcase_create("core");
  tcase_set_timeout(tc, 120);
  tcase_add_test(tc, agrees_with_numerical_o2);
  tcase_add_test(tc, agrees_with_numerical_t3);
  tcase_add_test(tc, agrees_at_low_inclination);
  tcase_add_test(tc, white_noise_scaling_laws);
  tcase_add_test(tc, fills_every_unknown);
  tcase_add_test(tc, workspace_reuse);
  tcase_add_test(tc, matches_reference);
  tcase_add_test(tc, condition_bound_covers_estimate);
  tcase_add_test(tc, doc_table_current);
  suite_add_tcase(s, tc);
  return testutil_run(s);
}
