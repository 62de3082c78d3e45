/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* libgeoreport: the public C API of georeport (pkg-config georeport).
 *
 * A mission is an opaque handle holding the parameters of the paper's
 * model (doc/model.md), the user formations loaded into it, the last
 * evaluation and the last error.  Every call that can fail returns a
 * status (georeport_status); the message that says what failed, naming
 * the file, line, setting or value, is georeport_last_error(m).  The
 * library never prints and never exits.  All numbers are SI unless a
 * name says otherwise (the --print --json keys: mdm_kg, f_peak_hz, ...).
 *
 * One handle must not be used by two threads at once; different handles
 * may.  Computations use the cores themselves (as georeport does).
 *
 * Stability: names, statuses and the layout of the structs below keep
 * their meaning within one SONAME (libgeoreport.so.0); additions change
 * the -version-info age, removals or layout changes the SONAME. */
#ifndef GEOREPORT_GEOREPORT_H
#define GEOREPORT_GEOREPORT_H
#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
  GEOREPORT_OK = 0,
  GEOREPORT_EINVAL = 1,    /* bad input: value, unit, range, file content */
  GEOREPORT_ENOTFOUND = 2, /* unknown parameter, formation, preset, quantity */
  GEOREPORT_EFAILED = 3,   /* a computation failed                          */
  GEOREPORT_ENOMEM = 4,    /* out of memory                                 */
  GEOREPORT_ERANGE = 5     /* index or count out of range                   */
} georeport_status;

/* A fixed English sentence for a status ("bad input", ...). */
const char *georeport_strerror(int status);
/* The package version, "0.1.0". */
const char *georeport_version(void);

/* ---- missions ------------------------------------------------------ */

typedef struct georeport_mission georeport_mission;

/* A mission at the registry's defaults; NULL only when out of memory. */
georeport_mission *georeport_mission_new(void);
/* An independent copy (parameters and user formations); NULL: no memory. */
georeport_mission *georeport_mission_copy(const georeport_mission *m);
void georeport_mission_free(georeport_mission *m);
/* The message of the last failed call on m ("" when none failed). */
const char *georeport_last_error(const georeport_mission *m);

/* A shipped preset (georeport --list-presets): replaces every parameter. */
int georeport_load_preset(georeport_mission *m, const char *name);
/* A mission file (README, "Mission files") or the same text from memory
 * (label names it in messages): loaded over the current values, so a
 * file may set only a few parameters.  Its `formations` list becomes
 * the mission's (what georeport_evaluate reports by default). */
int georeport_load_file(georeport_mission *m, const char *path);
int georeport_load_string(georeport_mission *m, const char *text,
                          const char *label);
/* A formation file (formations/README.md): its formation joins the
 * built-ins for every call that takes a formation id. */
int georeport_load_formation_file(georeport_mission *m, const char *path);

/* Sets parameter name from text as a user types it: "300 km", "25mW",
 * "7 dB", "1e-12", "thermal"; the unit must fit the parameter.
 * Validated (range, the band) as georeport --set is. */
int georeport_set(georeport_mission *m, const char *name, const char *value);
/* The same from an SI number (a choice: its index). */
int georeport_set_value(georeport_mission *m, const char *name, double value);
/* The SI value (a choice: its index) of parameter name. */
int georeport_get(georeport_mission *m, const char *name, double *value);
/* The value as georeport shows it, "200 km" or the choice's name. */
int georeport_format(georeport_mission *m, const char *name, char *buf,
                     size_t len);

/* ---- what there is ------------------------------------------------- */

typedef struct {
  const char *name;     /* "a0"                                          */
  const char *ascii;    /* "a_0"                                         */
  const char *unit;     /* SI, "m s^-2 Hz^-1/2" ("" dimensionless)        */
  const char *group;    /* "orbit", ..., "conventions"                    */
  const char *help;     /* one line                                      */
  int is_choice;        /* value is an index into choices               */
  int is_alias;         /* sets others too ("L": L12 and L23)           */
  double def, min, max; /* default and valid range (inclusive)          */
  const char *const *choices; /* NULL-terminated names, or NULL         */
} georeport_param;

int georeport_param_count(void);
/* Parameter i < georeport_param_count(); GEOREPORT_ERANGE else. */
int georeport_param_at(int i, georeport_param *out);

typedef struct {
  const char *id;       /* "T3"                                          */
  const char *symbol;   /* "alpha^T_3"                                   */
  const char *name;     /* one line                                      */
  int tdi, squeezed;    /* relies on known light times; squeezed light   */
  int nsats;
  int user;             /* loaded by georeport_load_formation_file       */
} georeport_formation;

/* The user formations of m, then the built-ins in the paper's order
 * (m may be NULL: the built-ins). */
int georeport_formation_count(const georeport_mission *m);
int georeport_formation_at(const georeport_mission *m, int i,
                           georeport_formation *out);

int georeport_preset_count(void);
/* Name and one-line help of preset i (help may be NULL). */
int georeport_preset_at(int i, const char **name, const char **help);

/* ---- evaluation ---------------------------------------------------- */

#define GEOREPORT_MAX_FORMATIONS 24
#define GEOREPORT_ID_LEN 24
#define GEOREPORT_REASON_LEN 160

/* Noise kinds, in the order of noise_share and of spectra. */
enum {
  GEOREPORT_NOISE_AN = 0,  /* accelerometer                            */
  GEOREPORT_NOISE_LPN = 1, /* laser phase (and left-over after TDI)    */
  GEOREPORT_NOISE_QN = 2,  /* quantum                                   */
  GEOREPORT_NOISE_NG = 3,  /* non-gravitational                         */
  GEOREPORT_NOISE_COUNT = 4
};
const char *georeport_noise_name(int kind); /* "an" "lpn" "qn" "ng" */

/* One formation's figures: the members of a --print --json formation.
 * A number that is missing is NaN (an undetectable mass: mdm_kg and
 * mdm_at_optimum_kg +inf) and its reason says why. */
typedef struct {
  char id[GEOREPORT_ID_LEN];
  int ok;                       /* 0: the row failed, error says why     */
  double mdm_kg, snr;           /* snr of the point mass M               */
  double optimal_separation_m, mdm_at_optimum_kg;
  int optimum_at_bound;         /* -1 lower edge, +1 upper, 0 inside     */
  int dominant_noise;           /* GEOREPORT_NOISE_*, -1 none            */
  double noise_share[GEOREPORT_NOISE_COUNT]; /* SNR-loss budget          */
  double qn_limit_xT, qn_limit_a0; /* eq:req1, eq:req2                   */
  double mdm_relative_accuracy;
  /* Why a figure is missing, "" when it is there. */
  char mdm_reason[GEOREPORT_REASON_LEN];     /* mdm_kg and snr           */
  char optimum_reason[GEOREPORT_REASON_LEN]; /* the optimum's two       */
  char xT_reason[GEOREPORT_REASON_LEN], a0_reason[GEOREPORT_REASON_LEN];
  char error[GEOREPORT_REASON_LEN];          /* ok = 0: what failed     */
  double mdm_ewh_m;             /* the MDM as water over a disc of radius
                                   disc_radius [m]; reason: mdm_reason  */
} georeport_row;

/* The figures of the whole set (they use the built-in O2 and T3). */
typedef struct {
  double tdi_gain;                /* MDM(O2) / MDM(T3)                    */
  double tdi_gain_nondestructive; /* max(1, tdi_gain)                     */
  double snr_ratio_at_peak;       /* T3 over O2 at f_peak                 */
  double f_peak_hz;               /* v0 / 2 L12                           */
  double received_power_w;        /* at L12, coherent light               */
  double delta_qn_m_rthz, delta_qn_squeezed_m_rthz;
  double effective_squeezing_db;
} georeport_summary;

/* Evaluates formations ids[0..n-1] (n = 0: the mission's list, else
 * every built-in) as georeport --print does; the rows and the summary
 * stay in m until the next evaluation. */
int georeport_evaluate(georeport_mission *m, const char *const *ids, int n);
int georeport_result_count(const georeport_mission *m);
int georeport_result_row(georeport_mission *m, int i, georeport_row *out);
int georeport_result_summary(georeport_mission *m, georeport_summary *out);
/* The MDM of one formation alone [kg] (+inf: undetectable), the number
 * georeport_evaluate gives, without the optimum and requirements; it
 * replaces the evaluation kept in m. */
int georeport_mdm(georeport_mission *m, const char *id, double *kg);

/* ---- spectra and sweeps -------------------------------------------- */

/* The band of the MDM integral [Hz]: fmin and its upper end. */
int georeport_band(georeport_mission *m, double *fmin, double *fmax);
/* Formation id at frequencies f[0..n-1] > 0: the signal |a(f)|
 * [m s^-2 Hz^-1], the noise ASDs per kind (noise has n *
 * GEOREPORT_NOISE_COUNT values, noise[k * n + i]) and their total
 * [m s^-2 Hz^-1/2], as georeport --spectrum.  Any output may be NULL. */
int georeport_spectrum(georeport_mission *m, const char *id, const double *f,
                       size_t n, double *signal, double *noise, double *total);

/* Figures of merit a sweep evaluates: "mdm", "snr", "mdm_opt", "l_opt",
 * "tdi_gain", ... (georeport_quantity_at). */
int georeport_quantity_count(void);
int georeport_quantity_at(int i, const char **name, const char **unit);
/* quantity of formation id with parameter param at values[0..n-1] (SI;
 * the other parameters as in m, which is left unchanged): out[i], NaN
 * where a point cannot be computed.  Gains and ratios are relative to
 * the built-in O2; the optimum is searched over 10 m .. 10^7 m. */
int georeport_sweep(georeport_mission *m, const char *id,
                    const char *quantity, const char *param,
                    const double *values, size_t n, double *out);

/* ---- gravity-field error spectra (doc/field.md, georeport --field) --- */

typedef struct {
  int degree;          /* maximum degree N, 2 .. 360                    */
  double arc_s;        /* arc length                                    */
  double step_s;       /* sampling interval                             */
  double days;         /* span of the arcs                              */
  double white_asd;    /* > 0: white noise of this ASD [m s^-2 Hz^-1/2];
                          0: the formation's own noise                   */
  double ewh_threshold_m; /* the resolution's cumulative-EWH threshold */
} georeport_field_settings;

/* --field's defaults: degree 30, 86400 s arcs, 30 s, 3 days, the
 * formation's noise, 0.01 m. */
void georeport_field_defaults(georeport_field_settings *s);

typedef struct {
  double resolution_km;   /* NaN: the threshold is not reached by N     */
  double condition;       /* of the normal matrix                       */
  double observations, unknowns;
} georeport_field_summary;

/* Field error spectra of formation id: each array holds degree - 1
 * values, l = 2 .. degree (any may be NULL): rms per coefficient, geoid
 * [m], cumulative geoid [m], EWH [m], cumulative EWH [m].  The settings
 * are checked as --field checks its options (doc/field.md's table):
 * GEOREPORT_EINVAL with the member, the option and --field's words. */
int georeport_field(georeport_mission *m, const char *id,
                    const georeport_field_settings *s, double *rms,
                    double *geoid, double *cumulative_geoid, double *ewh,
                    double *cumulative_ewh, georeport_field_summary *summary);

#ifdef __cplusplus
}
#endif
#endif
