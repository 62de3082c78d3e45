/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Theme loading for the interactive view (themes.h). */
#include "config.h"

#include "themes.h"

#include <dirent.h>
#include <stdio.h>
#include <string.h>

#include "plot/theme.h"

static void from_theme(const theme_tui *t, tui_palette *pal) {
  tui_palette_builtin(pal);
  pal->bg = t->background;
  pal->fg[TUI_ROLE_TEXT] = t->text;
  pal->fg[TUI_ROLE_TITLE] = t->highlight;
  pal->fg[TUI_ROLE_HEADER] = t->highlight;
  pal->fg[TUI_ROLE_SELECTED] = t->selected;
  pal->fg[TUI_ROLE_CHANGED] = t->changed;
  pal->fg[TUI_ROLE_ERROR] = t->error;
  pal->fg[TUI_ROLE_BAND] = t->changed;
  for (int i = 0; i < TUI_CURVES && t->ncurves > 0; i++)
    pal->fg[TUI_ROLE_CURVE + i] = t->curves[i % t->ncurves];
}

int tui_theme_palette(const char *name, tui_palette *pal, char *err,
                      size_t errlen) {
  static theme th; /* a few kB of fonts and palettes */
  tui_palette_builtin(pal);
  if (!name || strcmp(name, "builtin") == 0) return 0;
  if (theme_load(name, &th, err, errlen) != THEME_OK) return -1;
  from_theme(&th.tui, pal);
  return 0;
}

static void add(tui_theme_list *l, const char *name) {
  for (int i = 0; i < l->n; i++)
    if (strcmp(l->names[i], name) == 0) return;
  if (l->n < TUI_MAX_THEMES) snprintf(l->names[l->n++], TUI_THEME_NAME, "%s", name);
}

/* Every NAME.theme of dir. */
static void scan_dir(tui_theme_list *l, const char *dir) {
  DIR *d = opendir(dir);
  struct dirent *e;
  while (d && (e = readdir(d))) {
    size_t n = strlen(e->d_name);
    if (n > 6 && strcmp(e->d_name + n - 6, ".theme") == 0 && n - 6 < TUI_THEME_NAME) {
      char name[TUI_THEME_NAME];
      snprintf(name, sizeof name, "%.*s", (int)(n - 6), e->d_name);
      add(l, name);
    }
  }
  if (d) closedir(d);
}

void tui_theme_list_scan(tui_theme_list *l, const char *current) {
  char path[1024], user[1024];
  memset(l, 0, sizeof *l);
  add(l, "builtin");
  if (theme_find("paper", path, sizeof path) == 0) {
    char *slash = strrchr(path, '/');
    if (slash) *slash = '\0';
    scan_dir(l, slash ? path : ".");
  }
  if (tui_settings_dir(user, sizeof user - 8) == 0) { /* the user's themes */
    strcat(user, "/themes");
    scan_dir(l, user);
  }
  if (current) add(l, current);
  for (int i = 0; current && i < l->n; i++)
    if (strcmp(l->names[i], current) == 0) l->current = i;
}
