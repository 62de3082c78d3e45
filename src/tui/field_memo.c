/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The field worker's memory of quick looks (field_memo.h). */
#include "config.h"

#include "field_memo.h"

#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>


static tui_field_memo_entry *hit(tui_field_memo *m, tui_field_memo_entry *e) {
  e->used = ++m->clock;
  return e;
}

/* Row's field_inputs, made on first use (NULL: the registry is too
 * large for them). */
static const field_inputs *inputs(tui_field_memo *m, int row, const engine_formation *f) {
  if (!m->have_in[row]) m->have_in[row] = field_inputs_init(&m->in[row], f) ? -1 : 1;
  return m->have_in[row] > 0 ? &m->in[row] : NULL;
}

const tui_field_curves *tui_field_memo_params(tui_field_memo *m, int row,
                                              const engine_formation *f,
                                              const georeport_params *p) {
  const field_inputs *in = inputs(m, row, f);
  for (int k = 0; k < TUI_FIELD_MEMO && in; k++) {
    tui_field_memo_entry *e = &m->e[row][k];
    if (e->used && field_inputs_equal(in, &e->p, p, 0)) return &hit(m, e)->c;
  }
  return NULL;
}

/* Row's noise per kind for p: remembered, or made in place of the least
 * recently used.  NULL when it fails (*status says why). */
static const field_noise *noise_for(tui_field_memo *m, int row, const engine_formation *f,
                                    const field_inputs *in, const georeport_params *p,
                                    const field_settings *s, int *status) {
  tui_field_memo_noise *n = m->noise[row], *old = &n[0];
  size_t samples = (size_t)floor(s->arc / s->step + 1e-9);
  for (int k = 0; k < TUI_FIELD_NOISES; k++) {
    if (n[k].used && n[k].nz.nsamples == samples && n[k].nz.step == s->step &&
        field_inputs_equal(in, &n[k].nz.p, p, 1)) {
      n[k].used = ++m->clock;
      return &n[k].nz;
    }
    if (n[k].used < old->used) old = &n[k];
  }
  field_noise_free(&old->nz);
  old->used = 0;
  *status = field_noise_init(&old->nz, in, f, p, s);
  if (*status) {
    field_noise_free(&old->nz);
    return NULL;
  }
  old->used = ++m->clock;
  return &old->nz;
}

int tui_field_memo_build(tui_field_memo *m, int row, const engine_formation *f,
                         const georeport_params *p, const field_settings *s,
                         field_problem *pb) {
  const field_inputs *in = inputs(m, row, f);
  int status = GSL_SUCCESS;
  const field_noise *nz = in && !(s->white_asd > 0.0) ? noise_for(m, row, f, in, p, s, &status)
                                                      : NULL;
  if (status) {
    memset(pb, 0, sizeof *pb);
    return status;
  }
  return nz ? field_problem_init_noise(pb, f, p, s, in, nz) : field_problem_init(pb, f, p, s);
}

/* Everything of a problem the quick look reads besides the view's fixed
 * settings: compared value by value (the structs' padding is not). */
static int same_problem(const field_problem *a, const field_problem *b) {
  if (a->semi_major != b->semi_major || a->inclination != b->inclination ||
      a->mean_motion != b->mean_motion || a->nsamples != b->nsamples ||
      a->narcs != b->narcs || a->nsats != b->nsats || a->nlinks != b->nlinks ||
      a->nterms != b->nterms || a->nbins != b->nbins)
    return 0;
  for (int s = 0; s < a->nsats; s++)
    if (a->lag[s] != b->lag[s]) return 0;
  for (int l = 0; l < a->nlinks; l++)
    if (a->links[l].at != b->links[l].at || a->links[l].from != b->links[l].from) return 0;
  for (int t = 0; t < a->nterms; t++)
    if (a->terms[t].link != b->terms[t].link || a->terms[t].coef != b->terms[t].coef ||
        a->terms[t].delay != b->terms[t].delay)
      return 0;
  for (size_t k = 0; k <= a->nbins; k++)
    if (a->psd[k] != b->psd[k]) return 0;
  return 1;
}

/* Row's least recently used entry, emptied. */
static tui_field_memo_entry *oldest(tui_field_memo *m, int row) {
  tui_field_memo_entry *e = &m->e[row][0];
  for (int k = 1; k < TUI_FIELD_MEMO; k++)
    if (m->e[row][k].used < e->used) e = &m->e[row][k];
  free(e->key.psd);
  memset(e, 0, sizeof *e);
  return e;
}

const tui_field_curves *tui_field_memo_problem(tui_field_memo *m, int row,
                                               const field_problem *pb,
                                               const georeport_params *p) {
  for (int k = 0; k < TUI_FIELD_MEMO; k++) {
    tui_field_memo_entry *e = &m->e[row][k];
    if (e->used && e->key.psd && same_problem(&e->key, pb)) {
      hit(m, e);
      /* the next time at p without the problem: an entry of p alone (no
       * key), so that parameters the formation does not read (a0 of a
       * formation without accelerometer noise) alternate for free */
      tui_field_memo_entry *alias = oldest(m, row);
      alias->p = *p;
      alias->c = e->c;
      return &hit(m, alias)->c;
    }
  }
  return NULL;
}

void tui_field_memo_store(tui_field_memo *m, int row, field_problem *pb,
                          const georeport_params *p, const tui_field_curves *c) {
  tui_field_memo_entry *e = oldest(m, row);
  e->key = *pb;
  e->key.pl = e->key.pm = e->key.ps = NULL; /* still pb's */
  pb->psd = NULL;
  e->p = *p;
  e->c = *c;
  hit(m, e);
}

void tui_field_memo_free(tui_field_memo *m) {
  for (int i = 0; i < RESULTS_MAX_FORMATIONS; i++) {
    for (int k = 0; k < TUI_FIELD_MEMO; k++) free(m->e[i][k].key.psd);
    for (int k = 0; k < TUI_FIELD_NOISES; k++) field_noise_free(&m->noise[i][k].nz);
  }
  memset(m, 0, sizeof *m);
}
