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
 * not depend on the number of points. */
#include <cairo.h>
#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "../src/report/report_internal.h"
#include "georeport/mission.h"
#include "testutil.h"

#define SAME_COLOUR 0.15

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
    if (a->kind != 0) continue; /* shaded and hatched boxes */
    lines++;
    for (int j = 0; j < i; j++) {
      const plot_legend_entry *b = &ax->legend[j];
      if (b->kind != 0) continue;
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

static Suite *suite(void) {
  Suite *s = suite_create("theme_figures");
  TCase *tc = tcase_create("core");
  tcase_set_timeout(tc, 600);
  tcase_add_test(tc, spectrum_window);
  tcase_add_test(tc, legend_lines_apart_in_every_theme);
  suite_add_tcase(s, tc);
  return s;
}

int main(void) { return testutil_run(suite()); }
