/* Where georeport's shipped data (presets, formations, reports, themes)
 * is found: $GEOREPORT_DATADIR, the installed $(pkgdatadir), $srcdir (the
 * test suite), the source tree the program was built from, and ".". */
#ifndef GEOREPORT_DATADIR_H
#define GEOREPORT_DATADIR_H
#include <stddef.h>

#define DATADIR_MAX 5

/* The directories, in search order; unset ones are skipped.  Returns
 * how many were stored in dirs. */
int datadir_list(const char *dirs[DATADIR_MAX]);
/* First readable DIR/subdir/file; returns 1 with its path, else 0. */
int datadir_find(const char *subdir, const char *file, char *path,
                 size_t len);
/* "DIR1/subdir, DIR2/subdir, ..." for "not found" messages. */
void datadir_describe(const char *subdir, char *buf, size_t len);

#endif
