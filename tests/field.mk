# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The georeport developers
# Gravity-field error analysis (issue 10): spherical harmonics, the
# closed loop, Monte Carlo and white-noise equivalence, the command line.
check_PROGRAMS += tests/test_sphharm
TESTS += tests/test_sphharm
tests_test_sphharm_SOURCES = tests/test_sphharm.c
tests_test_sphharm_CFLAGS = $(TEST_CFLAGS)
tests_test_sphharm_LDADD = $(TEST_LDADD)
check_PROGRAMS += tests/test_field
TESTS += tests/test_field
tests_test_field_SOURCES = tests/test_field.c
tests_test_field_CFLAGS = $(TEST_CFLAGS)
tests_test_field_LDADD = $(TEST_LDADD)
TESTS += tests/test_field_cli.sh
EXTRA_DIST += tests/test_field_cli.sh
# --shard/--merge: refusals and equality (test_field_shard.sh), and
# doc/field.md's GNU parallel lines and Slurm job array run as written
# (both skip, 77, without GNU parallel or where Slurm cannot start).
TESTS += tests/test_field_shard.sh tests/test_field_parallel.sh \
	tests/test_field_slurm.sh tests/test_field_progress.sh
EXTRA_DIST += tests/test_field_shard.sh tests/test_field_parallel.sh \
	tests/test_field_slurm.sh tests/test_field_progress.sh tests/field_same_rms.py
# The quick-look method (issue 11): agreement with the numerical method,
# scaling laws; --method on the command line.
check_PROGRAMS += tests/test_field_quick
TESTS += tests/test_field_quick
tests_test_field_quick_SOURCES = tests/test_field_quick.c
tests_test_field_quick_CFLAGS = $(TEST_CFLAGS)
tests_test_field_quick_LDADD = $(TEST_LDADD)
TESTS += tests/test_field_quick_cli.sh
EXTRA_DIST += tests/test_field_quick_cli.sh

# --merge refuses a file by its header before reading it whole; the
# shards of tests/data/shards are also fuzz_shard's seeds.
TESTS += tests/test_field_shard_header.sh
EXTRA_DIST += tests/test_field_shard_header.sh tests/data/shards
# The quick-look method's results before its speed work (test_field_quick).
EXTRA_DIST += tests/data/field_quick
# What a field problem reads, and its PSD re-summed per noise kind
# (the interactive view's memory, issue 11).
check_PROGRAMS += tests/test_field_inputs
TESTS += tests/test_field_inputs
tests_test_field_inputs_SOURCES = tests/test_field_inputs.c
tests_test_field_inputs_CFLAGS = $(TEST_CFLAGS)
tests_test_field_inputs_LDADD = $(TEST_LDADD)
