/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Pages of the report PDF: the title page (mission and conventions), the
 * summary page (headline table and the list of figures) and one page a
 * figure (title, panels, caption). */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "report_internal.h"

#define MARGIN 42.0

static void text(cairo_t *cr, const theme *t, double x, double y,
                 const char *markup, double size, double wrap) {
  plot_text(cr, t, x, y, markup, size, t->foreground, PLOT_ANCHOR_NW, 0, wrap);
}

/* A LaTeX label of the paper ("an_aspec", "eq:req1", "LPNexp"): one word
 * with a colon or an underscore, or with small letters and a capital
 * after its first letter. */
static int is_paper_label(const char *s, size_t n) {
  int mark = 0, small = 0, inner_capital = 0;
  for (size_t i = 0; i < n; i++) {
    if (s[i] == ' ') return 0;
    if (s[i] == ':' || s[i] == '_') mark = 1;
    if (s[i] >= 'a' && s[i] <= 'z') small = 1;
    if (i > 0 && s[i] >= 'A' && s[i] <= 'Z') inner_capital = 1;
  }
  return n > 0 && (mark || (small && inner_capital));
}

/* Help text for print: the registry's " (label)" references to the paper
 * stay in --list-params and the docs, not on the page. */
static void help_for_print(const char *help, char *out, size_t len) {
  size_t n = 0;
  for (const char *p = help; *p && n + 1 < len;) {
    const char *close = p[0] == ' ' && p[1] == '(' ? strchr(p + 2, ')') : NULL;
    if (close && is_paper_label(p + 2, (size_t)(close - p - 2))) {
      p = close + 1;
      continue;
    }
    out[n++] = *p++;
  }
  out[n] = '\0';
}

/* One "symbol  value  (name)" line per registry parameter of a group set. */
static double param_lines(cairo_t *cr, const theme *t, const mission *m,
                          int conventions, double x, double y, double w) {
  const double lh = t->font_caption * 1.45;
  for (size_t i = 0; i < registry_count(); i++) {
    const registry_param *r = registry_at(i);
    int conv = strcmp(r->group, "conventions") == 0;
    if (conv != conventions || r->offset2 != REGISTRY_NO_OFFSET) continue;
    char value[64], esc[128], line[512];
    registry_format(r, registry_get(&m->p, r), value, sizeof value);
    report_unit_markup(value, esc, sizeof esc); /* "s^-2" -> superscript */
    snprintf(line, sizeof line, "%s = <b>%s</b>  <span size=\"smaller\">(%s)</span>",
             r->symbol, esc, r->name);
    text(cr, t, x, y, line, t->font_caption, w);
    y += lh;
    if (conventions) {
      char plain[256], help[256];
      help_for_print(r->help, plain, sizeof plain);
      plot_markup_escape(plain, help, sizeof help);
      text(cr, t, x + 12, y, help, t->font_caption * 0.9, w - 12);
      y += lh * 1.6;
    }
  }
  return y;
}

int report_page_title(cairo_t *cr, const theme *t, const report *r,
                      const mission *m, double w, double h) {
  (void)h;
  double y = MARGIN, tw = w - 2 * MARGIN, col = (tw - 24) / 2;
  char line[REPORT_STR * 2 + 4500];
  text(cr, t, MARGIN, y, r->title, t->font_title * 1.8, tw);
  y += t->font_title * 3.2;
  if (r->subtitle[0]) {
    text(cr, t, MARGIN, y, r->subtitle, t->font_label, tw);
    y += t->font_label * 2.4;
  }
  char name[REPORT_ID_LEN * 2];
  plot_markup_escape(r->name, name, sizeof name);
  snprintf(line, sizeof line,
           "Rendered by georeport %s from the report <tt>%s</tt>; the "
           "mission: %s; the exact parameters are in <tt>mission.cfg</tt>.",
           PACKAGE_VERSION, name,
           r->mission_source[0] ? r->mission_source
                                : "the report's own settings");
  text(cr, t, MARGIN, y, line, t->font_caption, tw);
  y += t->font_caption * 3;
  text(cr, t, MARGIN, y, "<b>Mission</b> (before each figure's overrides)",
       t->font_label, col);
  text(cr, t, MARGIN + col + 24, y, "<b>Conventions</b> (doc/model.md)",
       t->font_label, col);
  y += t->font_label * 2;
  param_lines(cr, t, m, 0, MARGIN, y, col);
  param_lines(cr, t, m, 1, MARGIN + col + 24, y, col);
  return 0;
}

int report_page_summary(const report_draw_ctx *c, const report_figure *table,
                        const report_figure_data *td, const double *seconds,
                        const int *which, int n, double w, double h,
                        char *err, size_t errlen) {
  (void)seconds;
  double y = MARGIN, tw = w - 2 * MARGIN;
  text(c->cr, c->t, MARGIN, y, "<b>Summary</b>", c->t->font_title * 1.4, tw);
  y += c->t->font_title * 2.6;
  if (table) {
    double fw, fh;
    report_draw_ctx tc = *c;
    tc.f = table;
    tc.d = td;
    report_figure_size_of(&tc, &fw, &fh);
    double s = fmin(tw / fw, h * 0.6 / fh);
    cairo_save(c->cr);
    cairo_translate(c->cr, MARGIN, y);
    cairo_scale(c->cr, s, s);
    int rc = report_draw_figure(&tc, 0, 0, fw, fh, err, errlen);
    cairo_restore(c->cr);
    if (rc) return rc;
    y += fh * s + 10;
  }
  text(c->cr, c->t, MARGIN, y, "<b>Figures</b>", c->t->font_label, tw);
  y += c->t->font_label * 1.9;
  for (int i = 0; i < n; i++) {
    const report_figure *f = &c->r->fig[which[i]];
    char id[REPORT_ID_LEN * 2], line[REPORT_STR * 2];
    plot_markup_escape(f->id, id, sizeof id);
    snprintf(line, sizeof line, "%d.  <tt>%s</tt>  %s  (page %d)", i + 1, id,
             f->title, i + 3);
    text(c->cr, c->t, MARGIN, y, line, c->t->font_caption, tw);
    y += c->t->font_caption * 1.5;
  }
  return 0;
}

int report_page_figure(const report_draw_ctx *c, int number, double w,
                       double h, char *err, size_t errlen) {
  double tw = w - 2 * MARGIN, cw, ch, fw, fh;
  char head[REPORT_STR * 2], id[REPORT_ID_LEN * 2];
  plot_markup_escape(c->f->id, id, sizeof id);
  snprintf(head, sizeof head, "<b>Figure %d</b> <tt>(%s)</tt>  %s", number, id,
           c->f->title);
  text(c->cr, c->t, MARGIN, MARGIN * 0.6, head, c->t->font_title, tw);
  double top = MARGIN * 0.6 + c->t->font_title * 2.2;
  plot_text_size(c->cr, c->t, c->f->caption, c->t->font_caption, tw, &cw, &ch);
  double avail = h - top - ch - MARGIN * 0.9;
  report_figure_size_of(c, &fw, &fh);
  double dh = fmin(avail, fh * tw / fw);
  int rc;
  if (c->f->width > 0) {
    /* at its print size (shrunk only to fit the page), centred */
    double s = fmin(1.0, fmin(tw / fw, avail / fh));
    dh = fh * s;
    cairo_save(c->cr);
    cairo_translate(c->cr, MARGIN + (tw - fw * s) / 2, top);
    cairo_scale(c->cr, s, s);
    rc = report_draw_figure(c, 0, 0, fw, fh, err, errlen);
    cairo_restore(c->cr);
  } else {
    /* the panels fill the page (fonts keep their sizes); a figure whose
     * natural height is smaller (tables, flat schematics) keeps it */
    for (int i = 0; i < c->f->npanels; i++)
      if (c->f->panels[i].type != REPORT_SCHEMATIC &&
          c->f->panels[i].type != REPORT_TABLE)
        dh = avail; /* plots stretch */
    rc = report_draw_figure(c, MARGIN, top, tw, dh, err, errlen);
  }
  if (!rc)
    plot_caption(c->cr, c->t, MARGIN, top + dh + 8, tw, c->f->caption, NULL);
  return rc;
}
