/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Themes for the interactive view: the tui block of plot/theme.h
 * turned into a palette, and the list F7 cycles through. */
#ifndef GEOREPORT_TUI_THEMES_H
#define GEOREPORT_TUI_THEMES_H
#include <stddef.h>

#include "colors.h"

#define TUI_MAX_THEMES 32
#define TUI_THEME_NAME 64

typedef struct {
  int n;
  char names[TUI_MAX_THEMES][TUI_THEME_NAME];
  int current;
} tui_theme_list;

/* Loads theme name (NULL: the built-in default) into pal; 0 or an error
 * message in err (pal then holds the built-in colours). */
int tui_theme_palette(const char *name, tui_palette *pal, char *err,
                      size_t errlen);
/* The installed themes (the folder that holds paper.theme), with
 * "builtin" first. */
void tui_theme_list_scan(tui_theme_list *l, const char *current);

/* settings.c: the user's directory, $XDG_CONFIG_HOME/georeport (or
 * ~/.config/georeport): settings and themes/NAME.theme.  0 or -1. */
int tui_settings_dir(char *buf, size_t len);

#endif
