/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The numbers the paper quotes (doc/model.md, "The paper's numbers"),
 * three ways: georeport against the independent reference model
 * (paper_closed_forms.c), computed here, to the accuracy of the slower of
 * the two; the reference model against the three-figure value printed in
 * doc/model.md's table, to that table's precision; and georeport against
 * the paper's one-figure value, to the paper's precision (paper_agrees).
 * h = 500 km, L = 200 km, v0 = 7600 m/s, x_T = 1e-15, G = 6.67e-11,
 * 25 mW, 5 cm receiving radius, w0 = 2.5 mm unless stated. */
#include <math.h>

#include "model/analysis.h"
#include "model/engine.h"
#include "model/mdm.h"
#include "model/optics.h"
#include "paper_closed_forms.h"
#include "testutil.h"

/* engine and reference integrate to 1e-8 and 1e-11: MDMs agree to 1e-6 */
#define REF_TOL 1e-6

typedef struct {
  engine_formation ef;
} compiled_t;

static void compile_formation(compiled_t *t, const char *id) {
  const formation_def *def = formation_builtin_find(id);
  ck_assert_msg(def != NULL, "built-in formation %s missing", id);
  char err[256] = "";
  int rc = engine_compile(def, &t->ef, err, sizeof err);
  ck_assert_msg(rc == 0, "engine_compile(%s) = %d: %s", id, rc, err);
}

static double mdm_of(const char *id, const georeport_params *p) {
  compiled_t t;
  compile_formation(&t, id);
  double m = NAN;
  int rc = analysis_mdm(&t.ef, p, ANALYSIS_TOL, &m);
  ck_assert_msg(rc == 0, "analysis_mdm(%s) = %d", id, rc);
  engine_formation_free(&t.ef);
  return m;
}

/* One unit of the leading significant figure of x. */
static double leading_unit(double x) {
  return pow(10.0, floor(log10(fabs(x))));
}

/* doc/model.md prints three significant figures: x must round to them. */
static void doc_agrees(double x, double printed, const char *what) {
  double half = 0.5 * leading_unit(printed) / 100.0;
  ck_assert_msg(fabs(x - printed) <= half * (1 + 1e-9),
                "%s = %.6g does not round to doc/model.md's %.3g", what, x,
                printed);
}

/* The paper prints one significant figure, rounded in places (4.55e-15 ->
 * "5e-15") and cut in others (5.68e9 -> "5e9"): x agrees when it rounds or
 * cuts to that figure, paper - half a unit <= x < paper + one unit. */
static void paper_agrees(double x, double paper, const char *what) {
  double u = leading_unit(paper);
  ck_assert_msg(x >= paper - 0.5 * u && x < paper + u,
                "%s = %.4g neither rounds nor cuts to the paper's %.1g", what,
                x, paper);
}

/* O2 (GRACE-FO), a0 = 1e-10: 3.33e11 kg (paper 3e11, sec. T6-DM). */
START_TEST(test_O2_grace_fo) {
  georeport_params p;
  pcf_params(&p);
  p.a0 = 1e-10;
  double m = mdm_of("O2", &p), ref = pcf_ref_mdm(PCF_O2, &p);
  ck_assert_rel(m, ref, REF_TOL);
  doc_agrees(ref, 3.33e11, "O2 a0=1e-10 MDM");
  paper_agrees(m, 3e11, "O2 a0=1e-10 MDM");
}
END_TEST

/* O2, a0 = 1e-12: 5.68e9 kg (paper 5e9). */
START_TEST(test_O2_grace_next) {
  georeport_params p;
  pcf_params(&p);
  p.a0 = 1e-12;
  double m = mdm_of("O2", &p), ref = pcf_ref_mdm(PCF_O2, &p);
  ck_assert_rel(m, ref, REF_TOL);
  doc_agrees(ref, 5.68e9, "O2 a0=1e-12 MDM");
  paper_agrees(m, 5e9, "O2 a0=1e-12 MDM");
}
END_TEST

/* T3, a0 = 1e-14: 4.87e7 kg (derivation), 9.74e7 kg (published); the
 * paper's 9e7 kg is the published transfer's (erratum 2); the derivation's
 * value, half of it, is not the paper's. */
START_TEST(test_T3) {
  georeport_params p;
  pcf_params(&p);
  p.a0 = 1e-14;
  double md = mdm_of("T3", &p), rd = pcf_ref_mdm(PCF_T3, &p);
  p.tdi_noise = TDI_NOISE_PUBLISHED;
  double mp = mdm_of("T3", &p), rp = pcf_ref_mdm(PCF_T3, &p);
  ck_assert_rel(md, rd, REF_TOL);
  ck_assert_rel(mp, rp, REF_TOL);
  doc_agrees(rd, 4.87e7, "T3 a0=1e-14 MDM (derivation)");
  doc_agrees(rp, 9.74e7, "T3 a0=1e-14 MDM (published)");
  paper_agrees(mp, 9e7, "T3 a0=1e-14 MDM (published)");
}
END_TEST

/* T6-DM ideal (pair_sep = 0), 2 W: 5.12e4 / 1.02e5 kg.  The paper's 9e4 kg
 * is reproduced by neither convention (doc/model.md's table says so), so
 * it is not checked. */
START_TEST(test_T6_ideal) {
  georeport_params p;
  pcf_params(&p);
  p.P0 = 2.0;
  double md = mdm_of("T6-DM", &p), rd = pcf_ref_mdm(PCF_T6, &p);
  p.tdi_noise = TDI_NOISE_PUBLISHED;
  double mp = mdm_of("T6-DM", &p), rp = pcf_ref_mdm(PCF_T6, &p);
  ck_assert_rel(md, rd, REF_TOL);
  ck_assert_rel(mp, rp, REF_TOL);
  doc_agrees(rd, 5.12e4, "T6-DM 2 W MDM (derivation)");
  doc_agrees(rp, 1.02e5, "T6-DM 2 W MDM (published)");
}
END_TEST

/* SNR ratio TDI / no TDI (T3 over O2): sqrt2 |sin(pi f L/v0)| at every f
 * (derivation; 1e-9), maximum sqrt2 at f = v0/2L = 0.019 Hz (paper: sqrt2
 * at f ~ 1e-2 Hz). */
START_TEST(test_snr_ratio) {
  georeport_params p;
  pcf_params(&p);
  compiled_t t3, o2;
  compile_formation(&t3, "T3");
  compile_formation(&o2, "O2");
  double fpk = p.v0 / (2 * p.L12), r = NAN;
  doc_agrees(fpk, 0.019, "f at the SNR ratio peak");
  paper_agrees(fpk, 1e-2, "f at the SNR ratio peak");
  ck_assert_int_eq(analysis_snr_ratio(&t3.ef, &o2.ef, &p, fpk, &r), 0);
  ck_assert_rel(r, sqrt(2.0), 1e-9);
  double fs[5] = {1e-4, 1e-3, 7e-3, 0.05, 0.1};
  for (int i = 0; i < 5; i++) {
    ck_assert_int_eq(analysis_snr_ratio(&t3.ef, &o2.ef, &p, fs[i], &r), 0);
    ck_assert_rel(r, sqrt(2.0) * fabs(sin(M_PI * fs[i] * p.L12 / p.v0)), 1e-9);
  }
  engine_formation_free(&t3.ef);
  engine_formation_free(&o2.ef);
}
END_TEST

/* delta_QN at 1 nW received: 1.157 pm/sqrt(Hz) (paper ~1 pm); both are
 * closed forms, so 1e-12. */
START_TEST(test_delta_qn_1nW) {
  double d = optics_delta_qn_from_power(1e-9, 1064e-9);
  double ref = pcf_delta_qn_power(1e-9, 1064e-9);
  ck_assert_rel(d, ref, 1e-12);
  ck_assert_msg(fabs(ref - 1.157e-12) <= 0.5e-15,
                "delta_QN(1 nW) = %.6g does not round to doc/model.md's "
                "1.157e-12",
                ref);
  paper_agrees(d, 1e-12, "delta_QN(1 nW)");
}
END_TEST

/* x_T at the quantum-noise limit, S2 at 200 km with r = 0.8
 * (squeezing_db = 0.8 * 20/ln 10): 5.82e-20 (paper 5e-20).  The a0 at the
 * limit is checked against the reference model only: 9.3e-17 is not the
 * paper's "a0 ~ 2e-16" at the paper's precision.  The requirements are
 * integrated to MDM_QUICK_TOL (analysis.c: four digits), hence 1e-4. */
START_TEST(test_qn_requirements) {
  georeport_params p;
  pcf_params(&p);
  p.squeezing_db = 0.8 * 20.0 / log(10.0);
  compiled_t s2;
  compile_formation(&s2, "S2");
  analysis_requirements req;
  ck_assert_int_eq(analysis_qn_requirements(&s2.ef, &p, &req), 0);
  double qn = pcf_ref_weighted(PCF_S2, 2, &p);
  double xT = p.xT * qn / pcf_ref_weighted(PCF_S2, 1, &p);
  ck_assert_rel(req.xT, xT, 1e-4);
  ck_assert_rel(req.a0, p.a0 * qn / pcf_ref_weighted(PCF_S2, 0, &p), 1e-4);
  doc_agrees(xT, 5.82e-20, "x_T at the QN limit");
  paper_agrees(req.xT, 5e-20, "x_T at the QN limit");
  engine_formation_free(&s2.ef);
}
END_TEST

/* Quantum-noise-only optimal separation, S2 with 7 dB, 25 cm, 25 mW,
 * a0 = 0, no laser noise: 1.82 km (paper "approximately 2 km"), an
 * interior minimum.  analysis.c places ln L to 1e-3 (OPT_LOG_TOL), the
 * reference to 1e-5: L agrees to 1e-3, the MDM there to REF_TOL. */
START_TEST(test_optimal_separation) {
  georeport_params p;
  pcf_params(&p);
  p.squeezing_db = 7.0;
  p.aperture = 0.25;
  p.a0 = 0.0;
  p.lpn_model = LPN_NONE;
  compiled_t s2;
  compile_formation(&s2, "S2");
  analysis_optimum opt;
  ck_assert_int_eq(analysis_optimal_separation(&s2.ef, &p, ANALYSIS_L_MIN,
                                               ANALYSIS_L_MAX, &opt),
                   0);
  double ref_mdm = NAN;
  int ref_at_bound = 1;
  double ref_L = pcf_ref_optimal_L(PCF_S2, &p, ANALYSIS_L_MIN, ANALYSIS_L_MAX,
                                   &ref_mdm, &ref_at_bound);
  ck_assert(!ref_at_bound);
  ck_assert(!opt.at_bound);
  ck_assert_rel(opt.L, ref_L, 1e-3);
  ck_assert_rel(opt.mdm, ref_mdm, REF_TOL);
  doc_agrees(ref_L, 1.82e3, "S2 QN-only optimal L");
  paper_agrees(opt.L, 2e3, "S2 QN-only optimal L");
  /* the MDM reported is the one at the L reported */
  p.L12 = p.L23 = opt.L;
  ck_assert_rel(opt.mdm, pcf_ref_mdm(PCF_S2, &p), REF_TOL);
  engine_formation_free(&s2.ef);
}
END_TEST

/* T6-DM with 1 m pairs, drag / 10, 2 W: equivalent to T3 with
 * a0 = 4.55e-15 (paper "a0 ~ 5e-15").  analysis.c solves on MDMs good to
 * 1e-10, the reference on 1e-11 ones; a0 enters the MDM about linearly
 * here, so 1e-6 (measured 2e-8). */
START_TEST(test_equivalent_a0) {
  georeport_params p;
  pcf_params(&p);
  p.pair_sep = 1.0;
  p.drag_factor = 0.1;
  p.P0 = 2.0;
  compiled_t t6, t3;
  compile_formation(&t6, "T6-DM");
  compile_formation(&t3, "T3");
  double a0 = NAN;
  ck_assert_int_eq(analysis_equivalent_a0(&t6.ef, &t3.ef, &p, &a0), 0);
  double ref = pcf_ref_equivalent_a0(&p);
  ck_assert_rel(a0, ref, 1e-6);
  doc_agrees(ref, 4.55e-15, "T6-DM equivalent a0");
  paper_agrees(a0, 5e-15, "T6-DM equivalent a0");
  engine_formation_free(&t6.ef);
  engine_formation_free(&t3.ef);
}
END_TEST

/* The reference model refuses to give a value GSL did not converge on:
 * each of these must end the test with ck_abort_msg (exit status 1 under
 * check's fork mode), never return. */
START_TEST(test_ref_band_integral_unconverged) {
  georeport_params p;
  pcf_params(&p);
  p.xT = NAN; /* a NaN integrand: QAG cannot reach its tolerance */
  pcf_ref_mdm(PCF_O2, &p);
}
END_TEST

START_TEST(test_ref_transmissivity_unconverged) {
  pcf_eta_offset_quad(0.05, NAN, 0.01);
}
END_TEST

START_TEST(test_ref_transmissivity_2d_unconverged) {
  pcf_eta_offset_quad2d(0.05, NAN, 0.01);
}
END_TEST

START_TEST(test_ref_equivalent_a0_unbracketed) {
  georeport_params p;
  pcf_params(&p);
  p.pair_sep = 200e3; /* drag x 1e6: no T3 a0 up to 1e-8 is as bad */
  p.drag_factor = 1e6;
  pcf_ref_equivalent_a0(&p);
}
END_TEST

static Suite *numbers_suite(void) {
  Suite *s = suite_create("paper numbers");
  TCase *tc = tcase_create("the paper's numbers");
  tcase_set_timeout(tc, 300);
  tcase_add_test(tc, test_O2_grace_fo);
  tcase_add_test(tc, test_O2_grace_next);
  tcase_add_test(tc, test_T3);
  tcase_add_test(tc, test_T6_ideal);
  tcase_add_test(tc, test_snr_ratio);
  tcase_add_test(tc, test_delta_qn_1nW);
  tcase_add_test(tc, test_qn_requirements);
  tcase_add_test(tc, test_optimal_separation);
  tcase_add_test(tc, test_equivalent_a0);
  suite_add_tcase(s, tc);
  TCase *refuse = tcase_create("reference model refuses");
  tcase_set_timeout(refuse, 60);
  tcase_add_exit_test(refuse, test_ref_band_integral_unconverged, 1);
  tcase_add_exit_test(refuse, test_ref_transmissivity_unconverged, 1);
  tcase_add_exit_test(refuse, test_ref_transmissivity_2d_unconverged, 1);
  tcase_add_exit_test(refuse, test_ref_equivalent_a0_unbracketed, 1);
  suite_add_tcase(s, refuse);
  return s;
}

int main(void) { return testutil_run(numbers_suite()); }
