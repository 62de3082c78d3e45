/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The fixture the 3D-simulation tests share: default parameters with
 * 100 km arms and the built-in degree-10 field as the prior. */
#ifndef GEOREPORT_SIM3D_FIXTURE_H
#define GEOREPORT_SIM3D_FIXTURE_H
#include "config/registry.h"
#include "sim3d/sim3d.h"

static georeport_params params;
static sim3d_field prior;

static void setup(void) {
  registry_defaults(&params);
  params.L12 = params.L23 = 100e3;
  sim3d_field_default(&prior, 10, 1);
}

static void teardown(void) { sim3d_field_free(&prior); }

#endif
