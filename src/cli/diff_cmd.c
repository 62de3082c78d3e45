/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* --diff A B: two missions side by side, what changed (the parameters
 * that differ) and what it did (every figure of merit of each formation,
 * with the ratio B/A).  A and B are mission files or preset names; the
 * other mission options (--set, --formation) apply to both. */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include <gsl/gsl_errno.h>

#include "cli.h"
#include "config/registry.h"
#include "json.h"

typedef struct {
  const char *name;           /* as given                            */
  cli_setup s;
  results_set r;
} diff_side;

/* A file when one of that name can be read, else a preset. */
static int is_preset(const char *name) {
  if (access(name, R_OK) == 0) return 0;
  for (size_t i = 0; i < mission_preset_count(); i++)
    if (strcmp(mission_preset_name(i), name) == 0) return 1;
  return 0;
}

/* One side's mission and results; any problem is said on stderr. */
static int build_side(const cli_options *o, diff_side *d) {
  if (!is_preset(d->name) && access(d->name, R_OK) != 0) {
    char known[256] = "";
    for (size_t i = 0; i < mission_preset_count(); i++)
      snprintf(known + strlen(known), sizeof known - strlen(known), "%s%s",
               i ? ", " : "", mission_preset_name(i));
    cli_error("--diff: '%.80s' is neither a readable mission file nor a "
              "preset (%s)", d->name, known);
    return CLI_EXIT_USAGE;
  }
  cli_options one = *o;
  one.config = is_preset(d->name) ? NULL : d->name;
  one.preset = one.config ? NULL : d->name;
  int status = cli_setup_open(&one, &d->s);
  if (status) return status;
  int rc = results_compute(&d->s.m.p, d->s.nforms ? d->s.forms : NULL,
                           d->s.nforms, RESULTS_ALL, &d->r);
  if (!rc) return 0;
  cli_error("%s: computing the results failed: %s", d->name, gsl_strerror(rc));
  return CLI_EXIT_FAILURE;
}

/* The alias L reads back L12: list each stored value once. */
static int is_alias(const registry_param *r) {
  return r->offset2 != REGISTRY_NO_OFFSET;
}

static int differs(const registry_param *r, const diff_side *a,
                   const diff_side *b) {
  return registry_get(&a->s.m.p, r) != registry_get(&b->s.m.p, r);
}

static double ratio(double a, double b) {
  return (a == 0.0 || !isfinite(a) || !isfinite(b)) ? (double)NAN : b / a;
}

static void sci(double v, char *buf, size_t len) {
  snprintf(buf, len, isfinite(v) ? "%.3g" : isinf(v) ? "inf" : "-", v);
}

static void table_params(FILE *out, const diff_side *a, const diff_side *b) {
  int same = 0;
  fprintf(out, "%-16s  %-26s  %-26s\n", "parameter", "A", "B");
  for (size_t i = 0; i < registry_count(); i++) {
    const registry_param *r = registry_at(i);
    if (is_alias(r)) continue;
    if (!differs(r, a, b)) {
      same++;
      continue;
    }
    char va[64], vb[64];
    registry_format(r, registry_get(&a->s.m.p, r), va, sizeof va);
    registry_format(r, registry_get(&b->s.m.p, r), vb, sizeof vb);
    fprintf(out, "%-16s  %-26s  %-26s\n", r->name, va, vb);
  }
  fprintf(out, "(%d other parameters are the same)\n\n", same);
}

static void table_row(FILE *out, const char *id, const char *what, double va,
                      double vb) {
  char sa[16], sb[16], sr[16];
  sci(va, sa, sizeof sa);
  sci(vb, sb, sizeof sb);
  sci(ratio(va, vb), sr, sizeof sr);
  fprintf(out, "%-10s %-16s %10s  %10s  %10s\n", id, what, sa, sb, sr);
}

static const char *dominant(const results_formation *f) {
  return f->dominant >= 0 && f->dominant < NOISE_COUNT
             ? engine_noise_name(f->dominant)
             : "-";
}

/* Formations are matched by id: those only one side reports are named. */
static const results_formation *find(const results_set *r, const char *id) {
  for (int i = 0; i < r->n; i++)
    if (strcmp(r->f[i].id, id) == 0) return &r->f[i];
  return NULL;
}

static void table_formation(FILE *out, const results_formation *fa,
                            const results_formation *fb) {
  if (!fb || fa->status || fb->status) {
    fprintf(out, "%-10s %s\n", fa->id,
            !fb ? "not reported for B" : "failed on one side");
    return;
  }
  table_row(out, fa->id, "MDM [kg]", fa->mdm, fb->mdm);
  table_row(out, "", "SNR(M)", fa->snr, fb->snr);
  /* The optimum at an edge of the search is a bound, not a value. */
  int edge = fa->optimum.at_bound || fb->optimum.at_bound;
  table_row(out, "", edge ? "Lopt [km] (edge)" : "Lopt [km]",
            fa->optimum.L / 1e3, fb->optimum.L / 1e3);
  table_row(out, "", "MDM@Lopt [kg]", fa->optimum.mdm, fb->optimum.mdm);
  fprintf(out, "%-10s %-16s %10s  %10s\n", "", "dominant noise",
          dominant(fa), dominant(fb));
}

static int print_table(FILE *out, const diff_side *a, const diff_side *b) {
  fprintf(out, "A = %s\nB = %s\n\n", a->name, b->name);
  table_params(out, a, b);
  fprintf(out, "%-10s %-16s %10s  %10s  %10s\n", "formation", "figure", "A",
          "B", "B/A");
  for (int i = 0; i < a->r.n; i++)
    table_formation(out, &a->r.f[i], find(&b->r, a->r.f[i].id));
  for (int i = 0; i < b->r.n; i++)
    if (!find(&a->r, b->r.f[i].id))
      fprintf(out, "%-10s not reported for A\n", b->r.f[i].id);
  fputc('\n', out);
  table_row(out, "TDI gain", "MDM(O2)/MDM(T3)", a->r.tdi_gain, b->r.tdi_gain);
  table_row(out, "SNR ratio", "T3/O2 at v0/2L", a->r.snr_ratio,
            b->r.snr_ratio);
  return ferror(out) ? -1 : 0;
}

static void json_pair(json_writer *w, const char *key, double va, double vb) {
  json_begin_object(w, key);
  json_number(w, "a", va);
  json_number(w, "b", vb);
  json_number(w, "ratio", ratio(va, vb));
  json_end_object(w);
}

static void json_params(json_writer *w, const diff_side *a,
                        const diff_side *b) {
  json_begin_object(w, "changed");
  for (size_t i = 0; i < registry_count(); i++) {
    const registry_param *r = registry_at(i);
    if (is_alias(r) || !differs(r, a, b)) continue;
    char va[64], vb[64];
    registry_format(r, registry_get(&a->s.m.p, r), va, sizeof va);
    registry_format(r, registry_get(&b->s.m.p, r), vb, sizeof vb);
    json_begin_object(w, r->name);
    if (r->kind == PARAM_CHOICE) {
      json_string(w, "a", va);
      json_string(w, "b", vb);
    } else {
      json_number(w, "a", registry_get(&a->s.m.p, r));
      json_number(w, "b", registry_get(&b->s.m.p, r));
    }
    json_end_object(w);
  }
  json_end_object(w);
}

static void json_formations(json_writer *w, const diff_side *a,
                            const diff_side *b) {
  json_begin_object(w, "formations");
  for (int i = 0; i < a->r.n; i++) {
    const results_formation *fa = &a->r.f[i], *fb = find(&b->r, fa->id);
    if (!fb || fa->status || fb->status) continue;
    json_begin_object(w, fa->id);
    json_pair(w, "mdm_kg", fa->mdm, fb->mdm);
    json_pair(w, "snr", fa->snr, fb->snr);
    json_pair(w, "optimal_separation_m", fa->optimum.L, fb->optimum.L);
    json_pair(w, "mdm_at_optimum_kg", fa->optimum.mdm, fb->optimum.mdm);
    json_begin_object(w, "dominant_noise");
    json_string(w, "a", dominant(fa));
    json_string(w, "b", dominant(fb));
    json_end_object(w);
    json_end_object(w);
  }
  json_end_object(w);
}

static int print_json(FILE *out, const diff_side *a, const diff_side *b) {
  json_writer w;
  json_init(&w, out);
  json_begin_object(&w, NULL);
  json_string(&w, "a", a->name);
  json_string(&w, "b", b->name);
  json_params(&w, a, b);
  json_formations(&w, a, b);
  json_pair(&w, "tdi_gain", a->r.tdi_gain, b->r.tdi_gain);
  json_pair(&w, "snr_ratio_at_peak", a->r.snr_ratio, b->r.snr_ratio);
  json_end_object(&w);
  fputc('\n', out);
  return ferror(out) ? -1 : 0;
}

static int render(const cli_options *o, const diff_side *a,
                  const diff_side *b) {
  cli_output out;
  int status = cli_output_open(&out);
  if (status) return status;
  int rc = o->json ? print_json(out.fp, a, b) : print_table(out.fp, a, b);
  if (rc) cli_error("cannot format the output");
  return cli_output_close(&out, rc == 0);
}

int cli_cmd_diff(const cli_options *o) {
  static diff_side side[2]; /* two result sets: keep them off the stack */
  int status = 0, built = 0;
  for (; built < 2 && !status; built++) {
    memset(&side[built], 0, sizeof side[built]);
    side[built].name = o->operands[built];
    status = build_side(o, &side[built]);
  }
  if (!status) status = render(o, &side[0], &side[1]);
  for (int i = 0; i < built; i++) cli_setup_free(&side[i].s);
  return status;
}
