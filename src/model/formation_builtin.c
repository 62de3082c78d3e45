/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The paper's formations, as data.  Each is satellites, measured links and
 * a combination of delayed, weighted measurements; the engine derives every
 * transfer function from this alone.  Delays use the symbols of
 * formation.h (T = light, S = transit, D = drift times). */
#include <string.h>

#include "model/formation.h"

#define SAT(id_, pos_, laser_, acc_) \
  { .id = id_, .position = pos_, .laser = laser_, .accelerometer = acc_ }
#define RT(id_, at_, from_) \
  { .id = id_, .kind = MEAS_ROUND_TRIP, .at = at_, .from = from_ }
#define OW(id_, at_, from_) \
  { .id = id_, .kind = MEAS_ONE_WAY, .at = at_, .from = from_ }
#define TERM(c_, m_, d_) { .coef = c_, .meas = m_, .delay = d_ }

/* The single-laser combination of TDIcomb with the laser on satellite 2,
 * and its mirror images of apen:altlpnfree (laser on 1 or 3). */
#define COMB_L2(m21, m23)                                        \
  TERM("1", m21, ""), TERM("-1", m23, ""), TERM("-1", m21, "2*T23"), \
      TERM("1", m23, "2*T12")
#define COMB_L1(m12, m13)                                        \
  TERM("1", m12, ""), TERM("-1", m13, ""), TERM("-1", m12, "2*T13"), \
      TERM("1", m13, "2*T12")
#define COMB_L3(m32, m31)                                        \
  TERM("1", m32, ""), TERM("-1", m31, ""), TERM("-1", m32, "2*T13"), \
      TERM("1", m31, "2*T23")

static const formation_def o2 = {
    .id = "O2", .symbol = "alpha^O_2",
    .name = "original two-satellite formation (GRACE-FO)",
    .nsats = 2,
    .sats = {SAT("1", "0", "C1", 1), SAT("2", "L12", "", 1)},
    .nmeas = 1, .meas = {RT("12", "1", "2")},
    .nterms = 1, .terms = {TERM("1", "12", "")}};

static const formation_def s2 = {
    .id = "S2", .symbol = "alpha^S_2",
    .name = "two satellites with squeezed light",
    .squeezed = 1, .nsats = 2,
    .sats = {SAT("1", "0", "C1", 1), SAT("2", "L12", "", 1)},
    .nmeas = 1, .meas = {RT("12", "1", "2")},
    .nterms = 1, .terms = {TERM("1", "12", "")}};

static const formation_def t3 = {
    .id = "T3", .symbol = "alpha^T_3",
    .name = "three satellites, TDI, single laser on the middle one",
    .tdi = 1, .nsats = 3,
    .sats = {SAT("1", "0", "", 1), SAT("2", "L12", "C", 1),
             SAT("3", "L12+L23", "", 1)},
    .nmeas = 2, .meas = {RT("21", "2", "1"), RT("23", "2", "3")},
    .nterms = 4, .terms = {COMB_L2("21", "23")}};

static const formation_def t3_l1 = {
    .id = "T3-L1", .symbol = "alpha^T_3 (L1)",
    .name = "three satellites, TDI, single laser on satellite 1",
    .tdi = 1, .nsats = 3,
    .sats = {SAT("1", "0", "C", 1), SAT("2", "L12", "", 1),
             SAT("3", "L12+L23", "", 1)},
    .nmeas = 2, .meas = {RT("12", "1", "2"), RT("13", "1", "3")},
    .nterms = 4, .terms = {COMB_L1("12", "13")}};

static const formation_def t3_l3 = {
    .id = "T3-L3", .symbol = "alpha^T_3 (L3)",
    .name = "three satellites, TDI, single laser on satellite 3",
    .tdi = 1, .nsats = 3,
    .sats = {SAT("1", "0", "", 1), SAT("2", "L12", "", 1),
             SAT("3", "L12+L23", "C", 1)},
    .nmeas = 2, .meas = {RT("32", "3", "2"), RT("31", "3", "1")},
    .nterms = 4, .terms = {COMB_L3("32", "31")}};

/* AltAccComb: three satellites of masses 1 : r : r^2 without
 * accelerometers, every single-laser combination L1, L2, L3 measured, and
 * Com_k combining them so that the stationary drag cancels. */
#define DM_SATS                                                         \
  .nsats = 3,                                                           \
  .sats = {{.id = "1", .position = "0", .laser = "C1"},                 \
           {.id = "2", .position = "L12", .mass = "mass_ratio",         \
            .laser = "C2"},                                             \
           {.id = "3", .position = "L12+L23",                           \
            .mass = "mass_ratio*mass_ratio", .laser = "C3"}}
#define NG_RT(id_, at_, from_)                                       \
  { .id = id_, .kind = MEAS_ROUND_TRIP, .at = at_, .from = from_, \
    .ng_residual = "arm" }
#define DERIVED(id_, ...)                                                 \
  { .id = id_, .kind = MEAS_DERIVED,                                      \
    .nterms = sizeof((formation_term[]){__VA_ARGS__}) / sizeof(formation_term), \
    .terms = {__VA_ARGS__} }
#define DM_MEAS                                                          \
  .nmeas = 9,                                                            \
  .meas = {NG_RT("12", "1", "2"), NG_RT("13", "1", "3"),                 \
           NG_RT("21", "2", "1"), NG_RT("23", "2", "3"),                 \
           NG_RT("31", "3", "1"), NG_RT("32", "3", "2"),                 \
           DERIVED("L1", COMB_L1("12", "13")),                           \
           DERIVED("L2", COMB_L2("21", "23")),                           \
           DERIVED("L3", COMB_L3("32", "31"))}

static const formation_def t3_dm = {
    .id = "T3-DM", .symbol = "alpha^T_3,DM",
    .name = "three different-mass satellites, stationary drag removed (Com_1)",
    .tdi = 1, DM_SATS, DM_MEAS,
    .nterms = 13,
    .terms = {TERM("1", "L1", ""), TERM("-1", "L1", "2*T23"),
              TERM("1/(mass_ratio*mass_ratio)", "L1", "2*S12"),
              TERM("-1/(mass_ratio*mass_ratio)", "L1", "2*T12+2*S12"),
              TERM("-2/mass_ratio", "L1", "S12"),
              TERM("1/mass_ratio", "L1", "2*T12+S12"),
              TERM("1/mass_ratio", "L1", "2*T23+S12"),
              TERM("-1", "L2", "2*T12"), TERM("1", "L2", "2*T12+2*T23"),
              TERM("-1/(mass_ratio*mass_ratio)", "L2", "2*S12"),
              TERM("1/(mass_ratio*mass_ratio)", "L2", "2*T12+2*S12"),
              TERM("1/mass_ratio", "L2", "S12"),
              TERM("-1/mass_ratio", "L2", "2*T12+2*T23+S12")}};

/* Com_2 and Com_3 of AltAccComb.  Com_2 as printed leaves the stationary
 * drag in: the term M1/M3 L3(t - 2 tau_S) must be subtracted, as the
 * algebra of doc/model.md shows (erratum 9). */
static const formation_def t3_dm2 = {
    .id = "T3-DM-Com2", .symbol = "alpha^T_3,DM (Com_2)",
    .name = "three different-mass satellites, combination Com_2",
    .tdi = 1, DM_SATS, DM_MEAS,
    .nterms = 12,
    .terms = {TERM("-1", "L1", ""), TERM("1", "L1", "2*T23"),
              TERM("-1/(mass_ratio*mass_ratio)", "L1", "2*S12+2*T23"),
              TERM("1/(mass_ratio*mass_ratio)", "L1", "2*T12+2*S12+2*T23"),
              TERM("1/mass_ratio", "L1", "S12"),
              TERM("-1/mass_ratio", "L1", "2*T12+2*T23+S12"),
              TERM("-1/(mass_ratio*mass_ratio)", "L3", "2*S12"),
              TERM("-1", "L3", "2*T12"), TERM("1", "L3", "2*T12+2*T23"),
              TERM("1/(mass_ratio*mass_ratio)", "L3", "2*T12+2*S12"),
              TERM("1/mass_ratio", "L3", "S12"),
              TERM("-1/mass_ratio", "L3", "2*T12+2*T23+S12")}};

static const formation_def t3_dm3 = {
    .id = "T3-DM-Com3", .symbol = "alpha^T_3,DM (Com_3)",
    .name = "three different-mass satellites, combination Com_3",
    .tdi = 1, DM_SATS, DM_MEAS,
    .nterms = 13,
    .terms = {TERM("1", "L3", ""), TERM("-1", "L3", "2*T23"),
              TERM("1/(mass_ratio*mass_ratio)", "L3", "2*S12"),
              TERM("-1/(mass_ratio*mass_ratio)", "L3", "2*T12+2*S12"),
              TERM("-2/mass_ratio", "L3", "S12"),
              TERM("1/mass_ratio", "L3", "2*T12+S12"),
              TERM("1/mass_ratio", "L3", "2*T23+S12"),
              TERM("1", "L2", ""), TERM("-1", "L2", "2*T23"),
              TERM("1/(mass_ratio*mass_ratio)", "L2", "2*S12+2*T23"),
              TERM("-1/(mass_ratio*mass_ratio)", "L2", "2*T12+2*S12+2*T23"),
              TERM("-1/mass_ratio", "L2", "S12"),
              TERM("1/mass_ratio", "L2", "2*T12+2*T23+S12")}};

/* SixSatApen: pairs A_j (mass 1) and B_j (mass r) fly together; B's
 * measurements run early by the drift times D_j.  phi_T = (r phi_B -
 * phi_A)/(r - 1) cancels the drag within a pair (2 phi_B - phi_A for
 * r = 2), and phi_6,T removes the laser noise. */
static const formation_def t6_dm = {
    .id = "T6-DM", .symbol = "alpha^T_6,DM",
    .name = "six differential-mass satellites in three close pairs, TDI",
    .tdi = 1, .nsats = 6,
    .sats = {{.id = "A1", .position = "0"},
             {.id = "B1", .position = "0", .mass = "mass_ratio", .offset = "D1"},
             {.id = "A2", .position = "L12", .laser = "C"},
             {.id = "B2", .position = "L12", .mass = "mass_ratio",
              .offset = "D2", .laser = "C"},
             {.id = "A3", .position = "L12+L23"},
             {.id = "B3", .position = "L12+L23", .mass = "mass_ratio",
              .offset = "D3"}},
    .nmeas = 6,
    .meas = {RT("A21", "A2", "A1"), RT("B21", "B2", "B1"),
             RT("A23", "A2", "A3"), RT("B23", "B2", "B3"),
             {.id = "T21", .kind = MEAS_DERIVED, .ng_residual = "pair_sep",
              .nterms = 2,
              .terms = {TERM("mass_ratio/(mass_ratio-1)", "B21", ""),
                        TERM("-1/(mass_ratio-1)", "A21", "")}},
             {.id = "T23", .kind = MEAS_DERIVED, .ng_residual = "pair_sep",
              .nterms = 2,
              .terms = {TERM("mass_ratio/(mass_ratio-1)", "B23", ""),
                        TERM("-1/(mass_ratio-1)", "A23", "")}}},
    .nterms = 8,
    .terms = {TERM("1", "T21", ""), TERM("-1", "T23", ""),
              TERM("-1", "T21", "2*T23"), TERM("1", "T23", "2*T12"),
              TERM("2", "T21", "2*T23-D3"), TERM("-2", "T23", "2*T12-D1"),
              TERM("-2", "T21", "-D2"), TERM("2", "T23", "-D2")}};

/* apen:altlpnfree: three lasers, six one-way measurements. */
#define THREE_LASERS                                                  \
  .tdi = 1, .nsats = 3,                                               \
  .sats = {SAT("1", "0", "C1", 1), SAT("2", "L12", "C2", 1),          \
           SAT("3", "L12+L23", "C3", 1)},                             \
  .nmeas = 6,                                                         \
  .meas = {OW("12", "1", "2"), OW("13", "1", "3"), OW("21", "2", "1"), \
           OW("23", "2", "3"), OW("31", "3", "1"), OW("32", "3", "2")}, \
  .nterms = 6

static const formation_def tdi_alpha = {
    .id = "TDI-alpha", .symbol = "alpha",
    .name = "three lasers, six one-way links, combination alpha",
    THREE_LASERS,
    .terms = {TERM("1", "13", ""), TERM("-1", "12", ""),
              TERM("1", "32", "T13"), TERM("-1", "23", "T12"),
              TERM("1", "21", "T23+T13"), TERM("-1", "31", "T23+T12")}};

static const formation_def tdi_beta = {
    .id = "TDI-beta", .symbol = "beta",
    .name = "three lasers, six one-way links, combination beta",
    THREE_LASERS,
    .terms = {TERM("1", "21", ""), TERM("-1", "23", ""),
              TERM("1", "13", "T12"), TERM("-1", "31", "T23"),
              TERM("1", "32", "T13+T12"), TERM("-1", "12", "T13+T23")}};

static const formation_def tdi_gamma = {
    .id = "TDI-gamma", .symbol = "gamma",
    .name = "three lasers, six one-way links, combination gamma",
    THREE_LASERS,
    .terms = {TERM("1", "32", ""), TERM("-1", "31", ""),
              TERM("1", "21", "T23"), TERM("-1", "12", "T13"),
              TERM("1", "13", "T23+T12"), TERM("-1", "23", "T13+T12")}};

static const formation_def *const builtin[] = {
    &o2, &s2, &t3, &t3_l1, &t3_l3, &t3_dm, &t3_dm2, &t3_dm3, &t6_dm,
    &tdi_alpha, &tdi_beta, &tdi_gamma};

int formation_builtin_count(void) {
  return (int)(sizeof builtin / sizeof builtin[0]);
}

const formation_def *formation_builtin(int i) {
  return i >= 0 && i < formation_builtin_count() ? builtin[i] : NULL;
}

const formation_def *formation_builtin_find(const char *id) {
  for (int i = 0; i < formation_builtin_count(); i++)
    if (strcmp(builtin[i]->id, id) == 0) return builtin[i];
  return NULL;
}

const formation_def *formation_catalog_find(const formation_catalog *c,
                                            const char *id) {
  for (int i = 0; c && i < c->nuser; i++)
    if (strcmp(c->user[i].id, id) == 0) return &c->user[i];
  return formation_builtin_find(id);
}
