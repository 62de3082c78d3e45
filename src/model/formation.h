/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Formations are data: satellites, measured links and a TDI combination
 * written as delayed, weighted measurement terms.  The engine (engine.h)
 * turns a definition into signal and noise transfer functions.
 *
 * Expressions (expr.h) may use every registry parameter by name and:
 *   c              speed of light
 *   T12 T23 T13    light travel times L12/c, L23/c, (L12+L23)/c  [s]
 *   S12 S23 S13    satellite transit times L/v0                  [s]
 *   D1 D2 D3       drift times drift_i/v0 (or /c, drift_delay)   [s]
 */
#ifndef GEOREPORT_FORMATION_H
#define GEOREPORT_FORMATION_H

#define FORMATION_ID_LEN 24
#define FORMATION_EXPR_LEN 96
#define FORMATION_MAX_SATS 8
#define FORMATION_MAX_MEAS 16
#define FORMATION_MAX_SUBTERMS 16
#define FORMATION_MAX_TERMS 32

typedef enum {
  MEAS_ROUND_TRIP = 0, /* local laser sent to the remote satellite and back  */
  MEAS_ONE_WAY = 1,    /* remote laser beaten against the local laser        */
  MEAS_DERIVED = 2     /* weighted, delayed sum of other measurements        */
} meas_kind_t;

typedef struct {
  char coef[FORMATION_EXPR_LEN];  /* "" = 1                                */
  char meas[FORMATION_ID_LEN];    /* measurement id                        */
  char delay[FORMATION_EXPR_LEN]; /* seconds, "" = 0                       */
} formation_term;

typedef struct {
  char id[FORMATION_ID_LEN];
  char position[FORMATION_EXPR_LEN]; /* distance behind the leader [m]    */
  char mass[FORMATION_EXPR_LEN];     /* relative mass, "" = 1             */
  char offset[FORMATION_EXPR_LEN];   /* timing offset of its ends [s]     */
  char laser[FORMATION_ID_LEN];      /* laser id; satellites may share one */
  int accelerometer;                 /* removes NG, adds AN               */
} formation_satellite;

typedef struct {
  char id[FORMATION_ID_LEN];
  int kind;                          /* meas_kind_t                       */
  char at[FORMATION_ID_LEN];         /* receiving satellite (raw)         */
  char from[FORMATION_ID_LEN];       /* remote satellite (raw)            */
  /* Distance over which the non-stationary NG acceleration decorrelates
   * for this measurement: "" none, "arm" the link length, or an
   * expression in metres.  One independent NGfreqspec term per
   * measurement, like quantum noise. */
  char ng_residual[FORMATION_EXPR_LEN];
  int nterms;                        /* derived measurements              */
  formation_term terms[FORMATION_MAX_SUBTERMS];
} formation_measurement;

typedef struct {
  char id[FORMATION_ID_LEN];          /* "T3"                             */
  char symbol[48];                    /* "alpha^T_3" (Pango-free ASCII)   */
  char name[96];                      /* one line                          */
  int tdi;        /* relies on known light times: left-over LPN applies   */
  int squeezed;   /* its links carry squeezed light (squeezing_db)        */
  int nsats;
  formation_satellite sats[FORMATION_MAX_SATS];
  int nmeas;
  formation_measurement meas[FORMATION_MAX_MEAS];
  int nterms;                         /* the output combination            */
  formation_term terms[FORMATION_MAX_TERMS];
} formation_def;

/* Built-in formations (formation_builtin.c), in the paper's order. */
int formation_builtin_count(void);
const formation_def *formation_builtin(int i);
const formation_def *formation_builtin_find(const char *id);

/* The formations a caller knows: its user definitions (formation files,
 * searched first), then the built-ins.  NULL: the built-ins alone. */
typedef struct {
  const formation_def *user;
  int nuser;
} formation_catalog;
const formation_def *formation_catalog_find(const formation_catalog *c,
                                            const char *id);

#endif
