/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The one parameter table.  Every other part of georeport (mission files,
 * --set, the TUI editor, figure labels, the README table) reads it; no
 * other file lists parameters.
 *
 * Ranges are inclusive.  A log-stepped parameter with zero_ok may also be
 * exactly 0 (the source is switched off); its min is then the smallest
 * positive value worth stepping to. */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "config_internal.h"
#include "config/registry.h"

#define OFF(field) offsetof(georeport_params, field)
#define NO2 REGISTRY_NO_OFFSET

static const char *const lpn_choices[] = {"thermal", "requirement", "none",
                                          NULL};
static const char *const tdi_choices[] = {"derivation", "published", NULL};
static const char *const leftover_choices[] = {"paper", "pessimistic", "raw",
                                               NULL};
static const char *const drift_choices[] = {"v0", "c", NULL};
static const char *const an_choices[] = {"per-link", "per-satellite", NULL};

/* Row helpers: a real parameter stepped in quarter decades, one stepped
 * linearly, and a named choice (index = the enum value in params.h). */
#define LOGP(nm, sym, asc, un, grp, hlp, off, off2, d, lo, hi, z)        \
  {nm, sym, asc, un, grp, hlp, PARAM_REAL, off, off2, d, lo, hi, STEP_LOG, \
   0.0, z, NULL}
#define LINP(nm, sym, asc, un, grp, hlp, off, d, lo, hi, st)                 \
  {nm, sym, asc, un, grp, hlp, PARAM_REAL, off, NO2, d, lo, hi, STEP_LINEAR, \
   st, 0, NULL}
#define CHOICE(nm, sym, grp, hlp, off, ch, n)                                \
  {nm, sym, nm, "", grp, hlp, PARAM_CHOICE, off, NO2, 0.0, 0.0, (n) - 1.0,  \
   STEP_LINEAR, 1.0, 0, ch}

#define ACC "m s^-2 Hz^-1/2"

static const registry_param params[] = {
    /* orbit and signal */
    LOGP("h", "h", "h", "m", "orbit",
         "orbital height above the point mass; f_h = v0/h (eq:acc_twosat)",
         OFF(h), NO2, 500e3, 1e3, 1e8, 0),
    LOGP("v0", "v<sub>0</sub>", "v_0", "m/s", "orbit",
         "along-track velocity; sets f_L = 2 v0/L12 and transit times L/v0",
         OFF(v0), NO2, 7600.0, 1.0, 1e5, 0),
    LINP("inclination", "i", "i", "rad", "orbit",
         "orbit inclination of the --field recovery (default 89 deg)",
         OFF(inclination), 89.0 * M_PI / 180.0, 0.0, M_PI, M_PI / 180.0),
    LOGP("L", "L", "L", "m", "orbit",
         "both arm lengths at once: sets L12 and L23 (reads back L12)",
         OFF(L12), OFF(L23), 200e3, 1e-3, 1e8, 0),
    LOGP("L12", "L<sub>12</sub>", "L_12", "m", "orbit",
         "separation of satellites 1 and 2 (eq:acc_twosat, apen:unequalsep)",
         OFF(L12), NO2, 200e3, 1e-3, 1e8, 0),
    LOGP("L23", "L<sub>23</sub>", "L_23", "m", "orbit",
         "separation of satellites 2 and 3 (apen:unequalsep)", OFF(L23), NO2,
         200e3, 1e-3, 1e8, 0),
    LOGP("M", "M", "M", "kg", "orbit",
         "point mass on the surface whose SNR is reported (SNR)", OFF(M), NO2,
         1e13, 1.0, 1e25, 0),
    LOGP("disc_radius", "r<sub>disc</sub>", "r_disc", "m", "orbit",
         "radius of the disc over which --print and the view spread the MDM "
         "as equivalent water height (doc/model.md)",
         OFF(disc_radius), NO2, 200e3, 1e3, 5e6, 0),
    LINP("G", "G", "G", "m^3 kg^-1 s^-2", "orbit",
         "gravitational constant; the paper uses 6.67e-11 (eq:acc_twosat)",
         OFF(G), 6.67e-11, 6.0e-11, 7.0e-11, 1e-14),
    /* accelerometer */
    LOGP("a0", "a<sub>0</sub>", "a_0", ACC, "accelerometer",
         "accelerometer white noise; 0 switches it off (an_aspec)", OFF(a0),
         NO2, 1e-10, 1e-20, 1e-6, 1),
    LOGP("fk", "f<sub>k</sub>", "f_k", "Hz", "accelerometer",
         "accelerometer 1/f corner frequency; 0 = white (an_aspec)", OFF(fk),
         NO2, 5e-3, 1e-7, 10.0, 1),
    /* laser */
    CHOICE("lpn_model", "LPN model", "laser",
           "laser phase noise: cavity thermal (lpn_aspec2), GRACE-FO "
           "requirement (lpn_aspec) or none",
           OFF(lpn_model), lpn_choices, 3),
    LOGP("xT", "x<sub>T</sub>", "x_T", "", "laser",
         "laser thermal noise of the cavity (lpn_aspec2)", OFF(xT), NO2,
         1e-15, 1e-25, 1e-9, 1),
    LOGP("xc", "x<sub>c</sub>", "x_c", "m Hz^-1/2", "laser",
         "laser white noise of the requirement (lpn_aspec, fig4new: 8 nm)",
         OFF(xc), NO2, 8e-9, 1e-18, 1e-3, 1),
    /* optics and quantum noise */
    LOGP("P0", "P<sub>0</sub>", "P_0", "W", "optics",
         "transmitted laser power (sec:loss)", OFF(P0), NO2, 25e-3, 1e-12,
         1e3, 0),
    LOGP("aperture", "a", "a", "m", "optics",
         "receiving aperture radius (sec:loss)", OFF(aperture), NO2, 0.05,
         1e-4, 10.0, 0),
    LOGP("w0", "w<sub>0</sub>", "w_0", "m", "optics",
         "transmitted beam waist; not stated in the paper (sec:loss)",
         OFF(w0), NO2, 2.5e-3, 1e-5, 1.0, 0),
    LOGP("wavelength", "&#955;", "lambda", "m", "optics",
         "laser wavelength (sec:loss)", OFF(wavelength), NO2, 1064e-9, 1e-7,
         1e-4, 0),
    LINP("pointing", "&#952;", "theta", "rad", "optics",
         "pointing error angle; beam off centre by L theta (sec:loss)",
         OFF(pointing), 0.0, 0.0, 0.1, 1e-6),
    LINP("squeezing_db", "r<sub>dB</sub>", "r_dB", "dB", "optics",
         "injected squeezing of squeezed formations (eq:SNspec)",
         OFF(squeezing_db), 7.0, 0.0, 30.0, 0.5),
    /* TDI */
    LOGP("delta_pos", "&#948;<sub>pos</sub>", "delta_pos", "m", "tdi",
         "arm-length knowledge; left-over LPN after TDI (LPNexp)",
         OFF(delta_pos), NO2, 5e-3, 1e-9, 1e3, 1),
    /* non-gravitational acceleration */
    LOGP("ng_an", "a<sub>n</sub>", "a_n", ACC, "non-gravitational",
         "differential NG acceleration at 200 km (NGfreqspec)", OFF(ng_an),
         NO2, 2e-8, 1e-20, 1e-3, 1),
    LOGP("ng_fn", "f<sub>n</sub>", "f_n", "Hz", "non-gravitational",
         "corner frequency of the NG spectrum (NGfreqspec)", OFF(ng_fn), NO2,
         3e-2, 1e-6, 10.0, 0),
    LOGP("pair_sep", "d<sub>AB</sub>", "d_AB", "m", "non-gravitational",
         "separation within a close A-B pair; NG residual scales with it "
         "(NGfreqspec)",
         OFF(pair_sep), NO2, 1.0, 1e-6, 1e6, 1),
    LOGP("drag_factor", "k<sub>drag</sub>", "k_drag", "", "non-gravitational",
         "drag relative to GRACE; scales the NG acceleration (NGfreqspec)",
         OFF(drag_factor), NO2, 1.0, 1e-6, 1e3, 1),
    LOGP("mass_ratio", "m<sub>B</sub>/m<sub>A</sub>", "m_B/m_A", "",
         "non-gravitational",
         "heavy/light satellite mass ratio of the DM formations (SixSatApen)",
         OFF(mass_ratio), NO2, 2.0, 1.0001, 1e3, 0),
    LINP("drift1", "&#916;<sub>1</sub>", "Delta_1", "m", "non-gravitational",
         "drift of pair 1 of the six-satellite formation (SixSatApen)",
         OFF(drift1), 0.0, -1e3, 1e3, 0.1),
    LINP("drift2", "&#916;<sub>2</sub>", "Delta_2", "m", "non-gravitational",
         "drift of pair 2 of the six-satellite formation (SixSatApen)",
         OFF(drift2), 0.0, -1e3, 1e3, 0.1),
    LINP("drift3", "&#916;<sub>3</sub>", "Delta_3", "m", "non-gravitational",
         "drift of pair 3 of the six-satellite formation (SixSatApen)",
         OFF(drift3), 0.0, -1e3, 1e3, 0.1),
    /* integration band */
    LOGP("fmin", "f<sub>min</sub>", "f_min", "Hz", "band",
         "lower limit of the MDM integral; the paper integrates from 0 "
         "(minmass)",
         OFF(fmin), NO2, 1e-12, 1e-20, 1.0, 0),
    LOGP("fmax", "f<sub>max</sub>", "f_max", "Hz", "band",
         "upper limit of the MDM integral; 0 = where K0 has decayed (minmass)",
         OFF(fmax), NO2, 0.0, 1e-6, 1e3, 1),
    /* conventions (errata of the paper, doc/model.md) */
    CHOICE("tdi_noise", "TDI noise", "conventions",
           "TDI noise transfer: 2 sqrt2 |sin(pi f/f_c)| as derived, or the "
           "appendix's form (tdi_noise_sources_apen)",
           OFF(tdi_noise), tdi_choices, 2),
    CHOICE("leftover_lpn", "left-over LPN", "conventions",
           "left-over laser phase noise after TDI: main text, pessimistic or "
           "raw expansion (LPNexp)",
           OFF(leftover_lpn), leftover_choices, 3),
    CHOICE("drift_delay", "drift delay", "conventions",
           "six-satellite drift delays Delta/v0 (the paper) or Delta/c "
           "(SixSatApen)",
           OFF(drift_delay), drift_choices, 2),
    CHOICE("an_model", "AN model", "conventions",
           "accelerometer noise: independent per link (the paper) or one "
           "source per accelerometer (an_aspec)",
           OFF(an_model), an_choices, 2),
};

#define NPARAMS (sizeof params / sizeof params[0])

size_t registry_count(void) { return NPARAMS; }

const registry_param *registry_at(size_t i) {
  return i < NPARAMS ? &params[i] : NULL;
}

const registry_param *registry_find(const char *name) {
  if (!name) return NULL;
  for (size_t i = 0; i < NPARAMS; i++)
    if (strcmp(params[i].name, name) == 0) return &params[i];
  return NULL;
}

const char *registry_suggest(const char *name) {
  if (!name) return NULL;
  cfg_suggestion s;
  cfg_suggest_init(&s);
  for (size_t i = 0; i < NPARAMS; i++) cfg_suggest_try(&s, name, params[i].name);
  return cfg_suggest_result(&s, name);
}

static double *real_field(georeport_params *p, size_t off) {
  return (double *)(void *)((char *)p + off);
}

static int *int_field(georeport_params *p, size_t off) {
  return (int *)(void *)((char *)p + off);
}

/* Stores an already validated value (and its second field, for "L"). */
static void store(georeport_params *p, const registry_param *r, double v) {
  if (r->kind == PARAM_CHOICE) {
    *int_field(p, r->offset) = (int)v;
    return;
  }
  *real_field(p, r->offset) = v;
  if (r->offset2 != REGISTRY_NO_OFFSET) *real_field(p, r->offset2) = v;
}

void registry_defaults(georeport_params *p) {
  memset(p, 0, sizeof *p);
  for (size_t i = 0; i < NPARAMS; i++) store(p, &params[i], params[i].def);
}

double registry_get(const georeport_params *p, const registry_param *r) {
  const char *base = (const char *)p + r->offset;
  if (r->kind == PARAM_CHOICE) return (double)*(const int *)(const void *)base;
  return *(const double *)(const void *)base;
}

const char *registry_choice_name(const registry_param *r, int v) {
  if (!r || r->kind != PARAM_CHOICE || v < 0) return NULL;
  for (int i = 0; r->choices[i]; i++)
    if (i == v) return r->choices[i];
  return NULL;
}

static int in_range(const registry_param *r, double v) {
  if (r->zero_ok && v == 0.0) return 1;
  return v >= r->min && v <= r->max;
}

/* "1 km to 100000 km", or "0 or 1e-20 .. " for a parameter with zero_ok. */
static void describe_range(const registry_param *r, char *buf, size_t len) {
  char lo[48], hi[48];
  registry_format(r, r->min, lo, sizeof lo);
  registry_format(r, r->max, hi, sizeof hi);
  snprintf(buf, len, "%s%s to %s", r->zero_ok ? "0 or " : "", lo, hi);
}

static int check_choice(const registry_param *r, double v, char *err,
                        size_t errlen) {
  if (v == floor(v) && in_range(r, v)) return 0;
  char list[160];
  cfg_choice_list(r, list, sizeof list);
  cfg_snprintf(err, errlen,
               "choice index %g is not valid (0 to %g for: %s)", v, r->max,
               list);
  return -1;
}

static int check_real(const registry_param *r, double v, char *err,
                      size_t errlen) {
  if (isnan(v) || isinf(v)) {
    snprintf(err, errlen, "%s is not a finite number", isnan(v) ? "NaN"
             : v > 0                                             ? "+Inf"
                                                                 : "-Inf");
    return -1;
  }
  if (in_range(r, v)) return 0;
  char val[48], range[112];
  registry_format(r, v, val, sizeof val);
  describe_range(r, range, sizeof range);
  if (v < 0 && r->min >= 0 && strcmp(r->unit, "m") == 0)
    snprintf(err, errlen, "negative length %s (valid: %s)", val, range);
  else
    snprintf(err, errlen, "%s is out of range (valid: %s)", val, range);
  return -1;
}

int registry_set(georeport_params *p, const registry_param *r, double v,
                 char *err, size_t errlen) {
  int rc = r->kind == PARAM_CHOICE ? check_choice(r, v, err, errlen)
                                   : check_real(r, v, err, errlen);
  if (rc == 0) store(p, r, v);
  return rc;
}

int registry_apply_override(georeport_params *p, const char *assignment,
                            char *err, size_t errlen) {
  const char *eq = strchr(assignment, '=');
  if (!eq) {
    snprintf(err, errlen, "'%s': expected NAME=VALUE", assignment);
    return -1;
  }
  char name[64];
  while (*assignment == ' ') assignment++;
  size_t n = (size_t)(eq - assignment);
  while (n > 0 && assignment[n - 1] == ' ') n--;
  if (n >= sizeof name) n = sizeof name - 1;
  memcpy(name, assignment, n);
  name[n] = '\0';
  const registry_param *r = registry_find(name);
  if (!r) {
    const char *s = registry_suggest(name);
    snprintf(err, errlen, "unknown parameter '%s'%s%s%s", name,
             s ? "; did you mean " : "", s ? s : "", s ? "?" : "");
    return -1;
  }
  char why[200];
  double v;
  if (registry_parse(r, eq + 1, &v, why, sizeof why) != 0 ||
      registry_set(p, r, v, why, sizeof why) != 0) {
    snprintf(err, errlen, "%s: %s", r->name, why);
    return -1;
  }
  return 0;
}
