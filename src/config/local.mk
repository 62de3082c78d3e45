# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The georeport developers
# Parameter registry, units, mission files, presets and formation files.
libgrcore_la_SOURCES += \
	src/config/config_internal.h \
	src/config/registry.h src/config/mission.h \
	src/config/datadir.h \
	src/config/cfgdoc.h \
	src/config/cnum.c \
	src/config/suggest.c \
	src/config/registry.c \
	src/config/registry_check.c \
	src/config/units.c \
	src/config/cfgdoc.c \
	src/config/cfgscan.c \
	src/config/mission.c \
	src/config/mission_save.c \
	src/config/mission_save.h src/config/mission_save_update.c \
	src/config/datadir.c \
	src/config/atomic_file.c \
	src/config/atomic_file.h \
	src/config/preset.c \
	src/config/formation_file.c

dist_presets_DATA += \
	presets/grace-fo.cfg \
	presets/grace-next.cfg \
	presets/lisa-grade.cfg \
	presets/quantum-limited.cfg \
	presets/low-orbit.cfg

dist_formations_DATA += formations/example-t3.cfg formations/README.md

# Gravity-field coefficient files of the 3D simulation (issue 5).
libgrcore_la_SOURCES += src/config/gravity_file.h src/config/gravity_file.c
libgrcore_la_SOURCES += src/config/sim3d_settings.h src/config/sim3d_settings.c
libgrcore_la_SOURCES += src/config/field_settings.h src/config/field_settings.c
# The load Love numbers (--field and libgeoreport's georeport_field).
libgrcore_la_SOURCES += src/config/love_file.h src/config/love_file.c

# The build tree's pointer to its sources (src/config/datadir.c): the
# program run from the build tree finds the reports, themes and presets
# without the path being compiled in.  Never installed.
noinst_DATA += src/georeport-srcdir.txt
src/georeport-srcdir.txt: Makefile
	$(MKDIR_P) src
	echo '$(abs_top_srcdir)' >$@.tmp && mv $@.tmp $@
CLEANFILES += src/georeport-srcdir.txt
