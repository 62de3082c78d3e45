/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Recording what plot_axes_finish draws, for tests that check the drawn
 * result (the lines of every legend) rather than the report files.  The
 * recorder rides on the cairo context as user data: no global state. */
#include <math.h>
#include <stdlib.h>

#include "plot_internal.h"

/* One recorder type for both kinds: the function of its kind is set. */
typedef struct {
  plot_legend_fn legend;
  plot_text_fn text;
  void *ctx;
} recorder;

static const cairo_user_data_key_t record_key, text_key;

static int attach(cairo_t *cr, const cairo_user_data_key_t *key,
                  recorder from) {
  recorder *r = malloc(sizeof *r);
  if (!r) return PLOT_EINVAL;
  *r = from;
  if (cairo_set_user_data(cr, key, r, free) != CAIRO_STATUS_SUCCESS) {
    free(r);
    return PLOT_EINVAL;
  }
  return PLOT_OK;
}

int plot_record_legends(cairo_t *cr, plot_legend_fn fn, void *ctx) {
  return attach(cr, &record_key, (recorder){fn, NULL, ctx});
}

void plot_record_axes(const plot_axes *ax) {
  const recorder *r = cairo_get_user_data(ax->cr, &record_key);
  if (r && r->legend) r->legend(ax, r->ctx);
}

/* Text boxes: schematics hand each label's box to the test's function. */
int plot_record_texts(cairo_t *cr, plot_text_fn fn, void *ctx) {
  return attach(cr, &text_key, (recorder){NULL, fn, ctx});
}

void plot_record_text(cairo_t *cr, double x, double y, double w, double h,
                      const char *markup) {
  const recorder *r = cairo_get_user_data(cr, &text_key);
  if (!r || !r->text) return;
  /* in device space, whatever the transformation the text was drawn in */
  double x0 = x, y0 = y, x1 = x + w, y1 = y + h;
  cairo_user_to_device(cr, &x0, &y0);
  cairo_user_to_device(cr, &x1, &y1);
  plot_rect b = {fmin(x0, x1), fmin(y0, y1), fabs(x1 - x0), fabs(y1 - y0)};
  r->text(&b, markup, r->ctx);
}
