/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Reading themes/NAME.theme (libconfig, through cfgdoc like every other
 * georeport file) into a theme (theme.h).  Every key is required; errors
 * read "FILE:LINE: KEY: problem". */
#include <libconfig.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "config/cfgdoc.h"
#include "config/datadir.h"
#include "plot/theme.h"

typedef struct {
  const char *file;
  const cfg_doc *d;
  char *err;
  size_t errlen;
  int failed;
} loader;

static void fail(loader *L, int line, const char *key, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
static void fail(loader *L, int line, const char *key, const char *fmt, ...) {
  if (L->failed) return;
  L->failed = 1;
  if (!L->err || L->errlen == 0) return;
  int n = snprintf(L->err, L->errlen, "%s:%d: %s: ", L->file,
                   line > 0 ? line : 1, key);
  if (n < 0 || (size_t)n >= L->errlen) return;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(L->err + n, L->errlen - (size_t)n, fmt, ap);
  va_end(ap);
}

static int file_missing(const char *path) { return access(path, F_OK) != 0; }

static int line_of(const config_setting_t *s) {
  for (; s; s = config_setting_parent(s)) {
    int l = (int)config_setting_source_line(s);
    if (l > 0) return l;
  }
  return 1;
}

/* A required member; reports "missing key" at the group's line. */
static config_setting_t *member(loader *L, config_setting_t *g,
                                const char *key, const char *path) {
  config_setting_t *s = config_setting_get_member(g, key);
  if (!s) fail(L, line_of(g), path, "missing key");
  return s;
}

static const char *get_string(loader *L, config_setting_t *g, const char *key,
                              const char *path) {
  config_setting_t *s = member(L, g, key, path);
  if (!s) return NULL;
  if (config_setting_type(s) != CONFIG_TYPE_STRING) {
    fail(L, line_of(s), path, "expected a string");
    return NULL;
  }
  return config_setting_get_string(s);
}

static double get_number(loader *L, config_setting_t *g, const char *key,
                         const char *path, double lo, double hi) {
  config_setting_t *s = member(L, g, key, path);
  if (!s) return 0.0;
  double v;
  char why[512];
  /* cfg_get_number refuses what libconfig 1.5 would wrap silently */
  if (cfg_get_number(L->d, s, path, &v, why, sizeof why) != 0) {
    if (!L->failed && L->err && L->errlen) snprintf(L->err, L->errlen, "%s", why);
    L->failed = 1;
    return 0.0;
  }
  if (!(v >= lo && v <= hi)) {
    fail(L, line_of(s), path, "%g is outside [%g, %g]", v, lo, hi);
    return 0.0;
  }
  return v;
}

typedef struct {
  const char *key;
  double *dst;
  double lo, hi;
} num_key;

/* Numbers GROUP.KEY of a group, each within its range. */
static void get_numbers(loader *L, config_setting_t *g, const char *group,
                        const num_key *k, int n) {
  for (int i = 0; i < n; i++) {
    char path[64];
    snprintf(path, sizeof path, "%s.%s", group, k[i].key);
    *k[i].dst = get_number(L, g, k[i].key, path, k[i].lo, k[i].hi);
  }
}

static void color_elem(loader *L, config_setting_t *s, const char *path,
                       theme_color *out) {
  if (config_setting_type(s) != CONFIG_TYPE_STRING) {
    fail(L, line_of(s), path, "expected a colour string");
    return;
  }
  const char *v = config_setting_get_string(s);
  if (theme_color_parse(v, out) != THEME_OK)
    fail(L, line_of(s), path,
         "unknown colour \"%s\" (use #rrggbb, #rrggbbaa or a name such as "
         "black, white, red, blue, orange, green, gray)", v);
}

static void get_color(loader *L, config_setting_t *g, const char *key,
                      theme_color *out) {
  config_setting_t *s = member(L, g, key, key);
  if (s) color_elem(L, s, key, out);
}

static void tui_elem(loader *L, config_setting_t *s, const char *path,
                     theme_tui_color *out) {
  char buf[16];
  const char *v = buf;
  if (config_setting_type(s) == CONFIG_TYPE_INT) {
    snprintf(buf, sizeof buf, "%d", config_setting_get_int(s));
  } else if (config_setting_type(s) == CONFIG_TYPE_STRING) {
    v = config_setting_get_string(s);
  } else {
    fail(L, line_of(s), path, "expected a curses colour");
    return;
  }
  if (theme_tui_color_parse(v, out) != THEME_OK)
    fail(L, line_of(s), path,
         "unknown terminal colour \"%s\" (black red green yellow blue "
         "magenta cyan white default, or 0..255)", v);
}

/* A list or array of n in [lo, hi] elements. */
static config_setting_t *get_list(loader *L, config_setting_t *g,
                                  const char *key, const char *path, int lo,
                                  int hi, int *n) {
  config_setting_t *s = member(L, g, key, path);
  *n = 0;
  if (!s) return NULL;
  if (!config_setting_is_aggregate(s) || config_setting_is_group(s)) {
    fail(L, line_of(s), path, "expected a list [ ... ]");
    return NULL;
  }
  *n = config_setting_length(s);
  if (*n < lo || *n > hi) {
    fail(L, line_of(s), path, "needs %d to %d entries, has %d", lo, hi, *n);
    return NULL;
  }
  return s;
}

/* A list of lo..hi colours into out[], count in *n. */
static config_setting_t *get_colors(loader *L, config_setting_t *g,
                                    const char *key, int lo, int hi,
                                    theme_color *out, int *n) {
  config_setting_t *s = get_list(L, g, key, key, lo, hi, n);
  if (s)
    for (int i = 0; i < *n; i++)
      color_elem(L, config_setting_get_elem(s, (unsigned)i), key, &out[i]);
  return s;
}

static config_setting_t *get_group(loader *L, config_setting_t *g,
                                   const char *key) {
  config_setting_t *s = member(L, g, key, key);
  if (s && !config_setting_is_group(s)) {
    fail(L, line_of(s), key, "expected a group { ... }");
    return NULL;
  }
  return s;
}

static void check_keys(loader *L, config_setting_t *g, const char *prefix,
                       const char *const *known) {
  for (int i = 0; i < config_setting_length(g); i++) {
    config_setting_t *s = config_setting_get_elem(g, (unsigned)i);
    const char *nm = config_setting_name(s);
    int ok = 0;
    for (int k = 0; known[k]; k++)
      if (nm && strcmp(nm, known[k]) == 0) ok = 1;
    if (!ok) {
      char path[96];
      snprintf(path, sizeof path, "%s%s", prefix, nm ? nm : "?");
      fail(L, line_of(s), path, "unknown key");
    }
  }
}

static void dash_elem(loader *L, config_setting_t *e, const char *path,
                      int *out) {
  const char *v = config_setting_get_string(e);
  if (!v || theme_dash_parse(v, out) != THEME_OK)
    fail(L, line_of(e), path,
         "unknown dash style \"%s\" (solid dashed dotted dashdot)",
         v ? v : "?");
}

/* roles = { NAME = [ "colour", "dash" ]; ... }: every role. */
static void read_roles(loader *L, config_setting_t *g, theme *t) {
  const char *known[THEME_ROLE_COUNT + 1];
  for (int i = 0; i < THEME_ROLE_COUNT; i++) known[i] = theme_role_name(i);
  known[THEME_ROLE_COUNT] = NULL;
  check_keys(L, g, "roles.", known);
  for (int i = 0; i < THEME_ROLE_COUNT && !L->failed; i++) {
    char path[64];
    int n;
    snprintf(path, sizeof path, "roles.%s", known[i]);
    config_setting_t *s = get_list(L, g, known[i], path, 2, 2, &n);
    if (!s) continue;
    color_elem(L, config_setting_get_elem(s, 0), path, &t->role[i].color);
    dash_elem(L, config_setting_get_elem(s, 1), path, &t->role[i].dash);
  }
}

static void read_theme(loader *L, config_setting_t *root, theme *t) {
  static const char *const top[] = {
      "name",    "background", "foreground", "grid",  "axis",
      "hatch",   "palette",    "dashes",     "shading", "colormap",
      "lines",   "font",       "tui",        "roles",   NULL};
  static const char *const lines[] = {"data", "axis", "grid", NULL};
  static const char *const font[] = {"family", "title", "label",  "tick",
                                     "legend", "caption", NULL};
  static const char *const tui[] = {"background", "text",    "highlight",
                                    "selected",   "changed", "error",
                                    "curves",     NULL};
  check_keys(L, root, "", top);
  const char *name = get_string(L, root, "name", "name");
  if (name) snprintf(t->name, sizeof t->name, "%s", name);
  get_color(L, root, "background", &t->background);
  get_color(L, root, "foreground", &t->foreground);
  get_color(L, root, "grid", &t->grid);
  get_color(L, root, "axis", &t->axis);
  get_color(L, root, "hatch", &t->hatch);

  int n;
  config_setting_t *pal = get_colors(L, root, "palette", THEME_MIN_PALETTE,
                                     THEME_MAX_PALETTE, t->palette,
                                     &t->npalette);
  int nd;
  config_setting_t *dash =
      get_list(L, root, "dashes", "dashes", 1, THEME_MAX_PALETTE, &nd);
  if (dash) {
    if (pal && nd != t->npalette)
      fail(L, line_of(dash), "dashes", "needs one entry per palette colour "
           "(%d), has %d", t->npalette, nd);
    for (int i = 0; i < nd && !L->failed; i++)
      dash_elem(L, config_setting_get_elem(dash, (unsigned)i), "dashes",
                &t->dash[i]);
  }
  get_colors(L, root, "shading", THEME_MIN_SHADING, THEME_MAX_SHADING,
             t->shading, &t->nshading);
  const char *cmap = get_string(L, root, "colormap", "colormap");
  if (cmap) {
    if (!theme_colormap_valid(cmap)) {
      fail(L, line_of(config_setting_get_member(root, "colormap")),
           "colormap", "unknown colour map \"%s\" (viridis magma cividis "
           "gray coolwarm)", cmap);
    } else {
      snprintf(t->colormap, sizeof t->colormap, "%s", cmap);
    }
  }

  config_setting_t *g = get_group(L, root, "lines");
  if (g) {
    check_keys(L, g, "lines.", lines);
    const num_key n3[] = {{"data", &t->line_data, 0.05, 20},
                          {"axis", &t->line_axis, 0.05, 20},
                          {"grid", &t->line_grid, 0.0, 20}};
    get_numbers(L, g, "lines", n3, 3);
  }
  g = get_group(L, root, "font");
  if (g) {
    check_keys(L, g, "font.", font);
    const char *fam = get_string(L, g, "family", "font.family");
    if (fam) snprintf(t->font_family, sizeof t->font_family, "%s", fam);
    const num_key n5[] = {{"title", &t->font_title, 2, 72},
                          {"label", &t->font_label, 2, 72},
                          {"tick", &t->font_tick, 2, 72},
                          {"legend", &t->font_legend, 2, 72},
                          {"caption", &t->font_caption, 2, 72}};
    get_numbers(L, g, "font", n5, 5);
  }
  g = get_group(L, root, "roles");
  if (g) read_roles(L, g, t);
  g = get_group(L, root, "tui");
  if (g) {
    check_keys(L, g, "tui.", tui);
    static const char *const keys[] = {"background", "text",    "highlight",
                                       "selected",   "changed", "error"};
    theme_tui_color *dst[] = {&t->tui.background, &t->tui.text,
                              &t->tui.highlight,  &t->tui.selected,
                              &t->tui.changed,    &t->tui.error};
    for (int i = 0; i < 6; i++) {
      char path[32];
      snprintf(path, sizeof path, "tui.%s", keys[i]);
      config_setting_t *s = member(L, g, keys[i], path);
      if (s) tui_elem(L, s, path, dst[i]);
    }
    config_setting_t *c =
        get_list(L, g, "curves", "tui.curves", 1, THEME_MAX_TUI_CURVES, &n);
    if (c) {
      t->tui.ncurves = n;
      for (int i = 0; i < n; i++)
        tui_elem(L, config_setting_get_elem(c, (unsigned)i), "tui.curves",
                 &t->tui.curves[i]);
    }
  }
}

static int load_file(const char *path, theme *out, char *err, size_t errlen) {
  char why[512];
  cfg_doc d;
  /* the shared reader: size cap, NUL bytes, unterminated strings, devices */
  int rc = cfg_doc_open_file(&d, path, why, sizeof why);
  if (rc) {
    if (err && errlen) snprintf(err, errlen, "%s", why);
    cfg_doc_close(&d);
    return file_missing(path) ? THEME_ENOTFOUND : THEME_EINVAL;
  }
  loader L = {path, &d, err, errlen, 0};
  theme t;
  theme_default(&t);
  read_theme(&L, config_root_setting(&d.cfg), &t);
  cfg_doc_close(&d);
  if (L.failed) return THEME_EINVAL;
  *out = t;
  return THEME_OK;
}

static int is_path(const char *s) {
  size_t n = strlen(s);
  return strchr(s, '/') != NULL || (n > 6 && strcmp(s + n - 6, ".theme") == 0);
}

int theme_find(const char *name, char *path, size_t pathlen) {
  char file[256];
  snprintf(file, sizeof file, "%s.theme", name);
  /* the user's own first (issue 13): $XDG_CONFIG_HOME/georeport/themes,
   * ~/.config/georeport/themes without it; then the shipped ones */
  const char *x = getenv("XDG_CONFIG_HOME"), *home = getenv("HOME");
  if ((x && *x) || (home && *home)) {
    int n = snprintf(path, pathlen, "%s%s/georeport/themes/%s",
                     x && *x ? x : home, x && *x ? "" : "/.config", file);
    if (n > 0 && (size_t)n < pathlen && access(path, R_OK) == 0)
      return THEME_OK;
  }
  return datadir_find("themes", file, path, pathlen) ? THEME_OK
                                                     : THEME_ENOTFOUND;
}

int theme_load(const char *name_or_path, theme *out, char *err,
               size_t errlen) {
  if (!name_or_path || !*name_or_path) {
    if (err && errlen) snprintf(err, errlen, "empty theme name");
    return THEME_EINVAL;
  }
  if (is_path(name_or_path)) return load_file(name_or_path, out, err, errlen);
  char path[4200];
  if (theme_find(name_or_path, path, sizeof path) != THEME_OK) {
    if (strcmp(name_or_path, "paper") == 0) { /* built in */
      theme_default(out);
      return THEME_OK;
    }
    if (err && errlen)
      snprintf(err, errlen,
               "unknown theme \"%s\" (shipped: paper dark print colorblind; "
               "or give a FILE.theme)", name_or_path);
    return THEME_ENOTFOUND;
  }
  return load_file(path, out, err, errlen);
}
