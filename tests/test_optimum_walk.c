/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Issue 13: the optimal separation (analysis_optimal_separation: a scan and
 * Brent on the quick rule, the MDM there to 1e-8) against a reference that
 * uses the precise rule throughout (a 21-point scan of +-0.5 in ln L about
 * the answer, then Brent to 1e-7), over the registry's ranges of the
 * parameters the MDM reads, for short and long formations.
 * - The MDM reported at the optimum is within 1e-5 of the reference's
 *   minimum (was 1.25e-2 for T3-DM at ng_fn = 3e-3 Hz: the quick rule's
 *   old ladder put one wide interval across the signal's peak).
 * - Where the minimum is not flat (ln MDM rises by 1e-6 within 0.05 in
 *   ln L), ln L is within 1e-3 of the reference's (was 4e-2 for O2 at
 *   the largest laser noise).
 * - An optimum on an edge of the range is one: the MDM falls towards it. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_min.h>
#include <math.h>

#include "model/analysis.h"
#include "model/constants.h"
#include "config/registry.h"
#include "testutil.h"
#include "testwalk.h"

static const char *const ids[] = {"O2", "T3", "T3-DM", "T6-DM", "TDI-alpha"};
#define NIDS (sizeof ids / sizeof ids[0])
static const char *const walked[] = {"h", "a0", "P0", "aperture", "xT",
                                     "fk", "ng_an", "ng_fn", "mass_ratio",
                                     "lpn_model", "an_model", "fmax"};
#define NWALKED (sizeof walked / sizeof walked[0])
#define REF_TOL 1e-10

typedef struct {
  const engine_formation *f;
  georeport_params p;
} ref_ctx;

static double precise_log_mdm(double u, void *vctx) {
  ref_ctx *c = vctx;
  double m = GR_NAN;
  c->p.L12 = c->p.L23 = exp(u);
  ck_assert_int_eq(analysis_mdm(c->f, &c->p, REF_TOL, &m), GSL_SUCCESS);
  return log(m);
}

/* The reference minimum of ln MDM near u0: its place and value. */
static void reference(ref_ctx *c, double u0, double *umin, double *vmin) {
  double u[21], v[21];
  int best = 0;
  for (int i = 0; i < 21; i++) {
    u[i] = u0 - 0.5 + 0.05 * i;
    v[i] = precise_log_mdm(u[i], c);
    if (v[i] < v[best]) best = i;
  }
  *umin = u[best];
  *vmin = v[best];
  if (best == 0 || best == 20) return; /* the caller's answer is off */
  gsl_function fn = {precise_log_mdm, c};
  gsl_min_fminimizer *m = gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent);
  ck_assert_ptr_nonnull(m);
  if (gsl_min_fminimizer_set_with_values(m, &fn, u[best], v[best], u[best - 1],
                                         v[best - 1], u[best + 1],
                                         v[best + 1]) == GSL_SUCCESS)
    for (int it = 0; it < 100; it++) {
      gsl_min_fminimizer_iterate(m);
      if (gsl_min_test_interval(gsl_min_fminimizer_x_lower(m),
                                gsl_min_fminimizer_x_upper(m), 1e-7,
                                0.0) == GSL_SUCCESS)
        break;
    }
  *umin = gsl_min_fminimizer_x_minimum(m);
  *vmin = gsl_min_fminimizer_f_minimum(m);
  gsl_min_fminimizer_free(m);
}

static void check_one(const engine_formation *f, const georeport_params *p,
                      const char *what, double *worst_excess) {
  analysis_optimum o;
  ck_assert_int_eq(analysis_optimal_separation(f, p, ANALYSIS_L_MIN,
                                               ANALYSIS_L_MAX, &o),
                   GSL_SUCCESS);
  if (!isfinite(o.mdm)) return; /* undetectable everywhere */
  ref_ctx c = {f, *p};
  double u = log(o.L);
  if (o.at_bound) { /* falling towards the edge, precisely */
    double inward = u - o.at_bound * 0.05;
    ck_assert_msg(precise_log_mdm(u, &c) <= precise_log_mdm(inward, &c),
                  "%s %s: MDM rises towards the edge it reports", f->def.id,
                  what);
    return;
  }
  double umin, vmin, here = log(o.mdm);
  reference(&c, u, &umin, &vmin);
  double excess = here - vmin;
  if (excess > *worst_excess) *worst_excess = excess;
  ck_assert_msg(excess <= 1e-5, "%s %s: MDM at L = %.6g m is %.3g above the"
                " minimum (at %.6g m)", f->def.id, what, o.L, excess,
                exp(umin));
  int flat = precise_log_mdm(umin + 0.05, &c) - vmin < 1e-6 &&
             precise_log_mdm(umin - 0.05, &c) - vmin < 1e-6;
  ck_assert_msg(flat || fabs(u - umin) <= 1e-3,
                "%s %s: ln L %.6g, the minimum's %.6g", f->def.id, what, u,
                umin);
}

START_TEST(test_walk) {
  engine_formation f;
  char err[200], what[64];
  double worst = 0.0;
  gsl_set_error_handler_off();
  ck_assert_int_eq(engine_compile(formation_builtin_find(ids[_i]), &f, err,
                                  sizeof err), 0);
  for (size_t w = 0; w < NWALKED; w++) {
    const registry_param *r = registry_find(walked[w]);
    ck_assert_ptr_nonnull(r);
    for (int k = 0; k < testwalk_values_of(r); k++) {
      georeport_params p;
      if (testwalk_set(&p, r, k, 0.0) != 0) continue;
      snprintf(what, sizeof what, "%s = %g", r->name,
               testwalk_value_at(r, k));
      check_one(&f, &p, what, &worst);
    }
  }
  engine_formation_free(&f);
  printf("%s: worst excess of ln MDM over the minimum %.2g\n", ids[_i], worst);
}
END_TEST

int main(void) {
  Suite *s = suite_create("optimum_walk");
  TCase *tc = tcase_create("walk");
  tcase_set_timeout(tc, 300);
  tcase_add_loop_test(tc, test_walk, 0, NIDS);
  suite_add_tcase(s, tc);
  return testutil_run(s);
}
