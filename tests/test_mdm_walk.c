/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Issue 13: mdm_integral cuts the band where the signal's exponential
 * tail adds nothing (mdm.c, in_tail).  Over the registry's ranges (every
 * real parameter at its minimum, maximum and log-middle, every choice),
 * for long and short formations, it agrees with the adaptive rule on the
 * whole band to 1e-8 relative (ANALYSIS_TOL, the MDM's own accuracy). */
#include <gsl/gsl_errno.h>
#include <math.h>

#include "model/analysis.h"
#include "model/mdm.h"
#include "config/registry.h"
#include "testutil.h"
#include "testwalk.h"

static const char *const ids[] = {"O2", "T3", "T3-DM", "T6-DM", "TDI-alpha"};
#define NIDS (sizeof ids / sizeof ids[0])
/* 3000 km: ~40 signal nulls below the K0 cutoff at the defaults, so the
 * cut applies; the walk's L values move it. */
#define WALK_L 3.0e6

/* 0 when the point cannot be bound or integrated (a constraint), which
 * both rules then share; else 1 with the two integrals compared. */
static int compare_at(const engine_formation *f, const georeport_params *p,
                      double *worst) {
  engine_bound b;
  double cut, full;
  if (engine_bind(f, p, &b) != GSL_SUCCESS) return 0;
  int s1 = mdm_integral(&b, ANALYSIS_TOL, &cut);
  int s2 = mdm_integral_full_band(&b, ANALYSIS_TOL, &full);
  engine_bound_free(&b);
  ck_assert_int_eq(s1, s2);
  if (s1 != GSL_SUCCESS) return 0;
  ck_assert_msg(testutil_rel_ok(cut, full, 1e-8),
                "%s: cut %.15g, full band %.15g (rel %.3g)", f->def.id, cut,
                full, fabs(cut / full - 1.0));
  double rel = full != 0.0 ? fabs(cut / full - 1.0) : fabs(cut);
  if (rel > *worst) *worst = rel;
  return 1;
}

START_TEST(test_walk) {
  const char *id = ids[_i];
  engine_formation f;
  char err[200];
  double worst = 0.0;
  int compared = 0;
  gsl_set_error_handler_off();
  ck_assert_int_eq(engine_compile(formation_builtin_find(id), &f, err, sizeof err), 0);
  for (size_t i = 0; i < registry_count(); i++) {
    const registry_param *r = registry_at(i);
    for (int k = 0; k < testwalk_values_of(r); k++) {
      georeport_params p;
      if (testwalk_set(&p, r, k, WALK_L) != 0) continue;
      compared += compare_at(&f, &p, &worst);
    }
  }
  engine_formation_free(&f);
  printf("%s: %d points, worst relative difference %.2g\n", id, compared, worst);
  ck_assert_int_gt(compared, 60); /* the walk did walk */
}
END_TEST

int main(void) {
  Suite *s = suite_create("mdm_walk");
  TCase *tc = tcase_create("walk");
  tcase_set_timeout(tc, 300);
  tcase_add_loop_test(tc, test_walk, 0, NIDS);
  suite_add_tcase(s, tc);
  return testutil_run(s);
}
