# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The georeport developers
# The interactive terminal view (issue 4).
noinst_LIBRARIES += libgrtui.a
libgrtui_a_CFLAGS = $(AM_CFLAGS) $(NCURSES_CFLAGS)
libgrtui_a_SOURCES = \
	src/tui/tui.h \
	src/tui/state.h src/tui/state.c src/tui/state_keys.c \
	src/tui/keys.h src/tui/keys.c \
	src/tui/cache.h src/tui/cache.c \
	src/tui/worker.h src/tui/worker.c \
	src/tui/canvas.h src/tui/canvas.c \
	src/tui/layout.h src/tui/layout.c \
	src/tui/colors.h src/tui/colors.c \
	src/tui/themes.h src/tui/themes.c \
	src/tui/draw.h src/tui/draw.c src/tui/draw_params.c \
	src/tui/draw_results.c src/tui/draw_plot.c src/tui/draw_dialog.c \
	src/tui/batch.h src/tui/batch.c \
	src/tui/app.h src/tui/app.c src/tui/requests.c src/tui/run.c \
	src/tui/terminal.c \
	src/tui/field.h src/tui/field.c src/tui/state_field.c src/tui/draw_field.c \
	src/tui/field_memo.h src/tui/field_memo.c \
	src/tui/bench.c
# Issue 13: the solve dialog.
libgrtui_a_SOURCES += src/tui/solve.c src/tui/baseline.c src/tui/settings.c
CLI_TUI_SOURCES = src/cli/tui_cmd.c
# The man page documents the command line and the interactive commands;
# its KEYS section is generated from the key table (tests/test_tui_state
# checks it, `tests/test_tui_state --man-keys` prints it).
dist_man1_MANS = doc/georeport.1
