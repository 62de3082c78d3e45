# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The georeport developers
# Non-recursive build: each folder describes itself in a local.mk.
ACLOCAL_AMFLAGS = -I m4
AM_CPPFLAGS = -I$(top_srcdir)/include -I$(top_srcdir)/src -DPKGDATADIR='"$(pkgdatadir)"'
AM_CFLAGS = $(WARN_CFLAGS) $(SAN_CFLAGS) $(PTHREAD_CFLAGS) $(GSL_CFLAGS) $(LIBCONFIG_CFLAGS) \
	$(FIELD_CFLAGS)
AM_LDFLAGS = $(SAN_CFLAGS) $(PTHREAD_CFLAGS)

ARFLAGS = cr
noinst_LIBRARIES =
noinst_LTLIBRARIES =
lib_LTLIBRARIES =
bin_PROGRAMS =
check_PROGRAMS =
EXTRA_PROGRAMS =
TESTS =
EXTRA_DIST = COPYING
# The user documentation is installed under $(docdir) as well.
dist_doc_DATA = README.md CITATION.cff doc/model.md doc/field.md doc/sim3d.md
dist_pkgdata_DATA =
presetsdir = $(pkgdatadir)/presets
dist_presets_DATA =
formationsdir = $(pkgdatadir)/formations
dist_formations_DATA =
themesdir = $(pkgdatadir)/themes
dist_themes_DATA =
reportsdir = $(pkgdatadir)/reports
dist_reports_DATA =
CLEANFILES =
noinst_DATA =

include src/model/local.mk
include src/sphharm/local.mk
include src/sim3d/local.mk
include src/field/local.mk
include src/config/local.mk
include src/plot/local.mk
include src/report/local.mk
include src/tui/local.mk
include src/api/local.mk
include src/cli/local.mk
include python/local.mk
include examples/local.mk
include tests/local.mk
include fuzz/local.mk

# The README's test command: unit tests, the distribution check, one
# more run of the suite under AddressSanitizer + UBSan, and the loaders'
# fuzz targets (clang, libFuzzer; fuzz/README.md).
check-all: check distcheck check-sanitizers check-fuzz

check-sanitizers:
	rm -rf sanitize && mkdir sanitize
	cd sanitize && $(abs_top_srcdir)/configure --enable-sanitizers \
	  CFLAGS="-O1 -g" >configure.log && $(MAKE) $(AM_MAKEFLAGS) check

check-fuzz:
	rm -rf fuzz-build && mkdir fuzz-build
	cd fuzz-build && $(abs_top_srcdir)/configure --enable-fuzz CC=clang \
	  CFLAGS="-O1 -g" >configure.log && $(MAKE) $(AM_MAKEFLAGS) fuzz-run

# The C unit tests and a few CLI runs under valgrind's memcheck
# (tests/valgrind.sh, README "Tests"); slow, so not in check-all.
check-valgrind: $(check_PROGRAMS) src/georeport$(EXEEXT)
	srcdir='$(srcdir)' top_builddir='$(top_builddir)' \
	  $(SHELL) $(srcdir)/tests/valgrind.sh $(check_PROGRAMS)

bench: src/georeport$(EXEEXT)
	src/georeport$(EXEEXT) --bench

clean-local:
	rm -rf sanitize fuzz-build fuzz-out valgrind-out

EXTRA_DIST += tests/valgrind.sh tests/valgrind.supp

.PHONY: check-all check-sanitizers check-fuzz check-valgrind bench
