/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Colour roles of the interactive view, filled from a theme's tui block
 * (plot/theme.h) or the built-in colours; with --no-color or a
 * terminal without colours every role falls back to an attribute
 * (bold, reverse, underline) so the layout stays readable. */
#ifndef GEOREPORT_TUI_COLORS_H
#define GEOREPORT_TUI_COLORS_H
#include "cache.h"

typedef enum {
  TUI_ROLE_TEXT = 1,
  TUI_ROLE_TITLE,
  TUI_ROLE_SELECTED,
  TUI_ROLE_CHANGED,
  TUI_ROLE_ERROR,
  TUI_ROLE_STALE,
  TUI_ROLE_HEADER,
  TUI_ROLE_BAND,
  TUI_ROLE_CURVE,          /* + curve index, TUI_CURVES of them */
  TUI_ROLE_COUNT = TUI_ROLE_CURVE + TUI_CURVES
} tui_role;

/* Colours of the roles, as curses colour numbers (-1 default). */
typedef struct {
  int fg[TUI_ROLE_COUNT];
  int bg;
} tui_palette;

void tui_palette_builtin(tui_palette *p);
/* mono: attributes only.  Call after initscr. */
void tui_colors_apply(const tui_palette *p, int mono);
/* Attributes to draw a role with (colour pair and/or attributes). */
int tui_attr(int role);
int tui_colors_mono(void);
/* A marker letter per curve for ASCII and monochrome plots. */
char tui_curve_marker(int curve);

#endif
