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

#include <stdlib.h>

#include "config_internal.h"
#include "config/atomic_file.h"
#include "mission_save.h"
#include "config/mission.h"
#include "config/registry.h"

int mission_save_is_alias(const registry_param *r) {
  return r->offset2 != REGISTRY_NO_OFFSET;
}

static int validate(const mission *m, char *err, size_t errlen) {
  georeport_params scratch = m->p;
  for (size_t i = 0; i < registry_count(); i++) {
    const registry_param *r = registry_at(i);
    char why[256];
    if (mission_save_is_alias(r) ||
        registry_set(&scratch, r, registry_get(&m->p, r), why, sizeof why) ==
            0)
      continue;
    snprintf(err, errlen, "cannot save: %s: %s", r->name, why);
    return 1;
  }
  return 0;
}

static void write_quoted(FILE *f, const char *s) {
  fputc('"', f);
  for (; *s; s++) {
    if (*s == '"' || *s == '\\') fputc('\\', f);
    fputc(*s, f);
  }
  fputc('"', f);
}

/* A libconfig float token: "500000" would read back as an integer. */
void mission_save_value(const registry_param *r, double v, char *buf,
                        size_t len) {
  if (r->kind == PARAM_CHOICE) {
    snprintf(buf, len, "\"%s\"", registry_choice_name(r, (int)v));
    return;
  }
  cfg_format_exact(v, buf, len);
  if (!strpbrk(buf, ".eE")) strncat(buf, ".0", len - strlen(buf) - 1);
}

/* The help line above each value, so the file documents itself. */
void mission_save_param(FILE *f, const char *indent, const registry_param *r,
                        double v) {
  char value[64], what[256];
  if (r->kind == PARAM_CHOICE) {
    cfg_choice_list(r, value, sizeof value);
    snprintf(what, sizeof what, "(%s)", value);
  } else {
    snprintf(what, sizeof what, "[%s]", r->unit[0] ? r->unit : "1");
  }
  mission_save_value(r, v, value, sizeof value);
  fprintf(f, "%s# %s %s\n%s%s = %s;\n", indent, r->help, what, indent,
          r->name, value);
}

void mission_save_formations(FILE *f, const mission *m) {
  fputc('(', f);
  for (int i = 0; i < m->nformations; i++) {
    fprintf(f, "%s", i ? ", " : " ");
    write_quoted(f, m->formations[i]);
  }
  fprintf(f, " )");
}

static void write_mission(FILE *f, const mission *m) {
  fprintf(f, "# georeport mission (format version %d).  Values are SI; see\n"
             "# georeport --list-params for units, ranges and help.\n"
             "version = %d;\n\nmission = {\n",
          MISSION_FORMAT_VERSION, MISSION_FORMAT_VERSION);
  const char *group = NULL;
  for (size_t i = 0; i < registry_count(); i++) {
    const registry_param *r = registry_at(i);
    if (mission_save_is_alias(r)) continue;
    if (!group || strcmp(group, r->group) != 0)
      fprintf(f, "%s  # ---- %s ----\n", group ? "\n" : "", r->group);
    group = r->group;
    mission_save_param(f, "  ", r, registry_get(&m->p, r));
  }
  fprintf(f, "};\n");
  if (m->nformations <= 0) return;
  fprintf(f, "\nformations = ");
  mission_save_formations(f, m);
  fprintf(f, ";\n");
}

/* An existing mission file keeps its comments and layout
 * (mission_save_update); anything else is written afresh. */
int mission_save(const char *path, const mission *m, char *err,
                 size_t errlen) {
  if (validate(m, err, errlen)) return 1;
  char *text = NULL;
  int st = mission_save_update(path, m, &text, err, errlen);
  if (st == 2) return 1;
  atomic_file a;
  if (atomic_file_open(&a, path, err, errlen) != 0) {
    free(text);
    return 1;
  }
  if (text)
    fputs(text, a.fp);
  else
    write_mission(a.fp, m);
  free(text);
  return atomic_file_commit(&a, err, errlen) != 0;
}
