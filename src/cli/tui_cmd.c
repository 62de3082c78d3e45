/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The interactive view: build the mission from the options like every
 * other command, then hand it to the view (src/tui). */
#include "config.h"

#include <string.h>

#include "cli.h"
#include "tui/tui.h"

/* The field panel's Love numbers, or NULL: the panel then says so (the
 * error is on stderr, the rest of the view works). */
const double *cli_tui_love(void) {
  static double love[TUI_FIELD_DEGREE + 1];
  return cli_field_love(TUI_FIELD_DEGREE, love) == 0 ? love : NULL;
}

int cli_cmd_tui(const cli_options *o) {
  static cli_setup s; /* the mission and compiled formations: large */
  int status = cli_setup_open(o, &s);
  if (status) return status;
  /* A mission read from standard input (-c -) has no file to save to. */
  const char *path = o->config && strcmp(o->config, "-") ? o->config : NULL;
  tui_config cfg = {s.m, s.nforms ? s.forms : NULL, s.nforms, path, o->theme,
                    o->no_color, cli_tui_love()};
  status = tui_run(&cfg);
  cli_setup_free(&s);
  return status;
}
