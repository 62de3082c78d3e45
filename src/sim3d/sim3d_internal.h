/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Shared between the sim3d_*.c files only. */
#ifndef GEOREPORT_SIM3D_INTERNAL_H
#define GEOREPORT_SIM3D_INTERNAL_H
#include <gsl/gsl_fft_halfcomplex.h>
#include <gsl/gsl_fft_real.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_odeiv2.h>
#include <gsl/gsl_vector.h>
#include <math.h>
#include "sim3d/sim3d.h"

/* sim3d_sampling.c: integrates sys from t = 0 with rk8pd and calls
 * store(k, y, ctx) at t = k step, k = 0 .. n-1; substeps > 0 fixed steps
 * per sample, 0 adaptive to tol.  y: the initial state, then the last. */
typedef void (*sim3d_store_fn)(size_t k, const double *y, void *ctx);
int sim3d_integrate_samples(gsl_odeiv2_system *sys, double *y, size_t n,
                            double step, int substeps,
                            const sim3d_tolerance *tol, sim3d_store_fn store,
                            void *ctx);
/* floor(arc / step) + 1 samples, t = 0 included. */
size_t sim3d_sample_count(double arc, double step);
/* The fixed steps per sample of the estimation's propagations (see
 * sim3d_tolerance): the same step sequence for every propagation of a
 * case makes the integration error a smooth function of the parameters,
 * so that it cancels between truth and model (adaptive steps left a
 * floor of 1e-10 relative in a one-day estimate). */
int sim3d_fixed_substeps(const sim3d_tolerance *tol, double step);

/* f0 (uninitialised) = prior without its central term C00, which the
 * propagators take analytically; unit (uninitialised) = coefficient k = 1
 * alone, of degree k->n.  Both to be freed. */
int sim3d_split_field(const sim3d_field *prior, const sim3d_coef *k,
                      sim3d_field *f0, sim3d_field *unit);

/* The arguments of a propagation in field prior + dc x coefficient k
 * checked (GSL_EINVAL), then sim3d_split_field. */
int sim3d_propagation_fields(const sim3d_field *prior, const sim3d_coef *k,
                             int nsat, double arc, double step,
                             sim3d_field *f0, sim3d_field *unit);

/* sim3d_lsq.c: least squares on a Jacobian (n x np, row-major). */
typedef struct {
  gsl_matrix *qr;              /* QR of the column-scaled Jacobian   */
  gsl_vector *tau, *scale;
} sim3d_lsq;
int sim3d_lsq_factor(sim3d_lsq *q, const double *jac, size_t n, size_t np);
/* gain (n): parameter 0 of the solution is gain . y. */
int sim3d_lsq_gain(const sim3d_lsq *q, double *gain);
/* dx (np): the least-squares solution for data y (n). */
int sim3d_lsq_solve(const sim3d_lsq *q, const double *y, double *dx);
void sim3d_lsq_free(sim3d_lsq *q);

/* The FFT tables of sim3d_colored.c, shared with sim3d_gls.c. */
struct sim3d_colored {
  size_t n;
  gsl_fft_real_wavetable *real;
  gsl_fft_halfcomplex_wavetable *hc;
  gsl_fft_real_workspace *work;
};

/* Earth-fixed <-> inertial: rotation by -/+ omega t about z. */
static inline void sim3d_to_fixed(double ct, double st, const double *x,
                                  double *xe) {
  xe[0] = ct * x[0] + st * x[1];
  xe[1] = -st * x[0] + ct * x[1];
  xe[2] = x[2];
}
static inline void sim3d_to_inertial(double ct, double st, const double *xe,
                                     double *x) {
  x[0] = ct * xe[0] - st * xe[1];
  x[1] = st * xe[0] + ct * xe[1];
  x[2] = xe[2];
}
static inline double sim3d_dot3(const double *a, const double *b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

#endif
