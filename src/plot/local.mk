# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The georeport developers
# The cairo plotting layer and the schematics (issue 3).
noinst_LIBRARIES += libgrplot.a
libgrplot_a_CFLAGS = $(AM_CFLAGS) $(CAIRO_CFLAGS)
libgrplot_a_SOURCES = \
	src/plot/theme.h \
	src/plot/plot.h \
	src/plot/schematic.h \
	src/plot/plot_internal.h \
	src/plot/theme.c \
	src/plot/colormap.c \
	src/config/theme_file.c \
	src/plot/plot_cfmt.c \
	src/plot/plot_format.c \
	src/plot/plot_ticks.c \
	src/plot/plot_text.c \
	src/plot/plot_axes.c \
	src/plot/plot_legend.c \
	src/plot/plot_record.c \
	src/plot/plot_data.c \
	src/plot/plot_errorbar.c \
	src/plot/plot_heatmap.c \
	src/plot/plot_contour.c \
	src/plot/plot_output.c \
	src/plot/schematic_internal.h \
	src/plot/schematic.c \
	src/plot/schematic_parts.c \
	src/plot/schematic_formation.c \
	src/plot/schematic_layout.c \
	src/plot/schematic_scheme.c \
	src/plot/schematic_paths.c \
	src/plot/schematic_optics.c

dist_themes_DATA += \
	themes/paper.theme \
	themes/dark.theme \
	themes/print.theme \
	themes/colorblind.theme
EXTRA_DIST += themes/README.md
