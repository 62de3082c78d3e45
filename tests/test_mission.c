/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Mission files: loading and its errors (file:line: setting), presets,
 * lossless atomic saving, locale independence. */
#define _GNU_SOURCE
#include <dirent.h>
#include <signal.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "config/mission.h"
#include "config/registry.h"
#include "locale_util.h"
#include "testutil.h"

static char err[1024];

static void data_path(char *buf, size_t len, const char *sub,
                      const char *name) {
  snprintf(buf, len, "%s/%s/%s", testutil_srcdir(), sub, name);
}

/* Presets come from the source tree, never from an installed copy. */
static void use_source_presets(void) {
  setenv("GEOREPORT_DATADIR", testutil_srcdir(), 1);
}

static int same_params(const georeport_params *a, const georeport_params *b) {
  for (size_t i = 0; i < registry_count(); i++) {
    const registry_param *r = registry_at(i);
    if (registry_get(a, r) != registry_get(b, r)) {
      fprintf(stderr, "%s differs: %.17g vs %.17g\n", r->name,
              registry_get(a, r), registry_get(b, r));
      return 0;
    }
  }
  return 1;
}

/* A mission with every value moved off its default (choices to their
 * last index), to show what a load does or does not overwrite. */
static void perturbed(mission *m) {
  mission_defaults(m);
  for (size_t i = 0; i < registry_count(); i++) {
    const registry_param *r = registry_at(i);
    double v = r->kind == PARAM_CHOICE ? r->max
               : r->step == STEP_LOG   ? sqrt(r->min * r->max)
                                       : 0.5 * (r->min + r->max) + r->lin_step;
    ck_assert_int_eq(registry_set(&m->p, r, v, err, sizeof err), 0);
  }
}

START_TEST(test_defaults) {
  mission m;
  georeport_params p;
  mission_defaults(&m);
  registry_defaults(&p);
  ck_assert(same_params(&m.p, &p));
  ck_assert_int_eq(m.nformations, 0);
}
END_TEST

START_TEST(test_load_string) {
  mission m;
  mission_defaults(&m);
  m.p.h = 400e3;
  const char *text =
      "version = 1;\n"
      "mission = { L = 2000; a0 = 1e-12; M = 5000000000L; fk = 0;\n"
      "  lpn_model = \"none\"; an_model = \"per-satellite\"; };\n"
      "formations = ( \"O2\", \"T3-DM\" );\n";
  ck_assert_int_eq(mission_load_string(text, "t", &m, err, sizeof err), 0);
  ck_assert(m.p.h == 400e3); /* applied over existing values */
  ck_assert(m.p.L12 == 2e3 && m.p.L23 == 2e3 && m.p.a0 == 1e-12);
  ck_assert(m.p.M == 5e9 && m.p.fk == 0.0);
  ck_assert_int_eq(m.p.lpn_model, LPN_NONE);
  ck_assert_int_eq(m.p.an_model, AN_PER_SATELLITE);
  ck_assert_int_eq(m.nformations, 2);
  ck_assert_str_eq(m.formations[0], "O2");
  ck_assert_str_eq(m.formations[1], "T3-DM");
  /* no version, no mission group: accepted, nothing changes */
  ck_assert_int_eq(mission_load_string("", "empty", &m, err, sizeof err), 0);
  ck_assert_int_eq(m.nformations, 2);
}
END_TEST

START_TEST(test_string_errors) {
  mission m, before;
  mission_defaults(&m);
  before = m;
  ck_assert_int_eq(mission_load_string("mission = { h = 1e3; a0 = -1; };",
                                       "inline", &m, err, sizeof err),
                   2);
  ck_assert_ptr_nonnull(strstr(err, "inline:1: a0: "));
  ck_assert(same_params(&m.p, &before.p)); /* h was not half-applied */
  ck_assert_int_eq(mission_load_string("mission = (1);", NULL, &m, err,
                                       sizeof err),
                   2);
  ck_assert_ptr_nonnull(strstr(err, "mission: wrong type"));
  ck_assert_int_eq(mission_load_string("formations = (\"O2\", \"O2\");", "d",
                                       &m, err, sizeof err),
                   2);
  ck_assert_ptr_nonnull(strstr(err, "twice"));
  ck_assert_int_eq(mission_load_string("version = \"1\";", "v", &m, err,
                                       sizeof err),
                   2);
  ck_assert_int_eq(
      mission_load_string("mission = { M = -2147483648; };", "ok", &m, err,
                          sizeof err),
      2); /* in int range, so no wrap, but M must be positive */
  ck_assert_ptr_nonnull(strstr(err, "out of range"));
  ck_assert_int_eq(mission_load_string("mission = { h = 100000; };", "i", &m,
                                       err, sizeof err),
                   0);
  ck_assert(m.p.h == 1e5);
}
END_TEST

/* Issue 14: mission files read unit strings as report files and --set
 * do ("200 km" = 200e3), and refuse a wrong unit at its line. */
START_TEST(test_unit_strings) {
  mission m;
  mission_defaults(&m);
  ck_assert_msg(mission_load_string("mission = { L = \"300 km\"; P0 = "
                                    "\"20 mW\"; a0 = \"1e-12\"; };",
                                    "u", &m, err, sizeof err) == 0,
                "%s", err);
  ck_assert(m.p.L12 == 300e3 && m.p.L23 == 300e3);
  ck_assert_double_eq_tol(m.p.P0, 20e-3, 1e-18);
  ck_assert(m.p.a0 == 1e-12);
  mission before = m;
  ck_assert_int_eq(mission_load_string("mission = {\n h = \"300 mW\"; };",
                                       "bad", &m, err, sizeof err),
                   2);
  ck_assert_ptr_nonnull(strstr(err, "bad:2: h: "));
  ck_assert(same_params(&m.p, &before.p));
}
END_TEST

static const struct {
  const char *file, *setting, *fragment;
  int line;
} bad_files[] = {
    {"wrong_type.cfg", "L12", "wrong type: expected a number", 5},
    {"unknown_name.cfg", "a1", "did you mean 'a0'", 4},
    {"out_of_range.cfg", "h", "out of range", 5},
    {"not_finite.cfg", "a0", "not a finite number", 3},
    {"negative_length.cfg", "L23", "negative length", 4},
    {"syntax_error.cfg", NULL, "syntax error", 4},
    {"bad_version.cfg", "version", "unsupported format version 2", 1},
    {"bad_choice.cfg", "lpn_model", "unknown choice 'thermel'", 3},
    {"choice_type.cfg", "tdi_noise", "expected a string", 4},
    {"int_overflow.cfg", "M", "too large", 4},
    {"unknown_top.cfg", "misson", "did you mean 'mission'", 2},
    {"bad_formations.cfg", "formations[2]", "expected a string", 5},
    {"bool_number.cfg", "drift1", "got a boolean", 3},
    /* what libconfig 1.5 would have loaded as if the text ended early */
    {"unterminated_string.cfg", NULL, "string not terminated", 4},
    {"unterminated_comment.cfg", NULL, "comment not terminated", 3},
    {"nul_byte.cfg", NULL, "NUL byte", 3},
    {"include.cfg", NULL, "@include is not supported", 3},
    {"version_overflow.cfg", "version", "too large for an integer", 2},
    {"empty_band.cfg", "fmin", "fmin = 10 mHz is not below fmax = 1 mHz", 5},
    {"empty_band_auto.cfg", "h", "not below the band's upper limit", 5},
};

START_TEST(test_bad_file) {
  char path[1024], expect[1200];
  data_path(path, sizeof path, "tests/data/missions", bad_files[_i].file);
  mission m, before;
  mission_defaults(&m);
  before = m;
  ck_assert_int_eq(mission_load(path, &m, err, sizeof err), 2);
  if (bad_files[_i].setting)
    snprintf(expect, sizeof expect, "%s:%d: %s: ", path, bad_files[_i].line,
             bad_files[_i].setting);
  else
    snprintf(expect, sizeof expect, "%s:%d: ", path, bad_files[_i].line);
  ck_assert_msg(strncmp(err, expect, strlen(expect)) == 0,
                "got '%s', expected it to start with '%s'", err, expect);
  ck_assert_msg(strstr(err, bad_files[_i].fragment), "'%s' lacks '%s'", err,
                bad_files[_i].fragment);
  ck_assert(same_params(&m.p, &before.p));
}
END_TEST

START_TEST(test_missing_file) {
  mission m;
  mission_defaults(&m);
  ck_assert_int_eq(
      mission_load("/nonexistent/mission.cfg", &m, err, sizeof err), 2);
  ck_assert_ptr_nonnull(strstr(err, "/nonexistent/mission.cfg: cannot open"));
}
END_TEST

/* Not files: refused before reading, never "too large". */
START_TEST(test_not_a_file) {
  mission m;
  mission_defaults(&m);
  ck_assert_int_eq(mission_load("/dev/zero", &m, err, sizeof err), 2);
  ck_assert_str_eq(err, "/dev/zero: is a device, not a regular file");
  ck_assert_int_eq(mission_load("/", &m, err, sizeof err), 2);
  ck_assert_str_eq(err, "/: is a directory, not a file");
}
END_TEST

/* "mission = {" then groups of per settings each, n in all. */
static char *many_settings(int n, int per) {
  char *text = malloc((size_t)n * 24 + 64), *p = text;
  p += sprintf(p, "mission = {\n");
  for (int i = 0; i < n; i++) {
    if (i % per == 0) p += sprintf(p, "%sg%d = {\n", i ? "};\n" : "", i);
    p += sprintf(p, " x%d = 1;\n", i);
  }
  sprintf(p, "};\n};\n");
  return text;
}

/* libconfig takes O(n^2) in the settings of one group (100 000: 204 s):
 * the caps refuse before it parses, and parsing at the caps is fast. */
START_TEST(test_setting_caps) {
  mission m;
  mission_defaults(&m);
  char *text = many_settings(100000, 100000);
  ck_assert_int_eq(mission_load_string(text, "big", &m, err, sizeof err), 2);
  ck_assert_str_eq(err, "big:503: too many settings in one group (at most "
                        "500)");
  free(text);
  text = many_settings(10001, 499); /* 10 001 '=' plus the groups' own */
  ck_assert_int_eq(mission_load_string(text, "many", &m, err, sizeof err), 2);
  ck_assert_msg(strstr(err, "too many settings (at most 10000 in one file)"),
                "%s", err);
  free(text);
  text = many_settings(9400, 499); /* under both caps: libconfig parses */
  ck_assert_int_eq(mission_load_string(text, "cap", &m, err, sizeof err), 2);
  ck_assert_ptr_nonnull(strstr(err, "cap:2: g0: unknown parameter"));
  free(text);
  /* No clock here (benchmarks time, tests do not): the messages above
   * come from the linear pre-scan, which refuses before libconfig's
   * quadratic group insert ever sees the settings (minutes before). */
}
END_TEST

/* ---- presets ---- */

START_TEST(test_preset_table) {
  static const char *const names[] = {"grace-fo", "grace-next", "lisa-grade",
                                      "quantum-limited", "low-orbit"};
  ck_assert_uint_eq(mission_preset_count(), 5);
  for (size_t i = 0; i < 5; i++) {
    ck_assert_str_eq(mission_preset_name(i), names[i]);
    ck_assert(mission_preset_help(i)[0]);
  }
  ck_assert_ptr_null(mission_preset_name(5));
  ck_assert_ptr_null(mission_preset_help(5));
}
END_TEST

/* The compiled-in help lines are the files' "# help:" lines. */
START_TEST(test_preset_help_matches_files) {
  for (size_t i = 0; i < mission_preset_count(); i++) {
    char path[1024], line[512], name[128];
    snprintf(name, sizeof name, "%s.cfg", mission_preset_name(i));
    data_path(path, sizeof path, "presets", name);
    FILE *f = fopen(path, "r");
    ck_assert_msg(f != NULL, "%s missing", path);
    int found = 0;
    while (!found && fgets(line, sizeof line, f))
      if (strncmp(line, "# help: ", 8) == 0) {
        line[strcspn(line, "\n")] = '\0';
        ck_assert_str_eq(line + 8, mission_preset_help(i));
        found = 1;
      }
    fclose(f);
    ck_assert_msg(found, "%s has no '# help:' line", path);
  }
}
END_TEST

/* grace-fo lists every parameter: loading it over any mission gives the
 * built-in defaults exactly. */
START_TEST(test_grace_fo_is_default) {
  use_source_presets();
  mission m, d;
  mission_defaults(&d);
  perturbed(&m);
  char path[1024];
  data_path(path, sizeof path, "presets", "grace-fo.cfg");
  ck_assert_msg(mission_load(path, &m, err, sizeof err) == 0, "%s", err);
  ck_assert(same_params(&m.p, &d.p));
  perturbed(&m);
  ck_assert_msg(mission_load_preset("grace-fo", &m, err, sizeof err) == 0,
                "%s", err);
  ck_assert(same_params(&m.p, &d.p));
}
END_TEST

START_TEST(test_presets_load) {
  use_source_presets();
  mission m;
  perturbed(&m);
  ck_assert_int_eq(mission_load_preset("grace-next", &m, err, sizeof err), 0);
  ck_assert(m.p.a0 == 1e-12 && m.p.h == 500e3 && m.p.L12 == 200e3);
  ck_assert_int_eq(mission_load_preset("lisa-grade", &m, err, sizeof err), 0);
  ck_assert(m.p.a0 == 1e-15);
  ck_assert_int_eq(
      mission_load_preset("quantum-limited", &m, err, sizeof err), 0);
  ck_assert(m.p.aperture == 0.25 && m.p.squeezing_db == 7.0);
  ck_assert(m.p.L12 == 2e3 && m.p.L23 == 2e3 && m.p.a0 == 0.0);
  ck_assert_int_eq(m.p.lpn_model, LPN_NONE);
  ck_assert_int_eq(mission_load_preset("low-orbit", &m, err, sizeof err), 0);
  ck_assert(m.p.h == 50e3 && m.p.L12 == 10.0 && m.p.a0 == 0.0);
  ck_assert(m.p.P0 == 25e-3); /* the rest is grace-fo */
}
END_TEST

START_TEST(test_preset_errors) {
  use_source_presets();
  mission m;
  mission_defaults(&m);
  ck_assert_int_eq(mission_load_preset("grace-f0", &m, err, sizeof err), 2);
  ck_assert_ptr_nonnull(strstr(err, "did you mean 'grace-fo'"));
  ck_assert_ptr_nonnull(strstr(err, "low-orbit"));
  ck_assert_int_eq(mission_load_preset("../presets/grace-fo", &m, err,
                                       sizeof err),
                   2);
  ck_assert_int_eq(mission_load_preset("", &m, err, sizeof err), 2);
}
END_TEST

/* ---- saving ---- */

/* A fresh directory under the build directory, removed by rm_tree. */
static void make_dir(char *dir, size_t len) {
  snprintf(dir, len, "test_mission.XXXXXX");
  ck_assert_ptr_nonnull(mkdtemp(dir));
}

static int count_entries(const char *dir) {
  DIR *d = opendir(dir);
  ck_assert_ptr_nonnull(d);
  int n = 0;
  for (struct dirent *e; (e = readdir(d));)
    n += strcmp(e->d_name, ".") != 0 && strcmp(e->d_name, "..") != 0;
  closedir(d);
  return n;
}

static void rm_tree(const char *dir) {
  DIR *d = opendir(dir);
  if (!d) return;
  char path[1200];
  for (struct dirent *e; (e = readdir(d));) {
    if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0) continue;
    snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
    if (rmdir(path) != 0) unlink(path);
  }
  closedir(d);
  rmdir(dir);
}

static char *read_all(const char *path) {
  FILE *f = fopen(path, "rb");
  ck_assert_ptr_nonnull(f);
  static char buf[65536];
  size_t n = fread(buf, 1, sizeof buf - 1, f);
  buf[n] = '\0';
  fclose(f);
  return strdup(buf);
}

/* Values libconfig 1.5's own writer would round (it keeps 15 digits). */
static void awkward(mission *m) {
  perturbed(m);
  m->p.L12 = 0.1 + 0.2;
  m->p.L23 = 1.0 / 3.0;
  m->p.w0 = 2.5e-3;
  m->p.v0 = 7600.000000000001;
  m->p.h = nextafter(500e3, 1e9);
  m->p.a0 = nextafter(1e-12, 0.0);
  m->p.M = 12345678901234567.0;
  m->p.drift1 = -1.0 / 7.0;
  m->p.pointing = 0.0;
  m->p.fmin = 1e-12;
  m->nformations = 3;
  strcpy(m->formations[0], "O2");
  strcpy(m->formations[1], "T6-DM");
  strcpy(m->formations[2], "odd\"id\\");
}

START_TEST(test_round_trip) {
  char dir[64], path[128];
  make_dir(dir, sizeof dir);
  snprintf(path, sizeof path, "%s/m.cfg", dir);
  mission m, back;
  awkward(&m);
  ck_assert_msg(mission_save(path, &m, err, sizeof err) == 0, "%s", err);
  mission_defaults(&back);
  ck_assert_msg(mission_load(path, &back, err, sizeof err) == 0, "%s", err);
  ck_assert(same_params(&m.p, &back.p));
  ck_assert_int_eq(back.nformations, 3);
  for (int i = 0; i < 3; i++)
    ck_assert_str_eq(back.formations[i], m.formations[i]);
  /* each value also survives alone next to its neighbours in ulps */
  for (size_t i = 0; i < registry_count(); i++) {
    const registry_param *r = registry_at(i);
    if (r->kind == PARAM_CHOICE || r->def == 0.0) continue;
    mission one;
    mission_defaults(&one);
    if (registry_set(&one.p, r, nextafter(r->def, r->max), err, sizeof err))
      continue;
    ck_assert_int_eq(mission_save(path, &one, err, sizeof err), 0);
    mission_defaults(&back);
    ck_assert_int_eq(mission_load(path, &back, err, sizeof err), 0);
    ck_assert(same_params(&one.p, &back.p));
  }
  ck_assert_int_eq(count_entries(dir), 1); /* no temporary left */
  rm_tree(dir);
}
END_TEST

/* Saves the defaults to DIR/m.cfg and returns the file's text. */
static char *save_defaults(char *dir, size_t dirlen, char *path,
                           size_t pathlen, mission *m) {
  make_dir(dir, dirlen);
  snprintf(path, pathlen, "%s/m.cfg", dir);
  mission_defaults(m);
  ck_assert_int_eq(mission_save(path, m, err, sizeof err), 0);
  return read_all(path);
}

/* After a save that failed: the old text intact, no temporary left. */
static void assert_untouched(char *dir, const char *path, char *before) {
  char *after = read_all(path);
  ck_assert_str_eq(before, after);
  ck_assert_int_eq(count_entries(dir), 1);
  free(before);
  free(after);
  rm_tree(dir);
}

START_TEST(test_save_refuses_invalid) {
  char dir[64], path[128];
  mission m;
  char *before = save_defaults(dir, sizeof dir, path, sizeof path, &m);
  m.p.a0 = NAN;
  ck_assert_int_ne(mission_save(path, &m, err, sizeof err), 0);
  ck_assert_ptr_nonnull(strstr(err, "a0"));
  assert_untouched(dir, path, before);
}
END_TEST

/* A write that fails half-way (file size limit, which even root obeys)
 * leaves the old file intact and no temporary behind. */
START_TEST(test_save_failure_keeps_old_file) {
  char dir[64], path[128];
  mission m;
  char *before = save_defaults(dir, sizeof dir, path, sizeof path, &m);
  /* only the soft limit, restored at once: CK_FORK=no must survive */
  void (*old_handler)(int) = signal(SIGXFSZ, SIG_IGN);
  struct rlimit old, lim;
  ck_assert_int_eq(getrlimit(RLIMIT_FSIZE, &old), 0);
  lim = old;
  lim.rlim_cur = 64;
  ck_assert_int_eq(setrlimit(RLIMIT_FSIZE, &lim), 0);
  m.p.a0 = 1e-12;
  int rc = mission_save(path, &m, err, sizeof err);
  setrlimit(RLIMIT_FSIZE, &old);
  signal(SIGXFSZ, old_handler);
  ck_assert_int_ne(rc, 0);
  ck_assert_ptr_nonnull(strstr(err, path));
  assert_untouched(dir, path, before);
}
END_TEST

START_TEST(test_save_unwritable) {
  char dir[64], path[128];
  make_dir(dir, sizeof dir);
  mission m;
  mission_defaults(&m);
  /* the target is a directory: rename fails after the temporary exists */
  snprintf(path, sizeof path, "%s/sub", dir);
  ck_assert_int_eq(mkdir(path, 0755), 0);
  ck_assert_int_ne(mission_save(path, &m, err, sizeof err), 0);
  ck_assert_int_eq(count_entries(dir), 1);
  snprintf(path, sizeof path, "%s/missing/m.cfg", dir);
  ck_assert_int_ne(mission_save(path, &m, err, sizeof err), 0);
  ck_assert_ptr_nonnull(strstr(err, path));
  /* a read-only directory (root may write anyway: skip that half) */
  ck_assert_int_eq(chmod(dir, 0555), 0);
  snprintf(path, sizeof path, "%s/m.cfg", dir);
  if (geteuid() != 0) {
    ck_assert_int_ne(mission_save(path, &m, err, sizeof err), 0);
    ck_assert_int_eq(count_entries(dir), 1);
  }
  chmod(dir, 0755);
  rm_tree(dir);
}
END_TEST

START_TEST(test_locale_independent) {
  if (!locale_util_use_comma()) return;
  char dir[64], path[128];
  make_dir(dir, sizeof dir);
  snprintf(path, sizeof path, "%s/m.cfg", dir);
  mission m, back;
  awkward(&m);
  ck_assert_int_eq(mission_save(path, &m, err, sizeof err), 0);
  char *text = read_all(path);
  ck_assert_ptr_nonnull(strstr(text, "w0 = 0.0025;"));
  ck_assert_ptr_null(strstr(text, "0,0025"));
  free(text);
  mission_defaults(&back);
  ck_assert_int_eq(mission_load(path, &back, err, sizeof err), 0);
  ck_assert(same_params(&m.p, &back.p));
  ck_assert_int_eq(mission_load_string("mission = { a0 = 1.5e-12; };", "s",
                                       &back, err, sizeof err),
                   0);
  ck_assert(back.p.a0 == 1.5e-12);
  setlocale(LC_ALL, "C");
  rm_tree(dir);
}
END_TEST

static Suite *mission_suite(void) {
  Suite *s = suite_create("mission");
  TCase *load = tcase_create("load");
  tcase_add_test(load, test_defaults);
  tcase_add_test(load, test_load_string);
  tcase_add_test(load, test_string_errors);
  tcase_add_test(load, test_unit_strings);
  tcase_add_loop_test(load, test_bad_file, 0,
                      (int)(sizeof bad_files / sizeof bad_files[0]));
  tcase_add_test(load, test_missing_file);
  tcase_add_test(load, test_not_a_file);
  tcase_add_test(load, test_setting_caps);
  suite_add_tcase(s, load);
  TCase *presets = tcase_create("presets");
  tcase_add_test(presets, test_preset_table);
  tcase_add_test(presets, test_preset_help_matches_files);
  tcase_add_test(presets, test_grace_fo_is_default);
  tcase_add_test(presets, test_presets_load);
  tcase_add_test(presets, test_preset_errors);
  suite_add_tcase(s, presets);
  TCase *save = tcase_create("save");
  tcase_add_test(save, test_round_trip);
  tcase_add_test(save, test_save_refuses_invalid);
  tcase_add_test(save, test_save_failure_keeps_old_file);
  tcase_add_test(save, test_save_unwritable);
  tcase_add_test(save, test_locale_independent);
  suite_add_tcase(s, save);
  return s;
}

int main(void) { return testutil_run(mission_suite()); }
