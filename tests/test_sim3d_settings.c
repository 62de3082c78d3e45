/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The 3D simulation's settings table (issue 9): one source of limits for
 * the command line and a report's simulation group, the defaults inside
 * them, and doc/sim3d.md's table generated from it. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "report/report.h"
#include "sim3d/sim3d.h"
#include "config/sim3d_settings.h"
#include "testutil.h"

/* Every row: found by key and option, its default accepted by its own
 * check, a real's limits as the table says. */
START_TEST(rows_consistent) {
  sim3d_config d;
  sim3d_config_default(&d);
  ck_assert_int_eq(sim3d_settings_check(&d, &(const sim3d_setting *){NULL}, (char[8]){0}, 8), 0);
  for (size_t i = 0; i < sim3d_setting_count(); i++) {
    const sim3d_setting *s = sim3d_setting_at(i);
    ck_assert_ptr_eq(sim3d_setting_find(s->key), s);
    ck_assert_ptr_eq(sim3d_setting_by_option(s->option), s);
    char text[64], err[256];
    sim3d_setting_format(s, &d, text, sizeof text);
    if (s->kind == SIM3D_SET_REAL) text[strcspn(text, " ")] = '\0';
    sim3d_config c = d;
    if (s->kind != SIM3D_SET_BOOL)
      ck_assert_msg(sim3d_setting_parse(s, text, &c, err, sizeof err) == 0, "%s: %s", s->key, err);
    ck_assert_msg(memcmp(&c, &d, sizeof c) == 0, "%s: default does not round-trip", s->key);
  }
  ck_assert_ptr_null(sim3d_setting_find("nonesuch"));
}
END_TEST

/* The limits that differed (issue 9: CLI 1e6 realisations, reports 1e5
 * and step <= 600 s) are the table's, whichever way the value comes. */
START_TEST(one_limit_both_ways) {
  const sim3d_setting *k = sim3d_setting_find("realisations"), *st = sim3d_setting_find("step");
  sim3d_config c;
  char err[256];
  sim3d_config_default(&c);
  ck_assert_int_eq(sim3d_setting_parse(k, "1000000", &c, err, sizeof err), 0);
  ck_assert_int_eq(c.realisations, 1000000);
  ck_assert_int_eq(sim3d_setting_set(k, 1000000, &c, err, sizeof err), 0);
  ck_assert_int_eq(sim3d_setting_parse(k, "1000001", &c, err, sizeof err), -1);
  ck_assert_str_eq(err, "expected an integer from 1 to 1000000, got '1000001'");
  ck_assert_int_eq(sim3d_setting_set(k, 2.5, &c, err, sizeof err), -1);
  ck_assert_int_eq(sim3d_setting_parse(st, "600", &c, err, sizeof err), 0);
  ck_assert_int_eq(sim3d_setting_parse(st, "600.5", &c, err, sizeof err), -1);
  ck_assert_int_eq(sim3d_setting_set(st, 0, &c, err, sizeof err), -1);
  ck_assert_str_eq(err, "expected a number above 0 and at most 600 s, got '0'");
  /* the constraints between settings */
  const sim3d_setting *which;
  sim3d_config_default(&c);
  c.states = 1;
  c.arc = 10 * c.step; /* 11 samples, 13 parameters */
  ck_assert_int_eq(sim3d_settings_check(&c, &which, err, sizeof err), -1);
  ck_assert_str_eq(which->key, "arc");
  ck_assert_str_eq(err, "11 samples cannot fit 13 parameters: need more than 13");
  c.arc = 9 * c.step;
  ck_assert_int_eq(sim3d_settings_check(&c, &which, err, sizeof err), -1);
  ck_assert_ptr_nonnull(strstr(err, "expected 10 steps <= arc"));
  sim3d_config_default(&c);
  c.coef.n = 12;
  ck_assert_int_eq(sim3d_settings_check(&c, &which, err, sizeof err), -1);
  ck_assert_str_eq(which->key, "coefficient");
}
END_TEST

/* A report group takes the same limits: 1e6 realisations and the
 * qn_convention load, 700 s steps do not (FILE:LINE: simulation.step). */
static int load_sim(const char *group, report *r, char *err, size_t len) {
  char path[] = "/tmp/georeport-sim3d-XXXXXX.cfg";
  int fd = mkstemps(path, 4);
  ck_assert_int_ge(fd, 0);
  FILE *fp = fdopen(fd, "w");
  fprintf(fp, "version = 1;\nfigures = (\n  { id = \"a\"; type = \"sim3d\"; formation = \"O2\";"
              " quantity = \"formal_precision\";\n    simulation = { %s };\n"
              "    x = { param = \"L\"; from = \"1 km\"; to = \"100 km\"; }; }\n);\n",
          group);
  fclose(fp);
  int rc = report_load(path, r, err, len);
  char want[128];
  snprintf(want, sizeof want, "%s:4: ", path);
  if (rc) ck_assert_msg(strncmp(err, want, strlen(want)) == 0, "'%s'", err);
  unlink(path);
  return rc;
}

START_TEST(report_group) {
  report r;
  char err[1024];
  ck_assert_msg(load_sim("realisations = 1000000; qn_convention = \"single\"; arc = 3600.0;",
                         &r, err, sizeof err) == 0, "%s", err);
  ck_assert_int_eq(r.fig[0].panels[0].sim.c.realisations, 1000000);
  ck_assert_int_eq(r.fig[0].panels[0].sim.c.qn_convention, SIM3D_QN_SINGLE);
  ck_assert(r.fig[0].panels[0].sim.c.arc == 3600.0);
  report_free(&r);
  ck_assert_int_ne(load_sim("step = 700;", &r, err, sizeof err), 0);
  ck_assert_ptr_nonnull(strstr(err, "step: expected a number above 0 and at most 600 s"));
  ck_assert_int_ne(load_sim("realisations = 1000001;", &r, err, sizeof err), 0);
  ck_assert_ptr_nonnull(strstr(err, "realisations: expected an integer from 1 to 1000000"));
  ck_assert_int_ne(load_sim("qn_convention = \"double\";", &r, err, sizeof err), 0);
  ck_assert_ptr_nonnull(strstr(err, "qn_convention: expected one of dual, single"));
  ck_assert_int_ne(load_sim("noise_free = true;", &r, err, sizeof err), 0);
  ck_assert_ptr_nonnull(strstr(err, "noise_free: unknown setting"));
}
END_TEST

/* doc/sim3d.md's table is the table's (regenerate with the block below
 * when a row changes). */
START_TEST(doc_table_current) {
  char path[1024];
  snprintf(path, sizeof path, "%s/doc/sim3d.md", testutil_srcdir());
  FILE *fp = fopen(path, "r");
  ck_assert_ptr_nonnull(fp);
  static char doc[1 << 17], line[4096];
  size_t n = 0;
  int in = 0;
  while (fgets(line, sizeof line, fp)) {
    if (strstr(line, "<!-- sim3d-settings:end -->")) in = 0;
    if (in) n += (size_t)snprintf(doc + n, sizeof doc - n, "%s", line);
    if (strstr(line, "<!-- sim3d-settings:begin -->")) in = 1;
  }
  fclose(fp);
  char *gen = NULL;
  size_t len = 0;
  FILE *mem = open_memstream(&gen, &len);
  sim3d_settings_write_doc(mem);
  fclose(mem);
  ck_assert_msg(strcmp(doc, gen) == 0, "doc/sim3d.md's settings table differs; it should be:\n%s", gen);
  free(gen);
}
END_TEST

int main(void) {
  Suite *s = suite_create("sim3d_settings");
  TCase *tc = tcase_create("settings");
  tcase_add_test(tc, rows_consistent);
  tcase_add_test(tc, one_limit_both_ways);
  tcase_add_test(tc, report_group);
  tcase_add_test(tc, doc_table_current);
  suite_add_tcase(s, tc);
  return testutil_run(s);
}
