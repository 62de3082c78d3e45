/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Gravity-field error analysis (issue 10): geometry, the noise-free
 * closed loop, Monte Carlo, white-noise equivalence with the time-domain
 * fit, the spectra's closed forms, the singular case. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "field/field.h"
#include "config/registry.h"
#include "sim3d/sim3d.h"
#include "sphharm/sphharm.h"
#include "testutil.h"

#define RE 6378136.3
#define OMEGA 7.292115e-5

static engine_formation formation(const char *id) {
  engine_formation f;
  char err[200];
  ck_assert_int_eq(engine_compile(formation_builtin_find(id), &f, err, sizeof err), 0);
  return f;
}

static field_problem problem(const char *id, int degree, double arc,
                             double step, double days, double asd) {
  georeport_params p;
  registry_defaults(&p);
  engine_formation f = formation(id);
  field_settings s = {degree, arc, step, days, asd, SIM3D_GM, RE, OMEGA};
  field_problem pb;
  ck_assert_int_eq(field_problem_init(&pb, &f, &p, &s), 0);
  engine_formation_free(&f);
  return pb;
}

static double dist(const double *a, const double *b) {
  return sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
              (a[2] - b[2]) * (a[2] - b[2]));
}

/* Radius R + h, inclination 89 deg (the registry default), chords L12
 * and L23 between neighbours at any time; T3's combination is the
 * engine's: two links, four terms. */
START_TEST(geometry_follows_the_formation) {
  georeport_params p;
  registry_defaults(&p);
  ck_assert_rel(p.inclination, 89.0 * M_PI / 180, 1e-15);
  field_problem pb = problem("T3", 4, 3000, 30, 1, 0);
  ck_assert_int_eq(pb.nlinks, 2);
  ck_assert_int_eq(pb.nterms, 4);
  double x0[3], x1[3], x2[3];
  for (double t = 0; t < 6000; t += 777) {
    field_position(&pb, 0, t, x0);
    field_position(&pb, 1, t, x1);
    field_position(&pb, 2, t, x2);
    double zero[3] = {0, 0, 0};
    ck_assert_rel(dist(x0, zero), RE + p.h, 1e-14);
    ck_assert_rel(dist(x0, x1), p.L12, 1e-9);
    ck_assert_rel(dist(x1, x2), p.L23, 1e-9);
  }
  /* t = 0: the leader on the node (inertial = Earth-fixed x axis). */
  field_position(&pb, 0, 0.0, x0);
  ck_assert_rel(x0[0], RE + p.h, 1e-15);
  field_problem_free(&pb);
}
END_TEST

/* Kaula: sigma_l = 1e-5 / l^2. */
static double *kaula(const field_problem *pb, unsigned long seed) {
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(r, seed);
  double *x = malloc(pb->nunknowns * sizeof *x);
  for (size_t j = 0; j < pb->nunknowns; j++)
    x[j] = gsl_ran_gaussian(r, 1e-5 / ((double)pb->pl[j] * pb->pl[j]));
  gsl_rng_free(r);
  return x;
}

/* Noise-free closed loop at degree 30 (957 unknowns; 3 days at 30 s,
 * one-day arcs): every coefficient to 1e-8 of its degree's Kaula sigma. */
START_TEST(closed_loop_recovers_kaula_field) {
  field_problem pb = problem("O2", 30, 86400, 30, 3, 0);
  size_t u = pb.nunknowns;
  ck_assert_uint_eq(u, 957);
  double *x = kaula(&pb, 7), *nmat = calloc(u * u, sizeof *nmat);
  double *rhs = calloc(u, sizeof *rhs), *sigma = malloc(u * sizeof *sigma);
  field_timing tm = {0};
  for (int a = 0; a < pb.narcs; a++)
    ck_assert_int_eq(field_arc_accumulate(&pb, a, nmat, rhs, x, NULL, &tm), 0);
  double cond;
  ck_assert_int_eq(field_solve(u, nmat, rhs, sigma, &cond), 0);
  double worst = 0;
  for (size_t j = 0; j < u; j++) {
    double kl = 1e-5 / ((double)pb.pl[j] * pb.pl[j]);
    worst = fmax(worst, fabs(rhs[j] - x[j]) / kl);
  }
  ck_assert_msg(worst < 1e-8, "worst error %.3g of the degree's sigma", worst);
  free(x); free(nmat); free(rhs); free(sigma);
  field_problem_free(&pb);
}
END_TEST

/* 50 realisations of white noise (time domain, per-sample sigma = ASD
 * sqrt(1/(2 dt))): the empirical degree RMS of the errors matches rms_l
 * to 10 % at every degree (degree 6, 2 one-day arcs at 30 s). */
START_TEST(monte_carlo_matches_formal_errors) {
  const double asd = 1e-11;
  field_problem pb = problem("O2", 6, 86400, 30, 2, asd);
  size_t u = pb.nunknowns, n = pb.nsamples;
  double *nmat = calloc(u * u, sizeof *nmat), *love = calloc(7, sizeof *love);
  double *rhs = malloc(u * sizeof *rhs), *noise = malloc(n * sizeof *noise);
  double *work = malloc(u * u * sizeof *work), *sigma = malloc(u * sizeof *sigma);
  double *sum2 = calloc(7, sizeof *sum2), cond;
  field_timing tm = {0};
  for (int a = 0; a < pb.narcs; a++)
    ck_assert_int_eq(field_arc_accumulate(&pb, a, nmat, NULL, NULL, NULL, &tm), 0);
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(r, 42);
  double sd = asd * sqrt(1.0 / (2.0 * pb.s.step));
  const int K = 50;
  for (int k = 0; k < K; k++) {
    memset(rhs, 0, u * sizeof *rhs);
    double *zero = calloc(u * u, sizeof *zero);
    for (int a = 0; a < pb.narcs; a++) {
      for (size_t i = 0; i < n; i++) noise[i] = gsl_ran_gaussian(r, sd);
      ck_assert_int_eq(field_arc_accumulate(&pb, a, zero, rhs, NULL, noise, &tm), 0);
    }
    free(zero);
    memcpy(work, nmat, u * u * sizeof *work);
    ck_assert_int_eq(field_solve(u, work, rhs, sigma, &cond), 0);
    for (size_t j = 0; j < u; j++) sum2[pb.pl[j]] += rhs[j] * rhs[j];
  }
  field_result res = {0};
  res.sigma = sigma;
  ck_assert_int_eq(field_summarise(&pb, love, 0.01, &res), 0);
  for (int l = 2; l <= 6; l++) {
    double emp = sqrt(sum2[l] / (K * (2.0 * l + 1)));
    ck_assert_rel(emp, res.rms[l - 2], 0.10);
  }
  res.sigma = NULL;
  field_result_free(&res);
  gsl_rng_free(r);
  free(nmat); free(love); free(rhs); free(noise); free(work); free(sigma); free(sum2);
  field_problem_free(&pb);
}
END_TEST

/* White noise: the Fourier-domain normals (DC dropped, an odd number of
 * samples so there is no Nyquist bin) equal the time-domain least
 * squares with a bias per arc, sum (g - mean g)(g - mean g)^T / sigma^2,
 * sigma^2 = ASD^2 / (2 dt), to 1e-9 of the largest diagonal entry. */
START_TEST(white_noise_equals_time_domain_fit) {
  const double asd = 2e-11;
  field_problem pb = problem("O2", 8, 2879 * 30.0, 30, 2879 * 30.0 / 86400, asd);
  size_t u = pb.nunknowns, n = pb.nsamples;
  ck_assert_uint_eq(n % 2, 1);
  double *nf = calloc(u * u, sizeof *nf), *g = malloc(n * u * sizeof *g);
  field_timing tm = {0};
  ck_assert_int_eq(field_arc_accumulate(&pb, 0, nf, NULL, NULL, NULL, &tm), 0);
  sphharm_ws w;
  ck_assert_int_eq(sphharm_alloc(&w, 8), 0);
  size_t nc = 3 * sphharm_count(8);
  double *ga = malloc(2 * nc * sizeof *ga), *gsa = malloc(2 * nc * sizeof *gsa);
  double *gb = ga + nc, *gsb = gsa + nc;
  for (size_t k = 0; k < n; k++) {
    double xa[3], xb[3], e[3], t = (double)k * pb.s.step;
    field_position(&pb, pb.links[0].at, t, xa);
    field_position(&pb, pb.links[0].from, t, xb);
    double d = dist(xa, xb);
    for (int c = 0; c < 3; c++) e[c] = (xb[c] - xa[c]) / d;
    sphharm_gradient(&w, SIM3D_GM, RE, xa, 2, ga, gsa);
    sphharm_gradient(&w, SIM3D_GM, RE, xb, 2, gb, gsb);
    for (size_t j = 0; j < u; j++) {
      size_t i = 3 * sphharm_index(pb.pl[j], pb.pm[j]);
      const double *A = (pb.ps[j] ? gsa : ga) + i, *B = (pb.ps[j] ? gsb : gb) + i;
      g[j * n + k] = e[0] * (B[0] - A[0]) + e[1] * (B[1] - A[1]) + e[2] * (B[2] - A[2]);
    }
  }
  for (size_t j = 0; j < u; j++) {
    double mean = 0;
    for (size_t k = 0; k < n; k++) mean += g[j * n + k] / (double)n;
    for (size_t k = 0; k < n; k++) g[j * n + k] -= mean;
  }
  double s2 = asd * asd / (2 * pb.s.step), dmax = 0;
  for (size_t j = 0; j < u; j++) dmax = fmax(dmax, nf[j + j * u]);
  for (size_t j = 0; j < u; j++)
    for (size_t i = 0; i <= j; i++) {
      double s = 0;
      for (size_t k = 0; k < n; k++) s += g[i * n + k] * g[j * n + k];
      ck_assert_double_eq_tol(nf[i + j * u], s / s2, 1e-9 * dmax);
    }
  sphharm_free(&w);
  free(ga); free(gsa); free(nf); free(g);
  field_problem_free(&pb);
}
END_TEST

/* The spectra's closed forms for sigma = s0 everywhere: rms_l = s0,
 * geoid_l = R s0 sqrt(2l+1), ewh_l = R rho_ave/(3 rho_w) (2l+1)^1.5 s0
 * /(1 + k_l); cumulative = root-sum-square; the resolution log-linear
 * between the bracketing degrees. */
START_TEST(spectra_closed_forms) {
  field_problem pb = problem("O2", 5, 86400, 30, 1, 1e-11);
  double love[6] = {0, 0, -0.303, -0.194, -0.132, -0.104};
  field_result r = {0};
  const double s0 = 1e-11;
  r.sigma = malloc(pb.nunknowns * sizeof *r.sigma);
  for (size_t j = 0; j < pb.nunknowns; j++) r.sigma[j] = s0;
  double c = RE * FIELD_RHO_AVE / (3 * FIELD_RHO_W), cum = 0, e[6];
  for (int l = 2; l <= 5; l++) {
    e[l] = c * pow(2.0 * l + 1, 1.5) * s0 / (1 + love[l]);
    cum += e[l] * e[l];
  }
  double thr = sqrt(e[2] * e[2] + e[3] * e[3] + 0.5 * e[4] * e[4]);
  ck_assert_int_eq(field_summarise(&pb, love, thr, &r), 0);
  for (int l = 2; l <= 5; l++) {
    ck_assert_rel(r.rms[l - 2], s0, 1e-14);
    ck_assert_rel(r.geoid[l - 2], RE * s0 * sqrt(2.0 * l + 1), 1e-14);
    ck_assert_rel(r.ewh[l - 2], e[l], 1e-14);
  }
  ck_assert_rel(r.cumulative_ewh[3], sqrt(cum), 1e-14);
  double c3 = r.cumulative_ewh[1], c4 = r.cumulative_ewh[2];
  double ls = 3 + (log(thr) - log(c3)) / (log(c4) - log(c3));
  ck_assert_rel(r.resolution_km, 20000.0 / ls, 1e-13);
  ck_assert(ls > 3 && ls < 4);
  ck_assert_int_eq(field_summarise(&pb, love, 1e9, &r), 0);
  ck_assert(isnan(r.resolution_km));
  field_result_free(&r);
  field_problem_free(&pb);
}
END_TEST

START_TEST(love_numbers_interpolate) {
  int deg[] = {0, 2, 4, 200};
  double k[] = {0, -0.3, -0.1, -0.007}, out[401];
  ck_assert_int_eq(field_love_interpolate(deg, k, 4, 400, out), 0);
  ck_assert_rel(out[3], -0.2, 1e-15);
  ck_assert_rel(out[1], -0.15, 1e-15);
  ck_assert_rel(out[200], -0.007, 1e-15);
  ck_assert_rel(out[400], -0.0035, 1e-15);
  int bad[] = {1, 2};
  ck_assert_int_eq(field_love_interpolate(bad, k, 2, 10, out), GSL_EINVAL);
}
END_TEST

/* Degree 30 from one day at 30 s: the ground track is too sparse; the
 * solve says so with the condition number. */
START_TEST(too_short_is_singular) {
  field_problem pb = problem("O2", 30, 86400, 30, 1, 1e-11);
  double love[31] = {0};
  field_result r;
  ck_assert_int_eq(field_run(&pb, love, 0.01, NULL, NULL, &r), GSL_ESING);
  ck_assert(r.condition > 1.0 / FIELD_SINGULAR_RCOND);
  field_result_free(&r);
  field_problem_free(&pb);
}
END_TEST

START_TEST(refuses_bad_settings) {
  georeport_params p;
  registry_defaults(&p);
  engine_formation f = formation("O2");
  field_settings good = {10, 86400, 5, 1, 0, SIM3D_GM, RE, OMEGA}, s;
  field_problem pb;
  s = good; s.degree = 1;
  ck_assert_int_eq(field_problem_init(&pb, &f, &p, &s), GSL_EINVAL);
  s = good; s.degree = 361;
  ck_assert_int_eq(field_problem_init(&pb, &f, &p, &s), GSL_EINVAL);
  s = good; s.step = 0;
  ck_assert_int_eq(field_problem_init(&pb, &f, &p, &s), GSL_EINVAL);
  s = good; s.arc = 45;
  ck_assert_int_eq(field_problem_init(&pb, &f, &p, &s), GSL_EINVAL);
  s = good; s.white_asd = -1;
  ck_assert_int_eq(field_problem_init(&pb, &f, &p, &s), GSL_EINVAL);
  s = good; s.days = 0.5;
  ck_assert_int_eq(field_problem_init(&pb, &f, &p, &s), GSL_EINVAL);
  s = good; s.arc = 50;
  ck_assert_int_eq(field_problem_init(&pb, &f, &p, &s), 0);
  field_problem_free(&pb);
  engine_formation_free(&f);
}
END_TEST

/* Shard k of n encoded into a new buffer (*len bytes). */
static unsigned char *encode_shard(const field_problem *pb, int k, int n,
                                   unsigned long long mission, size_t *len) {
  size_t u = pb->nunknowns;
  double *nmat = calloc(u * u, sizeof *nmat);
  field_timing tm = {0, 0, 0, 0};
  ck_assert_int_eq(field_accumulate(pb, k, n, nmat, NULL, NULL, &tm), 0);
  field_shard_info h;
  memset(&h, 0, sizeof h);
  h.degree = pb->s.degree;
  h.order = FIELD_ORDER_LMCS;
  h.shard = k;
  h.nshards = n;
  h.narcs = pb->narcs;
  h.shard_arcs = field_shard_arcs(k, n, pb->narcs);
  h.mission = mission;
  h.nforms = 1;
  h.nunknowns = u;
  strcpy(h.id[0], "O2");
  h.observations[0] = (unsigned long long)h.shard_arcs * pb->nsamples;
  *len = field_shard_size(&h);
  unsigned char *buf = malloc(*len);
  const double *mats[1] = {nmat};
  field_shard_encode(&h, mats, buf);
  free(nmat);
  return buf;
}

/* Three shards of four arcs (2 + 1 + 1, round robin), encoded, decoded,
 * added and solved: every rms equals the one-process run's to 1e-10
 * (relative; only the order of the additions differs). */
START_TEST(merged_shards_equal_one_process) {
  field_problem pb = problem("O2", 10, 86400, 60, 4, 0);
  double love[11] = {0};
  field_result whole, merged;
  ck_assert_int_eq(field_run(&pb, love, 0.01, NULL, NULL, &whole), 0);
  size_t u = pb.nunknowns;
  double *sum = calloc(u * u, sizeof *sum);
  int arcs = 0;
  for (int k = 1; k <= 3; k++) {
    size_t len;
    unsigned char *buf = encode_shard(&pb, k, 3, 42, &len);
    field_shard_info h;
    ck_assert_int_eq(field_shard_decode(buf, len, &h), 0);
    ck_assert_int_eq(h.shard, k);
    ck_assert_int_eq(h.nshards, 3);
    ck_assert_int_eq(h.degree, 10);
    ck_assert_uint_eq(h.mission, 42);
    ck_assert_str_eq(h.id[0], "O2");
    ck_assert_int_eq(h.shard_arcs, k == 1 ? 2 : 1);
    ck_assert_uint_eq(h.observations[0], (unsigned long long)h.shard_arcs * 1440);
    arcs += h.shard_arcs;
    field_shard_add(buf, &h, 0, sum);
    free(buf);
  }
  ck_assert_int_eq(arcs, 4);
  memset(&merged, 0, sizeof merged);
  ck_assert_int_eq(field_finish(&pb, sum, love, 0.01, &merged), 0);
  for (int l = 2; l <= 10; l++) ck_assert_rel(merged.rms[l - 2], whole.rms[l - 2], 1e-10);
  ck_assert_uint_eq(merged.observations, whole.observations);
  free(sum);
  field_result_free(&whole);
  field_result_free(&merged);
  field_problem_free(&pb);
}
END_TEST

/* A shard cut short, a flipped byte, a foreign file: refused, each with
 * its own status. */
START_TEST(shard_decode_refuses_damage) {
  field_problem pb = problem("O2", 4, 3000, 30, 1, 1e-11);
  size_t len;
  unsigned char *buf = encode_shard(&pb, 1, 1, 7, &len);
  field_shard_info h;
  ck_assert_uint_eq(len, 64 + 32 + 21 * 22 / 2 * 8 + 4);
  ck_assert_int_eq(field_shard_decode(buf, len, &h), 0);
  ck_assert_int_eq(field_shard_decode(buf, len - 1, &h), GSL_EBADLEN);
  ck_assert_int_eq(field_shard_decode(buf, 40, &h), GSL_EBADLEN);
  buf[len / 2] ^= 0x10;
  ck_assert_int_eq(field_shard_decode(buf, len, &h), GSL_ESANITY);
  buf[len / 2] ^= 0x10;
  buf[len - 1] ^= 0x01;
  ck_assert_int_eq(field_shard_decode(buf, len, &h), GSL_ESANITY);
  buf[len - 1] ^= 0x01;
  buf[8] = 2; /* version */
  ck_assert_int_eq(field_shard_decode(buf, len, &h), GSL_EINVAL);
  buf[8] = 1;
  buf[0] = 'X';
  ck_assert_int_eq(field_shard_decode(buf, len, &h), GSL_EINVAL);
  free(buf);
  field_problem_free(&pb);
}
END_TEST

/* The mission hash follows everything that shapes the normals. */
START_TEST(mission_hash_follows_the_run) {
  georeport_params p;
  registry_defaults(&p);
  const char *ids[1] = {"O2"};
  field_problem a = problem("O2", 4, 3000, 30, 1, 0);
  field_problem b = problem("O2", 4, 3000, 30, 1, 0);
  field_problem c = problem("O2", 4, 3000, 20, 1, 0);
  unsigned long long ha = field_mission_hash(&p, &a, ids, 1);
  ck_assert_uint_eq(ha, field_mission_hash(&p, &b, ids, 1));
  ck_assert_uint_ne(ha, field_mission_hash(&p, &c, ids, 1));
  p.h += 1.0;
  ck_assert_uint_ne(ha, field_mission_hash(&p, &a, ids, 1));
  /* FNV-1a 64 test vector: "a". */
  ck_assert_uint_eq(field_fnv1a(FIELD_FNV_OFFSET, "a"), 0xaf63dc4c8601ec8cULL);
  field_problem_free(&a);
  field_problem_free(&b);
  field_problem_free(&c);
}
END_TEST

int main(void) {
  gsl_set_error_handler_off();
  Suite *s = suite_create("field");
  TCase *tc = tcase_create("core");
  tcase_set_timeout(tc, 120);
  tcase_add_test(tc, geometry_follows_the_formation);
  tcase_add_test(tc, closed_loop_recovers_kaula_field);
  tcase_add_test(tc, monte_carlo_matches_formal_errors);
  tcase_add_test(tc, white_noise_equals_time_domain_fit);
  tcase_add_test(tc, spectra_closed_forms);
  tcase_add_test(tc, love_numbers_interpolate);
  tcase_add_test(tc, too_short_is_singular);
  tcase_add_test(tc, refuses_bad_settings);
  tcase_add_test(tc, merged_shards_equal_one_process);
  tcase_add_test(tc, shard_decode_refuses_damage);
  tcase_add_test(tc, mission_hash_follows_the_run);
  suite_add_tcase(s, tc);
  return testutil_run(s);
}
