/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Output files: one file per figure and format, and the report PDF.  The
 * plot layer writes each to a temporary name and renames it. */
#include <stdio.h>
#include <string.h>

#include "report_render.h"

/* The PDF's Title and Subject, as plain text (no Pango markup). */
static void set_title(plot_output *o, const char *title, const char *subject) {
  char t[2 * REPORT_STR], s[2 * REPORT_STR];
  report_markup_plain(title, t, sizeof t);
  report_markup_plain(subject, s, sizeof s);
  plot_surface_set_title(o, t, s[0] ? s : NULL);
}

int report_render_figure(const report_draw_ctx *c, const char *path,
                         int format, int dpi, char *err, size_t errlen) {
  plot_output o;
  double w, h;
  char why[512];
  report_figure_size_of(c, &w, &h);
  if (plot_surface_open(&o, path, format, w, h, dpi, why, sizeof why))
    return report_fail(c->r, 0, REPORT_EFAIL, err, errlen, "%s", why);
  set_title(&o, c->f->title, c->r->title);
  report_draw_ctx dc = *c;
  dc.cr = o.cr;
  /* the page background */
  plot_set_color(o.cr, c->t->background);
  cairo_paint(o.cr);
  int rc = report_draw_figure(&dc, 0, 0, w, h, err, errlen);
  if (rc) {
    plot_surface_abort(&o);
    return rc;
  }
  if (plot_surface_close(&o, why, sizeof why))
    return report_fail(c->r, 0, REPORT_EFAIL, err, errlen, "%s", why);
  return 0;
}

static int next_page(plot_output *o, const theme *t, char *err,
                     size_t errlen) {
  if (plot_surface_next_page(o, err, errlen)) return REPORT_EFAIL;
  plot_set_color(o->cr, t->background);
  cairo_paint(o->cr);
  return 0;
}

int report_render_pdf(const report_doc *doc, const char *path, char *err,
                      size_t errlen) {
  plot_output o;
  char why[512];
  const report *r = doc->ctx.r;
  if (plot_surface_open(&o, path, PLOT_FMT_PDF, REPORT_PAGE_W, REPORT_PAGE_H,
                        0, why, sizeof why))
    return report_fail(r, 0, REPORT_EFAIL, err, errlen, "%s", why);
  set_title(&o, r->title, r->subtitle);
  report_draw_ctx c = doc->ctx;
  c.cr = o.cr;
  plot_set_color(o.cr, c.t->background);
  cairo_paint(o.cr);
  int rc = report_page_title(o.cr, c.t, r, doc->m, REPORT_PAGE_W,
                             REPORT_PAGE_H);
  if (!rc) rc = next_page(&o, c.t, why, sizeof why);
  const report_figure *table = NULL;
  const report_figure_data *td = NULL;
  for (int i = 0; i < doc->n && !table; i++)
    if (r->fig[doc->which[i]].panels[0].type == REPORT_TABLE) {
      table = &r->fig[doc->which[i]];
      td = &doc->data[i];
    }
  if (!rc)
    rc = report_page_summary(&c, table, td, NULL, doc->which, doc->n,
                             REPORT_PAGE_W, REPORT_PAGE_H, err, errlen);
  for (int i = 0; i < doc->n && !rc; i++) {
    rc = next_page(&o, c.t, why, sizeof why);
    c.f = &r->fig[doc->which[i]];
    c.d = &doc->data[i];
    if (!rc)
      rc = report_page_figure(&c, i + 1, REPORT_PAGE_W, REPORT_PAGE_H, err,
                              errlen);
  }
  if (rc) {
    plot_surface_abort(&o);
    if (rc == REPORT_EFAIL && why[0] && !err[0])
      report_fail(r, 0, REPORT_EFAIL, err, errlen, "%s", why);
    return rc;
  }
  if (plot_surface_close(&o, why, sizeof why))
    return report_fail(r, 0, REPORT_EFAIL, err, errlen, "%s", why);
  return 0;
}
