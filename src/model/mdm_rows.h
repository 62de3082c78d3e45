/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Transfers remembered across the integrals of one search.
 *
 * Every transfer of a bound reads f only through w times its delays
 * (engine_transfers).  The searches change one parameter at a time: a
 * noise constant (the requirements) leaves the delays alone, and both arms
 * (the optimal separation) scale all of them by one factor s in a
 * homogeneous formation (positions and delays proportional to L12 = L23,
 * every built-in one).  Then in x = f T, T the longest signal delay, the
 * transfers are one function for the whole search, and so are the quick
 * rule's nodes: its break points are multiples of 1/T.  The rows keep
 * |H|^2 at each node of each panel, keyed by the panel's ends in x, and
 * an integral takes from them what an earlier one computed: 60 % of an
 * evaluation (the sines, cosines and series); the spectra (K0, the noise
 * shapes and levels) are still evaluated at the bound's own f.
 *
 * The rows compare every bound with the first one they saw, term by term
 * (coefficients equal, delays s times): a bound that is not the first one
 * scaled gets no rows and is integrated directly, so they can never give a
 * transfer of a different formation. */
#ifndef GEOREPORT_MDM_ROWS_H
#define GEOREPORT_MDM_ROWS_H
#include <gsl/gsl_integration.h>

#include "model/engine.h"

typedef struct mdm_rows mdm_rows;

mdm_rows *mdm_rows_new(void);
void mdm_rows_free(mdm_rows *r);
/* Forgets the first bound and every panel: the next bound is the first. */
void mdm_rows_clear(mdm_rows *r);

/* 1 when b is the first bound the rows saw with its delays scaled (the
 * first bound itself included): its integrals may use them. */
int mdm_rows_fit(mdm_rows *r, const engine_bound *b);

/* The transfers (t->n rows of b->nsrc + 1 values, engine_transfers) at
 * the nodes of t on [ua, ub] (ln f) of a bound that fits: remembered, or
 * computed now and kept.  NULL when out of memory (integrate directly). */
const double *mdm_rows_panel(mdm_rows *r, const engine_bound *b, double ua,
                             double ub, const gsl_integration_glfixed_table *t);
/* The transfers at one node (f = e^u) of a bound that fits, for the
 * adaptive rule, whose nodes are not panels: remembered by x, or computed
 * now and kept, in rows that keep points.  NULL: they do not, or out of
 * memory.  Within one search the adaptive rule's nodes do not come back
 * (hashing them cost --print 3 %); from call to call they do (the
 * interactive view's memo: its optima's MDMs at 1e-8, 19 % of a
 * keystroke's searches). */
const double *mdm_rows_point(mdm_rows *r, const engine_bound *b, double u);
void mdm_rows_keep_points(mdm_rows *r);

#endif
