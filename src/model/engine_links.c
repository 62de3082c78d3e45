/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The formation's output flattened onto its raw links (engine_links.h):
 * the same recursion through derived measurements as engine_bind's
 * flatten, with delays kept whole (a 3D model applies them exactly). */
#include "model/engine_links.h"

#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "engine_internal.h"

typedef struct {
  const engine_formation *f;
  const double *sym;
  engine_links *out;
  int failed;
} flattener;

/* Terms of one link at one delay (within 1e-12 s) are summed. */
static void push(flattener *fl, int m, double coef, double delay) {
  engine_links *o = fl->out;
  for (int k = 0; k < o->nterms; k++)
    if (o->term[k].meas == m && fabs(o->term[k].delay - delay) <= 1e-12) {
      o->term[k].coef += coef;
      return;
    }
  if (o->nterms == ENGINE_LINKS_MAX_TERMS) {
    fl->failed = 1;
    return;
  }
  engine_link_term t = {m, coef, delay};
  o->term[o->nterms++] = t;
}

static void add_meas(flattener *fl, int m, double coef, double delay) {
  const engine_formation *f = fl->f;
  if (f->def.meas[m].kind != MEAS_DERIVED) {
    push(fl, m, coef, delay);
    return;
  }
  for (int k = 0; k < f->def.meas[m].nterms; k++)
    add_meas(fl, f->sub_meas[m][k],
             coef * expr_eval(&f->prog[f->sub_coef[m][k]], fl->sym),
             delay + expr_eval(&f->prog[f->sub_delay[m][k]], fl->sym));
}

/* Cancelled terms (TDI's exact laser cancellations leave none in the
 * signal, but a user's combination may) are dropped. */
static void drop_zeros(engine_links *o) {
  int kept = 0;
  for (int k = 0; k < o->nterms; k++)
    if (o->term[k].coef != 0.0) o->term[kept++] = o->term[k];
  o->nterms = kept;
}

int engine_link_terms(const engine_formation *f, const georeport_params *p,
                      engine_links *out) {
  double *sym = malloc((size_t)engine_symbol_count() * sizeof *sym);
  if (!sym) return GSL_ENOMEM;
  engine_symbol_values(p, 1.0, 1.0, 1.0, sym);
  memset(out, 0, sizeof *out);
  out->nsats = f->def.nsats;
  for (int s = 0; s < f->def.nsats; s++)
    out->x[s] = expr_eval(&f->prog[f->sat_pos[s]], sym);
  flattener fl = {f, sym, out, 0};
  for (int k = 0; k < f->def.nterms; k++)
    add_meas(&fl, f->out_meas[k], expr_eval(&f->prog[f->out_coef[k]], sym),
             expr_eval(&f->prog[f->out_delay[k]], sym));
  free(sym);
  if (fl.failed) return GSL_EINVAL;
  drop_zeros(out);
  return GSL_SUCCESS;
}
