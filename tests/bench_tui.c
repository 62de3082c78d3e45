/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The headless benchmark of the interactive view's input path:
 * tests/bench_tui [N] steps a0 N times (default 200) through the state
 * machine, the results cache and a full frame, and prints the
 * keystroke-to-recomputed latencies; then min(N, 20) steps with the field
 * panel shown (issue 11), with the shipped Love numbers as the view has
 * them.  The default mission is used. */
#include "config.h"

#include <stdio.h>
#include <stdlib.h>

#include "../src/cli/cli.h"
#include "tui/tui.h"

int main(int argc, char **argv) {
  static double love[TUI_FIELD_DEGREE + 1];
  tui_config cfg = {0};
  mission_defaults(&cfg.m);
  cfg.m.p.a0 = 1e-12;
  if (cli_field_love(TUI_FIELD_DEGREE, love) != 0) return 1;
  cfg.love = love;
  int n = argc > 1 ? atoi(argv[1]) : 200;
  return tui_bench(&cfg, n, stdout);
}
