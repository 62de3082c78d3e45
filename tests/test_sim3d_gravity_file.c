/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Coefficient files: the ICGEM and CSV loaders agree with each other and
 * with the shared GGM03S file, and bad files name the line. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "config/gravity_file.h"
#include "sim3d/sim3d.h"
#include "testutil.h"

static char path_buf[4096];

static const char *data(const char *name) {
  snprintf(path_buf, sizeof path_buf, "%s/tests/data/gravity/%s", testutil_srcdir(), name);
  return path_buf;
}

static void gravity_at(const sim3d_field *f, double a[3]) {
  static const double x[3] = {3.1e6, -4.2e6, 4.4e6};
  sim3d_workspace *w = sim3d_workspace_alloc(f->nmax);
  sim3d_gravity(f, w, x, a);
  sim3d_workspace_free(w);
}

/* Writes f as an ICGEM file (%.16e: exact round trip). */
static void write_gfc(const sim3d_field *f, const char *path) {
  FILE *fp = fopen(path, "w");
  ck_assert_ptr_nonnull(fp);
  fprintf(fp, "earth_gravity_constant %.17g\nradius %.17g\nmax_degree %d\n"
              "norm fully_normalized\nend_of_head\n",
          f->gm, f->radius, f->nmax);
  for (int n = 0; n <= f->nmax; n++)
    for (int m = 0; m <= n; m++)
      fprintf(fp, "gfc %d %d %.16e %.16e 0 0\n", n, m, f->c[sim3d_index(n, m)],
              f->s[sim3d_index(n, m)]);
  ck_assert_int_eq(fclose(fp), 0);
}

START_TEST(small_files_agree) {
  sim3d_field a, b;
  char err[512];
  ck_assert_int_eq(gravity_file_load(data("small.gfc"), 60, &a, err, sizeof err), 0);
  ck_assert_int_eq(gravity_file_load(data("small.csv"), 60, &b, err, sizeof err), 0);
  ck_assert_int_eq(a.nmax, 3);
  ck_assert_int_eq(b.nmax, 3);
  ck_assert(a.c[sim3d_index(3, 1)] == 2.030466388182e-06);
  ck_assert(a.c[sim3d_index(0, 0)] == 1.0); /* D exponent */
  ck_assert(b.omega == 7.2921150e-5);
  double ga[3], gb[3];
  gravity_at(&a, ga);
  gravity_at(&b, gb);
  for (int j = 0; j < 3; j++) ck_assert_rel(ga[j], gb[j], 1e-15);
  /* Truncation to a lower degree on request. */
  sim3d_field_free(&a);
  ck_assert_int_eq(gravity_file_load(data("small.gfc"), 2, &a, err, sizeof err), 0);
  ck_assert_int_eq(a.nmax, 2);
  sim3d_field_free(&a);
  sim3d_field_free(&b);
}
END_TEST

/* The shared GGM03S file (skipped when the checkout has no ../shared). */
START_TEST(ggm03s_against_gfc) {
  char csv[4096], err[512], tmp[] = "/tmp/georeport-gfc-XXXXXX";
  snprintf(csv, sizeof csv, "%s/../shared/data/GGM03S_deg10.csv", testutil_srcdir());
  if (access(csv, R_OK) != 0) {
    fprintf(stderr, "skip: %s absent\n", csv);
    return;
  }
  sim3d_field a, b;
  ck_assert_int_eq(gravity_file_load_csv(csv, 60, &a, err, sizeof err), 0);
  ck_assert_int_eq(a.nmax, 10);
  ck_assert(a.c[sim3d_index(2, 0)] == SIM3D_C20);
  ck_assert(a.c[sim3d_index(5, 5)] == 1.748040283338e-07);
  int fd = mkstemp(tmp);
  ck_assert_int_ge(fd, 0);
  close(fd);
  write_gfc(&a, tmp);
  ck_assert_int_eq(gravity_file_load_gfc(tmp, 60, &b, err, sizeof err), 0);
  unlink(tmp);
  double ga[3], gb[3];
  gravity_at(&a, ga);
  gravity_at(&b, gb);
  for (int j = 0; j < 3; j++) ck_assert_rel(ga[j], gb[j], 1e-13);
  sim3d_field_free(&a);
  sim3d_field_free(&b);
}
END_TEST

/* Each bad file: status 2 and "FILE:LINE: problem". */
START_TEST(bad_files) {
  static const struct {
    const char *file, *line, *what;
  } cases[] = {
      {"bad_truncated.gfc", ":14: ", "truncated"},
      {"bad_degree.gfc", ":14: ", "out of range"},
      {"bad_duplicate.gfc", ":13: ", "duplicate"},
      {"bad_norm.gfc", ":6: ", "fully_normalized"},
      {"bad_truncated.csv", ":3: ", "truncated"},
      {"bad_degree.csv", ":5: ", "out of range"},
      {"bad_duplicate.csv", ":4: ", "duplicate"},
      {"bad_norm.csv", ":1: ", "normalised flag"},
      {"missing.gfc", "missing.gfc: ", "No such file"},
  };
  for (size_t i = 0; i < sizeof cases / sizeof *cases; i++) {
    sim3d_field f;
    char err[8192] = "";
    const char *p = data(cases[i].file);
    ck_assert_int_eq(gravity_file_load(p, 60, &f, err, sizeof err), GRAVITY_FILE_EBADINPUT);
    char want[4200];
    snprintf(want, sizeof want, "%s%s", p, cases[i].line);
    if (strcmp(cases[i].file, "missing.gfc") != 0)
      ck_assert_msg(strncmp(err, want, strlen(want)) == 0, "%s: '%s'", cases[i].file, err);
    ck_assert_msg(strstr(err, cases[i].what), "%s: '%s'", cases[i].file, err);
  }
}
END_TEST

/* Writes len bytes of text to a fresh temporary file; its path in tmp. */
static void write_tmp(char *tmp, const char *text, size_t len) {
  int fd = mkstemps(tmp, 4);
  ck_assert_int_ge(fd, 0);
  ck_assert_int_eq(write(fd, text, len), (ssize_t)len);
  close(fd);
}

/* expect: status 2 and an error starting with "PATH:LINE: " (line > 0)
 * or "PATH: " (line 0) that contains what. */
static void expect_bad(const char *path, int line, const char *what) {
  sim3d_field f;
  char err[8192] = "", want[4200];
  ck_assert_int_eq(gravity_file_load(path, 60, &f, err, sizeof err), GRAVITY_FILE_EBADINPUT);
  if (line > 0)
    snprintf(want, sizeof want, "%s:%d: ", path, line);
  else
    snprintf(want, sizeof want, "%s: ", path);
  ck_assert_msg(strncmp(err, want, strlen(want)) == 0, "%s: '%s'", path, err);
  ck_assert_msg(strstr(err, what), "%s: '%s' lacks '%s'", path, err, what);
}

#define GFC_HEAD(gm, r)                                                         \
  "earth_gravity_constant " gm "\nradius " r "\nmax_degree 2\n"                \
  "norm fully_normalized\nend_of_head\n"

/* Numbers that parse but fly no orbit are refused with the field named
 * (issue 9: GM 1e-300 printed nan, 1e300 a bare GSL message). */
START_TEST(physical_ranges) {
  static const struct {
    const char *text;
    int line;
    const char *what;
  } cases[] = {
      {GFC_HEAD("1e-300", "6378136.3") "gfc 0 0 1 0\n", 1, "earth_gravity_constant 1e-300"},
      {GFC_HEAD("1e300", "6378136.3") "gfc 0 0 1 0\n", 1, "earth_gravity_constant 1e+300"},
      {GFC_HEAD("3.986004415e14", "1e-300") "gfc 0 0 1 0\n", 2, "radius 1e-300"},
      {GFC_HEAD("3.986004415e14", "1e300") "gfc 0 0 1 0\n", 2, "radius 1e+300"},
      {GFC_HEAD("3.986004415e14", "6378136.3") "gfc 0 0 1 0\ngfc 2 0 1e300 0\n", 7,
       "C = 1e+300 (n = 2, m = 0)"},
      {GFC_HEAD("3.986004415e14", "6378136.3") "gfc 0 0 1 0\ngfc 2 1 0 -1.5\n", 7,
       "S = -1.5 (n = 2, m = 1)"},
  };
  for (size_t i = 0; i < sizeof cases / sizeof *cases; i++) {
    char tmp[] = "/tmp/georeport-gfc-XXXXXX.gfc";
    write_tmp(tmp, cases[i].text, strlen(cases[i].text));
    expect_bad(tmp, cases[i].line, cases[i].what);
    unlink(tmp);
  }
  static const char *const csv[] = {
      "1e300, 3.986004415e14, 7.2921150E-5, 2, 2, 1, 0, 0\n0, 0, 1, 0, 0, 0\n",
      "6378136.3, 1e-300, 7.2921150E-5, 2, 2, 1, 0, 0\n0, 0, 1, 0, 0, 0\n",
      "6378136.3, 3.986004415e14, 1, 2, 2, 1, 0, 0\n0, 0, 1, 0, 0, 0\n"};
  static const char *const csv_what[] = {"R 1e+300 m", "GM 1e-300", "omega 1 rad/s"};
  for (size_t i = 0; i < 3; i++) {
    char tmp[] = "/tmp/georeport-gfc-XXXXXX.csv";
    write_tmp(tmp, csv[i], strlen(csv[i]));
    expect_bad(tmp, 1, csv_what[i]);
    unlink(tmp);
  }
  /* The limits themselves are accepted. */
  static const char edge[] = GFC_HEAD("1e6", "1e8") "gfc 0 0 1 0\ngfc 2 0 -1 0\n";
  char tmp[] = "/tmp/georeport-gfc-XXXXXX.gfc";
  write_tmp(tmp, edge, sizeof edge - 1);
  sim3d_field f;
  char err[4200];
  ck_assert_msg(gravity_file_load(tmp, 60, &f, err, sizeof err) == 0, "%s", err);
  unlink(tmp);
  ck_assert(f.gm == 1e6 && f.radius == 1e8 && f.c[sim3d_index(2, 0)] == -1.0);
  sim3d_field_free(&f);
}
END_TEST

/* What is not a text file says so (issue 9: a NUL byte reported a long
 * line, a directory "no end_of_head", /dev/zero looped forever). */
START_TEST(not_text_files) {
  static const char nul[] = GFC_HEAD("3.986004415e14", "6378136.3") "gfc 0 0 1\0 0\n";
  char tmp[] = "/tmp/georeport-gfc-XXXXXX.gfc";
  write_tmp(tmp, nul, sizeof nul - 1);
  expect_bad(tmp, 6, "NUL byte at column 10");
  unlink(tmp);
  char dir[] = "/tmp/georeport-gfc-XXXXXX";
  ck_assert_ptr_nonnull(mkdtemp(dir));
  expect_bad(dir, 0, "not a regular file (a directory)");
  char fifo[4200];
  snprintf(fifo, sizeof fifo, "%s/fifo.gfc", dir);
  ck_assert_int_eq(mkfifo(fifo, 0600), 0);
  expect_bad(fifo, 0, "not a regular file (a FIFO)"); /* does not block */
  unlink(fifo);
  rmdir(dir);
  expect_bad("/dev/zero", 0, "not a regular file (a character device)");
  /* A line of 4094 characters is read, one of 4095 is not. */
  static char longl[2 * 4096 + 200];
  for (int len = 4094; len <= 4095; len++) {
    int n = snprintf(longl, sizeof longl, GFC_HEAD("3.986004415e14", "6378136.3")
                     "gfc 0 0 1 0%*s\n", len - 11, "");
    char t2[] = "/tmp/georeport-gfc-XXXXXX.gfc";
    write_tmp(t2, longl, (size_t)n);
    if (len == 4095) {
      expect_bad(t2, 6, "line longer than 4094 characters");
    } else {
      sim3d_field f;
      char err[4200];
      ck_assert_msg(gravity_file_load(t2, 60, &f, err, sizeof err) == 0, "%s", err);
      sim3d_field_free(&f);
    }
    unlink(t2);
  }
}
END_TEST

int main(void) {
  Suite *s = suite_create("sim3d_gravity_file");
  TCase *tc = tcase_create("gravity_file");
  tcase_add_test(tc, small_files_agree);
  tcase_add_test(tc, ggm03s_against_gfc);
  tcase_add_test(tc, bad_files);
  tcase_add_test(tc, physical_ranges);
  tcase_add_test(tc, not_text_files);
  suite_add_tcase(s, tc);
  return testutil_run(s);
}
