# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The georeport developers
# Spherical harmonics of the potential and their gradients (issue 10),
# shared by --field and --sim3d.
libgrcore_la_SOURCES += src/sphharm/sphharm.h src/sphharm/sphharm.c \
	src/sphharm/sphharm_sum.c
