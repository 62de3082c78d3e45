# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The georeport developers
# libgeoreport, installed shared and static: the public C API
# (include/georeport/georeport.h, the one installed header) over the
# model's convenience library.  -version-info CURRENT:REVISION:AGE
# (libtool manual, "Updating version info"): an added function bumps
# current and age, a changed or removed one current only, and resets age.
# georeport.h is the one installed header and the georeport_* functions
# it declares are all the shared object exports: the model inside
# (libgrcore.la) binds locally, so it is no ABI and costs no dynamic
# symbol lookups.  The program and the tests link libgrcore.la
# themselves (src/cli/local.mk, README "The library").
lib_LTLIBRARIES += libgeoreport.la
libgeoreport_la_SOURCES = \
	src/api/api_internal.h \
	src/api/api_mission.c \
	src/api/api_lists.c \
	src/api/api_evaluate.c \
	src/api/api_spectrum.c \
	src/api/api_field.c
libgeoreport_la_LIBADD = libgrcore.la $(LIBCONFIG_LIBS) $(GSL_LIBS) \
	$(FIELD_LIBS) -lm
libgeoreport_la_LDFLAGS = $(AM_LDFLAGS) -version-info 0:0:0 -no-undefined \
	-export-symbols-regex '^georeport_'
georeportincludedir = $(includedir)/georeport
georeportinclude_HEADERS = include/georeport/georeport.h
pkgconfigdir = $(libdir)/pkgconfig
pkgconfig_DATA = georeport.pc
EXTRA_DIST += georeport.pc.in
