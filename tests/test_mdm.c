/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Minimum detectable mass (minmass), SNR and the weighted-noise integrals
 * (mdm.h) against closed forms and an independent reference model:
 *  - pure quantum noise, small separation: with sin x ~ x and
 *    int_0^inf K0(x)^2 dx = pi^2/4, int_0^inf x^2 K0(x)^2 dx = pi^2/32,
 *      O2:  I = pi G^2 L^2 / (h v0^5 delta^2)
 *           M_min = 3 delta sqrt(h v0^5) / (2 sqrt(pi) G L)
 *      T3 (tdi_noise = derivation; the light-time sine cancels):
 *           I = pi G^2 L^4 / (16 h^3 v0^5 delta^2);
 *  - the reference model of paper_closed_forms.c (own spectra, own GSL
 *    integration in log f with the nulls as break points) for O2, S2, T3,
 *    T3-L1, T3-L3 and T6-DM, equal and unequal arms, both conventions;
 *  - invariance under M, scaling with a0, arm-swap and mirror symmetry,
 *    the band limits fmin and fmax, the noise budget. */
#include <math.h>

#include "model/engine.h"
#include "model/mdm.h"
#include "paper_closed_forms.h"
#include "testutil.h"

#define REL 1e-9 /* accuracy asked of the engine's integrals */

typedef struct {
  engine_formation ef;
  engine_bound b;
} bound_t;

static void open_formation(bound_t *t, const char *id,
                           const georeport_params *p) {
  const formation_def *def = formation_builtin_find(id);
  ck_assert_msg(def != NULL, "built-in formation %s missing", id);
  char err[256] = "";
  int rc = engine_compile(def, &t->ef, err, sizeof err);
  ck_assert_msg(rc == 0, "engine_compile(%s) = %d: %s", id, rc, err);
  rc = engine_bind(&t->ef, p, &t->b);
  ck_assert_msg(rc == 0, "engine_bind(%s) = %d", id, rc);
}

static void close_formation(bound_t *t) {
  engine_bound_free(&t->b);
  engine_formation_free(&t->ef);
}

static double engine_mdm(const char *id, const georeport_params *p) {
  bound_t t;
  open_formation(&t, id, p);
  double m = NAN;
  int rc = mdm_minimum_mass(&t.b, REL, &m);
  ck_assert_msg(rc == 0, "mdm_minimum_mass(%s) = %d", id, rc);
  close_formation(&t);
  return m;
}

static double engine_integral(const char *id, const georeport_params *p) {
  bound_t t;
  open_formation(&t, id, p);
  double v = NAN;
  int rc = mdm_integral(&t.b, REL, &v);
  ck_assert_msg(rc == 0, "mdm_integral(%s) = %d", id, rc);
  close_formation(&t);
  return v;
}

/* Quantum noise only: a0 = 0, no laser noise, L = 100 m. */
static void qn_only(georeport_params *p, double L) {
  pcf_params(p);
  p->a0 = 0.0;
  p->lpn_model = LPN_NONE;
  p->L12 = p->L23 = L;
}

/* O2, pure QN, L = 100 m: I and M_min from the K0^2 closed form, to
 * 1e-6 (the cut at fmin = 1e-12 Hz and the sin x ~ x error are < 1e-7);
 * SNR = 3 M / M_min = sqrt(4 I) M (1e-9). */
START_TEST(test_qn_closed_form_O2) {
  georeport_params p;
  qn_only(&p, 100.0);
  double dq = pcf_delta_qn(p.L12, 0, &p), L = p.L12;
  double I = M_PI * p.G * p.G * L * L / (p.h * pow(p.v0, 5) * dq * dq);
  double M = 3.0 * dq * sqrt(p.h * pow(p.v0, 5)) / (2 * sqrt(M_PI) * p.G * L);
  ck_assert_rel(engine_integral("O2", &p), I, 1e-6);
  bound_t t;
  open_formation(&t, "O2", &p);
  double mm = NAN, snr = NAN;
  ck_assert_int_eq(mdm_minimum_mass(&t.b, REL, &mm), 0);
  ck_assert_int_eq(mdm_snr(&t.b, REL, &snr), 0);
  ck_assert_rel(mm, M, 1e-6);
  ck_assert_rel(snr, 3.0 * p.M / mm, 1e-9);
  ck_assert_rel(snr, sqrt(4.0 * I) * p.M, 1e-6);
  close_formation(&t);
}
END_TEST

/* T3, pure QN, equal arms L = 100 m, tdi_noise = derivation:
 * I = pi G^2 L^4 / (16 h^3 v0^5 delta^2), to 1e-6.  (The signal there is
 * (w tau_S)^2 (w tau_L) ~ 1e-17 of its terms: a phasor sum must not lose
 * it.) */
START_TEST(test_qn_closed_form_T3) {
  georeport_params p;
  qn_only(&p, 100.0);
  double dq = pcf_delta_qn(p.L12, 0, &p), L = p.L12;
  double I = M_PI * p.G * p.G * pow(L, 4) /
             (16.0 * pow(p.h, 3) * pow(p.v0, 5) * dq * dq);
  ck_assert_rel(engine_integral("T3", &p), I, 1e-6);
}
END_TEST

/* A case list against the reference model, to 1e-6. */
typedef struct {
  const char *id;
  int form;
  double a0, L23;
  int lpn, tdi, left;
  double P0, pair_sep, drag;
} mdm_case;

START_TEST(test_reference_model) {
  static const mdm_case cases[] = {
      {"O2", PCF_O2, 1e-10, 200e3, LPN_THERMAL, 0, 0, 25e-3, 0, 1},
      {"O2", PCF_O2, 1e-12, 200e3, LPN_THERMAL, 0, 0, 25e-3, 0, 1},
      {"O2", PCF_O2, 1e-15, 200e3, LPN_THERMAL, 0, 0, 25e-3, 0, 1},
      {"O2", PCF_O2, 1e-12, 200e3, LPN_REQUIREMENT, 0, 0, 25e-3, 0, 1},
      {"O2", PCF_O2, 1e-14, 200e3, LPN_NONE, 0, 0, 25e-6, 0, 1},
      {"T3", PCF_T3, 1e-12, 200e3, LPN_THERMAL, 0, 0, 25e-3, 0, 1},
      {"T3", PCF_T3, 1e-14, 200e3, LPN_THERMAL, 0, 0, 25e-3, 0, 1},
      {"T3", PCF_T3, 1e-14, 200e3, LPN_THERMAL, 1, 0, 25e-3, 0, 1},
      {"T3", PCF_T3, 1e-15, 200e3, LPN_REQUIREMENT, 0, 0, 2.0, 0, 1},
      {"T3", PCF_T3, 1e-16, 200e3, LPN_THERMAL, 0, 1, 2.0, 0, 1},
      {"T3", PCF_T3, 1e-16, 200e3, LPN_THERMAL, 0, 2, 2.0, 0, 1},
      {"T3", PCF_T3, 1e-13, 150e3, LPN_THERMAL, 0, 0, 25e-3, 0, 1},
      {"T3", PCF_T3, 1e-13, 150e3, LPN_THERMAL, 1, 0, 25e-3, 0, 1},
      {"T3-L1", PCF_T3L1, 1e-13, 150e3, LPN_THERMAL, 0, 0, 25e-3, 0, 1},
      {"T3-L3", PCF_T3L3, 1e-13, 150e3, LPN_THERMAL, 0, 0, 25e-3, 0, 1},
      {"T3-L1", PCF_T3L1, 1e-15, 200e3, LPN_THERMAL, 1, 0, 25e-3, 0, 1},
      {"T6-DM", PCF_T6, 0, 200e3, LPN_THERMAL, 0, 0, 2.0, 0, 1},
      {"T6-DM", PCF_T6, 0, 200e3, LPN_THERMAL, 1, 0, 2.0, 0, 1},
      {"T6-DM", PCF_T6, 0, 200e3, LPN_THERMAL, 0, 0, 2.0, 1.0, 0.1},
      {"T6-DM", PCF_T6, 0, 150e3, LPN_THERMAL, 1, 0, 25e-3, 10.0, 1},
  };
  for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
    const mdm_case *c = &cases[i];
    georeport_params p;
    pcf_params(&p);
    p.a0 = c->a0;
    p.L23 = c->L23;
    p.lpn_model = c->lpn;
    p.tdi_noise = c->tdi;
    p.leftover_lpn = c->left;
    p.P0 = c->P0;
    p.pair_sep = c->pair_sep;
    p.drag_factor = c->drag;
    double m = engine_mdm(c->id, &p), e = pcf_ref_mdm(c->form, &p);
    ck_assert_msg(testutil_rel_ok(m, e, 1e-6),
                  "case %zu %s a0=%g L23=%g lpn=%d tdi=%d left=%d P0=%g: MDM "
                  "%.10g kg, reference %.10g kg (rel err %.3g, tol 1e-6)",
                  i, c->id, c->a0, c->L23, c->lpn, c->tdi, c->left, c->P0, m, e,
                  fabs(m - e) / e);
  }
}
END_TEST

/* S2 (squeezed, 7 dB, 25 cm apertures) at 2 km and 20 km, QN only, and
 * with some AN, against the reference, to 1e-6; squeezing lowers the MDM
 * at 2 km (at least by 1.5). */
START_TEST(test_reference_S2) {
  georeport_params p;
  qn_only(&p, 2e3);
  p.aperture = 0.25;
  p.squeezing_db = 7.0;
  double Ls[2] = {2e3, 20e3};
  for (int j = 0; j < 2; j++) {
    p.L12 = p.L23 = Ls[j];
    ck_assert_rel(engine_mdm("S2", &p), pcf_ref_mdm(PCF_S2, &p), 1e-6);
  }
  p.L12 = p.L23 = 2e3;
  ck_assert(engine_mdm("S2", &p) * 1.5 < engine_mdm("O2", &p));
  p.a0 = 1e-16;
  ck_assert_rel(engine_mdm("S2", &p), pcf_ref_mdm(PCF_S2, &p), 1e-6);
}
END_TEST

/* The MDM does not depend on the point mass M used for the spectra
 * (1e-9). */
START_TEST(test_mass_invariance) {
  const char *ids[3] = {"O2", "T3", "T6-DM"};
  for (int k = 0; k < 3; k++) {
    georeport_params p;
    pcf_params(&p);
    double m1 = engine_mdm(ids[k], &p);
    p.M = 1e7;
    ck_assert_rel(engine_mdm(ids[k], &p), m1, 1e-9);
  }
}
END_TEST

/* When accelerometer noise dominates (no laser noise, 2 W) the MDM is
 * proportional to a0: M(1e-9)/M(1e-10) = 10 for O2 and T3, to 1e-6. */
START_TEST(test_a0_scaling) {
  const char *ids[2] = {"O2", "T3"};
  for (int k = 0; k < 2; k++) {
    georeport_params p;
    pcf_params(&p);
    p.lpn_model = LPN_NONE;
    p.P0 = 2.0;
    p.a0 = 1e-10;
    double m1 = engine_mdm(ids[k], &p);
    p.a0 = 1e-9;
    ck_assert_rel(engine_mdm(ids[k], &p) / m1, 10.0, 1e-6);
  }
}
END_TEST

/* Swapping L12 and L23 of T3 (laser on the middle satellite), and
 * mirroring T3-L1 into T3-L3 with swapped arms: the paper's "symmetric in
 * both arm lengths".  It holds only approximately (light delays stay
 * delays under the mirror while transit delays reverse): the reference
 * model gives 1.3e-5 (T3) and 9e-5 (L1/L3) at 200/150 km.  Each value
 * against the reference (1e-6) and the symmetry to 1e-4 / 3e-4. */
START_TEST(test_arm_symmetry) {
  georeport_params p, q;
  pcf_params(&p);
  p.lpn_model = LPN_NONE;
  p.L23 = 150e3;
  q = p;
  q.L12 = 150e3;
  q.L23 = 200e3;
  double a = engine_mdm("T3", &p), b = engine_mdm("T3", &q);
  ck_assert_rel(a, pcf_ref_mdm(PCF_T3, &p), 1e-6);
  ck_assert_rel(b, pcf_ref_mdm(PCF_T3, &q), 1e-6);
  ck_assert_rel(a, b, 1e-4);
  double c = engine_mdm("T3-L1", &p), d = engine_mdm("T3-L3", &q);
  ck_assert_rel(c, pcf_ref_mdm(PCF_T3L1, &p), 1e-6);
  ck_assert_rel(d, pcf_ref_mdm(PCF_T3L3, &q), 1e-6);
  ck_assert_rel(c, d, 3e-4);
}
END_TEST

/* The band: fmin = 1e-4 instead of 1e-12 changes a QN-limited MDM by tens
 * of per cent (erratum 8); the engine follows fmin and fmax (reference,
 * 1e-6). */
START_TEST(test_band_limits) {
  georeport_params p;
  qn_only(&p, 100.0);
  double full = engine_mdm("O2", &p);
  p.fmin = 1e-4;
  double cut = engine_mdm("O2", &p);
  ck_assert_rel(cut, pcf_ref_mdm(PCF_O2, &p), 1e-6);
  ck_assert_msg(cut > 1.1 * full, "fmin = 1e-4: %g vs %g", cut, full);
  p.fmin = 1e-12;
  p.fmax = 0.02;
  ck_assert_rel(engine_mdm("O2", &p), pcf_ref_mdm(PCF_O2, &p), 1e-6);
  pcf_params(&p);
  p.fmax = 0.03;
  ck_assert_rel(engine_mdm("T3", &p), pcf_ref_mdm(PCF_T3, &p), 1e-6);
}
END_TEST

/* eq:req1 / eq:req2: int sqrt(S_k) |a_R| df for AN, LPN and QN of S2 at
 * 200 km (r = 0.8) against the reference, to 1e-6. */
START_TEST(test_weighted_noise) {
  georeport_params p;
  pcf_params(&p);
  p.squeezing_db = 0.8 * 20.0 / log(10.0);
  bound_t t;
  open_formation(&t, "S2", &p);
  int kinds[3] = {NOISE_AN, NOISE_LPN, NOISE_QN};
  for (int k = 0; k < 3; k++) {
    double v = NAN;
    ck_assert_int_eq(mdm_weighted_noise(&t.b, kinds[k], &v), 0);
    ck_assert_rel(v, pcf_ref_weighted(PCF_S2, kinds[k], &p), 1e-6);
  }
  close_formation(&t);
}
END_TEST

/* Noise budget: shares sum to 1 (1e-12); a QN-only case is all QN; an
 * AN-dominated one (a0 = 1e-10, no laser noise) is > 99 % AN. */
/* The MDM bridge: 1000 pi 1e10 kg of water over a disc of 100 km is 1 m
 * deep; the height goes as 1/r^2; an undetectable mass stays infinite. */
START_TEST(test_ewh) {
  ck_assert_double_eq_tol(mdm_ewh(1000.0 * M_PI * 1e10, 1e5), 1.0, 1e-15);
  ck_assert_double_eq_tol(mdm_ewh(1000.0 * M_PI * 1e10, 2e5), 0.25, 1e-15);
  ck_assert(isinf(mdm_ewh((double)INFINITY, 2e5)));
}
END_TEST

START_TEST(test_noise_budget) {
  georeport_params p;
  qn_only(&p, 100.0);
  double sh[NOISE_COUNT];
  bound_t t;
  open_formation(&t, "O2", &p);
  ck_assert_int_eq(mdm_noise_budget(&t.b, sh), 0);
  ck_assert_rel(sh[NOISE_QN], 1.0, 1e-12);
  ck_assert_rel(sh[NOISE_AN] + sh[NOISE_LPN] + sh[NOISE_NG], 0.0, 1e-12);
  close_formation(&t);
  pcf_params(&p);
  p.a0 = 1e-10;
  p.lpn_model = LPN_NONE;
  open_formation(&t, "O2", &p);
  ck_assert_int_eq(mdm_noise_budget(&t.b, sh), 0);
  ck_assert_rel(sh[0] + sh[1] + sh[2] + sh[3], 1.0, 1e-12);
  ck_assert(sh[NOISE_AN] > 0.99);
  close_formation(&t);
}
END_TEST

static Suite *mdm_suite(void) {
  Suite *s = suite_create("mdm");
  TCase *tc = tcase_create("minmass");
  tcase_set_timeout(tc, 300);
  tcase_add_test(tc, test_qn_closed_form_O2);
  tcase_add_test(tc, test_qn_closed_form_T3);
  tcase_add_test(tc, test_reference_model);
  tcase_add_test(tc, test_reference_S2);
  tcase_add_test(tc, test_mass_invariance);
  tcase_add_test(tc, test_a0_scaling);
  tcase_add_test(tc, test_arm_symmetry);
  tcase_add_test(tc, test_band_limits);
  tcase_add_test(tc, test_weighted_noise);
  tcase_add_test(tc, test_noise_budget);
  tcase_add_test(tc, test_ewh);
  suite_add_tcase(s, tc);
  return s;
}

int main(void) { return testutil_run(mdm_suite()); }
