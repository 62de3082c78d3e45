/* Schematics: every kind renders without error and is not blank; the
 * noises each formation removes follow from its data. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "georeport/plot.h"
#include "georeport/registry.h"
#include "georeport/schematic.h"
#include "testutil.h"

/* Renders kind on a w x h image; returns the share of pixels that differ
 * from the background. */
static double render_share(const char *kind, const schematic_args *a,
                           const theme *t, int w, int h) {
  cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
  cairo_t *cr = cairo_create(s);
  plot_set_color(cr, t->background);
  cairo_paint(cr);
  char err[256] = "";
  int st = schematic_draw(cr, t, kind, a, 0, 0, w, h, err, sizeof err);
  ck_assert_msg(st == 0, "%s: %s", kind, err);
  ck_assert_int_eq(cairo_status(cr), CAIRO_STATUS_SUCCESS);
  cairo_surface_flush(s);
  const unsigned char *d = cairo_image_surface_get_data(s);
  int stride = cairo_image_surface_get_stride(s);
  unsigned bg = 0xff000000u | (unsigned)lround(t->background.r * 255) << 16 |
                (unsigned)lround(t->background.g * 255) << 8 |
                (unsigned)lround(t->background.b * 255);
  long n = 0;
  for (int j = 0; j < h; j++)
    for (int i = 0; i < w; i++)
      n += *(const uint32_t *)(d + j * stride + 4 * i) != bg;
  cairo_destroy(cr);
  cairo_surface_destroy(s);
  return (double)n / ((double)w * h);
}

START_TEST(every_kind_renders) {
  theme t;
  theme_default(&t);
  georeport_params p;
  registry_defaults(&p);
  ck_assert_int_ge(schematic_kind_count(), 7);
  for (int i = 0; i < schematic_kind_count(); i++) {
    const char *k = schematic_kind_name(i);
    ck_assert(schematic_kind_valid(k));
    ck_assert_ptr_nonnull(schematic_kind_title(i));
    double asp = schematic_kind_aspect(k);
    ck_assert(asp > 0.3 && asp < 5);
    schematic_args a = {formation_builtin_find("T3"), &p, SCHEMATIC_NOISES};
    int h = 240, w = (int)(h * asp);
    double share = render_share(k, &a, &t, w, h);
    ck_assert_msg(share > 0.02, "%s: only %.4f of pixels drawn", k, share);
    /* without parameters too */
    a.p = NULL;
    share = render_share(k, &a, &t, w, h);
    ck_assert_msg(share > 0.02, "%s (no params): %.4f", k, share);
  }
}
END_TEST

START_TEST(every_builtin_formation) {
  theme t;
  theme_default(&t);
  for (int i = 0; i < formation_builtin_count(); i++) {
    const formation_def *f = formation_builtin(i);
    schematic_args a = {f, NULL, 0};
    double share = render_share("formation", &a, &t, 420, 150);
    ck_assert_msg(share > 0.02, "%s: %.4f", f->id, share);
    a.flags = SCHEMATIC_NO_GROUND | SCHEMATIC_NO_LABELS;
    ck_assert(render_share("formation", &a, &t, 420, 150) > 0.01);
  }
}
END_TEST

START_TEST(dark_theme_and_vector) {
  char path[1024], err[256];
  snprintf(path, sizeof path, "%s/themes/dark.theme", testutil_srcdir());
  theme t;
  ck_assert_msg(theme_load(path, &t, err, sizeof err) == 0, "%s", err);
  schematic_args a = {formation_builtin_find("T6-DM"), NULL, 0};
  ck_assert(render_share("multscheme", &a, &t, 230, 260) > 0.02);
  /* vector surfaces accept every kind */
  cairo_surface_t *s = cairo_recording_surface_create(
      CAIRO_CONTENT_COLOR_ALPHA, NULL);
  cairo_t *cr = cairo_create(s);
  for (int i = 0; i < schematic_kind_count(); i++)
    ck_assert_int_eq(schematic_draw(cr, &t, schematic_kind_name(i), &a, 10,
                                    10, 400, 300, err, sizeof err), 0);
  ck_assert_int_eq(cairo_status(cr), CAIRO_STATUS_SUCCESS);
  cairo_destroy(cr);
  cairo_surface_destroy(s);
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
  /* positions that cannot be evaluated fall back to definition order */
  formation_def f = *formation_builtin_find("T3");
  snprintf(f.sats[2].position, sizeof f.sats[2].position, "no_such_symbol");
  a.formation = &f;
  ck_assert_int_eq(schematic_draw(cr, &t, "formation", &a, 0, 0, 50, 50, err,
                                  sizeof err), 0);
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
  tcase_add_test(tc, every_kind_renders);
  tcase_add_test(tc, every_builtin_formation);
  tcase_add_test(tc, dark_theme_and_vector);
  tcase_add_test(tc, errors);
  tcase_add_test(tc, removed_noises);
  suite_add_tcase(s, tc);
  return s;
}

int main(void) { return testutil_run(suite()); }
