/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The settings a user chooses in the view persist between runs (issue
 * 13): the theme, the hidden rows, the baseline as typed after B, the
 * focused panel and the mass unit, in $XDG_CONFIG_HOME/georeport/tui.cfg
 * ($HOME/.config when XDG_CONFIG_HOME is unset), one "key = value" a
 * line, written atomically when the view ends.  A line that cannot be
 * read is skipped with its FILE:LINE on the status line. */
#include "config.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "app.h"
#include "config/atomic_file.h"

int tui_settings_dir(char *buf, size_t len) {
  const char *x = getenv("XDG_CONFIG_HOME"), *home = getenv("HOME");
  int n;
  if (x && *x)
    n = snprintf(buf, len, "%s/georeport", x);
  else if (home && *home)
    n = snprintf(buf, len, "%s/.config/georeport", home);
  else
    return -1;
  return n > 0 && (size_t)n < len ? 0 : -1;
}

static int settings_path(char *buf, size_t len) {
  char dir[ATOMIC_PATH_MAX - 16];
  if (tui_settings_dir(dir, sizeof dir)) return -1;
  int n = snprintf(buf, len, "%s/tui.cfg", dir);
  return n > 0 && (size_t)n < len ? 0 : -1;
}

static char *trim(char *s) {
  while (*s == ' ' || *s == '\t') s++;
  size_t n = strlen(s);
  while (n && (s[n - 1] == ' ' || s[n - 1] == '\n' || s[n - 1] == '\r')) s[--n] = '\0';
  return s;
}

static void hide(tui_app *a, const char *id) {
  for (int i = 0; i < a->nforms; i++)
    if (strcmp(a->forms[i].def.id, id) == 0) a->st->hidden[i] = 1;
}

/* One "key = value"; 0, or -1 for an unknown key or bad value. */
static int apply(tui_app *a, const char *key, const char *value) {
  tui_state *st = a->st;
  if (strcmp(key, "theme") == 0)
    snprintf(a->saved_theme, sizeof a->saved_theme, "%s", value);
  else if (strcmp(key, "hidden") == 0)
    hide(a, value);
  else if (strcmp(key, "baseline") == 0)
    snprintf(a->baseline_text, sizeof a->baseline_text, "%s", value);
  else if (strcmp(key, "panel") == 0 && strcmp(value, "results") == 0)
    st->panel = TUI_PANEL_RESULTS;
  else if (strcmp(key, "panel") == 0 && strcmp(value, "parameters") == 0)
    st->panel = TUI_PANEL_PARAMS;
  else if (strcmp(key, "masses") == 0 && (!strcmp(value, "kg") || !strcmp(value, "t")))
    st->mass_kg = strcmp(value, "kg") == 0;
  else
    return -1;
  return 0;
}

void tui_settings_load(tui_app *a) {
  char path[ATOMIC_PATH_MAX], line[512];
  if (settings_path(path, sizeof path)) return;
  FILE *fp = fopen(path, "r");
  if (!fp) return; /* none yet */
  for (int no = 1; fgets(line, sizeof line, fp); no++) {
    char *s = trim(line), *eq = strchr(s, '=');
    if (!*s || *s == '#') continue;
    if (eq) *eq = '\0';
    if (!eq || apply(a, trim(s), trim(eq + 1)) != 0)
      tui_state_message(a->st, 1, "%.200s:%d: '%.40s' skipped", path, no, trim(s));
  }
  fclose(fp);
  int vis = 0; /* a file that hides every row hides none */
  for (int i = 0; i < a->nforms; i++) vis += !a->st->hidden[i];
  if (!vis) memset(a->st->hidden, 0, sizeof a->st->hidden);
  if (a->st->hidden[a->st->frow]) tui_state_move_formation(a->st, 1);
}

/* After the first frame: the baseline needs the other mission's results. */
void tui_settings_baseline(tui_app *a) {
  if (!a->baseline_text[0]) return;
  snprintf(a->st->buf, sizeof a->st->buf, "%s", a->baseline_text);
  tui_app_baseline(a);
  if (a->st->mode == TUI_MODE_BASELINE) { /* it no longer resolves */
    tui_state_message(a->st, 1, "saved baseline %.60s: %.150s", a->baseline_text,
                      a->st->edit_err);
    a->st->mode = TUI_MODE_NORMAL;
    a->baseline_text[0] = '\0';
  }
}

static int mkdirs(const char *dir) {
  char tmp[ATOMIC_PATH_MAX];
  snprintf(tmp, sizeof tmp, "%s", dir);
  for (char *p = tmp + 1; *p; p++)
    if (*p == '/') {
      *p = '\0';
      if (mkdir(tmp, 0777) != 0 && errno != EEXIST) return -1;
      *p = '/';
    }
  return mkdir(tmp, 0777) != 0 && errno != EEXIST ? -1 : 0;
}

int tui_settings_save(const tui_app *a, char *err, size_t errlen) {
  char dir[ATOMIC_PATH_MAX - 16], path[ATOMIC_PATH_MAX];
  if (tui_settings_dir(dir, sizeof dir) || settings_path(path, sizeof path)) return 0;
  if (mkdirs(dir) != 0) {
    snprintf(err, errlen, "%.300s: %s", dir, strerror(errno));
    return -1;
  }
  atomic_file f;
  if (atomic_file_open(&f, path, err, errlen) != 0) return -1;
  const tui_state *st = a->st;
  fprintf(f.fp, "# georeport interactive view settings (written on quit)\n");
  if (a->themes.n)
    fprintf(f.fp, "theme = %s\n", a->themes.names[a->themes.current]);
  for (int i = 0; i < a->nforms; i++)
    if (st->hidden[i]) fprintf(f.fp, "hidden = %s\n", a->forms[i].def.id);
  if (st->baseline_on == TUI_BASELINE_MISSION || st->baseline_on == TUI_BASELINE_FORMATION)
    fprintf(f.fp, "baseline = %s\n", a->baseline_text);
  fprintf(f.fp, "panel = %s\n", st->panel == TUI_PANEL_RESULTS ? "results" : "parameters");
  fprintf(f.fp, "masses = %s\n", st->mass_kg ? "kg" : "t");
  return atomic_file_commit(&f, err, errlen);
}
