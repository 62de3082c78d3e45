/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Constraints between parameters that are each valid alone: the one
 * place that states them, for every way a mission is put together
 * (mission files, --set, reports).  Today there is one: the MDM band
 * (minmass) must not be empty. */
#include <stdio.h>
#include <string.h>

#include "config_internal.h"
#include "config/registry.h"
#include "model/spectra.h"

/* fmin < the band's upper limit: fmax, or with fmax = 0 where K0 has
 * decayed, 45 v0 / (2 pi h) (spectra_band_fmax). */
static int check_band(const georeport_params *p, const char **names,
                      char *err, size_t errlen) {
  double top = spectra_band_fmax(p);
  if (p->fmin < top) return 0;
  const registry_param *f = registry_find("fmin");
  char lo[48], hi[48];
  registry_format(f, p->fmin, lo, sizeof lo);
  registry_format(f, top, hi, sizeof hi);
  names[0] = "fmin";
  if (p->fmax > 0.0) {
    names[1] = "fmax";
    snprintf(err, errlen, "fmin = %s is not below fmax = %s (the MDM "
             "integral runs from fmin to fmax)", lo, hi);
    return -1;
  }
  names[1] = "h";
  names[2] = "v0";
  snprintf(err, errlen, "fmin = %s is not below the band's upper limit "
           "%s (fmax = 0: where K0 has decayed, 45 v0/(2 pi h)); lower "
           "fmin or set fmax", lo, hi);
  return -1;
}

int registry_check(const georeport_params *p,
                   const char *names[REGISTRY_MAX_INVOLVED + 1], char *err,
                   size_t errlen) {
  for (int i = 0; i <= REGISTRY_MAX_INVOLVED; i++) names[i] = NULL;
  return check_band(p, names, err, errlen);
}

int registry_involves(const char *const *names, const char *name) {
  const registry_param *r = registry_find(name);
  for (int i = 0; r && names[i]; i++) {
    const registry_param *n = registry_find(names[i]);
    /* "L" sets L12 and L23: it is involved when either is. */
    if (n && (n->offset == r->offset || n->offset == r->offset2)) return 1;
  }
  return 0;
}

/* The trimmed name of a "name=value" assignment. */
static const char *assignment_name(const char *assignment, char *name,
                                   size_t len) {
  size_t n = strcspn(assignment, "=");
  snprintf(name, len, "%.*s", (int)n, assignment);
  char *end = name + strlen(name);
  while (end > name && end[-1] == ' ') *--end = '\0';
  return name + strspn(name, " ");
}

int registry_assignment_involves(const char *const *names,
                                 const char *assignment) {
  char name[64];
  return registry_involves(names,
                           assignment_name(assignment, name, sizeof name));
}

int registry_apply_overrides(georeport_params *p, const char *const *sets,
                             int n, char *err, size_t errlen) {
  char why[256];
  for (int i = 0; i < n; i++)
    if (registry_apply_override(p, sets[i], why, sizeof why)) {
      snprintf(err, errlen, "--set: %s", why);
      return -1;
    }
  const char *names[REGISTRY_MAX_INVOLVED + 1];
  if (registry_check(p, names, why, sizeof why) == 0) return 0;
  /* The last --set that touches the constraint is the one to blame. */
  for (int i = n - 1; i >= 0; i--) {
    char name[64];
    const char *start = assignment_name(sets[i], name, sizeof name);
    if (registry_involves(names, start)) {
      snprintf(err, errlen, "--set %s: %s: %s", sets[i], start, why);
      return -1;
    }
  }
  snprintf(err, errlen, "mission: %s", why);
  return -1;
}
