/* Axes of report panels: what is swept (a registry parameter or the
 * frequency), over which range, and how it is shown. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "report_internal.h"

static const char *const axis_keys[] = {"param", "from", "to", "points",
                                        "scale", "min", "max", "unit",
                                        "label", NULL};

static int read_scale(rl_ctx *c, const config_setting_t *g, report_axis *a) {
  char scale[16] = "";
  if (rl_string(c, g, "scale", scale, sizeof scale)) return 2;
  if (!scale[0]) return 0;
  if (strcmp(scale, "log") && strcmp(scale, "linear"))
    return cfg_fail(c->d, config_setting_get_member(g, "scale"), "scale",
                    c->err, c->errlen, "expected \"log\" or \"linear\"");
  a->log = strcmp(scale, "log") == 0;
  return 0;
}

static int read_param(rl_ctx *c, const config_setting_t *g, report_axis *a) {
  char name[64] = "";
  if (rl_string(c, g, "param", name, sizeof name)) return 2;
  if (!name[0]) return 0;
  const config_setting_t *s = config_setting_get_member(g, "param");
  a->param = registry_find(name);
  if (!a->param) {
    const char *best = registry_suggest(name);
    return cfg_fail(c->d, s, "param", c->err, c->errlen,
                    "unknown parameter '%s'%s%s%s", name,
                    best ? "; did you mean '" : "", best ? best : "",
                    best ? "'?" : "");
  }
  if (a->param->kind != PARAM_REAL)
    return cfg_fail(c->d, s, "param", c->err, c->errlen,
                    "'%s' is a choice, not a number to sweep", name);
  return 0;
}

/* The swept range must be inside the parameter's valid range. */
static int check_range(rl_ctx *c, const config_setting_t *g,
                       const report_axis *a) {
  const config_setting_t *s = config_setting_get_member(g, "to");
  if (!(a->from > 0 || !a->log) || !(a->to > 0 || !a->log) ||
      !isfinite(a->from) || !isfinite(a->to) || a->from == a->to)
    return cfg_fail(c->d, s ? s : g, "to", c->err, c->errlen,
                    "need finite from != to (> 0 on a log axis)");
  if (!a->param) return 0;
  georeport_params p;
  char why[200];
  registry_defaults(&p);
  if (registry_set(&p, a->param, a->from, why, sizeof why) ||
      registry_set(&p, a->param, a->to, why, sizeof why))
    return cfg_fail(c->d, s ? s : g, "to", c->err, c->errlen, "%s", why);
  return 0;
}

static int read_unit(rl_ctx *c, const config_setting_t *g, const char *si,
                     report_axis *a) {
  a->factor = 1.0;
  if (rl_string(c, g, "unit", a->unit, sizeof a->unit)) return 2;
  if (!a->unit[0]) return 0;
  a->factor = report_unit_factor(si, a->unit);
  if (!isfinite(a->factor) || a->factor <= 0)
    return cfg_fail(c->d, config_setting_get_member(g, "unit"), "unit",
                    c->err, c->errlen, "'%s' is not a unit of '%s'", a->unit,
                    si[0] ? si : "a dimensionless value");
  return 0;
}

int rl_axis(rl_ctx *c, const config_setting_t *g, const char *name,
            int swept, report_axis *a) {
  const config_setting_t *s = config_setting_get_member(g, name);
  a->lo = a->hi = (double)NAN;
  a->factor = 1.0;
  if (!s) {
    if (swept != 1) return 0;
    return cfg_fail(c->d, g, name, c->err, c->errlen,
                    "missing: this panel needs the group %s = { ... }", name);
  }
  a->line = config_setting_source_line(s);
  if (!config_setting_is_group(s))
    return cfg_fail(c->d, s, name, c->err, c->errlen,
                    "expected a group { param = ...; from = ...; ... }");
  int rc = cfg_check_members(c->d, s, name, axis_keys, c->err, c->errlen);
  if (!rc) rc = read_param(c, s, a);
  if (!rc && swept == 1 && !a->param && strcmp(name, "f") != 0)
    return cfg_fail(c->d, s, name, c->err, c->errlen,
                    "missing: param = \"NAME\" (a registry parameter)");
  if (a->param) snprintf(a->unit_si, sizeof a->unit_si, "%s", a->param->unit);
  const char *si = a->unit_si;
  if (!rc) rc = read_scale(c, s, a);
  if (!rc) rc = read_unit(c, s, si, a);
  if (!rc) rc = rl_value(c, s, "from", si, &a->from);
  if (!rc) rc = rl_value(c, s, "to", si, &a->to);
  if (!rc) rc = rl_value(c, s, "min", si, &a->lo);
  if (!rc) rc = rl_value(c, s, "max", si, &a->hi);
  if (!rc) rc = rl_int(c, s, "points", 2, REPORT_MAX_POINTS, &a->points);
  if (!rc) rc = rl_string(c, s, "label", a->label, sizeof a->label);
  if (!rc && swept == 1) rc = check_range(c, s, a);
  return rc;
}

double report_axis_value(const report_axis *a, int i, int n) {
  if (n < 2) n = 2;
  double t = (double)i / (double)(n - 1);
  if (i <= 0) return a->from;
  if (i >= n - 1) return a->to;
  if (a->log) return exp(log(a->from) + t * (log(a->to) - log(a->from)));
  return a->from + t * (a->to - a->from);
}

int report_axis_points(const report_axis *a, double scale) {
  int n = a->points;
  if (scale > 0 && scale < 1) n = (int)ceil(n * scale);
  return n < 3 ? 3 : n;
}
