# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The georeport developers
# The 3D simulation (issue 5): its own folder under the rules of
# src/model (pure, no I/O, no globals).  It stays in libgrcore.la, as
# src/field does: src/config reads coefficient files into sim3d_field and
# sim3d evaluates the field with src/sphharm, so a library of its own
# would be a cycle of static libraries.
libgrcore_la_SOURCES += src/sim3d/sim3d.h src/sim3d/sim3d_internal.h \
	src/sim3d/sim3d_field.c \
	src/sim3d/sim3d_gravity.c src/sim3d/sim3d_orbit.c \
	src/sim3d/sim3d_encke.c src/sim3d/sim3d_measure.c \
	src/sim3d/sim3d_estimate.c src/sim3d/sim3d_noise.c \
	src/sim3d/sim3d_colored.c src/sim3d/sim3d_sampling.c \
	src/sim3d/sim3d_variational.c src/sim3d/sim3d_lsq.c \
	src/sim3d/sim3d_gls.c \
	src/sim3d/sim3d_sweep.c
