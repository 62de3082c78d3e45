/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The formation engine (engine.h) against the paper's closed forms, for
 * every built-in formation, at 30 log-spaced frequencies in 1e-5..1 Hz,
 * with equal arms (200 km) and unequal arms (L12 = 200 km, L23 = 150 km):
 *  - signals: eq:acc_twosat, eq:acc_TDIsat, the unequal-arm a_1, a_2
 *    (sign erratum), a_3, a_6,TDI with drifts, alpha/beta/gamma (beta's
 *    last delay 2 tau12 + tau23) and the Com_1..3 combinations, all with
 *    the main-text factor 2 (erratum 1);
 *  - noises: per-link AN and QN (each link's own delta_QN), the TDI noise
 *    transfer (erratum 2, both conventions), AN_TDI,1..3 (AN_21 -> AN_12),
 *    the six-satellite sqrt5 and NG residual, exact laser cancellation and
 *    the left-over LPN (erratum 4), the per-satellite AN model.
 * All references come from paper_closed_forms.c. */
#include <complex.h>
#include <math.h>
#include <string.h>

#include "model/analysis.h"
#include "model/constants.h"
#include "model/engine.h"
#include "model/expr.h"
#include "model/formation.h"
#include "config/registry.h"
#include "paper_closed_forms.h"
#include "testutil.h"

#define NF 30
static double freqs[NF];
static void setup(void) { pcf_logspace(1e-5, 1.0, NF, freqs); }

static double sq(double x) { return x * x; }
static double cabs2(double complex z) { return sq(creal(z)) + sq(cimag(z)); }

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

static void params_unequal(georeport_params *p) {
  pcf_params(p);
  p->L23 = 150e3;
}

/* ---------------------------------------------------------------- ids */

static const char *const all_ids[] = {
    "O2",        "S2",         "T3",         "T3-L1",
    "T3-L3",     "T3-DM",      "T3-DM-Com2", "T3-DM-Com3",
    "T6-DM",     "TDI-alpha",  "TDI-beta",   "TDI-gamma"};
#define NIDS ((int)(sizeof all_ids / sizeof all_ids[0]))

/* Every built-in id exists, compiles and binds; the TDI flag is set for
 * all but O2 and S2, and only S2 carries squeezed light.  At 10 mHz
 * every formation has a finite, positive signal and total noise. */
/* Issue 13: the requirement searches bind once where no expression of
 * the formation reads the noise constant searched (engine_reads_param),
 * and rebind at every trial where one does.  T3 with "+ 0*a0 + 0*xT" in
 * a position takes the second path; its requirements must be T3's. */
START_TEST(test_requirements_bind_once) {
  formation_def def = *formation_builtin_find("T3");
  engine_formation plain, reads;
  char err[256];
  strcat(def.sats[1].position, " + 0*a0 + 0*xT");
  ck_assert_int_eq(engine_compile(formation_builtin_find("T3"), &plain, err, sizeof err), 0);
  ck_assert_int_eq(engine_compile(&def, &reads, err, sizeof err), 0);
  ck_assert(!engine_reads_param(&plain, "a0"));
  ck_assert(!engine_reads_param(&plain, "xT"));
  ck_assert(engine_reads_param(&plain, "L12"));
  ck_assert(engine_reads_param(&reads, "a0"));
  ck_assert(engine_reads_param(&reads, "xT"));
  georeport_params p;
  registry_defaults(&p);
  analysis_requirements a, b;
  ck_assert_int_eq(analysis_qn_requirements(&plain, &p, &a), 0);
  ck_assert_int_eq(analysis_qn_requirements(&reads, &p, &b), 0);
  ck_assert(isfinite(a.xT) && isfinite(a.a0));
  ck_assert_rel(a.xT, b.xT, 1e-12);
  ck_assert_rel(a.a0, b.a0, 1e-12);
  engine_formation_free(&plain);
  engine_formation_free(&reads);
}
END_TEST

START_TEST(test_builtins) {
  georeport_params p;
  pcf_params(&p);
  for (int i = 0; i < NIDS; i++) {
    const formation_def *def = formation_builtin_find(all_ids[i]);
    ck_assert_msg(def != NULL, "missing built-in %s", all_ids[i]);
    int plain = !strcmp(all_ids[i], "O2") || !strcmp(all_ids[i], "S2");
    ck_assert_msg(def->tdi == !plain, "%s: tdi flag %d", all_ids[i], def->tdi);
    ck_assert_msg(def->squeezed == !strcmp(all_ids[i], "S2"),
                  "%s: squeezed flag %d", all_ids[i], def->squeezed);
    bound_t t;
    open_formation(&t, all_ids[i], &p);
    engine_point pt;
    double tot = engine_eval(&t.b, 1e-2, &pt);
    ck_assert_msg(isfinite(tot) && tot > 0, "%s: total %g", all_ids[i], tot);
    ck_assert_msg(isfinite(pt.signal) && pt.signal > 0, "%s: signal %g",
                  all_ids[i], pt.signal);
    ck_assert_rel(pt.psd[0] + pt.psd[1] + pt.psd[2] + pt.psd[3], tot, 1e-12);
    close_formation(&t);
  }
  ck_assert(formation_builtin_find("no-such-formation") == NULL);
}
END_TEST

/* ------------------------------------------------------------ signals */

/* Compares |engine transfer| with |H| and the engine's |signal| with
 * |a(f)| |H| at every test frequency, to tol. */
static void check_signal(const char *id, const georeport_params *p,
                         double complex (*H)(double, const pcf_times *),
                         double tol) {
  bound_t t;
  open_formation(&t, id, p);
  pcf_times tm;
  pcf_times_of(p, &tm);
  for (int i = 0; i < NF; i++) {
    double f = freqs[i];
    double h = cabs(H(f, &tm));
    engine_point pt;
    engine_eval(&t.b, f, &pt);
    double ht = engine_signal_transfer(&t.b, f);
    ck_assert_msg(testutil_rel_ok(ht, h, tol),
                  "%s L12=%g L23=%g f=%.6g: |H| = %.15g, expected %.15g "
                  "(rel err %.3g, tol %.3g)",
                  id, p->L12, p->L23, f, ht, h, fabs(ht - h) / h, tol);
    double s = pcf_acc0(f, p) * h;
    ck_assert_msg(testutil_rel_ok(pt.signal, s, tol),
                  "%s L12=%g L23=%g f=%.6g: signal = %.15g, expected %.15g "
                  "(rel err %.3g, tol %.3g)",
                  id, p->L12, p->L23, f, pt.signal, s, fabs(pt.signal - s) / s,
                  tol);
  }
  close_formation(&t);
}

/* O2 and S2: eq:acc_twosat (16 pi f G M/v0^2 K0 |sin(2 pi f/f_L)|), to
 * 1e-9; transfer |2 (1 - e^{-i w L/v0})|. */
START_TEST(test_signal_O2) {
  georeport_params p;
  pcf_params(&p);
  check_signal("O2", &p, pcf_H_O2, 1e-9);
  check_signal("S2", &p, pcf_H_O2, 1e-9);
  bound_t t;
  open_formation(&t, "O2", &p);
  for (int i = 0; i < NF; i++) {
    engine_point pt;
    engine_eval(&t.b, freqs[i], &pt);
    ck_assert_rel(pt.signal, pcf_eq_acc_twosat(freqs[i], p.L12, &p), 1e-9);
  }
  close_formation(&t);
}
END_TEST

/* T3, equal arms: eq:acc_TDIsat as printed, to 1e-9; unequal arms:
 * 2 a_2 with the bracket (-2 + E(2 tau23) + E(2 tau12)), to 1e-9. */
START_TEST(test_signal_T3) {
  georeport_params p;
  pcf_params(&p);
  check_signal("T3", &p, pcf_H_T3, 1e-9);
  bound_t t;
  open_formation(&t, "T3", &p);
  for (int i = 0; i < NF; i++) {
    engine_point pt;
    engine_eval(&t.b, freqs[i], &pt);
    ck_assert_rel(pt.signal, pcf_eq_acc_tdisat(freqs[i], p.L12, &p), 1e-9);
  }
  close_formation(&t);
  params_unequal(&p);
  check_signal("T3", &p, pcf_H_T3, 1e-9);
}
END_TEST

/* T3-L1 and T3-L3: 2 a_1 and 2 a_3 of apen:unequalsep, equal and
 * unequal arms, to 1e-9. */
START_TEST(test_signal_T3L1_T3L3) {
  georeport_params p;
  pcf_params(&p);
  check_signal("T3-L1", &p, pcf_H_T3L1, 1e-9);
  check_signal("T3-L3", &p, pcf_H_T3L3, 1e-9);
  params_unequal(&p);
  check_signal("T3-L1", &p, pcf_H_T3L1, 1e-9);
  check_signal("T3-L3", &p, pcf_H_T3L3, 1e-9);
}
END_TEST

/* T6-DM: with no drift phi_6,T = -(T3 combination), so the T3 transfer
 * (equal and unequal arms); with drifts 10, 25, 40 m, 2x the printed
 * a_6,TDI (equal arms) and its general-arm form, delays Delta/v0 and,
 * with drift_delay = c, Delta/c.  To 1e-9. */
START_TEST(test_signal_T6) {
  georeport_params p;
  pcf_params(&p);
  check_signal("T6-DM", &p, pcf_H_T3, 1e-9);
  params_unequal(&p);
  check_signal("T6-DM", &p, pcf_H_T3, 1e-9);
  pcf_params(&p);
  p.drift1 = 10.0;
  p.drift2 = 25.0;
  p.drift3 = 40.0;
  check_signal("T6-DM", &p, pcf_H_T6_printed, 1e-9);
  check_signal("T6-DM", &p, pcf_H_T6, 1e-9);
  p.L23 = 150e3;
  check_signal("T6-DM", &p, pcf_H_T6, 1e-9);
  p.L23 = 200e3;
  p.drift_delay = DRIFT_DELAY_C;
  p.drift1 = 3e4;
  p.drift2 = 5e4;
  p.drift3 = 1e4;
  check_signal("T6-DM", &p, pcf_H_T6_printed, 1e-9);
}
END_TEST

/* alpha, beta, gamma with phi_ij -> 2 (a_lead - a_trail): equal arms the
 * printed alpha_sig, gamma_sig and beta_sig with its last term at
 * t - 2 tau12 - tau23; unequal arms alpha_sig, gamma_sig (exact) and the
 * full beta derived from beta(t) (the printed beta_sig drops
 * phi13(t - tau12) - phi13(t - tau23), which vanishes only for equal
 * arms).  To 1e-9.  The uncorrected beta_sig differs by > 1e-3. */
START_TEST(test_signal_three_laser) {
  georeport_params p;
  pcf_params(&p);
  check_signal("TDI-alpha", &p, pcf_H_alpha, 1e-9);
  check_signal("TDI-beta", &p, pcf_H_beta_printed, 1e-9);
  check_signal("TDI-gamma", &p, pcf_H_gamma, 1e-9);
  bound_t t;
  open_formation(&t, "TDI-beta", &p);
  pcf_times tm;
  pcf_times_of(&p, &tm);
  double f = 1e-2;
  double h = engine_signal_transfer(&t.b, f);
  double bad = cabs(pcf_H_beta_uncorrected(f, &tm));
  ck_assert_msg(fabs(h - bad) > 1e-3 * bad,
                "TDI-beta follows the printed (uncorrected) beta_sig: %g vs %g",
                h, bad);
  close_formation(&t);
  params_unequal(&p);
  check_signal("TDI-alpha", &p, pcf_H_alpha, 1e-9);
  check_signal("TDI-beta", &p, pcf_H_beta_full, 1e-9);
  check_signal("TDI-gamma", &p, pcf_H_gamma, 1e-9);
}
END_TEST

/* Reads position and mass of the three satellites of a T3-DM definition
 * (sorted by position): the paper gives no masses, so the test takes the
 * formation's own. */
static int sym_resolve(const char *name, void *ctx) {
  (void)ctx;
  static const char *const names[] = {"mass_ratio", "L12", "L23", "c", NULL};
  for (int i = 0; names[i]; i++)
    if (!strcmp(name, names[i])) return i;
  return -1;
}

static double def_value(const char *text, double empty,
                        const georeport_params *p) {
  double vals[4] = {p->mass_ratio, p->L12, p->L23, GR_C_LIGHT};
  expr_program prog;
  char err[128] = "";
  int rc = expr_compile(text, empty, sym_resolve, NULL, &prog, err, sizeof err);
  ck_assert_msg(rc == 0, "cannot evaluate '%s' here: %s", text, err);
  return expr_eval(&prog, vals);
}

static void dm_masses(const char *id, const georeport_params *p,
                      double m[3]) {
  const formation_def *def = formation_builtin_find(id);
  ck_assert_msg(def && def->nsats == 3, "%s: expected 3 satellites", id);
  double x[3];
  for (int k = 0; k < 3; k++) {
    x[k] = def_value(def->sats[k].position, 0.0, p);
    m[k] = def_value(def->sats[k].mass, 1.0, p);
    ck_assert_msg(!def->sats[k].accelerometer,
                  "%s: satellite %d has an accelerometer", id, k);
  }
  for (int i = 0; i < 3; i++) /* sort by position */
    for (int j = i + 1; j < 3; j++)
      if (x[j] < x[i]) {
        double tx = x[i], tm = m[i];
        x[i] = x[j];
        m[i] = m[j];
        x[j] = tx;
        m[j] = tm;
      }
  ck_assert_rel(x[1] - x[0], p->L12, 1e-12);
  ck_assert_rel(x[2] - x[1], p->L23, 1e-12);
}

static const char *const com_ids[3] = {"T3-DM", "T3-DM-Com2", "T3-DM-Com3"};

/* Com_1..Com_3 (equal arms), derived closed forms:
 *   Com_1 = -2 a (1-A)^3 (1-s) s [(1 - M1/M2) + (M1/M3 - M1/M2) s],
 *   Com_2 = Com_1 (1 + A), Com_3 = -Com_1,   A = E(2 tau), s = E(tau_S),
 * where Com_2's isolated (M1/M3) L_3(t - 2 tau_S) term takes a minus sign
 * (as printed, the stationary drag does not cancel).  To 1e-9. */
START_TEST(test_signal_com) {
  georeport_params p;
  pcf_params(&p);
  pcf_times tm;
  pcf_times_of(&p, &tm);
  for (int w = 1; w <= 3; w++) {
    double m[3];
    dm_masses(com_ids[w - 1], &p, m);
    ck_assert_msg(!(m[0] == m[1] && m[1] == m[2]),
                  "%s: equal masses give no signal", com_ids[w - 1]);
    bound_t t;
    open_formation(&t, com_ids[w - 1], &p);
    for (int i = 0; i < NF; i++) {
      double f = freqs[i];
      double h = cabs(pcf_H_com(w, f, &tm, m[0], m[1], m[2]));
      double ht = engine_signal_transfer(&t.b, f);
      ck_assert_msg(testutil_rel_ok(ht, h, 1e-9),
                    "%s f=%.6g: |H| = %.15g, expected %.15g (rel err %.3g, "
                    "tol 1e-9)",
                    com_ids[w - 1], f, ht, h, fabs(ht - h) / h);
    }
    close_formation(&t);
  }
}
END_TEST

/* ------------------------------------------------------------- noises */

/* O2: AN = an_aspec^2, QN = sn_aspec^2 with delta_QN(L12) (coherent), no
 * NG; LPN = lpn_aspec2^2 (L12) at f <= 1e-2 Hz, to 1e-9, likewise
 * lpn_aspec for lpn_model = requirement; 0 for none. */
START_TEST(test_noise_O2) {
  georeport_params p;
  pcf_params(&p);
  double dq = pcf_delta_qn(p.L12, 0, &p);
  for (int m = 0; m < 3; m++) {
    p.lpn_model = m;
    bound_t t;
    open_formation(&t, "O2", &p);
    for (int i = 0; i < NF; i++) {
      double f = freqs[i];
      engine_point pt;
      engine_eval(&t.b, f, &pt);
      ck_assert_rel(pt.psd[NOISE_AN], sq(pcf_an(f, &p)), 1e-12);
      ck_assert_rel(pt.psd[NOISE_QN], sq(pcf_qn(f, dq)), 1e-9);
      ck_assert(pt.psd[NOISE_NG] == 0.0);
      if (m == LPN_NONE)
        ck_assert(pt.psd[NOISE_LPN] == 0.0);
      else if (f <= 1e-2)
        ck_assert_rel(pt.psd[NOISE_LPN], sq(pcf_lpn(f, p.L12, &p)), 1e-9);
    }
    close_formation(&t);
  }
}
END_TEST

/* O2 with a pointing error of 1e-5 rad (d = 2 m at 200 km): QN from the
 * off-centre transmissivity (reference by quadrature), to 1e-9. */
START_TEST(test_noise_O2_pointing) {
  georeport_params p;
  pcf_params(&p);
  p.pointing = 1e-5;
  double dq = pcf_delta_qn(p.L12, 0, &p);
  bound_t t;
  open_formation(&t, "O2", &p);
  for (int i = 0; i < NF; i++) {
    engine_point pt;
    engine_eval(&t.b, freqs[i], &pt);
    ck_assert_rel(pt.psd[NOISE_QN], sq(pcf_qn(freqs[i], dq)), 1e-9);
  }
  close_formation(&t);
}
END_TEST

/* S2: the O2 noises with squeezed light: QN from delta_QN with
 * e^{-2 r_eff} = eta e^{-2r} + 1 - eta (2 km, 25 cm, 7 dB), to 1e-9;
 * O2 with the same parameters ignores squeezing_db. */
START_TEST(test_noise_S2) {
  georeport_params p;
  pcf_params(&p);
  p.L12 = p.L23 = 2e3;
  p.aperture = 0.25;
  p.squeezing_db = 7.0;
  bound_t s2, o2;
  open_formation(&s2, "S2", &p);
  open_formation(&o2, "O2", &p);
  double dqs = pcf_delta_qn(2e3, 1, &p), dqc = pcf_delta_qn(2e3, 0, &p);
  ck_assert(dqs < 0.6 * dqc); /* sqrt(0.87 e^{-1.61} + 0.13) = 0.55 */
  for (int i = 0; i < NF; i++) {
    double f = freqs[i];
    engine_point a, b;
    engine_eval(&s2.b, f, &a);
    engine_eval(&o2.b, f, &b);
    ck_assert_rel(a.psd[NOISE_QN], sq(pcf_qn(f, dqs)), 1e-9);
    ck_assert_rel(b.psd[NOISE_QN], sq(pcf_qn(f, dqc)), 1e-9);
    ck_assert_rel(a.psd[NOISE_AN], b.psd[NOISE_AN], 1e-12);
    ck_assert_rel(a.psd[NOISE_LPN], b.psd[NOISE_LPN], 1e-12);
  }
  close_formation(&s2);
  close_formation(&o2);
}
END_TEST

/* Per-link noise through a TDI combination: for each raw link l with
 * transfer g_l(f), PSD = sum_l S_l |g_l|^2. */
typedef struct {
  double arm;       /* link length: its delta_QN / NG distance */
  double complex g; /* transfer of that link's noise term */
} link_tr;

static double links_psd(const link_tr *l, int n, double f, int kind,
                        const georeport_params *p) {
  double s = 0;
  for (int i = 0; i < n; i++) {
    double S;
    if (kind == NOISE_AN)
      S = sq(pcf_an(f, p));
    else if (kind == NOISE_QN)
      S = sq(pcf_qn(f, pcf_delta_qn(l[i].arm, 0, p)));
    else
      S = sq(pcf_ng(f, l[i].arm, p));
    s += S * cabs2(l[i].g);
  }
  return s;
}

/* Link transfers of the single-laser combinations (k = 2 doubles the
 * light times, tdi_noise = published):
 *   T3:    AN_21 (1 - E(2 tau23)) + AN_23 (1 - E(2 tau12))   [AN_TDI,2]
 *   T3-L1: AN_12 (1 - E(2 tau13)) + AN_13 (1 - E(2 tau12))   [AN_TDI,1]
 *   T3-L3: AN_23 (1 - E(2 tau13)) + AN_13 (1 - E(2 tau23))   [AN_TDI,3] */
static int single_laser_links(const char *id, double f,
                              const georeport_params *p, link_tr l[2]) {
  pcf_times t;
  pcf_times_of(p, &t);
  double k = p->tdi_noise == TDI_NOISE_PUBLISHED ? 2.0 : 1.0;
  double L13 = p->L12 + p->L23;
  if (!strcmp(id, "T3") || !strcmp(id, "T6-DM")) {
    l[0] = (link_tr){p->L12, pcf_d(f, 2 * k * t.T23)};
    l[1] = (link_tr){p->L23, pcf_d(f, 2 * k * t.T12)};
  } else if (!strcmp(id, "T3-L1")) {
    l[0] = (link_tr){p->L12, pcf_d(f, 2 * k * t.T13)};
    l[1] = (link_tr){L13, pcf_d(f, 2 * k * t.T12)};
  } else {
    l[0] = (link_tr){p->L23, pcf_d(f, 2 * k * t.T13)};
    l[1] = (link_tr){L13, pcf_d(f, 2 * k * t.T23)};
  }
  return 2;
}

static void check_single_laser_noise(const char *id,
                                     const georeport_params *p) {
  bound_t t;
  open_formation(&t, id, p);
  for (int i = 0; i < NF; i++) {
    double f = freqs[i];
    link_tr l[2];
    int n = single_laser_links(id, f, p, l);
    engine_point pt;
    engine_eval(&t.b, f, &pt);
    double an = links_psd(l, n, f, NOISE_AN, p);
    double qn = links_psd(l, n, f, NOISE_QN, p);
    ck_assert_msg(testutil_rel_ok(pt.psd[NOISE_AN], an, 1e-9),
                  "%s L12=%g L23=%g tdi_noise=%d f=%.6g: AN %.15g, expected "
                  "%.15g (tol 1e-9)",
                  id, p->L12, p->L23, p->tdi_noise, f, pt.psd[NOISE_AN], an);
    ck_assert_msg(testutil_rel_ok(pt.psd[NOISE_QN], qn, 1e-9),
                  "%s L12=%g L23=%g tdi_noise=%d f=%.6g: QN %.15g, expected "
                  "%.15g (tol 1e-9)",
                  id, p->L12, p->L23, p->tdi_noise, f, pt.psd[NOISE_QN], qn);
    ck_assert(pt.psd[NOISE_NG] == 0.0);
  }
  close_formation(&t);
}

/* T3 equal arms: AN and QN ASD = 2 sqrt2 |sin(pi f/f_c)| x the O2 ones
 * (derivation) and 2 sqrt2 |sin(2 pi f/f_c)| (published), to 1e-9;
 * unequal arms: AN_TDI,2 and QN with delta_QN(L12), delta_QN(L23). */
START_TEST(test_noise_T3) {
  georeport_params p;
  pcf_params(&p);
  for (int c = 0; c < 2; c++) {
    p.tdi_noise = c;
    bound_t t, o;
    open_formation(&t, "T3", &p);
    open_formation(&o, "O2", &p);
    double fc = GR_C_LIGHT / (2 * p.L12);
    for (int i = 0; i < NF; i++) {
      double f = freqs[i];
      engine_point a, b;
      engine_eval(&t.b, f, &a);
      engine_eval(&o.b, f, &b);
      double g = 2 * sqrt(2.0) * fabs(sin((c ? 2 : 1) * M_PI * f / fc));
      ck_assert_rel(sqrt(a.psd[NOISE_AN] / b.psd[NOISE_AN]), g, 1e-9);
      ck_assert_rel(sqrt(a.psd[NOISE_QN] / b.psd[NOISE_QN]), g, 1e-9);
    }
    close_formation(&t);
    close_formation(&o);
    check_single_laser_noise("T3", &p);
  }
  params_unequal(&p);
  check_single_laser_noise("T3", &p);
  p.tdi_noise = TDI_NOISE_PUBLISHED;
  check_single_laser_noise("T3", &p);
}
END_TEST

/* T3-L1 / T3-L3: AN_TDI,1 and AN_TDI,3; QN with delta_QN(L12) or
 * delta_QN(L23) and delta_QN(L12 + L23), to 1e-9. */
START_TEST(test_noise_T3L1_T3L3) {
  georeport_params p;
  pcf_params(&p);
  check_single_laser_noise("T3-L1", &p);
  check_single_laser_noise("T3-L3", &p);
  params_unequal(&p);
  check_single_laser_noise("T3-L1", &p);
  check_single_laser_noise("T3-L3", &p);
  p.tdi_noise = TDI_NOISE_PUBLISHED;
  check_single_laser_noise("T3-L1", &p);
}
END_TEST

/* T6-DM: no AN; QN = 5 x the T3 per-link QN (phi_T = 2 phi_B - phi_A);
 * NG = NGfreqspec (pair_sep/200 km) drag_factor per phi_T link through
 * the TDI transfer (both conventions), to 1e-9; with drifts the QN
 * transfers of SixSatApen:
 *   QN_21' [1 - E(2tau) + 2 E(2tau - D3) - 2 E(-D2)]
 *   QN_23' [-1 + E(2tau) - 2 E(2tau - D1) + 2 E(-D2)]. */
/* |h21|^2 + |h23|^2: the phi_6,T transfers of the two phi_T links with
 * the pair drifts of tm (SixSatApen, phi_23 read as phi_T23). */
static double t6_drift_power(double f, const pcf_times *tm) {
  double T = tm->T12;
  double complex h21 = 1.0 - pcf_E(f, 2 * T) + 2.0 * pcf_E(f, 2 * T - tm->D3) -
                       2.0 * pcf_E(f, -tm->D2);
  double complex h23 = -1.0 + pcf_E(f, 2 * T) - 2.0 * pcf_E(f, 2 * T - tm->D1) +
                       2.0 * pcf_E(f, -tm->D2);
  return cabs2(h21) + cabs2(h23);
}

START_TEST(test_noise_T6) {
  georeport_params p;
  pcf_params(&p);
  p.pair_sep = 1.0;
  p.drag_factor = 0.1;
  for (int c = 0; c < 2; c++)
    for (int arms = 0; arms < 2; arms++) {
      p.tdi_noise = c;
      p.L23 = arms ? 150e3 : 200e3;
      bound_t t;
      open_formation(&t, "T6-DM", &p);
      for (int i = 0; i < NF; i++) {
        double f = freqs[i];
        link_tr l[2];
        single_laser_links("T6-DM", f, &p, l);
        engine_point pt;
        engine_eval(&t.b, f, &pt);
        ck_assert(pt.psd[NOISE_AN] == 0.0);
        ck_assert_rel(pt.psd[NOISE_QN], 5.0 * links_psd(l, 2, f, NOISE_QN, &p),
                      1e-9);
        double ng = sq(pcf_ng(f, p.pair_sep, &p)) *
                    (cabs2(l[0].g) + cabs2(l[1].g));
        ck_assert_rel(pt.psd[NOISE_NG], ng, 1e-9);
      }
      close_formation(&t);
    }
  pcf_params(&p);
  p.drift1 = 10.0;
  p.drift2 = 25.0;
  p.drift3 = 40.0;
  bound_t t;
  open_formation(&t, "T6-DM", &p);
  pcf_times tm;
  pcf_times_of(&p, &tm);
  double dq = pcf_delta_qn(p.L12, 0, &p);
  for (int i = 0; i < NF; i++) {
    double f = freqs[i];
    double qn = 5.0 * sq(pcf_qn(f, dq)) * t6_drift_power(f, &tm);
    engine_point pt;
    engine_eval(&t.b, f, &pt);
    ck_assert_rel(pt.psd[NOISE_QN], qn, 1e-9);
  }
  close_formation(&t);
  /* NG residual with drifts: the same two transfers (1e-9) */
  p.pair_sep = 1.0;
  p.drag_factor = 0.1;
  open_formation(&t, "T6-DM", &p);
  for (int i = 0; i < NF; i++) {
    double f = freqs[i];
    engine_point pt;
    engine_eval(&t.b, f, &pt);
    ck_assert_rel(pt.psd[NOISE_NG],
                  sq(pcf_ng(f, 1.0, &p)) * t6_drift_power(f, &tm), 1e-9);
  }
  close_formation(&t);
}
END_TEST

/* phi_6,T stays laser-noise free with drifts: with C_T21 = C g21,
 * C_T23 = C g23 the combination is g21 g23 - g23 g21 = 0.  Drifts 10, 25,
 * 40 m, delta_pos = 0, equal and unequal arms: the LPN PSD stays below
 * 1e-6 of the 5 mm left-over. */
START_TEST(test_lpn_T6_drifts) {
  for (int arms = 0; arms < 2; arms++) {
    georeport_params p;
    pcf_params(&p);
    if (arms) p.L23 = 150e3;
    double ref[NF];
    for (int i = 0; i < NF; i++) ref[i] = sq(pcf_leftover(freqs[i], &p));
    p.delta_pos = 0.0;
    p.drift1 = 10.0;
    p.drift2 = 25.0;
    p.drift3 = 40.0;
    bound_t t;
    open_formation(&t, "T6-DM", &p);
    for (int i = 0; i < NF; i++) {
      engine_point pt;
      engine_eval(&t.b, freqs[i], &pt);
      ck_assert_msg(pt.psd[NOISE_LPN] <= 1e-6 * ref[i],
                    "T6-DM drifts L23=%g f=%.6g: LPN PSD %.6g (left-over "
                    "%.6g)",
                    p.L23, freqs[i], pt.psd[NOISE_LPN], ref[i]);
    }
    close_formation(&t);
  }
}
END_TEST

/* Stationary drag cancels: T6-DM with pair_sep = 0 leaves no NG at all
 * (below 1e-20 of the 200 km NGfreqspec PSD), also for mass_ratio = 3. */
START_TEST(test_ng_stationary_T6) {
  georeport_params p;
  pcf_params(&p);
  for (int r = 0; r < 2; r++) {
    p.mass_ratio = r ? 3.0 : 2.0;
    bound_t t;
    open_formation(&t, "T6-DM", &p);
    for (int i = 0; i < NF; i++) {
      double f = freqs[i];
      engine_point pt;
      engine_eval(&t.b, f, &pt);
      double ref = sq(pcf_ng(f, 200e3, &p));
      ck_assert_msg(pt.psd[NOISE_NG] <= 1e-20 * ref,
                    "T6-DM mass_ratio=%g f=%.6g: NG PSD %.6g with pair_sep = 0 "
                    "(stationary level %.6g)",
                    p.mass_ratio, f, pt.psd[NOISE_NG], ref);
    }
    close_formation(&t);
  }
}
END_TEST

/* Three-laser combinations: six distinct one-way measurements, each once
 * with coefficient +-1, so AN = 6 an_aspec^2 and QN = 2 S(L12) + 2 S(L23)
 * + 2 S(L13), whatever the delays (both conventions), to 1e-9. */
START_TEST(test_noise_three_laser) {
  static const char *const ids[3] = {"TDI-alpha", "TDI-beta", "TDI-gamma"};
  georeport_params p;
  for (int arms = 0; arms < 2; arms++)
    for (int c = 0; c < 2; c++)
      for (int k = 0; k < 3; k++) {
        pcf_params(&p);
        if (arms) p.L23 = 150e3;
        p.tdi_noise = c;
        bound_t t;
        open_formation(&t, ids[k], &p);
        double d12 = pcf_delta_qn(p.L12, 0, &p), d23 = pcf_delta_qn(p.L23, 0, &p),
               d13 = pcf_delta_qn(p.L12 + p.L23, 0, &p);
        for (int i = 0; i < NF; i++) {
          double f = freqs[i];
          engine_point pt;
          engine_eval(&t.b, f, &pt);
          ck_assert_rel(pt.psd[NOISE_AN], 6.0 * sq(pcf_an(f, &p)), 1e-9);
          double qn = 2.0 * (sq(pcf_qn(f, d12)) + sq(pcf_qn(f, d23)) +
                             sq(pcf_qn(f, d13)));
          ck_assert_rel(pt.psd[NOISE_QN], qn, 1e-9);
          ck_assert(pt.psd[NOISE_NG] == 0.0);
        }
        close_formation(&t);
      }
}
END_TEST

/* Com_1..3 noise, equal arms.  The L_i are the single-laser combinations
 * of independent round-trip links (L_1: 12, 13; L_2: 21, 23; L_3: 32, 31);
 * Com_j = L_a (1-A) X_a' - L_b (1-A) X_b' with the mass polynomials
 *   X1 = A - r12 s (1+A) + r13 s^2,  X2 = 1 - 2 r12 s + r13 s^2,
 *   X3 = -1 + r12 s (1+A) - r13 s^2 A   (r1j = M1/Mj),
 *   Com_1 = L_1 (1-A) X2 - L_2 (1-A) X1,
 *   Com_2 = L_1 (1-A) X3 - L_3 (1-A) X1,
 *   Com_3 = L_3 (1-A) X2 - L_2 (1-A) X3. */
static int com_links(int which, double f, const pcf_times *t,
                     const double m[3], const georeport_params *p,
                     link_tr l[4]) {
  double r12 = m[0] / m[1], r13 = m[0] / m[2];
  double complex A = pcf_E(f, 2 * t->T12), s = pcf_E(f, t->S12);
  double complex dA = pcf_d(f, 2 * t->T12);
  double complex X1 = A - r12 * s * (1.0 + A) + r13 * s * s;
  double complex X2 = 1.0 - 2.0 * r12 * s + r13 * s * s;
  double complex X3 = -1.0 + r12 * s * (1.0 + A) - r13 * s * s * A;
  double L13 = p->L12 + p->L23;
  /* the two link transfers of each L_i */
  link_tr L1[2] = {{p->L12, pcf_d(f, 2 * t->T13)}, {L13, -pcf_d(f, 2 * t->T12)}};
  link_tr L2[2] = {{p->L12, pcf_d(f, 2 * t->T23)},
                   {p->L23, -pcf_d(f, 2 * t->T12)}};
  link_tr L3[2] = {{p->L23, pcf_d(f, 2 * t->T13)}, {L13, -pcf_d(f, 2 * t->T23)}};
  const link_tr *a, *b;
  double complex ma, mb;
  if (which == 1) {
    a = L1, ma = dA * X2, b = L2, mb = -dA * X1;
  } else if (which == 2) {
    a = L1, ma = dA * X3, b = L3, mb = -dA * X1;
  } else {
    a = L3, ma = dA * X2, b = L2, mb = -dA * X3;
  }
  for (int i = 0; i < 2; i++) {
    l[i] = (link_tr){a[i].arm, a[i].g * ma};
    l[2 + i] = (link_tr){b[i].arm, b[i].g * mb};
  }
  return 4;
}

/* T3-DM (Com_1..3): no accelerometer noise; QN of the four independent
 * links through the expansion above; NG is only the
 * non-stationary residual, one NGfreqspec term per link at its own arm
 * length through the same transfers (the stationary drag cancels), to
 * 1e-6. */
START_TEST(test_noise_com) {
  georeport_params p;
  pcf_params(&p);
  pcf_times tm;
  pcf_times_of(&p, &tm);
  for (int w = 1; w <= 3; w++) {
    double m[3];
    dm_masses(com_ids[w - 1], &p, m);
    bound_t t;
    open_formation(&t, com_ids[w - 1], &p);
    for (int i = 0; i < NF; i++) {
      double f = freqs[i];
      link_tr l[4];
      int n = com_links(w, f, &tm, m, &p, l);
      engine_point pt;
      engine_eval(&t.b, f, &pt);
      ck_assert(pt.psd[NOISE_AN] == 0.0);
      double qn = links_psd(l, n, f, NOISE_QN, &p);
      double ng = links_psd(l, n, f, NOISE_NG, &p);
      ck_assert_msg(testutil_rel_ok(pt.psd[NOISE_QN], qn, 1e-6),
                    "%s f=%.6g: QN %.15g, expected %.15g (tol 1e-6)",
                    com_ids[w - 1], f, pt.psd[NOISE_QN], qn);
      ck_assert_msg(testutil_rel_ok(pt.psd[NOISE_NG], ng, 1e-6),
                    "%s f=%.6g: NG %.15g, expected residual %.15g (tol 1e-6)",
                    com_ids[w - 1], f, pt.psd[NOISE_NG], ng);
    }
    close_formation(&t);
  }
}
END_TEST

/* Laser noise in every TDI formation cancels exactly; what is left is the
 * left-over LPN of erratum 4: psd[LPN] = leftover^2 for paper,
 * pessimistic and raw (thermal), paper with the requirement spectrum, 0
 * for lpn_model = none, to 1e-6; with delta_pos = 0 the PSD stays below
 * 1e-6 of the 5 mm left-over (numerical cancellation). */
static const char *const tdi_ids[] = {"T3",         "T3-L1",      "T3-L3",
                                      "T3-DM",      "T3-DM-Com2", "T3-DM-Com3",
                                      "T6-DM",      "TDI-alpha",  "TDI-beta",
                                      "TDI-gamma"};

START_TEST(test_lpn_leftover) {
  int nt = (int)(sizeof tdi_ids / sizeof tdi_ids[0]);
  for (int k = 0; k < nt; k++)
    for (int arms = 0; arms < 2; arms++)
      for (int c = 0; c < 5; c++) {
        georeport_params p;
        pcf_params(&p);
        if (arms) p.L23 = 150e3;
        if (c < 3) p.leftover_lpn = c;
        if (c == 3) p.lpn_model = LPN_REQUIREMENT;
        if (c == 4) p.lpn_model = LPN_NONE;
        bound_t t;
        open_formation(&t, tdi_ids[k], &p);
        for (int i = 0; i < NF; i++) {
          double f = freqs[i];
          engine_point pt;
          engine_eval(&t.b, f, &pt);
          double e = sq(pcf_leftover(f, &p));
          ck_assert_msg(testutil_rel_ok(pt.psd[NOISE_LPN], e, 1e-6),
                        "%s L23=%g lpn_model=%d leftover=%d f=%.6g: LPN %.15g, "
                        "expected %.15g (tol 1e-6)",
                        tdi_ids[k], p.L23, p.lpn_model, p.leftover_lpn, f,
                        pt.psd[NOISE_LPN], e);
        }
        close_formation(&t);
      }
  for (int k = 0; k < nt; k++) {
    georeport_params p;
    pcf_params(&p);
    double ref[NF];
    for (int i = 0; i < NF; i++) ref[i] = sq(pcf_leftover(freqs[i], &p));
    p.delta_pos = 0.0;
    bound_t t;
    open_formation(&t, tdi_ids[k], &p);
    for (int i = 0; i < NF; i++) {
      engine_point pt;
      engine_eval(&t.b, freqs[i], &pt);
      ck_assert_msg(pt.psd[NOISE_LPN] <= 1e-6 * ref[i],
                    "%s f=%.6g: laser noise not cancelled: PSD %.6g with "
                    "delta_pos = 0 (5 mm left-over %.6g)",
                    tdi_ids[k], freqs[i], pt.psd[NOISE_LPN], ref[i]);
    }
    close_formation(&t);
  }
}
END_TEST

/* an_model = per-satellite.  O2: two accelerometers on one link, the same
 * PSD as per-link (1e-12).  T3: accelerometer 2 is shared by both links,
 * coefficients (1 - E(2tau23)), -(1 - E(2tau23)) - (1 - E(2tau12)),
 * (1 - E(2tau12)) on a0^2 (1 + (fk/f)^2); equal arms that is exactly
 * 6/4 = 1.5 x per-link (1e-9), unequal arms the formula (1e-9). */
START_TEST(test_an_per_satellite) {
  georeport_params p, q;
  pcf_params(&p);
  q = p;
  q.an_model = AN_PER_SATELLITE;
  bound_t a, b;
  open_formation(&a, "O2", &p);
  open_formation(&b, "O2", &q);
  for (int i = 0; i < NF; i++) {
    engine_point x, y;
    engine_eval(&a.b, freqs[i], &x);
    engine_eval(&b.b, freqs[i], &y);
    ck_assert_rel(y.psd[NOISE_AN], x.psd[NOISE_AN], 1e-12);
  }
  close_formation(&a);
  close_formation(&b);
  for (int arms = 0; arms < 2; arms++) {
    p.L23 = q.L23 = arms ? 150e3 : 200e3;
    open_formation(&a, "T3", &p);
    open_formation(&b, "T3", &q);
    pcf_times tm;
    pcf_times_of(&q, &tm);
    for (int i = 0; i < NF; i++) {
      double f = freqs[i];
      engine_point x, y;
      engine_eval(&a.b, f, &x);
      engine_eval(&b.b, f, &y);
      double complex g1 = pcf_d(f, 2 * tm.T23), g3 = pcf_d(f, 2 * tm.T12);
      double s1 = sq(pcf_an(f, &q)) / 2.0;
      double e = s1 * (cabs2(g1) + cabs2(g1 + g3) + cabs2(g3));
      ck_assert_rel(y.psd[NOISE_AN], e, 1e-9);
      if (!arms) ck_assert_rel(y.psd[NOISE_AN], 1.5 * x.psd[NOISE_AN], 1e-9);
    }
    close_formation(&a);
    close_formation(&b);
  }
}
END_TEST

static Suite *engine_suite(void) {
  Suite *s = suite_create("engine");
  TCase *tc = tcase_create("closed forms");
  tcase_add_checked_fixture(tc, setup, NULL);
  tcase_set_timeout(tc, 120);
  tcase_add_test(tc, test_builtins);
  tcase_add_test(tc, test_requirements_bind_once);
  tcase_add_test(tc, test_signal_O2);
  tcase_add_test(tc, test_signal_T3);
  tcase_add_test(tc, test_signal_T3L1_T3L3);
  tcase_add_test(tc, test_signal_T6);
  tcase_add_test(tc, test_signal_three_laser);
  tcase_add_test(tc, test_signal_com);
  tcase_add_test(tc, test_noise_O2);
  tcase_add_test(tc, test_noise_O2_pointing);
  tcase_add_test(tc, test_noise_S2);
  tcase_add_test(tc, test_noise_T3);
  tcase_add_test(tc, test_noise_T3L1_T3L3);
  tcase_add_test(tc, test_noise_T6);
  tcase_add_test(tc, test_ng_stationary_T6);
  tcase_add_test(tc, test_noise_three_laser);
  tcase_add_test(tc, test_noise_com);
  tcase_add_test(tc, test_lpn_leftover);
  tcase_add_test(tc, test_lpn_T6_drifts);
  tcase_add_test(tc, test_an_per_satellite);
  suite_add_tcase(s, tc);
  return s;
}

int main(void) { return testutil_run(engine_suite()); }
