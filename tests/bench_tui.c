/* The headless benchmark of the interactive view's input path:
 * tests/bench_tui [N] steps a0 N times (default 200) through the state
 * machine, the results cache and a full frame, and prints the
 * keystroke-to-recomputed latencies.  The default mission is used. */
#include "config.h"

#include <stdio.h>
#include <stdlib.h>

#include "georeport/tui.h"

int main(int argc, char **argv) {
  tui_config cfg = {0};
  mission_defaults(&cfg.m);
  cfg.m.p.a0 = 1e-12;
  int n = argc > 1 ? atoi(argv[1]) : 200;
  return tui_bench(&cfg, n, stdout);
}
