# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The georeport developers
# libgeoreport, its Python module and the examples (issue 14).
TESTS += tests/test_python.sh tests/test_examples.sh tests/test_install.sh
EXTRA_DIST += tests/test_python.sh tests/test_examples.sh \
	tests/test_install.sh tests/public_names.awk tests/python_env.sh \
	tests/test_python.py
# configure's Python (the tests fall back to /usr/bin/python3) and make
# (test_install.sh installs into a temporary DESTDIR).
AM_TESTS_ENVIRONMENT += PYTHON='$(PYTHON)'; MAKE='$(MAKE)'; export PYTHON MAKE;
# test_reproducible.sh: the one path compiled into the program on purpose.
AM_TESTS_ENVIRONMENT += pkgdatadir='$(pkgdatadir)'; export pkgdatadir;
# The C API linked as users link it.
check_PROGRAMS += tests/test_api
TESTS += tests/test_api
tests_test_api_SOURCES = tests/test_api.c
tests_test_api_CFLAGS = $(AM_CFLAGS) $(CHECK_CFLAGS)
tests_test_api_LDADD = libgeoreport.la $(CHECK_LIBS)
