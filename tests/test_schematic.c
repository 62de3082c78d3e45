/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Schematics: the formation drawing's layout follows the formation's
 * definition (positions to scale, the leader first, close pairs stacked,
 * every symbol formations may use, errors named); every kind draws
 * without error and draws something; the noises each formation removes
 * follow from its data. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "plot/plot.h"
#include "config/registry.h"
#include "plot/schematic.h"
#include "testutil.h"
#include "../src/plot/plot_internal.h" /* plot_record_texts */
#include "../src/plot/schematic_internal.h"

/* Draws kind on a recording surface; returns the inked area [pt^2]. */
static double ink(const char *kind, const schematic_args *a, const theme *t,
                  double w, double h) {
  cairo_surface_t *s =
      cairo_recording_surface_create(CAIRO_CONTENT_COLOR_ALPHA, NULL);
  cairo_t *cr = cairo_create(s);
  char err[256] = "";
  int st = schematic_draw(cr, t, kind, a, 0, 0, w, h, err, sizeof err);
  ck_assert_msg(st == 0, "%s: %s", kind, err);
  ck_assert_int_eq(cairo_status(cr), CAIRO_STATUS_SUCCESS);
  double x0, y0, iw, ih;
  cairo_recording_surface_ink_extents(s, &x0, &y0, &iw, &ih);
  cairo_destroy(cr);
  cairo_surface_destroy(s);
  return iw * ih;
}

/* The labels of every schematic kind stand apart: no two text boxes
 * overlap (less the logical boxes' leading, 18 % of a line above and
 * below, and 0.5 pt at the sides).  Drawn in the default and print
 * themes at print text sizes (8 pt labels, 7 pt ticks) and at the
 * widths the paper report gives them (a double-column figure's half,
 * 252 pt, and its whole, 504 pt; six-sat-drift only the whole): the
 * 2L12 of tdisuper a) (ii) ran into its heading. */
#define MAX_LABELS 256
typedef struct {
  int n;
  plot_rect box[MAX_LABELS];
  char text[MAX_LABELS][64];
} labels;

static void seen_label(const plot_rect *b, const char *markup, void *ctx) {
  labels *l = ctx;
  if (l->n >= MAX_LABELS) return;
  double dy = 0.10 * b->h, dx = 0.5;
  l->box[l->n] = (plot_rect){b->x + dx, b->y + dy, b->w - 2 * dx,
                             b->h - 2 * dy};
  snprintf(l->text[l->n], sizeof l->text[0], "%s", markup);
  l->n++;
}

static int overlap(const plot_rect *a, const plot_rect *b) {
  return a->x < b->x + b->w && b->x < a->x + a->w && a->y < b->y + b->h &&
         b->y < a->y + a->h;
}

START_TEST(labels_apart) {
  char path[1024], err[256] = "";
  theme th[2];
  theme_default(&th[0]);
  snprintf(path, sizeof path, "%s/themes/print.theme", testutil_srcdir());
  ck_assert_msg(theme_load(path, &th[1], err, sizeof err) == 0, "%s", err);
  georeport_params p;
  registry_defaults(&p);
  int checked = 0, bad = 0;
  for (int k = 0; k < 2; k++) {
    theme t = th[k];
    t.font_label = 8;
    t.font_tick = t.font_legend = t.font_caption = 7;
    t.font_title = 9;
    for (int i = 0; i < schematic_kind_count(); i++)
      for (int wi = 0; wi < 2; wi++) {
        const char *kind = schematic_kind_name(i);
        int six = strcmp(kind, "six-sat-drift") == 0;
        if (six && !wi) continue; /* six pairs need a full 7 in column */
        const char *fid = six ? "T6-DM" : "T3";
        schematic_args a = {formation_builtin_find(fid), &p, SCHEMATIC_NOISES};
        double w = wi ? 504 : 252, h = w / schematic_kind_aspect(kind);
        labels l = {0};
        cairo_surface_t *s =
            cairo_recording_surface_create(CAIRO_CONTENT_COLOR_ALPHA, NULL);
        cairo_t *cr = cairo_create(s);
        ck_assert_int_eq(plot_record_texts(cr, seen_label, &l), 0);
        ck_assert_msg(schematic_draw(cr, &t, kind, &a, 0, 0, w, h, err,
                                     sizeof err) == 0, "%s: %s", kind, err);
        for (int x = 0; x < l.n; x++)
          for (int y = 0; y < x; y++)
            if (overlap(&l.box[x], &l.box[y])) {
              fprintf(stderr, "%s (%s, %.0f pt): \"%s\" and \"%s\" overlap\n",
                      kind, th[k].name, w, l.text[x], l.text[y]);
              bad++;
            }
        checked += l.n;
        cairo_destroy(cr);
        cairo_surface_destroy(s);
      }
  }
  ck_assert_int_eq(bad, 0);
  ck_assert_int_gt(checked, 100); /* the labels were seen */
}
END_TEST

/* fig:scheme b) tells its four noises apart in every theme: the print
 * theme's palette made laser and accelerometer noise (and quantum and
 * non-gravitational) the same grey; the noise roles differ in colour
 * (a channel by more than 0.15) or dash. */
START_TEST(noise_styles_apart_in_every_theme) {
  static const char *const names[] = {"paper", "print", "dark", "colorblind"};
  for (size_t n = 0; n < sizeof names / sizeof *names; n++) {
    char path[1024], err[256];
    theme t;
    snprintf(path, sizeof path, "%s/themes/%s.theme", testutil_srcdir(),
             names[n]);
    ck_assert_msg(theme_load(path, &t, err, sizeof err) == 0, "%s", err);
    sch_ctx c = {NULL, &t, NULL, 1, 1, 1};
    for (int i = 0; i < 4; i++)
      for (int j = 0; j < i; j++) {
        theme_line a = sch_noise_line(&c, i), b = sch_noise_line(&c, j);
        int same = a.dash == b.dash && fabs(a.color.r - b.color.r) <= 0.15 &&
                   fabs(a.color.g - b.color.g) <= 0.15 &&
                   fabs(a.color.b - b.color.b) <= 0.15;
        ck_assert_msg(!same, "%s: noises %d and %d look the same", names[n],
                      i, j);
      }
  }
}
END_TEST

START_TEST(every_kind_draws) {
  theme t;
  char path[1024], err[256];
  snprintf(path, sizeof path, "%s/themes/dark.theme", testutil_srcdir());
  georeport_params p;
  registry_defaults(&p);
  ck_assert_int_ge(schematic_kind_count(), 7);
  for (int th = 0; th < 2; th++) {
    if (th == 0) theme_default(&t);
    else ck_assert_msg(theme_load(path, &t, err, sizeof err) == 0, "%s", err);
    for (int i = 0; i < schematic_kind_count(); i++) {
      const char *k = schematic_kind_name(i);
      ck_assert(schematic_kind_valid(k));
      ck_assert_ptr_nonnull(schematic_kind_title(i));
      double asp = schematic_kind_aspect(k);
      ck_assert(asp > 0.3 && asp < 5);
      /* six-sat-drift draws the pairs of T6-DM (T3 has none: refused) */
      const char *fid = strcmp(k, "six-sat-drift") == 0 ? "T6-DM" : "T3";
      schematic_args a = {formation_builtin_find(fid), &p, SCHEMATIC_NOISES};
      double h = 240, w = h * asp;
      /* most of the rectangle is drawn on, with parameters and without */
      ck_assert_msg(ink(k, &a, &t, w, h) > 0.5 * w * h, "%s", k);
      a.p = NULL;
      ck_assert_msg(ink(k, &a, &t, w, h) > 0.5 * w * h, "%s (no params)", k);
    }
  }
  for (int i = 0; i < formation_builtin_count(); i++) {
    schematic_args a = {formation_builtin(i), NULL,
                        SCHEMATIC_NO_GROUND | SCHEMATIC_NO_LABELS};
    theme_default(&t);
    ck_assert_msg(ink("formation", &a, &t, 420, 150) > 0, "%s",
                  formation_builtin(i)->id);
  }
}
END_TEST

/* The layout of id at p in the kind's own box (420 x 150). */
static schematic_layout layout_of(const formation_def *f,
                                  const georeport_params *p, unsigned flags) {
  schematic_layout L;
  char err[256] = "";
  ck_assert_msg(schematic_formation_layout(f, p, flags, 0, 0, 420, 150, &L,
                                           err, sizeof err) == 0,
                "%s: %s", f->id, err);
  return L;
}

/* Along track, drawn distances are the formation's distances to one
 * scale: x_i - x_j = (pos_j - pos_i) * (right - left) / span. */
static void check_to_scale(const schematic_layout *L) {
  double pmin = L->pos[0], pmax = L->pos[0];
  for (int i = 1; i < L->nsats; i++) {
    pmin = fmin(pmin, L->pos[i]);
    pmax = fmax(pmax, L->pos[i]);
  }
  double scale = (L->right - L->left) / (pmax - pmin);
  for (int i = 0; i < L->nsats; i++)
    ck_assert_double_eq_tol(L->x[i], L->right - (L->pos[i] - pmin) * scale,
                            1e-9 * L->right);
}

/* The defaults with the two arm lengths [m]. */
static georeport_params arms(double l12, double l23) {
  georeport_params p;
  registry_defaults(&p);
  p.L12 = l12;
  p.L23 = l23;
  return p;
}

START_TEST(layout_three_satellites) {
  georeport_params p = arms(100e3, 300e3);
  schematic_layout L = layout_of(formation_builtin_find("T3"), &p, 0);
  ck_assert_int_eq(L.nsats, 3);
  ck_assert_double_eq_tol(L.pos[0], 0, 1e-9);
  ck_assert_double_eq_tol(L.pos[1], 100e3, 1e-9);
  ck_assert_double_eq_tol(L.pos[2], 400e3, 1e-9);
  /* the leader first, on the right (the direction of flight) */
  ck_assert_double_eq_tol(L.x[0], L.right, 1e-9);
  ck_assert_double_eq_tol(L.x[2], L.left, 1e-9);
  ck_assert(L.x[0] > L.x[1] && L.x[1] > L.x[2]);
  /* separations proportional to L12 and L23 */
  ck_assert_double_eq_tol((L.x[0] - L.x[1]) / (L.x[1] - L.x[2]), 1.0 / 3.0,
                          1e-12);
  check_to_scale(&L);
  ck_assert_int_eq(L.maxn, 1);
  for (int i = 0; i < 3; i++) {
    ck_assert_int_eq(L.stacked[i], 0);
    ck_assert_double_eq_tol(L.y[i], L.track, 1e-12);
  }
  /* the masses of T3-DM: mass_ratio on the middle satellite */
  p.mass_ratio = 2.5;
  L = layout_of(formation_builtin_find("T3-DM"), &p, 0);
  ck_assert_double_eq_tol(L.mass[1], 2.5, 1e-15);
  ck_assert_double_eq_tol(L.mass[0], 1.0, 1e-15);
}
END_TEST

START_TEST(layout_six_satellites) {
  georeport_params p = arms(200e3, 50e3);
  const formation_def *f = formation_builtin_find("T6-DM");
  schematic_layout L = layout_of(f, &p, SCHEMATIC_NO_GROUND);
  ck_assert_int_eq(L.nsats, 6);
  ck_assert_int_eq(L.maxn, 2);
  /* three A-B pairs, each at one along-track place, stacked across */
  for (int k = 0; k < 3; k++) {
    int a = 2 * k, b = 2 * k + 1;
    ck_assert_msg(f->sats[a].id[0] == 'A' && f->sats[b].id[0] == 'B', "%s %s",
                  f->sats[a].id, f->sats[b].id);
    ck_assert_double_eq_tol(L.x[a], L.x[b], 1e-12);
    ck_assert(L.stacked[a] && L.stacked[b]);
    ck_assert_double_eq_tol(L.y[b] - L.y[a], 22, 1e-12);
    ck_assert_double_eq_tol((L.y[a] + L.y[b]) / 2, L.track, 1e-12);
  }
  ck_assert_double_eq_tol((L.x[0] - L.x[2]) / (L.x[2] - L.x[4]), 4.0, 1e-12);
  check_to_scale(&L);
}
END_TEST

/* fig:sixsatdrift: pair 1 is the leading pair (the paper; multscheme's
 * layout): on the right, the direction of flight, then pairs 2 and 3,
 * spaced as L12 and L23.  A formation without pairs is refused. */
START_TEST(drift_pairs_leader_first) {
  georeport_params p = arms(200e3, 50e3);
  const formation_def *f = formation_builtin_find("T6-DM");
  double x[3];
  int n = 0;
  char err[256] = "";
  ck_assert_int_eq(schematic_drift_pairs(f, &p, 70, 430, x, &n, err,
                                         sizeof err), 0);
  ck_assert_int_eq(n, 3);
  ck_assert_double_eq_tol(x[0], 430, 1e-9);
  ck_assert_double_eq_tol(x[2], 70, 1e-9);
  ck_assert_double_eq_tol((x[0] - x[1]) / (x[1] - x[2]), 4.0, 1e-12);
  /* the same order as the formation drawing of multscheme */
  schematic_layout L = layout_of(f, &p, SCHEMATIC_NO_GROUND);
  ck_assert(L.x[0] > L.x[2] && L.x[2] > L.x[4]);
  ck_assert_int_eq(schematic_drift_pairs(formation_builtin_find("T3"), &p, 70,
                                         430, x, &n, err, sizeof err),
                   PLOT_EINVAL);
  ck_assert_msg(strstr(err, "T3") != NULL, "%s", err);
}
END_TEST

/* Positions may use every name formation expressions know: each registry
 * parameter (the old schematic table stopped at 256) and the derived
 * light, transit and drift times. */
START_TEST(layout_symbols) {
  georeport_params p = arms(120e3, 80e3);
  formation_def f = *formation_builtin_find("T3");
  snprintf(f.sats[1].position, sizeof f.sats[1].position, "T12*c");
  snprintf(f.sats[2].position, sizeof f.sats[2].position, "S13*v0");
  schematic_layout L = layout_of(&f, &p, 0);
  ck_assert_double_eq_tol(L.pos[1], 120e3, 1e-9);
  ck_assert_double_eq_tol(L.pos[2], 200e3, 1e-9);
  int n = 0;
  for (size_t i = 0; i < registry_count(); i++) {
    const registry_param *r = registry_at(i);
    if (r->kind != PARAM_REAL) continue;
    snprintf(f.sats[2].position, sizeof f.sats[2].position, "L12+%s", r->name);
    L = layout_of(&f, &p, 0);
    ck_assert_double_eq_tol(L.pos[2], 120e3 + registry_get(&p, r),
                            1e-12 * (120e3 + fabs(registry_get(&p, r))));
    n++;
  }
  ck_assert_int_ge(n, 20);
}
END_TEST

START_TEST(errors) {
  theme t;
  theme_default(&t);
  cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 50, 50);
  cairo_t *cr = cairo_create(s);
  char err[256] = "";
  ck_assert_int_eq(schematic_draw(cr, &t, "nonsense", NULL, 0, 0, 50, 50, err,
                                  sizeof err), PLOT_EINVAL);
  ck_assert_ptr_nonnull(strstr(err, "nonsense"));
  ck_assert(!schematic_kind_valid("nonsense"));
  ck_assert(!schematic_kind_valid(NULL));
  schematic_args a = {NULL, NULL, 0};
  ck_assert_int_eq(schematic_draw(cr, &t, "formation", &a, 0, 0, 50, 50, err,
                                  sizeof err), PLOT_EINVAL);
  ck_assert_ptr_nonnull(strstr(err, "formation"));
  ck_assert_int_eq(schematic_draw(cr, &t, "geometry", &a, 0, 0, 0, 50, err,
                                  sizeof err), PLOT_EINVAL);
  /* a position that cannot be evaluated is an error naming the formation,
   * the satellite and the symbol, not a silent fallback layout */
  static const struct {
    const char *position, *mass, *says;
  } bad[] = {{"no_such_symbol", "", "no_such_symbol"},
             {"1/0", "", "division by zero"},
             {"L12", "0", "mass = 0"},
             {"L12", "-mass_ratio", "mass = -"}};
  for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
    formation_def f = *formation_builtin_find("T3");
    snprintf(f.sats[2].position, sizeof f.sats[2].position, "%s",
             bad[i].position);
    snprintf(f.sats[2].mass, sizeof f.sats[2].mass, "%s", bad[i].mass);
    a.formation = &f;
    err[0] = '\0';
    ck_assert_int_eq(schematic_draw(cr, &t, "formation", &a, 0, 0, 50, 50, err,
                                    sizeof err), PLOT_EINVAL);
    ck_assert_msg(strstr(err, "T3") && strstr(err, "satellite 3") &&
                      strstr(err, bad[i].says),
                  "%s: '%s'", bad[i].position, err);
  }
  cairo_destroy(cr);
  cairo_surface_destroy(s);
}
END_TEST

START_TEST(removed_noises) {
  const unsigned L = SCHEMATIC_RM_LASER, A = SCHEMATIC_RM_A0,
                 S = SCHEMATIC_RM_NG_STAT, N = SCHEMATIC_RM_NG_NONSTAT,
                 Q = SCHEMATIC_RM_QN;
  /* fig:multscheme's caption */
  ck_assert_uint_eq(schematic_removed_noises(formation_builtin_find("O2")),
                    S | N);
  ck_assert_uint_eq(schematic_removed_noises(formation_builtin_find("T3")),
                    L | S | N);
  ck_assert_uint_eq(schematic_removed_noises(formation_builtin_find("T3-DM")),
                    L | A | S);
  ck_assert_uint_eq(schematic_removed_noises(formation_builtin_find("T6-DM")),
                    L | A | S | N);
  ck_assert_uint_eq(schematic_removed_noises(formation_builtin_find("S2")),
                    S | N | Q);
  ck_assert_uint_eq(schematic_removed_noises(NULL), 0);
}
END_TEST

static Suite *suite(void) {
  Suite *s = suite_create("schematic");
  TCase *tc = tcase_create("core");
  tcase_set_timeout(tc, 60);
  tcase_add_test(tc, every_kind_draws);
  tcase_add_test(tc, layout_three_satellites);
  tcase_add_test(tc, layout_six_satellites);
  tcase_add_test(tc, drift_pairs_leader_first);
  tcase_add_test(tc, layout_symbols);
  tcase_add_test(tc, errors);
  tcase_add_test(tc, removed_noises);
  tcase_add_test(tc, noise_styles_apart_in_every_theme);
  tcase_add_test(tc, labels_apart);
  suite_add_tcase(s, tc);
  return s;
}

int main(void) { return testutil_run(suite()); }
