/* The numbers of issue 2's table ("Numbers it must reproduce"): the
 * independent model's values to 0.5 %, each also compared with the
 * paper's one-significant-figure value (published-convention numbers
 * within a factor 1.5, the others within the factor stated).
 * h = 500 km, L = 200 km, v0 = 7600 m/s, x_T = 1e-15, G = 6.67e-11,
 * 25 mW, 5 cm receiving radius, w0 = 2.5 mm unless stated. */
#include <math.h>

#include "georeport/analysis.h"
#include "georeport/engine.h"
#include "georeport/mdm.h"
#include "georeport/optics.h"
#include "paper_closed_forms.h"
#include "testutil.h"

#define TABLE_TOL 5e-3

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

/* within a factor k of the paper's rounded value */
static void near_paper(double x, double paper, double k, const char *what) {
  ck_assert_msg(x > paper / k && x < paper * k,
                "%s = %.4g is not within a factor %.2g of the paper's %.1g",
                what, x, k, paper);
}

/* O2 (GRACE-FO), a0 = 1e-10: 3.33e11 kg (paper 3e11). */
START_TEST(test_O2_grace_fo) {
  georeport_params p;
  pcf_params(&p);
  p.a0 = 1e-10;
  double m = mdm_of("O2", &p);
  ck_assert_rel(m, 3.33e11, TABLE_TOL);
  near_paper(m, 3e11, 1.5, "O2 a0=1e-10 MDM");
}
END_TEST

/* O2, a0 = 1e-12: 5.68e9 kg (paper 5e9). */
START_TEST(test_O2_grace_next) {
  georeport_params p;
  pcf_params(&p);
  p.a0 = 1e-12;
  double m = mdm_of("O2", &p);
  ck_assert_rel(m, 5.68e9, TABLE_TOL);
  near_paper(m, 5e9, 1.5, "O2 a0=1e-12 MDM");
}
END_TEST

/* T3, a0 = 1e-14: 4.87e7 kg (derivation), 9.74e7 kg (published); the
 * paper's 9e7 kg follows the published transfer (factor 1.5) and is
 * about twice the derivation value (factor 2). */
START_TEST(test_T3) {
  georeport_params p;
  pcf_params(&p);
  p.a0 = 1e-14;
  double md = mdm_of("T3", &p);
  p.tdi_noise = TDI_NOISE_PUBLISHED;
  double mp = mdm_of("T3", &p);
  ck_assert_rel(md, 4.87e7, TABLE_TOL);
  ck_assert_rel(mp, 9.74e7, TABLE_TOL);
  near_paper(mp, 9e7, 1.5, "T3 a0=1e-14 MDM (published)");
  near_paper(md, 9e7, 2.0, "T3 a0=1e-14 MDM (derivation)");
}
END_TEST

/* T6-DM ideal (pair_sep = 0), 2 W: 5.12e4 / 1.02e5 kg; paper 9e4. */
START_TEST(test_T6_ideal) {
  georeport_params p;
  pcf_params(&p);
  p.P0 = 2.0;
  double md = mdm_of("T6-DM", &p);
  p.tdi_noise = TDI_NOISE_PUBLISHED;
  double mp = mdm_of("T6-DM", &p);
  ck_assert_rel(md, 5.12e4, TABLE_TOL);
  ck_assert_rel(mp, 1.02e5, TABLE_TOL);
  near_paper(mp, 9e4, 1.5, "T6-DM 2 W MDM (published)");
  near_paper(md, 9e4, 2.0, "T6-DM 2 W MDM (derivation)");
}
END_TEST

/* SNR ratio TDI / no TDI (T3 over O2): sqrt2 |sin(pi f L/v0)| at every f
 * (derivation; 1e-9), maximum 1.414 at f = v0/2L = 0.019 Hz (0.5 %;
 * paper sqrt2 at ~1e-2 Hz). */
START_TEST(test_snr_ratio) {
  georeport_params p;
  pcf_params(&p);
  compiled_t t3, o2;
  compile_formation(&t3, "T3");
  compile_formation(&o2, "O2");
  double fpk = p.v0 / (2 * p.L12), r = NAN;
  ck_assert_rel(fpk, 0.019, 1e-12);
  ck_assert_int_eq(analysis_snr_ratio(&t3.ef, &o2.ef, &p, fpk, &r), 0);
  ck_assert_rel(r, 1.414, TABLE_TOL);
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

/* delta_QN at 1 nW received: 1.157 pm/sqrt(Hz) (paper ~1 pm). */
START_TEST(test_delta_qn_1nW) {
  double d = optics_delta_qn_from_power(1e-9, 1064e-9);
  ck_assert_rel(d, 1.157e-12, TABLE_TOL);
  near_paper(d, 1e-12, 1.5, "delta_QN(1 nW)");
}
END_TEST

/* x_T at the quantum-noise limit, S2 at 200 km with r = 0.8
 * (squeezing_db = 0.8 * 20/ln 10): 5.82e-20 (paper 5e-20).  The a0 at the
 * limit against the reference model (9.33e-17, 1e-4); the paper's
 * "a0 ~ 2e-16" is within a factor 2.5 of it. */
START_TEST(test_qn_requirements) {
  georeport_params p;
  pcf_params(&p);
  p.squeezing_db = 0.8 * 20.0 / log(10.0);
  compiled_t s2;
  compile_formation(&s2, "S2");
  analysis_requirements req;
  ck_assert_int_eq(analysis_qn_requirements(&s2.ef, &p, &req), 0);
  ck_assert_rel(req.xT, 5.82e-20, TABLE_TOL);
  near_paper(req.xT, 5e-20, 1.5, "x_T at the QN limit");
  double qn = pcf_ref_weighted(PCF_S2, 2, &p);
  ck_assert_rel(req.xT, p.xT * qn / pcf_ref_weighted(PCF_S2, 1, &p), 1e-4);
  ck_assert_rel(req.a0, p.a0 * qn / pcf_ref_weighted(PCF_S2, 0, &p), 1e-4);
  near_paper(req.a0, 2e-16, 2.5, "a0 at the QN limit");
  engine_formation_free(&s2.ef);
}
END_TEST

/* Quantum-noise-only optimal separation, S2 with 7 dB, 25 cm, 25 mW,
 * a0 = 0, no laser noise: 1.82 km (paper ~2 km), an interior minimum. */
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
  ck_assert_rel(opt.L, 1.82e3, TABLE_TOL);
  ck_assert(!opt.at_bound);
  near_paper(opt.L, 2e3, 1.5, "S2 QN-only optimal L");
  /* the MDM there is the reference model's at that L (1e-6) */
  p.L12 = p.L23 = opt.L;
  ck_assert_rel(opt.mdm, pcf_ref_mdm(PCF_S2, &p), 1e-6);
  engine_formation_free(&s2.ef);
}
END_TEST

/* T6-DM with 1 m pairs, drag / 10, 2 W: equivalent to T3 with
 * a0 = 4.54e-15 (paper 5e-15). */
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
  ck_assert_rel(a0, 4.54e-15, TABLE_TOL);
  near_paper(a0, 5e-15, 1.5, "T6-DM equivalent a0");
  /* consistency: T3 with that a0 has T6-DM's MDM (1e-4, root finding) */
  double m6 = mdm_of("T6-DM", &p);
  p.a0 = a0;
  ck_assert_rel(mdm_of("T3", &p), m6, 1e-4);
  engine_formation_free(&t6.ef);
  engine_formation_free(&t3.ef);
}
END_TEST

static Suite *numbers_suite(void) {
  Suite *s = suite_create("paper numbers");
  TCase *tc = tcase_create("issue 2 table");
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
  return s;
}

int main(void) { return testutil_run(numbers_suite()); }
