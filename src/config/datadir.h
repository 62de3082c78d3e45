/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Where georeport's shipped data (presets, formations, reports, themes,
 * data) is found, in this order: $GEOREPORT_DATADIR; the source tree of
 * the build tree the program runs from (named by DATADIR_BUILD_MARK
 * beside the executable, never compiled in); the installed
 * $(pkgdatadir); $srcdir (the test suite); and ".". */
#ifndef GEOREPORT_DATADIR_H
#define GEOREPORT_DATADIR_H
#include <stddef.h>

#define DATADIR_MAX 5
/* The build writes the source tree's path into this file in src/. */
#define DATADIR_BUILD_MARK "georeport-srcdir.txt"

/* The directories, in search order; unset ones are skipped.  Returns
 * how many were stored in dirs. */
int datadir_list(const char *dirs[DATADIR_MAX]);
/* First readable DIR/subdir/file; returns 1 with its path, else 0. */
int datadir_find(const char *subdir, const char *file, char *path,
                 size_t len);
/* "DIR1/subdir, DIR2/subdir, ..." for "not found" messages. */
void datadir_describe(const char *subdir, char *buf, size_t len);

#endif
