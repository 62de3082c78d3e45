/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Issue 12: in every theme, the lines of a panel's legend stay apart.
 * Every figure of the shipped reports (paper, sim3d, mission, and the
 * mission at the grace-next preset) is computed once, then drawn in every
 * theme of themes/ on a recording surface; plot_record_legends hands over
 * each finished panel, and no two line entries of a panel may share both
 * dash and colour.  Colours count as the same when no channel (alpha
 * included) differs by more than 0.15 of full scale (38/255): closer
 * than that, a reader cannot tell them apart beside each other.  And
 * no legend covers a drawn curve, reference line or its label.  The
 * sweeps are thinned (points x 0.2, sim3d arcs x 0.05): the styles do
 * not depend on the number of points.  Also: a map draws every contour
 * level it asks for. */
#include <cairo.h>
#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "../src/report/report_internal.h"
#include "config/mission.h"
#include "config/registry.h"
#include "testutil.h"

#define SAME_COLOUR 0.15
#define MAX_LEGEND_SHARE 0.30

typedef struct {
  const char *where; /* "report/figure/theme" */
  int panels;        /* panels with two or more line entries */
  int entries;
} tally;

static int same_colour(theme_color a, theme_color b) {
  return fabs(a.r - b.r) <= SAME_COLOUR && fabs(a.g - b.g) <= SAME_COLOUR &&
         fabs(a.b - b.b) <= SAME_COLOUR && fabs(a.a - b.a) <= SAME_COLOUR;
}

static void check_panel(const plot_axes *ax, void *ctx) {
  tally *t = ctx;
  int lines = 0;
  for (int i = 0; i < ax->nlegend; i++) {
    const plot_legend_entry *a = &ax->legend[i];
    /* lines, with or without points and bars; not the shaded and
     * hatched boxes */
    if (a->kind != 0 && a->kind != PLOT_LEGEND_ERRORBAR) continue;
    lines++;
    for (int j = 0; j < i; j++) {
      const plot_legend_entry *b = &ax->legend[j];
      if (b->kind != 0 && b->kind != PLOT_LEGEND_ERRORBAR) continue;
      ck_assert_msg(a->style.dash != b->style.dash ||
                        !same_colour(a->style.color, b->style.color),
                    "%s panel %s \"%s\": \"%s\" and \"%s\" share colour "
                    "(%.2f %.2f %.2f) and dash %d",
                    t->where, ax->panel, ax->title, a->text, b->text,
                    a->style.color.r, a->style.color.g, a->style.color.b,
                    a->style.dash);
    }
  }
  t->entries += lines;
  if (lines >= 2) t->panels++;
  /* the legend covers no curve, reference line or label: inside the
   * axes where it is free, else outside them */
  if (ax->nlegend == 0 || ax->legend_pos == PLOT_LEGEND_NONE) return;
  const plot_rect *b = &ax->legend_box;
  plot_rect g = {b->x - PLOT_LEGEND_MARGIN, b->y - PLOT_LEGEND_MARGIN,
                 b->w + 2 * PLOT_LEGEND_MARGIN, b->h + 2 * PLOT_LEGEND_MARGIN};
  double cover = plot_cover_length(&g, ax->seg, ax->nseg);
  ck_assert_msg(cover == 0, "%s panel %s \"%s\": the legend (%s) covers %.1f pt "
                "of curves", t->where, ax->panel, ax->title,
                ax->legend_at == PLOT_LEGEND_OUTSIDE ? "outside" : "inside",
                cover);
  /* an outside legend leaves the data most of the panel: below, at most
   * 30 % of its height, right of it 30 % of its width (noise_spec a) took
   * 68 % in one column below) */
  if (ax->legend_at == PLOT_LEGEND_OUTSIDE) {
    double share = ax->legend_below ? b->h / ax->h : b->w / ax->w;
    ck_assert_msg(share <= MAX_LEGEND_SHARE,
                  "%s panel %s \"%s\": the legend %s the axes takes %.0f %% "
                  "of the panel's %s", t->where, ax->panel, ax->title,
                  ax->legend_below ? "below" : "right of", 100 * share,
                  ax->legend_below ? "height" : "width");
  }
  /* ... in the room its axes left (the 1 cm EWH line's text, moved to
   * the legend in the smaller axes, made it a row taller than the room
   * and it ran into the x axis's title) */
  if (ax->legend_at == PLOT_LEGEND_OUTSIDE && ax->legend_pos == PLOT_LEGEND_OUTSIDE &&
      ax->legend_room_bh > 0 && ax->legend_below)
    ck_assert_msg(b->h <= ax->legend_room_bh + 0.5,
                  "%s panel %s \"%s\": the legend below is %.1f pt high, "
                  "its room %.1f pt", t->where, ax->panel, ax->title, b->h,
                  ax->legend_room_bh);
  int inside = b->x >= ax->px && b->y >= ax->py &&
               b->x + b->w <= ax->px + ax->pw && b->y + b->h <= ax->py + ax->ph;
  ck_assert_msg(ax->legend_at != PLOT_LEGEND_OUTSIDE || !inside,
                "%s panel %s: no free place, yet the legend is inside",
                t->where, ax->panel);
}

static int load_themes(theme *out, int max) {
  char dir[1024];
  snprintf(dir, sizeof dir, "%s/themes", testutil_srcdir());
  DIR *d = opendir(dir);
  ck_assert_msg(d != NULL, "%s", dir);
  int n = 0;
  for (struct dirent *e; (e = readdir(d)) && n < max;) {
    size_t len = strlen(e->d_name);
    if (len < 7 || strcmp(e->d_name + len - 6, ".theme") != 0) continue;
    char path[2200], err[512];
    snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
    ck_assert_msg(theme_load(path, &out[n], err, sizeof err) == 0, "%s", err);
    n++;
  }
  closedir(d);
  return n;
}

static void draw_all(const report *r, const report_figure *f,
                     const report_figure_data *data, const georeport_params *p,
                     const theme *th, int nth, const char *name, tally *t) {
  double w, h;
  report_figure_size(f, &w, &h);
  for (int k = 0; k < nth; k++) {
    char where[256], err[512] = "";
    snprintf(where, sizeof where, "%s/%s/%s", name, f->id, th[k].name);
    t->where = where;
    cairo_surface_t *s = cairo_recording_surface_create(
        CAIRO_CONTENT_COLOR_ALPHA, NULL);
    cairo_t *cr = cairo_create(s);
    ck_assert_int_eq(plot_record_legends(cr, check_panel, t), 0);
    report_draw_ctx c = {r, f, data, p, &th[k], cr};
    ck_assert_msg(report_draw_figure(&c, 0, 0, w, h, err, sizeof err) == 0,
                  "%s: %s", where, err);
    cairo_destroy(cr);
    cairo_surface_destroy(s);
  }
}

/* Loads reports/NAME.cfg and its mission as the batch does (defaults,
 * the report's mission group, then the preset if any). */
static void load_report(const char *name, const char *preset, report *r,
                        mission *m) {
  char path[1024], err[1024] = "";
  snprintf(path, sizeof path, "%s/reports/%s.cfg", testutil_srcdir(), name);
  ck_assert_msg(report_load(path, r, err, sizeof err) == 0, "%s", err);
  mission_defaults(m);
  ck_assert_int_eq(report_apply_sets(r, &r->mission, &m->p, err, sizeof err),
                   0);
  if (preset)
    ck_assert_msg(mission_load_preset(preset, m, err, sizeof err) == 0,
                  "%s", err);
}

/* Returns the number of panels with two or more legend lines. */
static int check_report(const char *name, const char *preset,
                        const theme *th, int nth) {
  char err[1024] = "";
  report r;
  mission m;
  load_report(name, preset, &r, &m);
  report_formations *fs = report_formations_new(&r);
  ck_assert_ptr_nonnull(fs);
  tally t = {NULL, 0, 0};
  for (int i = 0; i < r.nfig; i++) {
    report_figure_data d;
    int rc = report_compute_scaled(&r, &r.fig[i], &m.p, fs, 0.2, 0.05, &d,
                                   err, sizeof err);
    ck_assert_msg(rc == 0 || rc == REPORT_EFAIL, "%s: %s", r.fig[i].id, err);
    draw_all(&r, &r.fig[i], &d, &m.p, th, nth, name, &t);
    report_figure_data_free(&d);
  }
  report_formations_free(fs);
  report_free(&r);
  return t.panels / nth;
}

/* The y axis of every panel drawn, its lowest total noise and its
 * labelled ticks. */
typedef struct {
  int n;
  double ymin[8], ymax[8];
  int labels[8];
} axes_seen;

static void seen(const plot_axes *ax, void *ctx) {
  axes_seen *s = ctx;
  if (s->n >= 8) return;
  int k = 0;
  for (int i = 0; i < ax->yt.n; i++) k += ax->yt.t[i].major;
  s->ymin[s->n] = fmin(ax->ya.min, ax->ya.max);
  s->ymax[s->n] = fmax(ax->ya.min, ax->ya.max);
  s->labels[s->n++] = k;
}

static double total_min(const report_panel_data *d) {
  double lo = INFINITY;
  for (int k = 0; k < d->ncols; k++)
    for (size_t i = 0; d->col[k].kind == REPORT_KIND_TOTAL && i < d->col[k].n;
         i++)
      if (d->col[k].v[i] > 0) lo = fmin(lo, d->col[k].v[i]);
  return lo;
}

/* The mission report's first figure at grace-next ran its y axis down to
 * 1e-185 (the signal's fall-off) with no labels above 1e-95: now the
 * window ends a decade below the lowest noise, at most 13 decades under
 * the total noise's minimum, and has 4 to 10 labels. */
START_TEST(spectrum_window) {
  char err[1024] = "";
  report r;
  mission m;
  load_report("mission", "grace-next", &r, &m);
  const report_figure *f = report_find_figure(&r, "design_spectra");
  ck_assert_ptr_nonnull(f);
  report_formations *fs = report_formations_new(&r);
  report_figure_data d;
  ck_assert_int_eq(report_compute_scaled(&r, f, &m.p, fs, 0.2, 0.05, &d, err,
                                         sizeof err),
                   0);
  theme th;
  theme_default(&th);
  axes_seen s = {0};
  double w, h;
  report_figure_size(f, &w, &h);
  cairo_surface_t *sf =
      cairo_recording_surface_create(CAIRO_CONTENT_COLOR_ALPHA, NULL);
  cairo_t *cr = cairo_create(sf);
  plot_record_legends(cr, seen, &s);
  report_draw_ctx c = {&r, f, &d, &m.p, &th, cr};
  ck_assert_int_eq(report_draw_figure(&c, 0, 0, w, h, err, sizeof err), 0);
  cairo_destroy(cr);
  cairo_surface_destroy(sf);
  ck_assert_int_eq(s.n, f->npanels);
  for (int i = 0; i < s.n; i++) {
    double tmin = total_min(&d.p[i]);
    ck_assert_msg(s.ymin[i] < tmin / 10 * 1.0001 && s.ymin[i] >= tmin * 1e-13,
                  "panel %d: y from %g, total noise from %g", i, s.ymin[i],
                  tmin);
    ck_assert_int_ge(s.labels[i], PLOT_MIN_LABELS);
    ck_assert_int_le(s.labels[i], PLOT_MAX_LABELS);
  }
  report_figure_data_free(&d);
  report_formations_free(fs);
  report_free(&r);
}
END_TEST

static void count_segment(double x0, double y0, double x1, double y1,
                          void *ctx) {
  (void)x0, (void)y0, (void)x1, (void)y1;
  ++*(size_t *)ctx;
}

/* A figure of the paper report computed in full (scale 1) or thinned. */
typedef struct {
  report r;
  mission m;
  report_formations *fs;
  report_figure_data d;
  const report_figure *f;
} computed;

static void compute_paper_scaled(const char *id, double scale, computed *c) {
  char err[1024] = "";
  load_report("paper", NULL, &c->r, &c->m);
  c->f = report_find_figure(&c->r, id);
  ck_assert_ptr_nonnull(c->f);
  c->fs = report_formations_new(&c->r);
  ck_assert_int_eq(report_compute_scaled(&c->r, c->f, &c->m.p, c->fs, scale,
                                         scale < 1 ? 0.05 : 1, &c->d, err,
                                         sizeof err), 0);
}

static void compute_paper_figure(const char *id, computed *c) {
  compute_paper_scaled(id, 1, c);
}

static void computed_free(computed *c) {
  report_figure_data_free(&c->d);
  report_formations_free(c->fs);
  report_free(&c->r);
}

/* diff_sat_length asked for 6 contours and drew 3 (a 1-2-5 ladder over
 * three decades fell back to decades): now 6 levels, each inside the
 * data and crossing the map (marching squares finds segments), on the
 * 80 x 80 grid of the report. */
START_TEST(map_draws_every_contour) {
  computed c;
  compute_paper_figure("diff_sat_length", &c);
  const report_panel *pn = &c.f->panels[0];
  ck_assert_int_eq(pn->contours, 6);
  const report_panel_data *pd = &c.d.p[0];
  ck_assert_int_eq(pd->nx, 80);
  ck_assert_int_eq(pd->ny, 80);
  size_t n = pd->nx * pd->ny;
  double lv[REPORT_MAP_MAX_LEVELS], x[80], y[80];
  for (size_t i = 0; i < 80; i++) {
    x[i] = pd->col[0].v[i];
    y[i] = pd->col[1].v[i * 80];
  }
  size_t m6 = report_map_levels(1, pn->contours, pd->col[2].v, n, lv);
  ck_assert_int_eq(m6, 6);
  plot_grid g = {80, 80, x, y, pd->col[2].v, 1, 1, 1};
  for (size_t k = 0; k < m6; k++) {
    size_t segs = 0;
    if (k) ck_assert(lv[k] > lv[k - 1]);
    plot_marching_squares(&g, lv[k], count_segment, &segs);
    ck_assert_msg(segs >= 10, "level %g: %zu segments", lv[k], segs);
  }
  /* linear scale too, and no range gives none */
  double z[4] = {1, 2, 3, 4};
  ck_assert_int_eq(report_map_levels(0, 3, z, 4, lv), 3);
  ck_assert_double_eq_tol(lv[1], 2.5, 1e-12);
  ck_assert_int_eq(report_map_levels(1, 6, z, 1, lv), 0);
  computed_free(&c);
}
END_TEST

/* The headline table's agreement column: a mark per convention, ✗ with
 * the ratio where georeport's value neither rounds nor cuts to the
 * paper's printed figure (T3 under the derivation, the published SNR
 * ratio 0.707 against sqrt 2, the a0 at the quantum-noise limit with the
 * 1/f corner), ✓ elsewhere (the same a0 with white noise). */
START_TEST(headline_agreement) {
  ck_assert_int_eq(report_paper_digits("3e11"), 1);
  ck_assert_int_eq(report_paper_digits("1.414"), 4);
  ck_assert_int_eq(report_paper_digits("0.050"), 2);
  ck_assert_int_eq(report_paper_digits("3 kg"), 0);
  ck_assert_int_eq(report_paper_digits("-1"), 0);
  ck_assert(report_paper_agrees("3e11", 3.33e11));
  ck_assert(report_paper_agrees("9e7", 9.74e7));  /* cut, not rounded */
  ck_assert(!report_paper_agrees("9e7", 4.87e7));
  ck_assert(!report_paper_agrees("9e7", 1.0e8));
  ck_assert(report_paper_agrees("1.414", 1.41421));
  ck_assert(!report_paper_agrees("1.414", 0.70711));
  computed c;
  compute_paper_figure("headline", &c);
  const report_panel *pn = &c.f->panels[0];
  const report_column *a = NULL;
  for (int k = 0; k < c.d.p[0].ncols; k++)
    if (strcmp(c.d.p[0].col[k].name, "agreement") == 0) a = &c.d.p[0].col[k];
  ck_assert_ptr_nonnull(a);
  static const struct {
    const char *label_start, *marks;
  } want[] = {
      {"MDM of α<sup>O</sup><sub>2</sub> (GRACE", "\u2713 / \u2713"},
      {"MDM of α<sup>T</sup><sub>3</sub>", "\u2717 \u00d70.54 / \u2713"},
      {"Maximum SNR ratio", "\u2713 / \u2717 \u00d70.5"},
      {"a<sub>0</sub> at the quantum-noise limit", "\u2717 \u00d70.47 / "
                                                   "\u2717 \u00d70.47"},
      {"the same, white", "\u2713 / \u2713"}};
  for (size_t w = 0; w < sizeof want / sizeof *want; w++) {
    int found = 0;
    for (int i = 0; i < pn->nrows; i++)
      if (strncmp(pn->rows[i].label, want[w].label_start,
                  strlen(want[w].label_start)) == 0) {
        found = 1;
        ck_assert_str_eq(a->text[i], want[w].marks);
      }
    ck_assert_msg(found, "%s", want[w].label_start);
  }
  computed_free(&c);
}
END_TEST

/* Rows follow their text: under a fixed 24 pt row the two-line cases and
 * values of the headline table sat on the rules.  Drawn at 3 px/pt (as
 * a PNG, hinted) in the default theme, every rule (a pixel row grey over
 * most of the width) has 1 pt (2 to 4 px) free of ink above and below. */
START_TEST(table_rows_follow_text) {
  computed c;
  compute_paper_figure("headline", &c);
  theme t;
  theme_default(&t);
  report_draw_ctx dc = {&c.r, c.f, &c.d, &c.m.p, &t, NULL};
  double w, h, w0, h0, s = 3.0;
  report_figure_size_of(&dc, &w, &h);
  report_figure_size(c.f, &w0, &h0);
  ck_assert_double_gt(h, h0); /* wrapped rows: taller than one line each */
  int W = (int)ceil(w * s), H = (int)ceil(h * s);
  cairo_surface_t *img = cairo_image_surface_create(CAIRO_FORMAT_RGB24, W, H);
  cairo_t *cr = cairo_create(img);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_scale(cr, s, s);
  dc.cr = cr;
  char err[512] = "";
  ck_assert_msg(report_draw_figure(&dc, 0, 0, w, h, err, sizeof err) == 0,
                "%s", err);
  cairo_surface_flush(img);
  const unsigned char *px = cairo_image_surface_get_data(img);
  int stride = cairo_image_surface_get_stride(img);
  /* grey: a rule row (the 0.3 pt rules are faint when antialiased);
   * dark: ink of text */
  int *grey = calloc((size_t)H, sizeof *grey);
  int *dark = calloc((size_t)H, sizeof *dark);
  for (int y = 0; y < H; y++)
    for (int x = 0; x < W; x++) {
      const unsigned char *p = px + y * stride + 4 * x;
      grey[y] += p[0] + p[1] + p[2] < 3 * 235;
      dark[y] += p[0] + p[1] + p[2] < 3 * 160;
    }
  int rules = 0;
  for (int y = 0; y < H; y++) {
    if (grey[y] < W * 0.8) continue;
    int end = y;
    while (end + 1 < H && grey[end + 1] >= W * 0.8) end++;
    for (int k = 1; k <= 3; k++) {
      /* a faint antialiased edge row of the rule itself is allowed */
      if (y - k - 1 >= 0)
        ck_assert_msg(dark[y - k - 1] == 0, "ink %d px above the rule at "
                      "%.1f pt", k + 1, y / s);
      if (end + k + 1 < H)
        ck_assert_msg(dark[end + k + 1] == 0, "ink %d px below the rule at "
                      "%.1f pt", k + 1, end / s);
    }
    rules++;
    y = end;
  }
  ck_assert_int_eq(rules, c.f->panels[0].nrows + 1);
  free(grey);
  free(dark);
  cairo_destroy(cr);
  cairo_surface_destroy(img);
  computed_free(&c);
}
END_TEST

/* The mission report marks the design point on every sweep panel: a
 * design line whose computed column is the mission's value of the x
 * parameter (here at the grace-next preset, so not a default); the
 * TDI-gain figure has its 10x power curve (P0*=10) and the numbers table
 * the noise budget, shares summing to 1. */
START_TEST(mission_design_point) {
  char err[1024] = "", why[256];
  report r;
  mission m;
  load_report("mission", "grace-next", &r, &m);
  report_formations *fs = report_formations_new(&r);
  int sweeps = 0;
  for (int i = 0; i < r.nfig; i++) {
    const report_figure *f = &r.fig[i];
    report_figure_data d;
    ck_assert_int_eq(report_compute_scaled(&r, f, &m.p, fs, 0.2, 0.05, &d,
                                           err, sizeof err), 0);
    for (int k = 0; k < f->npanels; k++) {
      const report_panel *pn = &f->panels[k];
      if (!pn->x.param) continue;
      sweeps++;
      georeport_params p;
      ck_assert_int_eq(report_curve_params(&r, f, pn, NULL, &m.p, &p, err,
                                           sizeof err), 0);
      int marked = 0;
      for (int c = 0; c < d.p[k].ncols; c++) {
        const report_column *col = &d.p[k].col[c];
        if (col->role != REPORT_COL_MARK ||
            pn->vlines[col->curve].quantity != REPORT_VLINE_DESIGN)
          continue;
        ck_assert_double_eq_tol(col->v[0], registry_get(&p, pn->x.param),
                                1e-12 * fabs(col->v[0]));
        marked++;
      }
      ck_assert_msg(marked == 1, "%s panel %d: %d design lines", f->id, k,
                    marked);
    }
    if (strcmp(f->id, "design_tdi_gain") == 0) {
      ck_assert_int_eq(f->panels[0].ncurves, 2);
      georeport_params a = m.p, b = m.p;
      ck_assert_int_eq(report_apply_sets(&r, &f->panels[0].curves[1].set, &b,
                                         err, sizeof err), 0);
      ck_assert_double_eq_tol(b.P0, 10 * a.P0, 1e-12 * b.P0);
    }
    if (strcmp(f->id, "design_numbers") == 0) {
      double sum = 0;
      int n = 0;
      const report_panel *pn = &f->panels[0];
      for (int c = 0; c < d.p[0].ncols; c++)
        if (d.p[0].col[c].role == REPORT_COL_Y)
          for (int row = 0; row < pn->nrows; row++)
            if (pn->rows[row].share >= 0) {
              sum += d.p[0].col[c].v[row];
              n++;
            }
      ck_assert_int_eq(n, NOISE_COUNT);
      ck_assert_double_eq_tol(sum, 1.0, 1e-9);
    }
    report_figure_data_free(&d);
  }
  ck_assert_int_ge(sweeps, 6);
  /* NAME*=F: relative to the current value, refused when malformed */
  georeport_params q;
  registry_defaults(&q);
  double p0 = q.P0;
  ck_assert_int_eq(report_apply_set(&q, "P0*=10", why, sizeof why), 0);
  ck_assert_double_eq_tol(q.P0, 10 * p0, 1e-12 * q.P0);
  ck_assert_int_ne(report_apply_set(&q, "P0*=-1", why, sizeof why), 0);
  ck_assert_int_ne(report_apply_set(&q, "P0*=x", why, sizeof why), 0);
  ck_assert_int_ne(report_apply_set(&q, "Pz*=2", why, sizeof why), 0);
  report_formations_free(fs);
  report_free(&r);
}
END_TEST

static void count_errorbar_entries(const plot_axes *ax, void *ctx) {
  int *n = ctx;
  for (int i = 0; i < ax->nlegend; i++) {
    n[0]++;
    n[1] += ax->legend[i].kind == PLOT_LEGEND_ERRORBAR;
  }
}

/* TDI_SNlim: the two Monte-Carlo curves (points with their spread) show
 * a point with its error bar in the legend, the two formal curves a
 * plain line (the legend showed four plain lines). */
START_TEST(monte_carlo_legend) {
  char err[1024] = "";
  computed k;
  compute_paper_scaled("TDI_SNlim", 0.2, &k);
  theme th;
  theme_default(&th);
  int n[2] = {0, 0};
  double w, h;
  report_figure_size(k.f, &w, &h);
  cairo_surface_t *sf =
      cairo_recording_surface_create(CAIRO_CONTENT_COLOR_ALPHA, NULL);
  cairo_t *cr = cairo_create(sf);
  plot_record_legends(cr, count_errorbar_entries, n);
  report_draw_ctx c = {&k.r, k.f, &k.d, &k.m.p, &th, cr};
  ck_assert_int_eq(report_draw_figure(&c, 0, 0, w, h, err, sizeof err), 0);
  cairo_destroy(cr);
  cairo_surface_destroy(sf);
  /* drawn twice (the legend's first try inside the axes) */
  ck_assert_int_eq(n[0] % 4, 0);
  ck_assert_int_eq(n[1] * 2, n[0]);
  computed_free(&k);
}
END_TEST

/* TDI_SNlim (x.refine = 2): every curve's best point has its neighbours
 * within a quarter of the coarse grid's log step (two halvings), and the
 * coarse points are all still there. */
START_TEST(sim3d_grid_refined_at_optima) {
  computed k;
  compute_paper_scaled("TDI_SNlim", 0.2, &k);
  const report_axis *a = &k.f->panels[0].x;
  ck_assert_int_eq(a->refine, 2);
  const report_figure_data d = k.d;
  const report_column *x = &d.p[0].col[0];
  int n0 = report_axis_points(a, 0.2);
  ck_assert_int_gt((int)x->n, n0);
  double step = log(a->to / a->from) / (n0 - 1), tol = 1e-9;
  for (int i = 0; i < n0; i++) {
    double v = report_axis_value(a, i, n0);
    int found = 0;
    for (size_t j = 0; j < x->n; j++) found |= fabs(x->v[j] / v - 1) < tol;
    ck_assert_msg(found, "coarse point %g missing", v);
  }
  for (int i = 1; i < d.p[0].ncols; i++) {
    const report_column *c = &d.p[0].col[i];
    if (c->role != REPORT_COL_Y) continue;
    size_t b = 0;
    for (size_t j = 1; j < c->n; j++)
      if (c->v[j] > c->v[b] || !isfinite(c->v[b])) b = j;
    if (b > 0)
      ck_assert_msg(log(x->v[b] / x->v[b - 1]) <= step / 4 * (1 + tol),
                    "%s: best at %g, left neighbour %g", c->name, x->v[b],
                    x->v[b - 1]);
    if (b + 1 < c->n)
      ck_assert_msg(log(x->v[b + 1] / x->v[b]) <= step / 4 * (1 + tol),
                    "%s: best at %g, right neighbour %g", c->name, x->v[b],
                    x->v[b + 1]);
  }
  computed_free(&k);
}
END_TEST

START_TEST(legend_lines_apart_in_every_theme) {
  theme th[16];
  int nth = load_themes(th, 16);
  ck_assert_int_ge(nth, 4); /* paper dark print colorblind */
  /* the counts keep the test from passing by drawing nothing */
  ck_assert_int_ge(check_report("paper", NULL, th, nth), 12);
  ck_assert_int_ge(check_report("sim3d", NULL, th, nth), 3);
  ck_assert_int_ge(check_report("mission", NULL, th, nth), 5);
  ck_assert_int_ge(check_report("mission", "grace-next", th, nth), 5);
}
END_TEST

/* A reference line's style is its dash in every theme: the print theme
 * drew the dotted optimum lines of slots 2 and 3 solid (dotted advanced
 * by dotted); a line without a style keeps its role's dash. */
START_TEST(vline_style_is_its_dash) {
  theme th[16];
  int nth = load_themes(th, 16);
  static const char *const names[] = {"paper", "sim3d", "mission"};
  int styled = 0, plain = 0;
  for (int k = 0; k < nth; k++)
    for (int n = 0; n < 3; n++) {
      report r;
      mission m;
      load_report(names[n], NULL, &r, &m);
      for (int i = 0; i < r.nfig; i++)
        for (int j = 0; j < r.fig[i].npanels; j++) {
          const report_panel *pn = &r.fig[i].panels[j];
          for (int l = 0; l < pn->nvlines; l++) {
            const report_vline *v = &pn->vlines[l];
            plot_style s = report_vline_style(&th[k], v);
            int want = v->dash >= 0 ? v->dash
                       : v->color >= 0
                           ? theme_palette_dash(&th[k], v->color)
                           : theme_role_line(&th[k], v->role, 0).dash;
            ck_assert_msg(s.dash == want, "%s/%s/%s line %d: dash %d, not %d",
                          names[n], r.fig[i].id, th[k].name, l, s.dash, want);
            styled += v->dash >= 0;
            plain += v->dash < 0;
          }
        }
      report_free(&r);
    }
  /* the shipped reports have both kinds: the optima dotted, the design
   * point in its role's dash */
  ck_assert_int_gt(styled, 0);
  ck_assert_int_gt(plain, 0);
}
END_TEST

static Suite *suite(void) {
  Suite *s = suite_create("theme_figures");
  TCase *tc = tcase_create("core");
  tcase_set_timeout(tc, 600);
  tcase_add_test(tc, spectrum_window);
  tcase_add_test(tc, map_draws_every_contour);
  tcase_add_test(tc, headline_agreement);
  tcase_add_test(tc, mission_design_point);
  tcase_add_test(tc, legend_lines_apart_in_every_theme);
  tcase_add_test(tc, monte_carlo_legend);
  tcase_add_test(tc, sim3d_grid_refined_at_optima);
  tcase_add_test(tc, vline_style_is_its_dash);
  tcase_add_test(tc, table_rows_follow_text);
  suite_add_tcase(s, tc);
  return s;
}

int main(void) { return testutil_run(suite()); }
