/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The noise budget's shares (mdm_noise_budget: the quick rule's nodes and
 * tail stop, "three digits") against a brute-force rule
 * (32 Gauss-Legendre points on panels of at most 0.05 in ln f and an
 * eighth of an oscillation) over the registry's ranges, at a long
 * separation (3000 km: ~40 oscillations in the band): within 1e-3 of each
 * share, absolute.  Measured: 4e-6 (O2), 3.5e-6 (T3-DM), 1e-8 (TDI-alpha);
 * 4e-4 for O2 at L = 100 000 km (1300 oscillations).  Bands of more than
 * 500 oscillations (h = 1 km, L = 100 000 km) are left out: the windowed
 * regime's budget is not held to three digits (doc/model.md). */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <math.h>
#include <string.h>

#include "model/mdm.h"
#include "config/registry.h"
#include "testutil.h"
#include "testwalk.h"

static const char *const ids[] = {"O2", "T3-DM", "TDI-alpha"};
#define NIDS (sizeof ids / sizeof ids[0])
#define BRUTE_NODES 32

/* 0 when a noise is infinite there (the budget then gives its kind the
 * whole share, a convention, not an integral). */
static int brute_shares(const engine_bound *b, double share[NOISE_COUNT]) {
  double lo = log(b->p.fmin), hi = log(mdm_band_top(&b->p));
  double acc[NOISE_COUNT] = {0}, sum = 0.0, T = b->longest_delay;
  gsl_integration_glfixed_table *t = gsl_integration_glfixed_table_alloc(BRUTE_NODES);
  ck_assert_ptr_nonnull(t);
  for (double u = lo; u < hi;) {
    double du = T > 0.0 ? fmin(0.05, log1p(0.125 / (T * exp(u)))) : 0.05;
    double v = fmin(u + du, hi);
    for (size_t j = 0; j < BRUTE_NODES; j++) {
      double x, w;
      engine_point pt;
      gsl_integration_glfixed_point(u, v, j, &x, &w, t);
      double f = exp(x), total = engine_eval(b, f, &pt);
      if (isinf(total)) {
        gsl_integration_glfixed_table_free(t);
        return 0;
      }
      if (!(total > 0.0) || pt.signal == 0.0) continue;
      double s = pt.signal / b->p.M, base = w * f * s * s / total;
      for (int k = 0; k < NOISE_COUNT; k++) acc[k] += base * pt.psd[k] / total;
    }
    u = v;
  }
  gsl_integration_glfixed_table_free(t);
  for (int k = 0; k < NOISE_COUNT; k++) sum += acc[k];
  for (int k = 0; k < NOISE_COUNT; k++) share[k] = sum > 0.0 ? acc[k] / sum : 0.0;
  return sum > 0.0;
}

START_TEST(test_walk) {
  engine_formation f;
  char err[200];
  double worst = 0.0;
  int compared = 0;
  gsl_set_error_handler_off();
  ck_assert_int_eq(engine_compile(formation_builtin_find(ids[_i]), &f, err,
                                  sizeof err), 0);
  for (size_t i = 0; i < registry_count(); i++) {
    const registry_param *r = registry_at(i);
    for (int k = 0; k < testwalk_values_of(r); k++) {
      georeport_params p;
      engine_bound b;
      double got[NOISE_COUNT], want[NOISE_COUNT];
      if (testwalk_set(&p, r, k, 3e6) != 0) continue;
      if (engine_bind(&f, &p, &b) != GSL_SUCCESS) continue;
      double waves = (mdm_band_top(&p) - p.fmin) * b.longest_delay;
      int ok = waves <= 500.0 && mdm_noise_budget(&b, got) == GSL_SUCCESS &&
               brute_shares(&b, want);
      engine_bound_free(&b);
      if (!ok) continue;
      for (int q = 0; q < NOISE_COUNT; q++) {
        double d = fabs(got[q] - want[q]);
        if (d > worst) worst = d;
        ck_assert_msg(d <= 1e-3, "%s %s = %g: share %s %.6f, brute force %.6f",
                      ids[_i], r->name, testwalk_value_at(r, k),
                      engine_noise_name(q), got[q], want[q]);
      }
      compared++;
    }
  }
  engine_formation_free(&f);
  printf("%s: %d points, worst share difference %.2g\n", ids[_i], compared, worst);
  ck_assert_int_gt(compared, 60); /* the walk did walk */
}
END_TEST

int main(void) {
  Suite *s = suite_create("budget_walk");
  TCase *tc = tcase_create("walk");
  tcase_set_timeout(tc, 300);
  tcase_add_loop_test(tc, test_walk, 0, NIDS);
  suite_add_tcase(s, tc);
  return testutil_run(s);
}
