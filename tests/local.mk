# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The georeport developers
# Test programs: each fragment adds to check_PROGRAMS and TESTS.
TEST_CFLAGS = $(AM_CFLAGS) $(CHECK_CFLAGS)
TEST_LDADD = libgrcore.la $(CHECK_LIBS) $(LIBCONFIG_LIBS) $(GSL_LIBS) $(FIELD_LIBS) -lm
AM_TESTS_ENVIRONMENT = srcdir='$(srcdir)'; top_builddir='$(top_builddir)'; sanitized='$(SAN_CFLAGS)'; export srcdir top_builddir sanitized;
EXTRA_DIST += tests/testutil.h tests/testwalk.h
include tests/physics.mk
include tests/config.mk
include tests/cli.mk
include tests/plot.mk
include tests/report.mk
include tests/tui.mk
include tests/sim3d.mk
include tests/field.mk

# Without the check library the unit tests cannot be built: say so,
# rather than a compiler error about check.h (configure warned).
if !HAVE_CHECK
$(check_PROGRAMS): require-check-library
require-check-library:
	@echo "make check: the unit tests need the check library (Debian package: check); re-run configure after installing it" >&2
	@exit 1
endif
include tests/api.mk
