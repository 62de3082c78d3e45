# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The georeport developers
# Tests of the registry, units, mission files, presets and formation files.
CONFIG_TESTS = tests/test_registry tests/test_units tests/test_mission \
	tests/test_formation_file
check_PROGRAMS += $(CONFIG_TESTS)
TESTS += $(CONFIG_TESTS)

tests_test_registry_SOURCES = tests/test_registry.c
tests_test_registry_CFLAGS = $(TEST_CFLAGS)
tests_test_registry_LDADD = $(TEST_LDADD)

tests_test_units_SOURCES = tests/test_units.c tests/locale_util.h
tests_test_units_CFLAGS = $(TEST_CFLAGS)
tests_test_units_LDADD = $(TEST_LDADD)

tests_test_mission_SOURCES = tests/test_mission.c tests/locale_util.h
tests_test_mission_CFLAGS = $(TEST_CFLAGS)
tests_test_mission_LDADD = $(TEST_LDADD)

# Issue 13: saving over a mission file keeps its comments.
check_PROGRAMS += tests/test_mission_save
TESTS += tests/test_mission_save
tests_test_mission_save_SOURCES = tests/test_mission_save.c
tests_test_mission_save_CFLAGS = $(TEST_CFLAGS)
tests_test_mission_save_LDADD = $(TEST_LDADD)

tests_test_formation_file_SOURCES = tests/test_formation_file.c
tests_test_formation_file_CFLAGS = $(TEST_CFLAGS)
tests_test_formation_file_LDADD = $(TEST_LDADD)

EXTRA_DIST += \
	tests/data/missions/bad_choice.cfg \
	tests/data/missions/bad_formations.cfg \
	tests/data/missions/bad_version.cfg \
	tests/data/missions/bool_number.cfg \
	tests/data/missions/nul_byte.cfg \
	tests/data/missions/include.cfg \
	tests/data/missions/unterminated_comment.cfg \
	tests/data/missions/unterminated_string.cfg \
	tests/data/missions/version_overflow.cfg \
	tests/data/missions/choice_type.cfg \
	tests/data/missions/empty_band.cfg \
	tests/data/missions/empty_band_auto.cfg \
	tests/data/missions/int_overflow.cfg \
	tests/data/missions/negative_length.cfg \
	tests/data/missions/not_finite.cfg \
	tests/data/missions/out_of_range.cfg \
	tests/data/missions/syntax_error.cfg \
	tests/data/missions/unknown_name.cfg \
	tests/data/missions/unknown_top.cfg \
	tests/data/missions/wrong_type.cfg \
	tests/data/formations/bad_div_zero.cfg \
	tests/data/formations/bad_huge_number.cfg \
	tests/data/formations/bad_key.cfg \
	tests/data/formations/bad_kind.cfg \
	tests/data/formations/bad_link.cfg \
	tests/data/formations/bad_nan.cfg \
	tests/data/formations/bad_overflow.cfg \
	tests/data/formations/bad_symbol.cfg \
	tests/data/formations/bad_term.cfg \
	tests/data/formations/missing_id.cfg \
	tests/data/formations/symbol_inf.cfg
# Issue 9: bad inputs of the loaders, end to end through the CLI.
TESTS += tests/test_loaders.sh
EXTRA_DIST += tests/test_loaders.sh
