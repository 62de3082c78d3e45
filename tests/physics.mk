# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The georeport developers
# Independent physics tests: the model against the paper's closed forms
# (tests/paper_closed_forms.c holds the reference formulas).
PHYSICS_REF = tests/paper_closed_forms.c tests/paper_closed_forms.h

check_PROGRAMS += tests/test_spectra tests/test_optics tests/test_engine \
	tests/test_mdm tests/test_paper_numbers
TESTS += tests/test_spectra tests/test_optics tests/test_engine \
	tests/test_mdm tests/test_paper_numbers

tests_test_spectra_SOURCES = tests/test_spectra.c $(PHYSICS_REF)
tests_test_spectra_CFLAGS = $(TEST_CFLAGS)
tests_test_spectra_LDADD = $(TEST_LDADD)

tests_test_optics_SOURCES = tests/test_optics.c $(PHYSICS_REF)
tests_test_optics_CFLAGS = $(TEST_CFLAGS)
tests_test_optics_LDADD = $(TEST_LDADD)

tests_test_engine_SOURCES = tests/test_engine.c $(PHYSICS_REF)
tests_test_engine_CFLAGS = $(TEST_CFLAGS)
tests_test_engine_LDADD = $(TEST_LDADD)

tests_test_mdm_SOURCES = tests/test_mdm.c $(PHYSICS_REF)
tests_test_mdm_CFLAGS = $(TEST_CFLAGS)
tests_test_mdm_LDADD = $(TEST_LDADD)

tests_test_paper_numbers_SOURCES = tests/test_paper_numbers.c $(PHYSICS_REF)
tests_test_paper_numbers_CFLAGS = $(TEST_CFLAGS)
tests_test_paper_numbers_LDADD = $(TEST_LDADD)

# Sweeps (sweep.h): parallel runs and the paper's trends along them.
check_PROGRAMS += tests/test_sweep
TESTS += tests/test_sweep
tests_test_sweep_SOURCES = tests/test_sweep.c
tests_test_sweep_CFLAGS = $(TEST_CFLAGS)
tests_test_sweep_LDADD = $(TEST_LDADD)

# Issue 9: the bounded-cost integral, the band cap, the aperture series,
# the reasons of missing figures.
check_PROGRAMS += tests/test_missing
TESTS += tests/test_missing
tests_test_missing_SOURCES = tests/test_missing.c
tests_test_missing_CFLAGS = $(TEST_CFLAGS)
tests_test_missing_LDADD = $(TEST_LDADD)

# Issue 13: the loops' thread count (affinity mask, GEOREPORT_JOBS, --jobs).
check_PROGRAMS += tests/test_jobs
TESTS += tests/test_jobs tests/test_jobs.sh
EXTRA_DIST += tests/test_jobs.sh
tests_test_jobs_SOURCES = tests/test_jobs.c
tests_test_jobs_CFLAGS = $(TEST_CFLAGS)
tests_test_jobs_LDADD = $(TEST_LDADD)

# Issue 13: the MDM's tail cut against the whole band over the registry.
check_PROGRAMS += tests/test_mdm_walk
TESTS += tests/test_mdm_walk
tests_test_mdm_walk_SOURCES = tests/test_mdm_walk.c
tests_test_mdm_walk_CFLAGS = $(TEST_CFLAGS)
tests_test_mdm_walk_LDADD = $(TEST_LDADD)
# Issue 13: solving for a parameter.
check_PROGRAMS += tests/test_solve_model
TESTS += tests/test_solve_model
tests_test_solve_model_SOURCES = tests/test_solve_model.c
tests_test_solve_model_CFLAGS = $(TEST_CFLAGS)
tests_test_solve_model_LDADD = $(TEST_LDADD)
# Issue 13 (speed): the result set's short cuts keep its numbers.
check_PROGRAMS += tests/test_fast_paths
TESTS += tests/test_fast_paths
tests_test_fast_paths_SOURCES = tests/test_fast_paths.c
tests_test_fast_paths_CFLAGS = $(TEST_CFLAGS)
tests_test_fast_paths_LDADD = $(TEST_LDADD)

check_PROGRAMS += tests/test_mdm_adapt
TESTS += tests/test_mdm_adapt
tests_test_mdm_adapt_SOURCES = tests/test_mdm_adapt.c
tests_test_mdm_adapt_CFLAGS = $(TEST_CFLAGS)
tests_test_mdm_adapt_LDADD = $(TEST_LDADD)

check_PROGRAMS += tests/test_optimum_walk
TESTS += tests/test_optimum_walk
tests_test_optimum_walk_SOURCES = tests/test_optimum_walk.c
tests_test_optimum_walk_CFLAGS = $(TEST_CFLAGS)
tests_test_optimum_walk_LDADD = $(TEST_LDADD)

check_PROGRAMS += tests/test_budget_walk
TESTS += tests/test_budget_walk
tests_test_budget_walk_SOURCES = tests/test_budget_walk.c
tests_test_budget_walk_CFLAGS = $(TEST_CFLAGS)
tests_test_budget_walk_LDADD = $(TEST_LDADD)

# Issue 13: the transfers a search remembers.
check_PROGRAMS += tests/test_mdm_rows
TESTS += tests/test_mdm_rows
tests_test_mdm_rows_SOURCES = tests/test_mdm_rows.c
tests_test_mdm_rows_CFLAGS = $(TEST_CFLAGS)
tests_test_mdm_rows_LDADD = $(TEST_LDADD)

# Issue 13: a bound at another separation by rescaling.
check_PROGRAMS += tests/test_engine_scale
TESTS += tests/test_engine_scale
tests_test_engine_scale_SOURCES = tests/test_engine_scale.c
tests_test_engine_scale_CFLAGS = $(TEST_CFLAGS)
tests_test_engine_scale_LDADD = $(TEST_LDADD)
