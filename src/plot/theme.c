/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The theme struct: built-in "paper" defaults, colour and dash parsing. */
#include <string.h>
#include <strings.h>

#include "plot/theme.h"

typedef struct {
  const char *name;
  unsigned rgb;
} named_color;

/* CSS-like names; "mauve" as the paper's shading. */
static const named_color color_names[] = {
    {"black", 0x000000},     {"white", 0xffffff},     {"red", 0xff0000},
    {"green", 0x008000},     {"blue", 0x0000ff},      {"orange", 0xff8000},
    {"yellow", 0xffff00},    {"cyan", 0x00ffff},      {"magenta", 0xff00ff},
    {"gray", 0x808080},      {"grey", 0x808080},      {"lightgray", 0xd3d3d3},
    {"lightgrey", 0xd3d3d3}, {"darkgray", 0x404040},  {"darkgrey", 0x404040},
    {"brown", 0x8b4513},     {"purple", 0x800080},    {"violet", 0x8f00ff},
    {"pink", 0xffc0cb},      {"navy", 0x000080},      {"teal", 0x008080},
    {"olive", 0x808000},     {"maroon", 0x800000},    {"mauve", 0xb784a7},
    {"lime", 0x00ff00},      {"darkblue", 0x00008b},  {"darkred", 0x8b0000},
    {"darkgreen", 0x006400}, {"skyblue", 0x87ceeb},   {"gold", 0xffd700},
};

static int hexval(int c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

static theme_color rgb(unsigned v) {
  theme_color c = {((v >> 16) & 0xff) / 255.0, ((v >> 8) & 0xff) / 255.0,
                   (v & 0xff) / 255.0, 1.0};
  return c;
}

static theme_color rgba(unsigned v, double a) {
  theme_color c = rgb(v);
  c.a = a;
  return c;
}

int theme_color_parse(const char *text, theme_color *out) {
  if (!text) return THEME_EINVAL;
  if (text[0] == '#') {
    size_t n = strlen(text + 1);
    if (n != 6 && n != 8) return THEME_EINVAL;
    unsigned v[4] = {0, 0, 0, 255};
    for (size_t i = 0; i < n / 2; i++) {
      int hi = hexval(text[1 + 2 * i]), lo = hexval(text[2 + 2 * i]);
      if (hi < 0 || lo < 0) return THEME_EINVAL;
      v[i] = (unsigned)(hi * 16 + lo);
    }
    out->r = v[0] / 255.0;
    out->g = v[1] / 255.0;
    out->b = v[2] / 255.0;
    out->a = v[3] / 255.0;
    return THEME_OK;
  }
  if (strcasecmp(text, "transparent") == 0 || strcasecmp(text, "none") == 0) {
    *out = rgba(0, 0.0);
    return THEME_OK;
  }
  for (size_t i = 0; i < sizeof color_names / sizeof color_names[0]; i++)
    if (strcasecmp(text, color_names[i].name) == 0) {
      *out = rgb(color_names[i].rgb);
      return THEME_OK;
    }
  return THEME_EINVAL;
}

static const char *const curses_names[] = {"black", "red",     "green",
                                           "yellow", "blue",   "magenta",
                                           "cyan",  "white"};

int theme_tui_color_parse(const char *text, theme_tui_color *out) {
  if (!text || !*text) return THEME_EINVAL;
  if (strcasecmp(text, "default") == 0) {
    *out = -1;
    return THEME_OK;
  }
  for (int i = 0; i < 8; i++)
    if (strcasecmp(text, curses_names[i]) == 0) {
      *out = i;
      return THEME_OK;
    }
  int v = 0;
  for (const char *s = text; *s; s++) {
    if (*s < '0' || *s > '9' || v > 255) return THEME_EINVAL;
    v = v * 10 + (*s - '0');
  }
  if (v > 255) return THEME_EINVAL;
  *out = v;
  return THEME_OK;
}

static const char *const dash_names[] = {"solid", "dashed", "dotted",
                                         "dashdot"};

int theme_dash_parse(const char *text, int *out) {
  if (!text) return THEME_EINVAL;
  for (int i = 0; i < 4; i++)
    if (strcasecmp(text, dash_names[i]) == 0) {
      *out = i;
      return THEME_OK;
    }
  return THEME_EINVAL;
}

theme_color theme_palette(const theme *t, int i) {
  int n = t->npalette > 0 ? t->npalette : 1;
  if (i < 0) i = -i;
  return t->palette[i % n];
}

int theme_palette_dash(const theme *t, int i) {
  int n = t->npalette > 0 ? t->npalette : 1;
  if (i < 0) i = -i;
  return t->dash[i % n];
}

static theme_line compose(theme_color c, int dash, int variant) {
  theme_line l = {c, ((dash + variant) % 4 + 4) % 4};
  return l;
}

theme_line theme_curve_line(const theme *t, int slot, int variant) {
  return compose(theme_palette(t, slot), theme_palette_dash(t, slot),
                 variant);
}

theme_line theme_role_line(const theme *t, int role, int variant) {
  if (role < 0 || role >= THEME_ROLE_COUNT) role = THEME_ROLE_ACCENT;
  return compose(t->role[role].color, t->role[role].dash, variant);
}

static const char *const role_names[THEME_ROLE_COUNT] = {
    "reference", "design-point", "accent",   "total-noise", "noise-an",
    "noise-lpn", "noise-qn",     "noise-ng", "ng-reference"};

const char *theme_role_name(int role) {
  return role >= 0 && role < THEME_ROLE_COUNT ? role_names[role] : NULL;
}

int theme_role_parse(const char *name) {
  for (int i = 0; name && i < THEME_ROLE_COUNT; i++)
    if (strcmp(name, role_names[i]) == 0) return i;
  return -1;
}

/* The paper theme's roles: brown references, the paper's fig:scheme b
 * noise colours (accelerometer green, laser red, quantum orange, NG
 * teal), black total noise, purple NG acceleration. */
static void default_roles(theme *out) {
  static const struct {
    unsigned rgb;
    int dash;
  } r[THEME_ROLE_COUNT] = {
      {0x8b4513, THEME_DASH_SOLID},   {0xc000c0, THEME_DASH_SOLID},
      {0xd62728, THEME_DASH_SOLID},   {0x1a1a1a, THEME_DASH_SOLID},
      {0x2ca02c, THEME_DASH_SOLID},   {0xd62728, THEME_DASH_SOLID},
      {0xff8c00, THEME_DASH_SOLID},   {0x17a2a2, THEME_DASH_SOLID},
      {0x9467bd, THEME_DASH_DASHDOT}};
  for (int i = 0; i < THEME_ROLE_COUNT; i++) {
    out->role[i].color = rgb(r[i].rgb);
    out->role[i].dash = r[i].dash;
  }
}

void theme_default(theme *out) {
  /* pgfplots-like: blue, red, orange, green, then black, brown, violet,
   * teal; all solid (colour distinguishes the curves). */
  static const unsigned pal[] = {0x1f3fbf, 0xd62728, 0xff8c00, 0x2ca02c,
                                 0x000000, 0x8b4513, 0x9467bd, 0x17a2a2};
  memset(out, 0, sizeof *out);
  strcpy(out->name, "paper");
  out->background = rgb(0xffffff);
  out->foreground = rgb(0x1a1a1a);
  out->grid = rgb(0xe0e0e0);
  out->axis = rgb(0x000000);
  out->hatch = rgb(0xc03030);
  out->npalette = 8;
  for (int i = 0; i < 8; i++) {
    out->palette[i] = rgb(pal[i]);
    out->dash[i] = THEME_DASH_SOLID;
  }
  out->nshading = 3;
  out->shading[0] = rgba(0xe8483f, 0.35); /* red: first formation only */
  out->shading[1] = rgba(0x3f6fe8, 0.35); /* blue: new formation only  */
  out->shading[2] = rgba(0xa060b0, 0.45); /* mauve: both               */
  strcpy(out->colormap, "viridis");
  default_roles(out);
  out->line_data = 1.4;
  out->line_axis = 0.8;
  out->line_grid = 0.4;
  strcpy(out->font_family, "Sans");
  out->font_title = 11.0;
  out->font_label = 10.0;
  out->font_tick = 8.5;
  out->font_legend = 8.0;
  out->font_caption = 8.0;
  out->tui.background = -1;
  out->tui.text = -1;
  out->tui.highlight = 3; /* yellow  */
  out->tui.selected = 6;  /* cyan    */
  out->tui.changed = 2;   /* green   */
  out->tui.error = 1;     /* red     */
  out->tui.ncurves = 6;
  static const int curves[] = {4, 1, 3, 2, 7, 5};
  for (int i = 0; i < 6; i++) out->tui.curves[i] = curves[i];
}
