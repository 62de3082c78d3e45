# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The georeport developers
# Gravity-field error analysis (issue 10): orbits and links, one arc's
# normal equations in the Fourier domain, the solve, the spectra.
libgrcore_la_SOURCES += include/georeport/field.h \
	src/field/field_problem.c src/field/field_arc.c src/field/field_cmplx.h \
	src/field/field_solve.c src/field/field_summary.c src/field/field_run.c \
	src/field/field_shard.c \
	src/field/field_lumped.h src/field/field_lumped.c src/field/field_quick.c \
	src/field/field_quick.h src/field/field_spd.h
# The load Love numbers the EWH spectra use (read by src/cli/field_love.c).
fielddatadir = $(pkgdatadir)/data
dist_fielddata_DATA = data/love_numbers.txt
