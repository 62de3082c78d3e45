/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The shipped load Love numbers (data/love_numbers.txt, found on the
 * data search path): "degree k'_l" per line, '#' comments. */
#ifndef GEOREPORT_LOVE_FILE_H
#define GEOREPORT_LOVE_FILE_H
#include <stddef.h>

/* k'_l, l = 0..degree, interpolated by field_love_interpolate.  Returns
 * 0; GSL_EFAILED when the file is not found or cannot be opened;
 * GSL_EINVAL for a malformed one ("FILE:LINE: ..." in err). */
int love_file_load(int degree, double *love, char *err, size_t errlen);

#endif
