/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* What a field problem reads (field_inputs, issue 11's live panel): the
 * parameters it is said not to read leave every built-in formation's
 * problem bit for bit as it was, the rest are compared; and the problem
 * whose PSD is re-summed from the noise per kind at unit constants
 * (field_noise) equals a fresh field_problem_init to 1e-12 per bin for
 * every built-in formation and new values of a0, xT and xc. */
#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "field/field.h"
#include "config/registry.h"
#include "sim3d/sim3d.h"
#include "testutil.h"

#define RESUM_TOL 1e-12 /* a few ulp of the kinds' sum, per bin */

static const field_settings settings = {20,   86400.0,  30.0,        2.0,
                                        0.0,  SIM3D_GM, SIM3D_RADIUS, SIM3D_OMEGA};

static engine_formation formation(int i) {
  engine_formation f;
  char err[200];
  ck_assert_int_eq(engine_compile(formation_builtin(i), &f, err, sizeof err), 0);
  return f;
}

/* a and b bit for bit, but for psd within tol relative (0: exactly). */
static void same_problem(const field_problem *a, const field_problem *b, double tol) {
  ck_assert(a->semi_major == b->semi_major && a->inclination == b->inclination);
  ck_assert(a->mean_motion == b->mean_motion && a->nsamples == b->nsamples);
  ck_assert_int_eq(a->narcs, b->narcs);
  ck_assert_uint_eq(a->nunknowns, b->nunknowns);
  ck_assert_int_eq(a->nsats, b->nsats);
  ck_assert_mem_eq(a->lag, b->lag, sizeof a->lag);
  ck_assert_int_eq(a->nlinks, b->nlinks);
  ck_assert_mem_eq(a->links, b->links, (size_t)a->nlinks * sizeof *a->links);
  ck_assert_int_eq(a->nterms, b->nterms);
  ck_assert_mem_eq(a->terms, b->terms, (size_t)a->nterms * sizeof *a->terms);
  ck_assert_uint_eq(a->nbins, b->nbins);
  for (size_t k = 0; k <= a->nbins; k++) {
    if (tol == 0.0) ck_assert_mem_eq(&a->psd[k], &b->psd[k], sizeof a->psd[k]);
    else ck_assert_msg(fabs(a->psd[k] - b->psd[k]) <= tol * fabs(b->psd[k]),
                       "bin %zu: %.17g against %.17g", k, a->psd[k], b->psd[k]);
  }
}

static int index_of(const char *name) {
  for (size_t i = 0; i < registry_count(); i++)
    if (strcmp(registry_at(i)->name, name) == 0) return (int)i;
  ck_abort_msg("no parameter %s", name);
  return -1;
}

/* M, G, disc_radius, fmin, fmax: not read, and the problem does not
 * change with them; h, a0, squeezing_db and every other one read. */
START_TEST(unread_parameters_change_nothing) {
  const char *unread[] = {"M", "G", "disc_radius", "fmin", "fmax"};
  for (int i = 0; i < formation_builtin_count(); i++) {
    engine_formation f = formation(i);
    field_inputs in;
    ck_assert_int_eq(field_inputs_init(&in, &f), 0);
    georeport_params p;
    registry_defaults(&p);
    field_problem a, b;
    ck_assert_int_eq(field_problem_init(&a, &f, &p, &settings), 0);
    for (size_t u = 0; u < sizeof unread / sizeof *unread; u++) {
      const registry_param *r = registry_at((size_t)index_of(unread[u]));
      georeport_params q = p;
      char err[200];
      double v = registry_get(&p, r) != r->max ? r->max : r->min;
      ck_assert_int_eq(registry_set(&q, r, v, err, sizeof err), 0);
      ck_assert(!in.read[index_of(unread[u])]);
      ck_assert(field_inputs_equal(&in, &p, &q, 0));
      ck_assert_int_eq(field_problem_init(&b, &f, &q, &settings), 0);
      same_problem(&b, &a, 0.0);
      field_problem_free(&b);
    }
    int read = 0;
    for (int k = 0; k < in.n; k++) read += in.read[k];
    ck_assert_int_eq(read, in.n - 5);
    georeport_params q = p;
    q.h += 1.0;
    ck_assert(!field_inputs_equal(&in, &p, &q, 0) && !field_inputs_equal(&in, &p, &q, 1));
    q = p;
    q.a0 *= 2;
    ck_assert(!field_inputs_equal(&in, &p, &q, 0) && field_inputs_equal(&in, &p, &q, 1));
    q = p;
    q.squeezing_db += 1;
    ck_assert(!field_inputs_equal(&in, &p, &q, 1));
    field_problem_free(&a);
    engine_formation_free(&f);
  }
}
END_TEST

/* Every built-in formation, both laser models, a0 = 0 (no accelerometer
 * noise at all): the re-summed PSD within RESUM_TOL of a fresh one, the
 * rest of the problem the same. */
START_TEST(resummed_noise_equals_fresh) {
  for (int i = 0; i < formation_builtin_count(); i++) {
    engine_formation f = formation(i);
    field_inputs in;
    ck_assert_int_eq(field_inputs_init(&in, &f), 0);
    ck_assert(in.scaled[NOISE_AN] && in.scaled[NOISE_LPN]);
    for (int model = LPN_THERMAL; model <= LPN_REQUIREMENT; model++) {
      georeport_params p;
      registry_defaults(&p);
      p.lpn_model = model;
      field_noise nz;
      ck_assert_int_eq(field_noise_init(&nz, &in, &f, &p, &settings), 0);
      double a0[] = {p.a0, 3.7 * p.a0, 0.0}, x[] = {1.0, 0.3, 11.0};
      for (int c = 0; c < 3; c++) {
        georeport_params q = p;
        q.a0 = a0[c];
        q.xT *= x[c];
        q.xc *= x[2 - c];
        ck_assert(field_inputs_equal(&in, &nz.p, &q, 1));
        field_problem a, b;
        ck_assert_int_eq(field_problem_init_noise(&a, &f, &q, &settings, &in, &nz), 0);
        ck_assert_int_eq(field_problem_init(&b, &f, &q, &settings), 0);
        same_problem(&a, &b, RESUM_TOL);
        field_problem_free(&a);
        field_problem_free(&b);
      }
      field_noise_free(&nz);
    }
    engine_formation_free(&f);
  }
}
END_TEST

/* White noise ignores the noise per kind; another sampling's noise
 * (fewer samples, or as many at another step) is refused. */
START_TEST(resum_white_and_other_bins) {
  engine_formation f = formation(0);
  field_inputs in;
  ck_assert_int_eq(field_inputs_init(&in, &f), 0);
  georeport_params p;
  registry_defaults(&p);
  field_noise nz;
  ck_assert_int_eq(field_noise_init(&nz, &in, &f, &p, &settings), 0);
  field_settings w = settings, other = settings;
  w.white_asd = 1e-11;
  other.step = 60.0;
  field_settings finer = settings;
  finer.arc = 2 * 86400.0;
  finer.step = 60.0; /* the same number of samples, other frequencies */
  field_problem a, b;
  ck_assert_int_eq(field_problem_init_noise(&a, &f, &p, &w, &in, &nz), 0);
  ck_assert_int_eq(field_problem_init(&b, &f, &p, &w), 0);
  same_problem(&a, &b, 0.0);
  field_problem_free(&a);
  field_problem_free(&b);
  ck_assert_int_eq(field_problem_init_noise(&a, &f, &p, &other, &in, &nz), GSL_EBADLEN);
  ck_assert_ptr_null(a.psd);
  ck_assert_int_eq(field_problem_init_noise(&a, &f, &p, &finer, &in, &nz), GSL_EBADLEN);
  field_noise_free(&nz);
  engine_formation_free(&f);
}
END_TEST

int main(void) {
  gsl_set_error_handler_off();
  Suite *s = suite_create("field_inputs");
  TCase *tc = tcase_create("core");
  tcase_set_timeout(tc, 120);
  tcase_add_test(tc, unread_parameters_change_nothing);
  tcase_add_test(tc, resummed_noise_equals_fresh);
  tcase_add_test(tc, resum_white_and_other_bins);
  suite_add_tcase(s, tc);
  return testutil_run(s);
}
