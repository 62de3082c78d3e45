# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The georeport developers
# The model: a libtool convenience library (PIC objects), the body of the
# installed libgeoreport (src/api/local.mk) and of the tests.
noinst_LTLIBRARIES += libgrcore.la
libgrcore_la_SOURCES = \
	src/model/expr.c \
	src/model/spectra.c \
	src/model/optics.c \
	src/model/formation_builtin.c \
	src/model/engine_internal.h \
	src/model/engine_symbols.c \
	src/model/engine_compile.c \
	src/model/engine_bind.c \
	src/model/engine_satellites.c \
	src/model/engine_eval.c \
	src/model/engine_transfer.c \
	src/model/engine_scale.c \
	src/model/mdm.c \
	src/model/mdm_adapt.c src/model/mdm_adapt.h \
	src/model/mdm_rows.c src/model/mdm_rows.h \
	src/model/mdm_ewh.c \
	src/model/analysis.c \
	src/model/results.c \
	src/model/sweep.c \
	src/model/parallel.c \
	src/model/optimum_cache.c \
	src/model/optimum_cache.h \
	src/model/parallel.h \
	src/model/jobs.h \
	src/model/cpu_clock.h
libgrcore_la_SOURCES += \
	src/model/params.h src/model/constants.h \
	src/model/spectra.h src/model/optics.h \
	src/model/expr.h src/model/formation.h \
	src/model/engine.h src/model/mdm.h \
	src/model/analysis.h src/model/results.h \
	src/model/sweep.h
# The output combination flattened onto raw links (--field, issue 10).
libgrcore_la_SOURCES += src/model/engine_links.h src/model/engine_links.c
# Solving for a parameter (issue 13).
libgrcore_la_SOURCES += src/model/solve.h src/model/solve.c \
	src/model/solve_field.h src/model/solve_field.c
