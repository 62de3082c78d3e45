/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Signal and noise spectra (spectra.h) against the paper's closed forms:
 * acc_0, eq:arsig/eq:acc_twosat (16 pi, erratum 1), eq:acc_TDIsat,
 * an_aspec, lpn_aspec, lpn_aspec2, sn_aspec, NGfreqspec, the left-over
 * laser phase noise conventions (errata 3 and 4) and the band edge. */
#include <math.h>

#include "model/constants.h"
#include "model/spectra.h"
#include "paper_closed_forms.h"
#include "testutil.h"

#define NF 30
static double freqs[NF];

static void setup(void) { pcf_logspace(1e-5, 1.0, NF, freqs); }

/* acc_0 = 4 pi i f G M / v0^2 K0(2 pi f h / v0), to 1e-12. */
START_TEST(test_single_signal) {
  georeport_params p;
  pcf_params(&p);
  for (int i = 0; i < NF; i++)
    ck_assert_rel(spectra_single_signal(freqs[i], &p), pcf_acc0(freqs[i], &p),
                  1e-12);
}
END_TEST

/* The K0 form of acc_0 against a direct numerical Fourier transform of the
 * time-domain along-track acceleration -G M t v0/(h^2 + t^2 v0^2)^{3/2}
 * (no Bessel function involved), to 1e-7, for 2 pi f h/v0 in 0.05..10. */
START_TEST(test_single_signal_fourier) {
  georeport_params p;
  pcf_params(&p);
  for (int i = 0; i < 12; i++) {
    double kappa = 0.05 * pow(200.0, i / 11.0);
    double f = kappa * p.v0 / (2.0 * M_PI * p.h);
    ck_assert_rel(spectra_single_signal(f, &p), pcf_acc0_fourier(f, &p), 1e-7);
  }
}
END_TEST

/* eq:acc_twosat exactly as printed (16 pi), to 1e-12, for two
 * separations; and the ratio pair/single = 4 |sin(pi f L/v0)| (the 2 of
 * the difference times the 2 of "twice the phase"): an 8 pi
 * implementation is off by a factor 2. */
START_TEST(test_pair_signal) {
  georeport_params p;
  pcf_params(&p);
  double Ls[2] = {200e3, 150e3};
  for (int j = 0; j < 2; j++)
    for (int i = 0; i < NF; i++) {
      double f = freqs[i], L = Ls[j];
      ck_assert_rel(spectra_pair_signal(f, L, &p), pcf_eq_acc_twosat(f, L, &p),
                    1e-12);
      ck_assert_rel(spectra_pair_signal(f, L, &p) / spectra_single_signal(f, &p),
                    4.0 * fabs(sin(M_PI * f * L / p.v0)), 1e-12);
    }
  /* nulls at f = n v0 / L: the signal vanishes there (relative 1e-12 of
   * its value half-way between nulls) */
  for (int n = 1; n <= 2; n++) {
    double fn = n * p.v0 / 200e3, fm = (n - 0.5) * p.v0 / 200e3;
    ck_assert(spectra_pair_signal(fn, 200e3, &p) <=
              1e-12 * spectra_pair_signal(fm, 200e3, &p));
  }
}
END_TEST

/* eq:acc_TDIsat as printed (64 pi), to 1e-12, and the main-text ratio
 * |a_R,TDI|/|a_R| = 4 |sin(2 pi f/f_L)| |sin(pi f/f_c)|, f_c = c/2L. */
START_TEST(test_tdi_signal) {
  georeport_params p;
  pcf_params(&p);
  for (int i = 0; i < NF; i++) {
    double f = freqs[i], L = 200e3;
    ck_assert_rel(spectra_tdi_signal(f, L, &p), pcf_eq_acc_tdisat(f, L, &p),
                  1e-12);
    ck_assert_rel(spectra_tdi_signal(f, L, &p) / spectra_pair_signal(f, L, &p),
                  4.0 * fabs(sin(M_PI * f * L / p.v0)) *
                      fabs(sin(M_PI * f / (GR_C_LIGHT / (2 * L)))),
                  1e-12);
  }
}
END_TEST

/* The signal is linear in M and in G (to 1e-14). */
START_TEST(test_signal_linear_in_mass) {
  georeport_params p, q;
  pcf_params(&p);
  q = p;
  q.M = 3.5e9;
  double f = 4e-3;
  ck_assert_rel(spectra_pair_signal(f, 2e5, &q),
                spectra_pair_signal(f, 2e5, &p) * 3.5e9 / 1e13, 1e-14);
}
END_TEST

/* an_aspec: sqrt2 a0 sqrt(1 + (fk/f)^2); the single accelerometer has no
 * sqrt2.  To 1e-14. */
START_TEST(test_an) {
  georeport_params p;
  pcf_params(&p);
  for (int i = 0; i < NF; i++) {
    double f = freqs[i];
    ck_assert_rel(spectra_an(f, &p), pcf_an(f, &p), 1e-14);
    ck_assert_rel(spectra_an_single(f, &p), pcf_an(f, &p) / sqrt(2.0), 1e-14);
  }
  /* white level well above fk: sqrt2 a0 (1 + 1e-10 / 2) at f = 500 Hz */
  ck_assert_rel(spectra_an(500.0, &p), sqrt(2.0) * 1e-12, 1e-9);
  p.a0 = 0.0;
  ck_assert(spectra_an(1e-3, &p) == 0.0);
}
END_TEST

/* lpn_aspec2 (thermal), lpn_aspec (requirement) and none, to 1e-14;
 * linear in L (Appendix lpnScaleLin). */
START_TEST(test_lpn) {
  georeport_params p;
  pcf_params(&p);
  for (int m = 0; m < 3; m++) {
    p.lpn_model = m;
    for (int i = 0; i < NF; i++) {
      double f = freqs[i];
      double e = pcf_lpn(f, 200e3, &p);
      if (m == LPN_NONE)
        ck_assert(spectra_lpn(f, 200e3, &p) == 0.0);
      else
        ck_assert_rel(spectra_lpn(f, 200e3, &p), e, 1e-14);
      ck_assert_rel(spectra_lpn(f, 50e3, &p), 0.25 * e, 1e-14);
    }
  }
  /* spot values: thermal at 10 mHz, 200 km:
   * (2 pi 0.01)^2 1e-15 2e5 / 0.1 = 7.8956835e-12 */
  p.lpn_model = LPN_THERMAL;
  ck_assert_rel(spectra_lpn(1e-2, 200e3, &p), 7.895683520871486e-12, 1e-12);
  /* requirement at 10 mHz, 220 km: 8e-9 sqrt(1.09) sqrt(2) (2 pi 0.01)^2 */
  p.lpn_model = LPN_REQUIREMENT;
  ck_assert_rel(spectra_lpn(1e-2, 220e3, &p),
                8e-9 * sqrt(1.09) * sqrt(2.0) * pow(2 * M_PI * 0.01, 2),
                1e-12);
}
END_TEST

/* The raw one-laser ASD gives spectra_lpn through the small-f round trip
 * 4 pi f L / c, for any L: raw * 4 pi f L / c = lpn(f, L), to 1e-12. */
START_TEST(test_laser_raw) {
  georeport_params p;
  pcf_params(&p);
  for (int m = 0; m < 2; m++) {
    p.lpn_model = m;
    for (int i = 0; i < NF; i++) {
      double f = freqs[i];
      double Ls[2] = {200e3, 1e3};
      for (int j = 0; j < 2; j++)
        ck_assert_rel(spectra_laser_raw(f, &p) * 4 * M_PI * f * Ls[j] /
                          GR_C_LIGHT,
                      spectra_lpn(f, Ls[j], &p), 1e-12);
    }
  }
}
END_TEST

/* sn_aspec: sqrt2 (2 pi f)^2 delta_QN, to 1e-14. */
START_TEST(test_qn) {
  for (int i = 0; i < NF; i++)
    ck_assert_rel(spectra_qn(freqs[i], 1.157e-12), pcf_qn(freqs[i], 1.157e-12),
                  1e-14);
}
END_TEST

/* NGfreqspec: a_n / (1 + (f/f_n)^2)^3, linear in the distance (reference
 * 200 km) and in the drag factor, to 1e-14. */
START_TEST(test_ng) {
  georeport_params p;
  pcf_params(&p);
  p.drag_factor = 0.1;
  for (int i = 0; i < NF; i++) {
    double f = freqs[i];
    ck_assert_rel(spectra_ng(f, 1.0, &p), pcf_ng(f, 1.0, &p), 1e-14);
    ck_assert_rel(spectra_ng(f, 200e3, &p), pcf_ng(f, 200e3, &p), 1e-14);
  }
  /* at f = f_n the level is a_n / 8 */
  p.drag_factor = 1.0;
  ck_assert_rel(spectra_ng(0.03, 200e3, &p), 2e-8 / 8.0, 1e-14);
  ck_assert_rel(spectra_ng(1e-9, 1.0, &p), 2e-8 / 200e3, 1e-12);
}
END_TEST

/* Left-over LPN (erratum 4) with delta = delta_pos / c (erratum 3), to
 * 1e-12:  paper 8 pi (delta_pos/c) f sqrt(S_LPN(L12));  pessimistic
 * (2 pi f)^2 x_T 8 delta_pos / sqrt f;  raw 2 (delta_pos/L12) sqrt(S_LPN). */
START_TEST(test_leftover) {
  georeport_params p;
  pcf_params(&p);
  for (int c = 0; c < 3; c++) {
    p.leftover_lpn = c;
    for (int i = 0; i < NF; i++)
      ck_assert_rel(spectra_lpn_leftover(freqs[i], &p),
                    pcf_leftover(freqs[i], &p), 1e-12);
  }
  /* erratum 3: 5 mm / c = 1.6678e-11 s, not 1e-10 s */
  p.leftover_lpn = LEFTOVER_PAPER;
  double f = 1e-2;
  ck_assert_rel(spectra_lpn_leftover(f, &p) / spectra_lpn(f, p.L12, &p),
                8 * M_PI * 1.6678204759907602e-11 * f, 1e-12);
  /* paper form with the requirement spectrum */
  p.lpn_model = LPN_REQUIREMENT;
  ck_assert_rel(spectra_lpn_leftover(f, &p),
                8 * M_PI * (5e-3 / GR_C_LIGHT) * f * pcf_lpn(f, p.L12, &p),
                1e-12);
  /* no laser noise, nothing left over */
  p.lpn_model = LPN_NONE;
  for (int c = 0; c < 3; c++) {
    p.leftover_lpn = c;
    ck_assert(spectra_lpn_leftover(f, &p) == 0.0);
  }
  /* raw and paper differ by c / (4 pi f L12): at 10 mHz and 200 km, 1.19e4 */
  p.lpn_model = LPN_THERMAL;
  p.leftover_lpn = LEFTOVER_RAW;
  double raw = spectra_lpn_leftover(f, &p);
  p.leftover_lpn = LEFTOVER_PAPER;
  ck_assert_rel(raw / spectra_lpn_leftover(f, &p),
                GR_C_LIGHT / (4 * M_PI * f * p.L12), 1e-12);
}
END_TEST

/* Band edge: 2 pi f h / v0 = 45 (0.10887 Hz at 500 km, 7600 m/s), or
 * fmax when set. */
START_TEST(test_band_fmax) {
  georeport_params p;
  pcf_params(&p);
  ck_assert_rel(spectra_band_fmax(&p), 45.0 * 7600 / (2 * M_PI * 500e3), 1e-14);
  p.fmax = 0.05;
  ck_assert_rel(spectra_band_fmax(&p), 0.05, 1e-15);
}
END_TEST

static Suite *spectra_suite(void) {
  Suite *s = suite_create("spectra");
  TCase *tc = tcase_create("closed forms");
  tcase_add_checked_fixture(tc, setup, NULL);
  tcase_set_timeout(tc, 60);
  tcase_add_test(tc, test_single_signal);
  tcase_add_test(tc, test_single_signal_fourier);
  tcase_add_test(tc, test_pair_signal);
  tcase_add_test(tc, test_tdi_signal);
  tcase_add_test(tc, test_signal_linear_in_mass);
  tcase_add_test(tc, test_an);
  tcase_add_test(tc, test_lpn);
  tcase_add_test(tc, test_laser_raw);
  tcase_add_test(tc, test_qn);
  tcase_add_test(tc, test_ng);
  tcase_add_test(tc, test_leftover);
  tcase_add_test(tc, test_band_fmax);
  suite_add_tcase(s, tc);
  return s;
}

int main(void) { return testutil_run(spectra_suite()); }
