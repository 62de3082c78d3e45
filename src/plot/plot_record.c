/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Recording what plot_axes_finish draws, for tests that check the drawn
 * result (the lines of every legend) rather than the report files.  The
 * recorder rides on the cairo context as user data: no global state. */
#include <math.h>
#include <stdlib.h>

#include "plot_internal.h"

typedef struct {
  plot_legend_fn fn;
  void *ctx;
} recorder;

static const cairo_user_data_key_t record_key;

int plot_record_legends(cairo_t *cr, plot_legend_fn fn, void *ctx) {
  recorder *r = malloc(sizeof *r);
  if (!r) return PLOT_EINVAL;
  r->fn = fn;
  r->ctx = ctx;
  if (cairo_set_user_data(cr, &record_key, r, free) != CAIRO_STATUS_SUCCESS) {
    free(r);
    return PLOT_EINVAL;
  }
  return PLOT_OK;
}

void plot_record_axes(const plot_axes *ax) {
  const recorder *r = cairo_get_user_data(ax->cr, &record_key);
  if (r && r->fn) r->fn(ax, r->ctx);
}

/* Text boxes: schematics hand each label's box to the test's function. */
typedef struct {
  plot_text_fn fn;
  void *ctx;
} text_recorder;

static const cairo_user_data_key_t text_key;

int plot_record_texts(cairo_t *cr, plot_text_fn fn, void *ctx) {
  text_recorder *r = malloc(sizeof *r);
  if (!r) return PLOT_EINVAL;
  r->fn = fn;
  r->ctx = ctx;
  if (cairo_set_user_data(cr, &text_key, r, free) != CAIRO_STATUS_SUCCESS) {
    free(r);
    return PLOT_EINVAL;
  }
  return PLOT_OK;
}

void plot_record_text(cairo_t *cr, double x, double y, double w, double h,
                      const char *markup) {
  const text_recorder *r = cairo_get_user_data(cr, &text_key);
  if (!r || !r->fn) return;
  /* in device space, whatever the transformation the text was drawn in */
  double x0 = x, y0 = y, x1 = x + w, y1 = y + h;
  cairo_user_to_device(cr, &x0, &y0);
  cairo_user_to_device(cr, &x1, &y1);
  plot_rect b = {fmin(x0, x1), fmin(y0, y1), fabs(x1 - x0), fabs(y1 - y0)};
  r->fn(&b, markup, r->ctx);
}
