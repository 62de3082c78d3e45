/* Helpers shared by the sources in src/config beyond the public
 * georeport/cfgdoc.h.  Everything is locale-independent: mission files and
 * --set values must mean the same under de_DE (decimal comma) as under C. */
#ifndef GEOREPORT_CONFIG_INTERNAL_H
#define GEOREPORT_CONFIG_INTERNAL_H
#include <stddef.h>

#include "georeport/cfgdoc.h"
#include "georeport/registry.h"

/* ---- choices (units.c) ---- */
/* "thermal, requirement, none" */
void cfg_choice_list(const registry_param *r, char *buf, size_t len);

#endif
