/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Whether the terminal can show the interactive view, asked of terminfo
 * before curses starts: initscr on an unset or unknown TERM prints its
 * own message and exits the program, and a terminal without cursor
 * addressing (TERM=dumb) draws garbage.  The caller falls back to the
 * --print table instead. */
#include "config.h"

#include <curses.h>
#include <stdio.h>
#include <stdlib.h>
#include <term.h>
#include <unistd.h>

#include "tui/tui.h"

int tui_terminal_check(char *why, size_t len) {
  const char *term = getenv("TERM");
  int err = 0;
  if (!term || !term[0]) {
    snprintf(why, len, "TERM is not set");
    return -1;
  }
  if (setupterm(NULL, STDOUT_FILENO, &err) != OK) {
    if (err == 1)
      snprintf(why, len, "terminal '%.60s' is a hardcopy terminal", term);
    else if (err == 0)
      snprintf(why, len, "terminal '%.60s' is not in the terminfo database", term);
    else
      snprintf(why, len, "no terminfo database for terminal '%.60s'", term);
    return -1;
  }
  const char *cup = tigetstr("cup");
  int ok = cup && cup != (const char *)-1;
  del_curterm(cur_term);
  if (!ok) {
    snprintf(why, len, "terminal '%.60s' cannot move the cursor", term);
    return -1;
  }
  return 0;
}
