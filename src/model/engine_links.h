/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* A formation's output as a combination of its raw links: the
 * (link, coefficient, delay) terms the formation engine flattens, for
 * models that compute each link's signal themselves (--field, issue 10).
 * The engine's 1D signal of a raw link is 2 (a_lead - a_trail); a caller
 * supplying the line-of-sight acceleration difference d_m(t) of raw link
 * m gets the formation's observable as sum_k coef_k d_{link_k}(t -
 * delay_k), half the engine's signal. */
#ifndef GEOREPORT_ENGINE_LINKS_H
#define GEOREPORT_ENGINE_LINKS_H
#include "model/engine.h"

#define ENGINE_LINKS_MAX_TERMS 512

typedef struct {
  int meas;        /* raw measurement index into def.meas               */
  double coef;     /* weight                                             */
  double delay;    /* seconds, true light, transit and drift times       */
} engine_link_term;

typedef struct {
  int nsats;
  double x[FORMATION_MAX_SATS];  /* distance behind the leader [m]        */
  int nterms;
  engine_link_term term[ENGINE_LINKS_MAX_TERMS]; /* merged: distinct
                                                    (meas, delay) pairs   */
} engine_links;

/* Flattens f's output combination at parameters p.  Returns 0, or
 * GSL_EINVAL when the combination has more than ENGINE_LINKS_MAX_TERMS
 * distinct terms. */
int engine_link_terms(const engine_formation *f, const georeport_params *p,
                      engine_links *out);

#endif
