/* Coefficient files: the ICGEM and CSV loaders agree with each other and
 * with the shared GGM03S file, and bad files name the line. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "georeport/gravity_file.h"
#include "georeport/sim3d.h"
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

int main(void) {
  Suite *s = suite_create("sim3d_gravity_file");
  TCase *tc = tcase_create("gravity_file");
  tcase_add_test(tc, small_files_agree);
  tcase_add_test(tc, ggm03s_against_gfc);
  tcase_add_test(tc, bad_files);
  suite_add_tcase(s, tc);
  return testutil_run(s);
}
