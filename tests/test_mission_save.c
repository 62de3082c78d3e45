/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Saving over an existing mission file (issue 13): the values that
 * change are rewritten in place, missing settings are added to the
 * mission group, every other byte (comments #, // and block, blank
 * lines, settings on one line, multi-line values, unit strings, the
 * order) stays; the file re-reads to the mission saved. */
#define _GNU_SOURCE /* asprintf */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "config/mission.h"
#include "config/registry.h"
#include "testutil.h"

static const char base[] =
    "# My mission: notes that must survive\n"
    "version = 1;   // trailing comment\n"
    "\n"
    "/* block\n"
    "   comment */\n"
    "mission = {\n"
    "  h = 500e3;  a0 = 1e-12; # two on a line\n"
    "  L = \"200 km\";          # unit string\n"
    "  P0 =\n"
    "    25e-3;   // multi-line value\n"
    "  lpn_model = \"thermal\";\n"
    "\n"
    "  # end of group\n"
    "};\n"
    "formations = ( \"O2\", \"T3\" ); # list\n";

static char dir[64], path[128];
static char err[1024];

static void setup(void) {
  snprintf(dir, sizeof dir, "test_mission_save.XXXXXX");
  ck_assert_ptr_nonnull(mkdtemp(dir));
  snprintf(path, sizeof path, "%s/m.cfg", dir);
}

static void teardown(void) {
  unlink(path);
  ck_assert_int_eq(rmdir(dir), 0); /* no temporary left behind */
}

static void put(const char *text) {
  FILE *f = fopen(path, "w");
  ck_assert_ptr_nonnull(f);
  fputs(text, f);
  ck_assert_int_eq(fclose(f), 0);
}

static char *get(void) {
  static char buf[16384];
  FILE *f = fopen(path, "r");
  ck_assert_ptr_nonnull(f);
  size_t n = fread(buf, 1, sizeof buf - 1, f);
  fclose(f);
  buf[n] = '\0';
  return buf;
}

/* text with the first old replaced by new (malloc'd). */
static char *replaced(const char *text, const char *old, const char *new) {
  const char *at = strstr(text, old);
  ck_assert_ptr_nonnull(at);
  char *out = NULL;
  ck_assert_int_ge(asprintf(&out, "%.*s%s%s", (int)(at - text), text, new,
                            at + strlen(old)),
                   0);
  return out;
}

/* The file as the loader reads it, over the defaults. */
static void load(mission *m) {
  mission_defaults(m);
  ck_assert_msg(mission_load(path, m, err, sizeof err) == 0, "%s", err);
}

/* Saved and re-read: every parameter bit for bit, the formations. */
static void save_and_check(const mission *m) {
  mission back;
  ck_assert_msg(mission_save(path, m, err, sizeof err) == 0, "%s", err);
  load(&back);
  for (size_t i = 0; i < registry_count(); i++) {
    const registry_param *r = registry_at(i);
    double a = registry_get(&m->p, r), b = registry_get(&back.p, r);
    ck_assert_msg(memcmp(&a, &b, sizeof a) == 0, "%s: %.17g read back as %.17g",
                  r->name, a, b);
  }
  ck_assert_int_eq(back.nformations, m->nformations);
  for (int i = 0; i < m->nformations; i++)
    ck_assert_str_eq(back.formations[i], m->formations[i]);
}

/* One changed value on a line it shares: that token alone changes. */
START_TEST(test_one_value) {
  mission m;
  put(base);
  load(&m);
  m.p.a0 = 2e-12;
  save_and_check(&m);
  char *want = replaced(base, "a0 = 1e-12;", "a0 = 2e-12;");
  ck_assert_str_eq(get(), want);
  free(want);
  save_and_check(&m); /* nothing changes: the text stays */
  want = replaced(base, "a0 = 1e-12;", "a0 = 2e-12;");
  ck_assert_str_eq(get(), want);
  free(want);
}
END_TEST

/* A unit string, a multi-line value and a choice, in place. */
START_TEST(test_strings_and_lines) {
  mission m;
  put(base);
  load(&m);
  m.p.L12 = m.p.L23 = 150e3;
  m.p.P0 = 0.03;
  ck_assert_int_eq(registry_set(&m.p, registry_find("lpn_model"), 2.0, err, sizeof err), 0);
  save_and_check(&m);
  char *a = replaced(base, "\"200 km\"", "150000.0");
  char *b = replaced(a, "25e-3;", "0.03;");
  char *want = replaced(b, "\"thermal\"", "\"none\"");
  ck_assert_str_eq(get(), want);
  free(a);
  free(b);
  free(want);
}
END_TEST

/* L12 alone no longer what the file's L says, and w0 not in the file:
 * both added before the group's "};", in the group's indentation, with
 * their help lines; 0.025 without float noise. */
START_TEST(test_added_settings) {
  mission m;
  put(base);
  load(&m);
  m.p.L12 = 3e5;
  m.p.w0 = 0.025;
  save_and_check(&m);
  const char *text = get(), *mark = "  # end of group\n";
  size_t head = (size_t)(strstr(base, mark) - base) + strlen(mark);
  ck_assert_int_eq(strncmp(text, base, head), 0);
  const char *tail = base + head; /* "};\nformations ..." */
  size_t n = strlen(text), nt = strlen(tail);
  ck_assert_str_eq(text + n - nt, tail);
  char added[512];
  snprintf(added, sizeof added, "%.*s", (int)(n - nt - head), text + head);
  ck_assert_ptr_nonnull(strstr(added, "\n  L12 = 300000.0;\n"));
  ck_assert_ptr_nonnull(strstr(added, "\n  w0 = 0.025;\n"));
  ck_assert_ptr_nonnull(strstr(added, "  # ")); /* the help lines */
  ck_assert_ptr_null(strstr(added, "0.025000"));
}
END_TEST

/* A group on one line without a terminator; a file without a group; a
 * formations list emptied and one added. */
START_TEST(test_other_layouts) {
  mission m;
  put("mission = { h = 500e3 } # one line\n");
  load(&m);
  m.p.a0 = 2e-12;
  save_and_check(&m);
  ck_assert_str_eq(get(), "mission = { h = 500e3 a0 = 2e-12; } # one line\n");

  put("# only a comment\nversion = 1;\n");
  load(&m);
  m.p.a0 = 2e-12;
  m.nformations = 1;
  strcpy(m.formations[0], "T3");
  save_and_check(&m);
  const char *text = get();
  ck_assert_int_eq(strncmp(text, "# only a comment\nversion = 1;\nmission = {\n", 42), 0);
  ck_assert_ptr_nonnull(strstr(text, "\n  a0 = 2e-12;\n};\nformations = ( \"T3\" );\n"));

  put(base);
  load(&m);
  m.nformations = 0;
  save_and_check(&m);
  char *want = replaced(base, "( \"O2\", \"T3\" )", "( )");
  ck_assert_str_eq(get(), want);
  free(want);
}
END_TEST

/* A file that is no mission file (here: not even libconfig) is written
 * afresh: there is nothing of it to keep. */
START_TEST(test_fresh) {
  put("not a mission {\n");
  mission m;
  mission_defaults(&m);
  m.p.a0 = 2e-12;
  save_and_check(&m);
  ck_assert_int_eq(strncmp(get(), "# georeport mission", 19), 0);
}
END_TEST

int main(void) {
  Suite *s = suite_create("mission_save");
  TCase *tc = tcase_create("update");
  tcase_add_checked_fixture(tc, setup, teardown);
  tcase_add_test(tc, test_one_value);
  tcase_add_test(tc, test_strings_and_lines);
  tcase_add_test(tc, test_added_settings);
  tcase_add_test(tc, test_other_layouts);
  tcase_add_test(tc, test_fresh);
  suite_add_tcase(s, tc);
  return testutil_run(s);
}
