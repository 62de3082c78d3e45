# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The georeport developers
# Tests of src/tui (see tests/local.mk for TEST_CFLAGS/TEST_LDADD).
# The state machine, the key table and the man page, without a terminal.
check_PROGRAMS += tests/test_tui_state
tests_test_tui_state_SOURCES = tests/test_tui_state.c
tests_test_tui_state_CFLAGS = $(TEST_CFLAGS) $(NCURSES_CFLAGS)
tests_test_tui_state_LDADD = libgrtui.a $(TEST_LDADD) $(NCURSES_LIBS)
TESTS += tests/test_tui_state
# The field panel's results, Kaula's rule, baseline, worker and keys
# (issue 11).
check_PROGRAMS += tests/test_tui_field
tests_test_tui_field_SOURCES = tests/test_tui_field.c
tests_test_tui_field_CFLAGS = $(TEST_CFLAGS) $(NCURSES_CFLAGS)
tests_test_tui_field_LDADD = libgrtui.a $(TEST_LDADD) $(NCURSES_LIBS)
TESTS += tests/test_tui_field
# The view driven end to end in tmux (skips with 77 without tmux).
TESTS += tests/test_tui_tmux.sh
# The field panel in tmux at 80x24 and 120x40 (issue 11).
TESTS += tests/test_tui_field_tmux.sh
EXTRA_DIST += tests/test_tui_tmux.sh tests/tmuxlib.sh tests/test_tui_field_tmux.sh \
	tests/data/tui/mission.cfg \
	tests/data/tui/bad-formation.cfg tests/data/tui/bad-range.cfg
# The headless benchmark of the input path (built by make check, run by
# hand or by the lead's --bench: tests/bench_tui [N]).
check_PROGRAMS += tests/bench_tui
# the Love numbers as the command line reads them (field_love.c, its
# error line output.c)
tests_bench_tui_SOURCES = tests/bench_tui.c src/cli/field_love.c src/cli/output.c
tests_bench_tui_CFLAGS = $(TEST_CFLAGS) $(NCURSES_CFLAGS)
tests_bench_tui_LDADD = libgrtui.a libgrplot.a $(TEST_LDADD) $(NCURSES_LIBS) $(CAIRO_LIBS)
# Issue 13: the two design questions answered on screen (tmux).
TESTS += tests/test_tui_design.sh
EXTRA_DIST += tests/test_tui_design.sh tests/tmuxlib.sh
# Issue 13: trust and habits on a real terminal (tmux).
TESTS += tests/test_tui_habits.sh
EXTRA_DIST += tests/test_tui_habits.sh
# Issue 13: the solve dialog's field resolution, without a terminal.
check_PROGRAMS += tests/test_tui_solve
tests_test_tui_solve_SOURCES = tests/test_tui_solve.c
tests_test_tui_solve_CFLAGS = $(TEST_CFLAGS) $(NCURSES_CFLAGS)
tests_test_tui_solve_LDADD = libgrtui.a libgrplot.a $(TEST_LDADD) $(NCURSES_LIBS) $(CAIRO_LIBS)
TESTS += tests/test_tui_solve
