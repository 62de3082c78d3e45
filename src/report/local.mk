# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The georeport developers
# Report files, figure types and the batch driver (issue 3).
noinst_LIBRARIES += libgrreport.a
libgrreport_a_CFLAGS = $(AM_CFLAGS) $(CAIRO_CFLAGS)
libgrreport_a_SOURCES = \
	src/report/report.h \
	src/report/report_internal.h \
	src/report/report_render.h \
	src/report/report_load.c \
	src/report/report_panel.c \
	src/report/report_settings.c \
	src/report/report_axis.c \
	src/report/report_units.c \
	src/report/report_params.c \
	src/report/report_compute.c \
	src/report/report_failed.c \
	src/report/report_marks.c \
	src/report/report_sim3d_load.c \
	src/report/report_sim3d.c \
	src/report/report_spectrum.c \
	src/report/report_table.c \
	src/report/report_csv.c \
	src/report/report_draw.c \
	src/report/report_draw_xy.c \
	src/report/report_draw_spectrum.c \
	src/report/report_draw_map.c \
	src/report/report_draw_table.c \
	src/report/report_pages.c \
	src/report/report_render.c \
	src/report/report_find.c \
	src/report/report_batch.c \
	src/report/report_check.c \
	src/report/report_field_load.c \
	src/report/report_field.c \
	src/report/report_draw_field.c
CLI_BATCH_SOURCES = src/cli/batch.c
dist_reports_DATA += reports/paper.cfg reports/sim3d.cfg reports/mission.cfg
