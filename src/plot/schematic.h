/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Schematic drawings (src/plot/schematic_*.c): the paper's diagrams, drawn
 * into a rectangle of a cairo_t with a theme.  "formation" and
 * "multscheme" are generated from formation definitions (formation.h);
 * the others are fixed diagrams labelled from the parameters when given.
 *
 * Kinds:
 *   formation          one formation: satellites along track with masses,
 *                      lasers, links (round trip <->, one way ->),
 *                      accelerometers, the point mass M and the height h
 *   multscheme         fig:multscheme: O2, T3, T3-DM, T6-DM, S2 with the
 *                      noises each removes
 *   geometry           fig:scheme a: two satellites over a point mass
 *   measurement-chain  fig:scheme b: the GRACE-FO chain, noises coloured
 *   tdi-paths          fig:tdisuper a: true / one-laser / TDI paths
 *   optical-loss       fig:sn_mech: diverging beam, aperture, offset d(L)
 *   six-sat-drift      fig:sixsatdrift: three A-B pairs drifting */
#ifndef GEOREPORT_SCHEMATIC_H
#define GEOREPORT_SCHEMATIC_H
#include <stddef.h>
#include <cairo.h>
#include "model/formation.h"
#include "model/params.h"
#include "plot/theme.h"

/* flags */
#define SCHEMATIC_NOISES 1u      /* formation: list the noises it removes */
#define SCHEMATIC_NO_GROUND 2u   /* formation: no point mass / height     */
#define SCHEMATIC_NO_LABELS 4u   /* formation: no symbol label            */

typedef struct {
  const formation_def *formation; /* "formation": required               */
  const georeport_params *p;      /* optional: values in labels (h, L12) */
  unsigned flags;
} schematic_args;

/* Noises a formation removes (bits), derived from its data:
 * tdi -> laser phase noise; accelerometers on every satellite -> both
 * NG terms (measured, at the price of a0); no accelerometers and
 * satellites of different mass -> a0 and the stationary NG; a
 * measurement whose ng_residual is a short distance (not "arm": the close
 * pairs of T6-DM) -> the non-stationary NG too; squeezed -> quantum noise
 * reduced (never removed). */
#define SCHEMATIC_RM_LASER 1u
#define SCHEMATIC_RM_A0 2u
#define SCHEMATIC_RM_NG_STAT 4u
#define SCHEMATIC_RM_NG_NONSTAT 8u
#define SCHEMATIC_RM_QN 16u
unsigned schematic_removed_noises(const formation_def *f);

/* Where the "formation" drawing puts the satellites of f, in the box
 * (x, y, w, h) of its design units (420 x 150 for the kind alone):
 * along track to scale with the formation's own positions for p (NULL:
 * the defaults), the leader (position 0) on the right, the direction of
 * flight; satellites at one position (the close pairs of T6-DM) stacked
 * across track.  Positions and masses are the engine's
 * (engine_satellites), with every symbol formations may use. */
typedef struct {
  int nsats;
  double pos[FORMATION_MAX_SATS];  /* distance behind the leader [m] */
  double mass[FORMATION_MAX_SATS]; /* relative mass                  */
  double x[FORMATION_MAX_SATS], y[FORMATION_MAX_SATS]; /* centres     */
  int stacked[FORMATION_MAX_SATS]; /* one of a close pair            */
  int maxn;                        /* most satellites at a position  */
  double left, right, track;       /* the along-track span, its height */
} schematic_layout;
/* 0, or PLOT_EINVAL with a message naming the formation and satellite
 * when an expression does not compile or a value is not finite. */
int schematic_formation_layout(const formation_def *f,
                               const georeport_params *p, unsigned flags,
                               double x, double y, double w, double h,
                               schematic_layout *out, char *err,
                               size_t errlen);

/* Where the "six-sat-drift" drawing puts the close pairs of f (the
 * satellites "A<j>" / "B<j>" of T6-DM): x[j-1] is the along-track centre
 * of pair j in [left, right] [design units], from
 * schematic_formation_layout, so pair 1 (the leader) is on the right, the
 * direction of flight, as in "multscheme"; *npairs of them (1..3).
 * Returns 0, or PLOT_EINVAL with a message in err when f has no pair
 * "A1" or its layout fails. */
int schematic_drift_pairs(const formation_def *f, const georeport_params *p,
                          double left, double right, double x[3],
                          int *npairs, char *err, size_t errlen);

/* Draws kind into the rectangle (x, y, w, h) [pt].  Returns 0, or
 * PLOT_EINVAL (2) for an unknown kind, a missing formation or a
 * formation whose layout fails (above), with a message in err. */
int schematic_draw(cairo_t *cr, const theme *t, const char *kind,
                   const schematic_args *a, double x, double y, double w,
                   double h, char *err, size_t errlen);
/* What schematic_draw would evaluate, without drawing: the layouts of
 * the formations kind shows, for a->p.  0, or PLOT_EINVAL with the same
 * message schematic_draw would give, so that a caller can refuse a bad
 * formation before it writes anything. */
int schematic_check(const char *kind, const schematic_args *a, char *err,
                    size_t errlen);
/* 1 if kind is one of the names above. */
int schematic_kind_valid(const char *kind);
/* Kinds by index (0 .. count-1), and a one-line description. */
int schematic_kind_count(void);
const char *schematic_kind_name(int i);
const char *schematic_kind_title(int i);
/* Natural aspect ratio (width / height) of a kind, for page layout. */
double schematic_kind_aspect(const char *kind);

#endif
