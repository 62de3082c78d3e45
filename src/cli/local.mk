# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The georeport developers
# The georeport program: main.c parses the command line, src/cli holds the
# commands and the text views.  It links the installed libgeoreport as
# any user does and uses its API where the API says what the program
# needs (--version, --list-presets); the rest of the model, which
# libgeoreport exports nothing of, it links privately from libgrcore.la
# (README "The library").
bin_PROGRAMS += src/georeport
src_georeport_SOURCES = \
	src/main.c \
	src/cli/cli.h \
	src/cli/setup.c \
	src/cli/output.c \
	src/cli/commands.c \
	src/cli/lists.c \
	src/cli/bench.c src/cli/bench_sim3d.c src/cli/bench_field.c src/cli/bench_quick.c \
	src/cli/json.h \
	src/cli/json.c \
	src/cli/print_table.c \
	src/cli/diff_cmd.c \
	src/cli/print_json.c \
	src/cli/print_spectrum.c \
	src/cli/sim3d_cmd.c \
	src/cli/print_sim3d.c \
	src/cli/field_cmd.c src/cli/field_love.c src/cli/print_field.c \
	src/cli/field_shard_cmd.c src/cli/progress.c
# --solve (issue 13)
src_georeport_SOURCES += src/cli/solve_cmd.c
# batch.c (issue 3) and tui_cmd.c (issue 4) are listed by their issues'
# fragments through these two variables.
src_georeport_SOURCES += $(CLI_BATCH_SOURCES) $(CLI_TUI_SOURCES)
src_georeport_CFLAGS = $(AM_CFLAGS) $(CAIRO_CFLAGS) $(NCURSES_CFLAGS)
src_georeport_LDADD = libgrtui.a libgrreport.a libgrplot.a libgrcore.la libgeoreport.la \
	$(NCURSES_LIBS) $(CAIRO_LIBS) $(LIBCONFIG_LIBS) $(GSL_LIBS) $(FIELD_LIBS) -lm
# The installed program finds the installed library without ldconfig
# (libtool leaves out the run path for /usr/local/lib, which ld.so then
# finds only after ldconfig); in the build tree libtool's wrapper puts
# the build's library first.
src_georeport_LDFLAGS = $(AM_LDFLAGS) -Wl,-rpath,$(libdir)
