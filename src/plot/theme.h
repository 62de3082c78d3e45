/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Themes: colours, line widths, dash styles and fonts of the plots, plus
 * the colours of the TUI.  A theme is plain data; themes/NAME.theme files
 * (libconfig) are read by theme_load (src/config/theme_file.c), the
 * built-in "paper" theme comes from theme_default (src/plot/theme.c).
 *
 * File format (every key is required; see themes/paper.theme):
 *   name = "paper";
 *   background = "white";  foreground = "#202020";
 *   grid = "#dddddd";      axis = "black";     hatch = "#808080";
 *   palette = [ "#1f4e9c", "red", ... ];        (THEME_MIN_PALETTE..MAX)
 *   dashes  = [ "solid", "dashed", ... ];       (one per palette entry;
 *             solid | dashed | dotted | dashdot)
 *   shading = [ "#e06060", "#6080e0", "#b080c0" ];  (>= 3, with alpha)
 *   colormap = "viridis";                   (viridis | magma | gray | ...)
 *   roles = { reference = [ "#8b4513", "solid" ]; ... };  (colour and
 *             dash of each line role, every one of theme_role_name's)
 *   lines = { data = 1.5; axis = 0.8; grid = 0.4; };      (points)
 *   font  = { family = "Sans"; title = 12.0; label = 10.0; tick = 8.0;
 *             legend = 8.0; caption = 8.0; };            (points)
 *   tui   = { background = "black"; text = "white"; highlight = "yellow";
 *             selected = "cyan"; changed = "green"; error = "red";
 *             curves = [ "blue", "red", ... ]; };   (curses colour names
 *             black red green yellow blue magenta cyan white, or 0..255)
 * Colours: "#rrggbb", "#rrggbbaa" or a name of theme_color_parse's table. */
#ifndef GEOREPORT_THEME_H
#define GEOREPORT_THEME_H
#include <stddef.h>

#define THEME_NAME_LEN 64
#define THEME_FONT_LEN 64
#define THEME_MIN_PALETTE 8
#define THEME_MAX_PALETTE 16
#define THEME_MIN_SHADING 3
#define THEME_MAX_SHADING 8
#define THEME_MAX_TUI_CURVES 16

/* Status codes of theme_load and theme_color_parse (as the CLI's exit
 * status for bad input). */
#define THEME_OK 0
#define THEME_ENOTFOUND 1  /* no such theme name / unreadable file      */
#define THEME_EINVAL 2     /* syntax error, unknown colour, missing key */

typedef struct {
  double r, g, b, a; /* 0..1 */
} theme_color;

typedef enum {
  THEME_DASH_SOLID = 0,
  THEME_DASH_DASHED = 1,
  THEME_DASH_DOTTED = 2,
  THEME_DASH_DASHDOT = 3
} theme_dash;

/* Lines that mean the same in every figure: reports and the drawing
 * name the role, the theme gives its colour and dash.  Names (report
 * files, theme files): theme_role_name. */
typedef enum {
  THEME_ROLE_REFERENCE = 0, /* other missions' levels (GRACE-FO, LISA) */
  THEME_ROLE_DESIGN_POINT,  /* the mission's own design point          */
  THEME_ROLE_ACCENT,        /* anything else to single out             */
  THEME_ROLE_TOTAL_NOISE,   /* total noise ASD of a spectrum           */
  THEME_ROLE_NOISE_AN,      /* accelerometer noise                     */
  THEME_ROLE_NOISE_LPN,     /* laser phase noise                       */
  THEME_ROLE_NOISE_QN,      /* quantum noise                           */
  THEME_ROLE_NOISE_NG,      /* residual non-gravitational noise        */
  THEME_ROLE_NG_REFERENCE,  /* the non-gravitational acceleration ASD  */
  THEME_ROLE_COUNT
} theme_role;

typedef struct {
  theme_color color;
  int dash; /* theme_dash */
} theme_line;

/* A curses colour: 0..255, or -1 for the terminal default. */
typedef int theme_tui_color;

typedef struct {
  theme_tui_color background, text, highlight, selected, changed, error;
  int ncurves;
  theme_tui_color curves[THEME_MAX_TUI_CURVES];
} theme_tui;

typedef struct {
  char name[THEME_NAME_LEN];
  theme_color background, foreground, grid, axis, hatch;
  int npalette;
  theme_color palette[THEME_MAX_PALETTE];
  int dash[THEME_MAX_PALETTE];          /* theme_dash per palette index */
  int nshading;
  theme_color shading[THEME_MAX_SHADING]; /* signal-above-noise regions  */
  char colormap[THEME_NAME_LEN];        /* heat maps: theme_colormap_*  */
  double line_data, line_axis, line_grid; /* widths [pt]                */
  char font_family[THEME_FONT_LEN];     /* Pango family; "Sans" fallback */
  double font_title, font_label, font_tick, font_legend, font_caption; /* pt */
  theme_line role[THEME_ROLE_COUNT];
  theme_tui tui;
} theme;

/* The built-in "paper" theme (white background, blue/red/orange/green as
 * the paper's pgfplots); needs no files. */
void theme_default(theme *out);

/* Loads a theme.  name_or_path containing '/' or ending in ".theme" is a
 * file; otherwise NAME.theme is looked up in $GEOREPORT_DATADIR/themes,
 * PKGDATADIR "/themes", $srcdir/themes and ./themes, in that order.
 * Returns THEME_OK, THEME_ENOTFOUND, or THEME_EINVAL with the message
 * "FILE:LINE: KEY: problem" in err.  out is untouched on error. */
int theme_load(const char *name_or_path, theme *out, char *err, size_t errlen);

/* Finds NAME.theme on the search path above; writes the path. */
int theme_find(const char *name, char *path, size_t pathlen);

/* Parses "#rrggbb", "#rrggbbaa" or a colour name (black, white, red,
 * green, blue, orange, ... see theme.c).  Returns 0 or THEME_EINVAL. */
int theme_color_parse(const char *text, theme_color *out);

/* Parses a curses colour name (black red green yellow blue magenta cyan
 * white, "default") or a number 0..255.  Returns 0 or THEME_EINVAL. */
int theme_tui_color_parse(const char *text, theme_tui_color *out);

/* Parses "solid" "dashed" "dotted" "dashdot".  Returns 0 or THEME_EINVAL. */
int theme_dash_parse(const char *text, int *out);

/* Palette entry i (wraps around) and its dash style. */
theme_color theme_palette(const theme *t, int i);
int theme_palette_dash(const theme *t, int i);

/* The line of a curve whose identity is palette slot `slot` and line
 * variant `variant` (a report's style: 0 solid = the slot's own dash,
 * 1 dashed, 2 dotted, 3 dashdot).  The theme maps the pair to colour and
 * dash together: the slot's colour, and the slot's dash advanced by the
 * variant (mod 4), so that a theme telling slots apart by dash (print)
 * still tells the variants of one slot apart. */
theme_line theme_curve_line(const theme *t, int slot, int variant);
/* A role's line with a variant, composed the same way. */
theme_line theme_role_line(const theme *t, int role, int variant);

/* "reference" "design-point" "accent" "total-noise" "noise-an"
 * "noise-lpn" "noise-qn" "noise-ng" "ng-reference"; NULL out of range. */
const char *theme_role_name(int role);
/* The role of a name, or -1. */
int theme_role_parse(const char *name);

/* Colour maps for heat maps: v in [0,1] -> colour.  Names: "viridis",
 * "magma", "gray", "coolwarm".  theme_colormap_valid returns 1 if known. */
int theme_colormap_valid(const char *name);
theme_color theme_colormap(const char *name, double v);

#endif
