/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The MDM bridge (issue 11): the point mass of minmass read in the units
 * of the field, as the equivalent water height (EWH) of that mass spread
 * evenly over a disc (doc/model.md, "Figures of merit"). */
#include "model/mdm.h"

#include <math.h>

#include "field/field.h"

double mdm_ewh(double mass, double radius) {
  return mass / (FIELD_RHO_W * M_PI * radius * radius);
}
