/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Optics of appendix sec:loss (optics.h): Gaussian beam, centred and
 * off-centre aperture transmissivity, photon rate (erratum 6), squeezing
 * and delta_QN.  References: the formulas typed in from the paper, the
 * khwaja2019low series summed in long double (benign cases), an
 * all-positive long double form of the same series and direct quadrature
 * of the Gaussian over the displaced disc (cases where the literal series
 * cancels catastrophically). */
#include <gsl/gsl_sf_bessel.h>
#include <math.h>

#include "model/constants.h"
#include "model/optics.h"
#include "paper_closed_forms.h"
#include "testutil.h"

/* z_R = pi w0^2 / lambda = 18.4539 m for 2.5 mm at 1064 nm; w(L) =
 * w0 sqrt(1 + (L/z_R)^2).  To 1e-14. */
START_TEST(test_beam) {
  double zr = optics_rayleigh_range(2.5e-3, 1064e-9);
  ck_assert_rel(zr, M_PI * 6.25e-6 / 1064e-9, 1e-14);
  ck_assert_rel(zr, 18.4539042152, 1e-9);
  ck_assert_rel(optics_beam_radius(0.0, 2.5e-3, 1064e-9), 2.5e-3, 1e-15);
  ck_assert_rel(optics_beam_radius(zr, 2.5e-3, 1064e-9), 2.5e-3 * sqrt(2.0),
                1e-14);
  double Ls[4] = {10.0, 2e3, 200e3, 1e7};
  for (int i = 0; i < 4; i++)
    ck_assert_rel(optics_beam_radius(Ls[i], 2.5e-3, 1064e-9),
                  pcf_beam_radius(Ls[i], 2.5e-3, 1064e-9), 1e-14);
}
END_TEST

/* Centred: 1 - exp(-2 a^2/w^2), to 1e-14, including a/w = 1e-9 where a
 * naive 1 - exp() returns 0 (expected 2e-18 (1 - 1e-18)). */
START_TEST(test_centred) {
  double r[6] = {1e-9, 1e-4, 0.1, 0.7, 2.0, 5.0};
  for (int i = 0; i < 6; i++)
    ck_assert_rel(optics_transmission_centred(r[i] * 3.0, 3.0),
                  pcf_eta_centred(r[i] * 3.0, 3.0), 1e-14);
  ck_assert_rel(optics_transmission_centred(1e-9, 1.0), 2e-18, 1e-14);
  ck_assert_rel(optics_transmission_centred(10.0, 1.0), 1.0, 1e-15);
}
END_TEST

/* d -> 0: the off-centre series is the centred formula, to 1e-13
 * (exactly d = 0 and d = 1e-9 w, where the first correction is 1e-18). */
START_TEST(test_offset_centred_limit) {
  double r[5] = {1e-6, 0.05, 0.5, 1.5, 4.0};
  for (int i = 0; i < 5; i++) {
    double w = 2.0, a = r[i] * w;
    ck_assert_rel(optics_transmission_offset(a, w, 0.0),
                  pcf_eta_centred(a, w), 1e-13);
    ck_assert_rel(optics_transmission_offset(a, w, 1e-9 * w),
                  pcf_eta_centred(a, w), 1e-13);
  }
}
END_TEST

/* Benign range (a/w and d/w of order 1): the literal khwaja series summed
 * in long double (d/w <= 1.2, where it keeps 1e-17), to 1e-12; the
 * all-positive tail form, to 1e-12, and the quadrature, to 1e-10. */
START_TEST(test_offset_literal_series) {
  double as[4] = {0.2, 0.6, 1.0, 2.5}, ds[4] = {0.1, 0.5, 1.2, 3.0};
  double w = 1.7;
  for (int i = 0; i < 4; i++)
    for (int j = 0; j < 4; j++) {
      double a = as[i] * w, d = ds[j] * w;
      double eta = optics_transmission_offset(a, w, d);
      if (ds[j] <= 1.2)
        ck_assert_rel(eta, (double)pcf_eta_offset_literal(a, w, d), 1e-12);
      ck_assert_rel(eta, (double)pcf_eta_offset_tail(a, w, d), 1e-12);
      ck_assert_rel(eta, pcf_eta_offset_quad(a, w, d), 1e-10);
    }
}
END_TEST

/* Where the literal 1 - e^{-y} sum_i y^i/i! cancels catastrophically:
 * tiny a/w (y = 2a^2/w^2 down to 2e-14) with moderate or large d.
 * References: the all-positive tail form in long double and the direct
 * quadrature, to 1e-9; and the small-disc limit eta = y e^{-x} (1 + O(y)). */
START_TEST(test_offset_cancellation) {
  struct {
    double a, w, d;
  } c[6] = {{1e-5, 100.0, 50.0},  {1e-5, 100.0, 150.0}, {1e-4, 27.1, 10.0},
            {0.05, 271.0, 400.0}, {1e-6, 10.0, 3.0},     {2e-3, 30.0, 60.0}};
  for (int i = 0; i < 6; i++) {
    double a = c[i].a, w = c[i].w, d = c[i].d;
    double eta = optics_transmission_offset(a, w, d);
    ck_assert_rel(eta, (double)pcf_eta_offset_tail(a, w, d), 1e-9);
    ck_assert_rel(eta, pcf_eta_offset_quad(a, w, d), 1e-9);
    double x = 2 * d * d / (w * w), y = 2 * a * a / (w * w);
    if (y < 1e-6) ck_assert_rel(eta, y * exp(-x), 1e-5);
  }
}
END_TEST

/* One case against a plain (r, theta) double quadrature of the Gaussian
 * intensity over the disc, to 1e-8. */
START_TEST(test_offset_quad2d) {
  double a = 0.05, w = 0.3, d = 0.12;
  ck_assert_rel(optics_transmission_offset(a, w, d),
                pcf_eta_offset_quad2d(a, w, d), 1e-8);
  a = 1e-3;
  w = 0.5;
  d = 0.9;
  ck_assert_rel(optics_transmission_offset(a, w, d),
                pcf_eta_offset_quad2d(a, w, d), 1e-8);
}
END_TEST

/* Swapping the aperture radius and the offset: with x = 2d^2/w^2,
 * y = 2a^2/w^2 the series is P(N_y > N_x) for independent Poisson
 * variables, so eta(a,d) + eta(d,a) = 1 - e^{-x-y} I0(2 sqrt(xy)).
 * To 1e-12 (relative to the right-hand side). */
START_TEST(test_offset_swap_identity) {
  double as[4] = {0.1, 0.5, 1.0, 2.0}, ds[3] = {0.3, 0.9, 1.6};
  double w = 1.0;
  for (int i = 0; i < 4; i++)
    for (int j = 0; j < 3; j++) {
      double a = as[i], d = ds[j];
      double x = 2 * d * d, y = 2 * a * a, z = 2 * sqrt(x * y);
      double rhs = 1.0 - exp(-pow(sqrt(x) - sqrt(y), 2)) *
                             gsl_sf_bessel_I0_scaled(z);
      ck_assert_rel(optics_transmission_offset(a, w, d) +
                        optics_transmission_offset(d, w, a),
                    rhs, 1e-12);
    }
}
END_TEST

/* Limits and monotonicity: 0 <= eta <= 1; a >> w, d gives 1 (1e-12);
 * d >> a + w gives ~0 (< 1e-30); eta decreases with d, increases with a. */
START_TEST(test_offset_limits) {
  double w = 1.0;
  ck_assert_rel(optics_transmission_offset(20.0, w, 2.0), 1.0, 1e-12);
  double far = optics_transmission_offset(0.5, w, 12.0);
  ck_assert(far >= 0.0 && far < 1e-30);
  double prev = 2.0;
  for (int j = 0; j <= 40; j++) {
    double e = optics_transmission_offset(0.8, w, 0.1 * j);
    ck_assert(e >= 0.0 && e <= 1.0);
    ck_assert_msg(e < prev, "eta not decreasing in d at d = %g", 0.1 * j);
    prev = e;
  }
  prev = -1.0;
  for (int i = 1; i <= 40; i++) {
    double e = optics_transmission_offset(0.1 * i, w, 0.7);
    ck_assert_msg(e > prev, "eta not increasing in a at a = %g", 0.1 * i);
    prev = e;
  }
}
END_TEST

/* 1 nW received: N = P lambda/(h c) photons/s and delta_QN =
 * (lambda/2 pi)/sqrt(4N) = 1.157 pm/sqrt(Hz) (issue 2 table, 0.5 %),
 * exactly the formula to 1e-12; ~1 pm in the paper (factor 1.5). */
START_TEST(test_delta_qn_power) {
  double dq = optics_delta_qn_from_power(1e-9, 1064e-9);
  ck_assert_rel(dq, pcf_delta_qn_power(1e-9, 1064e-9), 1e-12);
  ck_assert_rel(dq, 1.157e-12, 5e-3);
  ck_assert(dq > 1e-12 / 1.5 && dq < 1e-12 * 1.5);
  /* delta_QN ~ 1/sqrt(P) */
  ck_assert_rel(optics_delta_qn_from_power(4e-9, 1064e-9), 0.5 * dq, 1e-12);
}
END_TEST

/* A 200 km link with the default optics: every field of optics_link,
 * N = eta P0 lambda/(h c) with eta counted once (erratum 6). */
START_TEST(test_link_200km) {
  georeport_params p;
  pcf_params(&p);
  optics_link l;
  optics_link_eval(200e3, 0, &p, &l);
  double w = pcf_beam_radius(200e3, p.w0, p.wavelength);
  double eta = pcf_eta_centred(p.aperture, w);
  double N = eta * p.P0 * p.wavelength / (GR_PLANCK * GR_C_LIGHT);
  ck_assert_rel(l.beam_radius, w, 1e-14);
  ck_assert(l.offset == 0.0);
  ck_assert_rel(l.eta, eta, 1e-12);
  ck_assert_rel(l.eta, 6.8109e-6, 1e-4); /* ~2 (0.05/27.0945)^2 */
  ck_assert_rel(l.received_power, eta * p.P0, 1e-12);
  ck_assert_rel(l.photon_rate, N, 1e-12);
  ck_assert_rel(l.sq_variance, 1.0, 1e-15);
  ck_assert_rel(l.eff_squeezing_db, 0.0, 1e-12);
  ck_assert_rel(l.delta_qn, p.wavelength / (2 * M_PI) / sqrt(4 * N), 1e-12);
  ck_assert_rel(optics_delta_qn(200e3, 0, &p), l.delta_qn, 1e-14);
  ck_assert_rel(l.delta_qn, pcf_delta_qn(200e3, 0, &p), 1e-12);
}
END_TEST

/* Pointing error theta: d(L) = L tan(theta), eta from the off-centre
 * series (against quadrature, 1e-9) and delta_QN from it. */
START_TEST(test_link_pointing) {
  georeport_params p;
  pcf_params(&p);
  double th[3] = {1e-6, 1e-5, 1e-4};
  for (int i = 0; i < 3; i++) {
    p.pointing = th[i];
    optics_link l;
    optics_link_eval(200e3, 0, &p, &l);
    double w = pcf_beam_radius(200e3, p.w0, p.wavelength);
    ck_assert_rel(l.offset, 200e3 * tan(th[i]), 1e-14);
    ck_assert_rel(l.eta, pcf_eta_offset_quad(p.aperture, w, l.offset), 1e-9);
    ck_assert_rel(l.delta_qn, pcf_delta_qn(200e3, 0, &p), 1e-9);
  }
}
END_TEST

/* Squeezing: r = squeezing_db ln10/20, sq_variance = eta e^{-2r} + 1 - eta
 * (r_eff), eff_squeezing_db = -10 log10(sq_variance), delta_QN scaled by
 * sqrt(sq_variance).  A 2 km link with 25 cm apertures and 7 dB; the
 * unsqueezed flag ignores squeezing_db; with eta -> 1 the effective
 * squeezing is the injected one and delta_QN drops by e^{-r}. */
START_TEST(test_squeezing) {
  georeport_params p;
  pcf_params(&p);
  p.squeezing_db = 7.0;
  p.aperture = 0.25;
  optics_link sq, co;
  optics_link_eval(2e3, 1, &p, &sq);
  optics_link_eval(2e3, 0, &p, &co);
  double eta = pcf_eta_centred(0.25, pcf_beam_radius(2e3, p.w0, p.wavelength));
  double e2r = exp(-2.0 * 7.0 * log(10.0) / 20.0);
  double var = eta * e2r + 1.0 - eta;
  ck_assert_rel(sq.eta, eta, 1e-12);
  ck_assert_rel(sq.sq_variance, var, 1e-12);
  ck_assert_rel(sq.eff_squeezing_db, -10.0 * log10(var), 1e-12);
  ck_assert_rel(co.sq_variance, 1.0, 1e-15);
  ck_assert_rel(sq.delta_qn, co.delta_qn * sqrt(var), 1e-12);
  ck_assert_rel(sq.delta_qn, pcf_delta_qn(2e3, 1, &p), 1e-12);
  /* eta -> 1: 10 m link into a 25 cm aperture */
  optics_link near;
  optics_link_eval(10.0, 1, &p, &near);
  ck_assert_rel(near.eta, 1.0, 1e-12);
  ck_assert_rel(near.eff_squeezing_db, 7.0, 1e-9);
  optics_link nearc;
  optics_link_eval(10.0, 0, &p, &nearc);
  ck_assert_rel(near.delta_qn / nearc.delta_qn, exp(-7.0 * log(10.0) / 20.0),
                1e-9);
  /* r = 0.8 (appendix apen:SNLreq) is 6.9487 dB */
  p.squeezing_db = 0.8 * 20.0 / log(10.0);
  optics_link_eval(10.0, 1, &p, &near);
  ck_assert_rel(near.sq_variance, exp(-1.6), 1e-9);
}
END_TEST

static Suite *optics_suite(void) {
  Suite *s = suite_create("optics");
  TCase *tc = tcase_create("sec:loss");
  tcase_set_timeout(tc, 60);
  tcase_add_test(tc, test_beam);
  tcase_add_test(tc, test_centred);
  tcase_add_test(tc, test_offset_centred_limit);
  tcase_add_test(tc, test_offset_literal_series);
  tcase_add_test(tc, test_offset_cancellation);
  tcase_add_test(tc, test_offset_quad2d);
  tcase_add_test(tc, test_offset_swap_identity);
  tcase_add_test(tc, test_offset_limits);
  tcase_add_test(tc, test_delta_qn_power);
  tcase_add_test(tc, test_link_200km);
  tcase_add_test(tc, test_link_pointing);
  tcase_add_test(tc, test_squeezing);
  suite_add_tcase(s, tc);
  return s;
}

int main(void) { return testutil_run(optics_suite()); }
