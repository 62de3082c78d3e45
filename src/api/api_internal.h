/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The mission handle behind georeport.h, shared by the files of src/api. */
#ifndef GEOREPORT_API_INTERNAL_H
#define GEOREPORT_API_INTERNAL_H
#include "georeport/georeport.h"
#include "model/engine.h"
#include "config/mission.h"
#include "model/results.h"

#define API_MAX_USER GEOREPORT_MAX_FORMATIONS
#define API_ERR_LEN 1024

struct georeport_mission {
  mission m;
  formation_def user[API_MAX_USER];  /* georeport_load_formation_file  */
  int nuser;
  results_set *results;              /* the last evaluation, or NULL    */
  char err[API_ERR_LEN];
};

/* Stores the message of a failure in m and returns status. */
int api_fail(georeport_mission *m, int status, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
/* Clears the message: the call starts without an error. */
void api_begin(georeport_mission *m);
/* Compiles formation id (user ones first) into f.  A status; the
 * message names id. */
int api_compile(georeport_mission *m, const char *id, engine_formation *f);
/* The same into a new *out (api_formation_free releases it). */
int api_compile_new(georeport_mission *m, const char *id,
                    engine_formation **out);
void api_formation_free(engine_formation *f);
/* The registry entry of name, or the ENOTFOUND message with the
 * nearest known name. */
int api_param(georeport_mission *m, const char *name, const void **reg);
/* A GSL status of the model as a georeport_status. */
int api_status(int gsl_status);

#endif
