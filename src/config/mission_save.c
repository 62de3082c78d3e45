/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Saving missions: every parameter, exactly, atomically.
 *
 * libconfig 1.5's writer prints floats with too few digits (0.1+0.2 comes
 * back as 0.3), so the file is written here: the shortest "%.Ng" that
 * reads back bit for bit, in the "C" locale.  The text goes to a
 * temporary file in the target's directory, is fsynced and renamed over
 * the target, so a crash or a full disk never leaves half a mission. */
#include <stdio.h>
#include <string.h>

#include "config_internal.h"
#include "config/atomic_file.h"
#include "config/mission.h"
#include "config/registry.h"

/* The alias "L" is not saved: L12 and L23 say it. */
static int is_alias(const registry_param *r) {
  return r->offset2 != REGISTRY_NO_OFFSET;
}

static int validate(const mission *m, char *err, size_t errlen) {
  georeport_params scratch = m->p;
  for (size_t i = 0; i < registry_count(); i++) {
    const registry_param *r = registry_at(i);
    char why[256];
    if (is_alias(r) ||
        registry_set(&scratch, r, registry_get(&m->p, r), why, sizeof why) ==
            0)
      continue;
    snprintf(err, errlen, "cannot save: %s: %s", r->name, why);
    return 1;
  }
  return 0;
}

/* A libconfig float token: "500000" would read back as an integer. */
static void float_token(double v, char *buf, size_t len) {
  cfg_format_exact(v, buf, len);
  if (!strpbrk(buf, ".eE")) strncat(buf, ".0", len - strlen(buf) - 1);
}

static void write_quoted(FILE *f, const char *s) {
  fputc('"', f);
  for (; *s; s++) {
    if (*s == '"' || *s == '\\') fputc('\\', f);
    fputc(*s, f);
  }
  fputc('"', f);
}

/* The help line above each value, so the file documents itself. */
static void write_param(FILE *f, const registry_param *r, double v) {
  char value[64];
  if (r->kind == PARAM_CHOICE) {
    cfg_choice_list(r, value, sizeof value);
    fprintf(f, "  # %s (%s)\n  %s = \"%s\";\n", r->help, value, r->name,
            registry_choice_name(r, (int)v));
    return;
  }
  float_token(v, value, sizeof value);
  fprintf(f, "  # %s [%s]\n  %s = %s;\n", r->help,
          r->unit[0] ? r->unit : "1", r->name, value);
}

static void write_mission(FILE *f, const mission *m) {
  fprintf(f, "# georeport mission (format version %d).  Values are SI; see\n"
             "# georeport --list-params for units, ranges and help.\n"
             "version = %d;\n\nmission = {\n",
          MISSION_FORMAT_VERSION, MISSION_FORMAT_VERSION);
  const char *group = NULL;
  for (size_t i = 0; i < registry_count(); i++) {
    const registry_param *r = registry_at(i);
    if (is_alias(r)) continue;
    if (!group || strcmp(group, r->group) != 0)
      fprintf(f, "%s  # ---- %s ----\n", group ? "\n" : "", r->group);
    group = r->group;
    write_param(f, r, registry_get(&m->p, r));
  }
  fprintf(f, "};\n");
  if (m->nformations <= 0) return;
  fprintf(f, "\nformations = (");
  for (int i = 0; i < m->nformations; i++) {
    fprintf(f, "%s", i ? ", " : " ");
    write_quoted(f, m->formations[i]);
  }
  fprintf(f, " );\n");
}

int mission_save(const char *path, const mission *m, char *err,
                 size_t errlen) {
  if (validate(m, err, errlen)) return 1;
  atomic_file a;
  if (atomic_file_open(&a, path, err, errlen) != 0) return 1;
  write_mission(a.fp, m);
  return atomic_file_commit(&a, err, errlen) != 0;
}
