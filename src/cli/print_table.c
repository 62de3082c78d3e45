/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* --print: the result set as a table for people.  Numbers carry three
 * significant figures, the precision the paper quotes and more than the
 * model's inputs usually justify. */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "cli.h"
#include "field/field.h"
#include "config/registry.h"

/* Parameters shown in the header line: the ones that set the regime. */
static const char *const header_params[] = {
    "h", "L12", "L23", "a0", "lpn_model", "P0", "aperture", "M"};

/* "inf" for an undetectable mass, "-" for a missing figure; the
 * footnotes say why. */
static void sci(double v, char *buf, size_t len) {
  if (v == 0) v = 0.0; /* -0 (e.g. no squeezing left) prints as 0 */
  if (isfinite(v))
    snprintf(buf, len, "%.2e", v);
  else
    snprintf(buf, len, isinf(v) ? "inf" : "-");
}

/* One "name = value" list, wrapped before column 79. */
static void print_header(FILE *out, const georeport_params *p) {
  char val[64], item[96];
  size_t n = sizeof header_params / sizeof header_params[0];
  int col = fprintf(out, "Mission:");
  for (size_t i = 0; i < n; i++) {
    const registry_param *r = registry_find(header_params[i]);
    if (!r) continue;
    registry_format(r, registry_get(p, r), val, sizeof val);
    int len = snprintf(item, sizeof item, " %s = %s%s", r->name, val,
                       i + 1 < n ? "," : "");
    if (col + len > 78) col = fprintf(out, "\n ");
    col += fprintf(out, "%s", item);
  }
  fputs("\n\n", out);
}

static int id_width(const results_set *r) {
  int w = (int)strlen("formation");
  for (int i = 0; i < r->n; i++)
    if ((int)strlen(r->f[i].id) > w) w = (int)strlen(r->f[i].id);
  return w;
}

/* '<' or '>' when the minimiser stopped at an edge of the search range:
 * the true optimum lies at or beyond that edge. */
static char bound_mark(const analysis_optimum *o) {
  if (!o->at_bound) return ' ';
  return o->at_bound < 0 ? '<' : '>';
}

static void print_columns(FILE *out, int w, const georeport_params *p) {
  const char *laser = p->lpn_model == LPN_REQUIREMENT ? "x_c@QN" : "x_T@QN";
  fprintf(out, "%-*s  %8s  %8s  %8s  %9s   %8s  %-5s  %8s  %8s\n", w, "formation",
          "MDM [kg]", "EWH [m]", "SNR(M)", "Lopt [km]", "MDM@Lopt", "noise", laser,
          "a0@QN");
}

static void print_row(FILE *out, int w, const results_formation *f) {
  char mdm[16], ewh[16], snr[16], lopt[16], mopt[16], xt[16], a0[16];
  if (f->status != GSL_SUCCESS) {
    fprintf(out, "%-*s  failed: %s\n", w, f->id, gsl_strerror(f->status));
    return;
  }
  sci(f->mdm, mdm, sizeof mdm);
  sci(f->mdm_ewh, ewh, sizeof ewh);
  sci(f->snr, snr, sizeof snr);
  sci(f->optimum.L / 1e3, lopt, sizeof lopt);
  sci(f->optimum.mdm, mopt, sizeof mopt);
  sci(f->req.xT, xt, sizeof xt);
  sci(f->req.a0, a0, sizeof a0);
  const char *dom = f->dominant >= 0 && f->dominant < NOISE_COUNT
                        ? engine_noise_name(f->dominant)
                        : "-";
  fprintf(out, "%-*s  %8s  %8s  %8s  %9s%c  %8s  %-5s  %8s  %8s\n", w, f->id, mdm,
          ewh, snr, lopt, bound_mark(&f->optimum), mopt, dom, xt, a0);
}

/* One line per missing or infinite figure of a row: what and why. */
static void reason_line(FILE *out, const char *id, const char *what,
                        const char *why, int status) {
  if (!why) return;
  fprintf(out, "%s %s: %s%s%s\n", id, what, why,
          status != GSL_SUCCESS ? ": " : "",
          status != GSL_SUCCESS ? gsl_strerror(status) : "");
}

static void print_reasons(FILE *out, const results_set *r) {
  for (int i = 0; i < r->n; i++) {
    const results_formation *f = &r->f[i];
    if (f->status != GSL_SUCCESS) continue;
    reason_line(out, f->id, "MDM", f->mdm_why, GSL_SUCCESS);
    if (f->mdm_rel_err > ANALYSIS_TOL)
      fprintf(out, "%s MDM: good to %.1e only (asked %.0e)\n", f->id,
              f->mdm_rel_err, ANALYSIS_TOL);
    if (!f->mdm_why) reason_line(out, f->id, "Lopt", f->optimum.why, GSL_SUCCESS);
    reason_line(out, f->id, "x_T@QN", f->req.xT_why, f->req.xT_status);
    reason_line(out, f->id, "a0@QN", f->req.a0_why, f->req.a0_status);
  }
}

static void print_footnotes(FILE *out, const georeport_params *p,
                            const results_set *r) {
  int lo = 0, hi = 0;
  for (int i = 0; i < r->n; i++) {
    char m = r->f[i].status == GSL_SUCCESS ? bound_mark(&r->f[i].optimum) : ' ';
    lo |= m == '<';
    hi |= m == '>';
  }
  if (lo)
    fprintf(out,
            "< optimum at the lower edge of the search range (%g m);\n"
            "  the true optimum is at or below it\n",
            ANALYSIS_L_MIN);
  if (hi)
    fprintf(out,
            "> optimum at the upper edge of the search range (%g km);\n"
            "  the true optimum is at or above it\n",
            ANALYSIS_L_MAX / 1e3);
  print_reasons(out, r);
  char disc[48];
  registry_format(registry_find("disc_radius"), p->disc_radius, disc, sizeof disc);
  fprintf(out,
          "EWH: the MDM as equivalent water height over a disc of radius %s\n"
          "  (disc_radius): MDM / (rho_w pi r^2), rho_w = %g kg m^-3\n",
          disc, FIELD_RHO_W);
  fputs(
      "noise: the dominant one, with the largest share of the SNR loss\n"
      "  (an accelerometer, lpn laser phase, qn quantum, ng "
      "non-gravitational)\n"
      "x_T@QN (x_c@QN), a0@QN: laser and accelerometer noise levels at which\n"
      "  they would equal quantum noise (eq:req1, eq:req2)\n",
      out);
}

static void summary_line(FILE *out, const char *label, double v,
                         const char *unit) {
  char num[16];
  sci(v, num, sizeof num);
  fprintf(out, "%-44s %s%s%s\n", label, num, unit[0] ? " " : "", unit);
}

static void print_summary(FILE *out, const results_set *r) {
  char label[64], f[16];
  sci(r->f_peak, f, sizeof f);
  snprintf(label, sizeof label, "SNR ratio T3 / O2 at v0/2L12 = %s Hz:", f);
  fputc('\n', out);
  summary_line(out, "TDI gain, MDM(O2) / MDM(T3):", r->tdi_gain, "");
  summary_line(out, "  non-destructive, max(1, gain):", r->tdi_gain_nondestructive, "");
  summary_line(out, label, r->snr_ratio, "");
  summary_line(out, "Received power at L12:", r->link_coherent.received_power,
               "W");
  summary_line(out,
               "delta_QN at L12, coherent light:", r->link_coherent.delta_qn,
               "m Hz^-1/2");
  summary_line(out, "delta_QN at L12, squeezed light (S2):", r->link.delta_qn,
               "m Hz^-1/2");
  summary_line(
      out, "Effective squeezing at L12 (S2):", r->link.eff_squeezing_db, "dB");
}

int cli_print_table(FILE *out, const georeport_params *p,
                    const results_set *r) {
  int w = id_width(r);
  print_header(out, p);
  print_columns(out, w, p);
  for (int i = 0; i < r->n; i++) print_row(out, w, &r->f[i]);
  fputc('\n', out);
  print_footnotes(out, p, r);
  print_summary(out, r);
  return ferror(out) ? -1 : 0;
}
