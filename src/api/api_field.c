/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* georeport_field: the gravity-field error spectra of one formation
 * (src/field), with --field's defaults and its checks of the settings. */
#include "config.h"

#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "api_internal.h"
#include "config/field_settings.h"
#include "config/love_file.h"
#include "field/field.h"

/* --field's defaults are its settings table's (field_config_default):
 * the API restates none of them. */
void georeport_field_defaults(georeport_field_settings *s) {
  field_config c;
  field_config_default(&c);
  georeport_field_settings d = {c.s.degree, c.s.arc, c.s.step, c.s.days,
                                c.s.white_asd, c.threshold};
  *s = d;
}

/* The caller's settings over --field's defaults (the Earth, the method). */
static void to_config(const georeport_field_settings *g, field_config *c) {
  field_config_default(c);
  c->s.degree = g->degree;
  c->s.arc = g->arc_s;
  c->s.step = g->step_s;
  c->s.days = g->days;
  c->s.white_asd = g->white_asd;
  c->threshold = g->ewh_threshold_m;
}

/* The georeport_field_settings member of each table setting the API
 * has (by its place in field_config); NULL: the API keeps the default. */
static const char *member_name(const field_setting *t) {
  static const struct {
    size_t offset;
    const char *name;
  } names[] = {
      {offsetof(field_config, s.degree), "degree"},
      {offsetof(field_config, s.arc), "arc_s"},
      {offsetof(field_config, s.step), "step_s"},
      {offsetof(field_config, s.days), "days"},
      {offsetof(field_config, s.white_asd), "white_asd"},
      {offsetof(field_config, threshold), "ewh_threshold_m"},
  };
  for (size_t i = 0; i < sizeof names / sizeof *names; i++)
    if (names[i].offset == t->offset) return names[i].name;
  return NULL;
}

/* --field's checks (its settings table), the messages naming the
 * member and the option. */
static int check(georeport_mission *m, const field_config *c) {
  char err[400];
  for (size_t i = 0; i < field_setting_count(); i++) {
    const field_setting *t = field_setting_at(i);
    if (member_name(t) && field_setting_check(t, c, err, sizeof err))
      return api_fail(m, GEOREPORT_EINVAL, "%s, --field %s: %s",
                      member_name(t), t->option, err);
  }
  const field_setting *which = NULL;
  if (field_settings_check(c, &which, err, sizeof err))
    return api_fail(m, GEOREPORT_EINVAL, "%s, --field %s: %s",
                    member_name(which), which->option, err);
  return GEOREPORT_OK;
}

static int problem(georeport_mission *m, const engine_formation *f,
                   const field_config *c, field_problem *pb) {
  int st = field_problem_init(pb, f, &m->m.p, &c->s);
  if (st == GSL_EINVAL)
    return api_fail(m, GEOREPORT_EINVAL, "formation %s: a link joins two "
                    "satellites at the same place on the orbit (no line of "
                    "sight) or its combination is empty", f->def.id);
  if (st == GSL_EDOM)
    return api_fail(m, GEOREPORT_EFAILED, "formation %s: the noise PSD is not "
                    "positive at every bin", f->def.id);
  if (st) return api_fail(m, api_status(st), "formation %s: %s", f->def.id,
                          gsl_strerror(st));
  return GEOREPORT_OK;
}

static void copy_curve(double *dst, const double *src, size_t n) {
  if (dst) memcpy(dst, src, n * sizeof *dst);
}

static void report(const field_result *r, double *rms, double *geoid,
                   double *cgeoid, double *ewh, double *cewh,
                   georeport_field_summary *sum) {
  size_t nl = (size_t)r->degree - 1;
  copy_curve(rms, r->rms, nl);
  copy_curve(geoid, r->geoid, nl);
  copy_curve(cgeoid, r->cumulative_geoid, nl);
  copy_curve(ewh, r->ewh, nl);
  copy_curve(cewh, r->cumulative_ewh, nl);
  if (sum) {
    georeport_field_summary s = {r->resolution_km, r->condition,
                                 (double)r->observations, (double)r->nunknowns};
    *sum = s;
  }
}

static int run(georeport_mission *m, const field_problem *pb, const char *id,
               const georeport_field_settings *s, double *love,
               field_result *r) {
  char err[1200];
  int st = love_file_load(s->degree, love, err, sizeof err);
  if (st) return api_fail(m, api_status(st), "%s", err);
  st = field_run(pb, love, s->ewh_threshold_m, NULL, NULL, r);
  if (st == GSL_ESING)
    return api_fail(m, GEOREPORT_EFAILED, "formation %s: singular normal "
                    "matrix (condition number %.3g): the arcs do not resolve "
                    "degree %d; use more days or a lower degree",
                    id, r->condition, s->degree);
  if (st) return api_fail(m, api_status(st), "formation %s: %s", id,
                          gsl_strerror(st));
  return GEOREPORT_OK;
}

int georeport_field(georeport_mission *m, const char *id,
                    const georeport_field_settings *s, double *rms,
                    double *geoid, double *cumulative_geoid, double *ewh,
                    double *cumulative_ewh, georeport_field_summary *summary) {
  api_begin(m);
  field_config c;
  to_config(s, &c);
  int st = check(m, &c);
  engine_formation *f = NULL;
  if (!st) st = api_compile_new(m, id, &f);
  if (st) return st;
  field_problem pb;
  field_result r;
  memset(&r, 0, sizeof r);
  double *love = malloc((size_t)(s->degree + 1) * sizeof *love);
  st = love ? problem(m, f, &c, &pb)
            : api_fail(m, GEOREPORT_ENOMEM, "out of memory");
  if (!st) {
    st = run(m, &pb, f->def.id, s, love, &r);
    if (!st)
      report(&r, rms, geoid, cumulative_geoid, ewh, cumulative_ewh, summary);
    field_result_free(&r);
    field_problem_free(&pb);
  }
  free(love);
  api_formation_free(f);
  return st;
}
