/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The recovery problem of one formation: settings checked, the
 * unknowns' order, the satellites' lags along the orbit, the links and
 * their combination (from the formation engine), the noise PSD per bin
 * (the engine's total S_T / 4, or white). */
#include "field/field.h"

#include "config/registry.h"

#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static int settings_ok(const field_settings *s) {
  if (s->degree < FIELD_MIN_DEGREE || s->degree > FIELD_MAX_DEGREE) return 0;
  if (!(s->step > 0.0) || !(s->arc > 0.0) || !(s->days > 0.0)) return 0;
  if (!(s->white_asd >= 0.0) || !isfinite(s->white_asd)) return 0;
  if (!(s->arc / s->step >= FIELD_MIN_SAMPLES)) return 0;
  return s->days * 86400.0 / s->arc >= 1.0 - 1e-9;
}

static int order_unknowns(field_problem *pb) {
  int N = pb->s.degree;
  pb->nunknowns = (size_t)(N + 1) * (size_t)(N + 1) - 4;
  pb->pl = malloc(pb->nunknowns * sizeof *pb->pl);
  pb->pm = malloc(pb->nunknowns * sizeof *pb->pm);
  pb->ps = malloc(pb->nunknowns * sizeof *pb->ps);
  if (!pb->pl || !pb->pm || !pb->ps) return GSL_ENOMEM;
  size_t j = 0;
  for (int l = 2; l <= N; l++)
    for (int m = 0; m <= l; m++)
      for (int s = 0; s <= (m > 0); s++, j++) {
        pb->pl[j] = l;
        pb->pm[j] = m;
        pb->ps[j] = s;
      }
  return GSL_SUCCESS;
}

/* Satellites sorted by their distance behind the leader; each trails
 * the one ahead by the angle whose chord is the distance between them. */
static int place_satellites(field_problem *pb, const engine_links *el) {
  int idx[FORMATION_MAX_SATS];
  if (el->nsats < 2) return GSL_EINVAL;
  pb->nsats = el->nsats;
  for (int s = 0; s < el->nsats; s++) idx[s] = s;
  for (int i = 1; i < el->nsats; i++)
    for (int k = i; k > 0 && el->x[idx[k]] < el->x[idx[k - 1]]; k--) {
      int t = idx[k];
      idx[k] = idx[k - 1];
      idx[k - 1] = t;
    }
  double lag = 0.0;
  pb->lag[idx[0]] = 0.0;
  for (int i = 1; i < el->nsats; i++) {
    double d = el->x[idx[i]] - el->x[idx[i - 1]];
    if (d > 2.0 * pb->semi_major) return GSL_EINVAL;
    lag += 2.0 * asin(d / (2.0 * pb->semi_major));
    pb->lag[idx[i]] = lag;
  }
  return GSL_SUCCESS;
}

/* The distinct raw links of the combination, each of nonzero length. */
static int collect_links(field_problem *pb, const engine_formation *f,
                         const engine_links *el) {
  int link_of[FORMATION_MAX_MEAS];
  for (int m = 0; m < FORMATION_MAX_MEAS; m++) link_of[m] = -1;
  pb->nlinks = pb->nterms = 0;
  for (int k = 0; k < el->nterms; k++) {
    int m = el->term[k].meas;
    if (link_of[m] < 0) {
      field_link L = {f->meas_at[m], f->meas_from[m]};
      if (pb->lag[L.at] == pb->lag[L.from]) return GSL_EINVAL;
      link_of[m] = pb->nlinks;
      pb->links[pb->nlinks++] = L;
    }
    field_term t = {link_of[m], el->term[k].coef, el->term[k].delay};
    pb->terms[pb->nterms++] = t;
  }
  return pb->nterms > 0 ? GSL_SUCCESS : GSL_EINVAL;
}

/* The engine's noise at bins 1..nbins of an arc of n samples: the total
 * PSD into total (may be NULL), each kind's into kind[k] (NULL: none
 * wanted), both over 4 (the 1D model's S_T belongs to twice the
 * line-of-sight difference). */
static int bin_spectra(const engine_formation *f, const georeport_params *p, size_t n,
                       double step, size_t nbins, double *total,
                       double *const kind[NOISE_COUNT]) {
  engine_bound b;
  int status = engine_bind(f, p, &b);
  if (status) return status;
  for (size_t k = 1; k <= nbins; k++) {
    engine_point pt;
    double S = engine_eval(&b, (double)k / ((double)n * step), &pt);
    if (total) total[k] = S / 4.0;
    for (int i = 0; i < NOISE_COUNT && kind; i++)
      if (kind[i]) kind[i][k] = pt.psd[i] / 4.0;
  }
  engine_bound_free(&b);
  return GSL_SUCCESS;
}

static int psd_ok(const field_problem *pb) {
  for (size_t k = 1; k <= pb->nbins; k++)
    if (!(pb->psd[k] > 0.0) || !isfinite(pb->psd[k])) return GSL_EDOM;
  return GSL_SUCCESS;
}

static int alloc_psd(field_problem *pb) {
  pb->nbins = (pb->nsamples - 1) / 2;
  pb->psd = malloc((pb->nbins + 1) * sizeof *pb->psd);
  if (!pb->psd) return GSL_ENOMEM;
  pb->psd[0] = 0.0;
  return GSL_SUCCESS;
}

/* The PSD per bin: white, or the formation's. */
static int noise_psd(field_problem *pb, const engine_formation *f,
                     const georeport_params *p) {
  int status = alloc_psd(pb);
  if (status) return status;
  if (pb->s.white_asd > 0.0) {
    for (size_t k = 1; k <= pb->nbins; k++)
      pb->psd[k] = pb->s.white_asd * pb->s.white_asd;
    return GSL_SUCCESS;
  }
  status = bin_spectra(f, p, pb->nsamples, pb->s.step, pb->nbins, pb->psd, NULL);
  return status ? status : psd_ok(pb);
}

/* Everything but the noise: settings, orbit, unknowns, satellites, links. */
static int problem_geometry(field_problem *pb, const engine_formation *f,
                            const georeport_params *p, const field_settings *s) {
  memset(pb, 0, sizeof *pb);
  if (!settings_ok(s)) return GSL_EINVAL;
  pb->s = *s;
  pb->semi_major = s->radius + p->h;
  pb->inclination = p->inclination;
  pb->mean_motion = sqrt(s->gm / (pb->semi_major * pb->semi_major *
                                  pb->semi_major));
  pb->nsamples = (size_t)floor(s->arc / s->step + 1e-9);
  pb->narcs = (int)floor(s->days * 86400.0 / s->arc + 1e-9);
  engine_links el;
  int status = order_unknowns(pb);
  if (!status) status = engine_link_terms(f, p, &el);
  if (!status) status = place_satellites(pb, &el);
  if (!status) status = collect_links(pb, f, &el);
  return status;
}

int field_problem_init(field_problem *pb, const engine_formation *f,
                       const georeport_params *p, const field_settings *s) {
  int status = problem_geometry(pb, f, p, s);
  if (!status) status = noise_psd(pb, f, p);
  if (status) field_problem_free(pb);
  return status;
}

void field_problem_free(field_problem *pb) {
  free(pb->pl);
  free(pb->pm);
  free(pb->ps);
  free(pb->psd);
  pb->pl = pb->pm = pb->ps = NULL;
  pb->psd = NULL;
}

/* Inertial r = a (cos u, sin u cos i, sin u sin i), node on x; the
 * Earth-fixed frame is rotated by omega t about z. */
void field_position(const field_problem *pb, int sat, double t, double x[3]) {
  double u = pb->mean_motion * t - pb->lag[sat];
  double a = pb->semi_major, ci = cos(pb->inclination), si = sin(pb->inclination);
  double xi = a * cos(u), yi = a * sin(u) * ci, zi = a * sin(u) * si;
  double th = pb->s.omega * t, c = cos(th), s = sin(th);
  x[0] = c * xi + s * yi;
  x[1] = -s * xi + c * yi;
  x[2] = zi;
}

/* The parameters only the signal and the MDM read. */
static const char *const signal_only[] = {"M", "G", "disc_radius", "fmin", "fmax"};

/* The noise constants: kind's PSD is proportional to the square of the
 * one its model uses (the accelerometers' a0; the lasers' xT or xc by
 * lpn_model, the left-over after TDI included). */
static const struct {
  const char *name;
  int kind;
} constants[] = {{"a0", NOISE_AN}, {"xT", NOISE_LPN}, {"xc", NOISE_LPN}};
#define NCONSTANTS (sizeof constants / sizeof constants[0])

/* The kinds whose constants no expression of f reads. */
static void scaled_kinds(const engine_formation *f, int scaled[NOISE_COUNT]) {
  for (int k = 0; k < NOISE_COUNT; k++) scaled[k] = 0;
  for (size_t c = 0; c < NCONSTANTS; c++) scaled[constants[c].kind] = 1;
  for (size_t c = 0; c < NCONSTANTS; c++)
    if (engine_reads_param(f, constants[c].name)) scaled[constants[c].kind] = 0;
}

int field_inputs_init(field_inputs *in, const engine_formation *f) {
  memset(in, 0, sizeof *in);
  if (registry_count() > FIELD_MAX_PARAMS) return GSL_EINVAL;
  int *scaled = in->scaled;
  scaled_kinds(f, scaled);
  in->n = (int)registry_count();
  for (int i = 0; i < in->n; i++) {
    const char *name = registry_at((size_t)i)->name;
    in->read[i] = 1;
    for (size_t k = 0; k < sizeof signal_only / sizeof *signal_only; k++)
      if (strcmp(name, signal_only[k]) == 0) in->read[i] = (unsigned char)engine_reads_param(f, name);
    for (size_t c = 0; c < NCONSTANTS; c++)
      if (strcmp(name, constants[c].name) == 0) in->constant[i] = (unsigned char)scaled[constants[c].kind];
  }
  return GSL_SUCCESS;
}

int field_inputs_equal(const field_inputs *in, const georeport_params *a,
                       const georeport_params *b, int but_constants) {
  for (int i = 0; i < in->n; i++) {
    const registry_param *r = registry_at((size_t)i);
    if (!in->read[i] || (but_constants && in->constant[i])) continue;
    double x = registry_get(a, r), y = registry_get(b, r);
    if (memcmp(&x, &y, sizeof x) != 0) return 0;
  }
  return 1;
}

/* The scale of kind's unit PSD at p: its constant squared, or 1. */
static double kind_scale(const field_inputs *in, const georeport_params *p, int kind) {
  if (!in->scaled[kind]) return 1.0;
  if (kind == NOISE_AN) return p->a0 * p->a0;
  if (kind != NOISE_LPN) return 1.0;
  double x = p->lpn_model == LPN_THERMAL ? p->xT : p->xc;
  return x * x;
}

int field_noise_init(field_noise *nz, const field_inputs *in, const engine_formation *f,
                     const georeport_params *p, const field_settings *s) {
  memset(nz, 0, sizeof *nz);
  if (!settings_ok(s)) return GSL_EINVAL;
  nz->p = *p;
  nz->nsamples = (size_t)floor(s->arc / s->step + 1e-9);
  nz->nbins = (nz->nsamples - 1) / 2;
  nz->step = s->step;
  georeport_params unit = *p;
  if (in->scaled[NOISE_AN]) unit.a0 = 1.0;
  if (in->scaled[NOISE_LPN]) unit.xT = unit.xc = 1.0;
  for (int k = 0; k < NOISE_COUNT; k++)
    if (!(nz->psd[k] = calloc(nz->nbins + 1, sizeof *nz->psd[k]))) return GSL_ENOMEM;
  return bin_spectra(f, &unit, nz->nsamples, s->step, nz->nbins, NULL, nz->psd);
}

void field_noise_free(field_noise *nz) {
  for (int k = 0; k < NOISE_COUNT; k++) free(nz->psd[k]);
  memset(nz, 0, sizeof *nz);
}

/* engine_eval's total, the kinds in its order. */
int field_problem_init_noise(field_problem *pb, const engine_formation *f,
                             const georeport_params *p, const field_settings *s,
                             const field_inputs *in, const field_noise *nz) {
  int status = problem_geometry(pb, f, p, s);
  if (!status) status = alloc_psd(pb);
  if (!status && s->white_asd > 0.0) {
    for (size_t k = 1; k <= pb->nbins; k++) pb->psd[k] = s->white_asd * s->white_asd;
  } else if (!status && (nz->nsamples != pb->nsamples || nz->step != s->step)) {
    status = GSL_EBADLEN;
  } else if (!status) {
    double c[NOISE_COUNT];
    for (int k = 0; k < NOISE_COUNT; k++) c[k] = kind_scale(in, p, k);
    for (size_t j = 1; j <= pb->nbins; j++) {
      double S = 0.0;
      for (int k = 0; k < NOISE_COUNT; k++) S += c[k] * nz->psd[k][j];
      pb->psd[j] = S;
    }
    status = psd_ok(pb);
  }
  if (status) field_problem_free(pb);
  return status;
}
