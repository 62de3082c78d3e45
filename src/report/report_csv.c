/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* The data behind a figure: named columns, their CSV file (RFC 4180,
 * UTF-8) and its provenance (JSON).  One column per plotted curve with
 * unique plain-text "name [unit]" headers without commas (text cells are
 * quoted); numbers in the C locale with the shortest digits that read
 * back exactly, an empty field where there is none; written to a
 * temporary file and renamed, so no half-written file is ever left. */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "config/atomic_file.h"
#include "report_internal.h"

report_column *report_data_add(report_panel_data *d, int role, int curve,
                               int kind, const char *name, const char *unit,
                               size_t n) {
  if (d->ncols >= REPORT_MAX_COLUMNS) return NULL;
  report_column *c = &d->col[d->ncols];
  memset(c, 0, sizeof *c);
  c->role = role;
  c->curve = curve;
  c->kind = kind;
  report_markup_plain(name, c->name, sizeof c->name);
  snprintf(c->unit, sizeof c->unit, "%s", unit);
  c->n = n;
  if (role == REPORT_COL_TEXT)
    c->text = calloc(n ? n : 1, sizeof *c->text);
  else
    c->v = calloc(n ? n : 1, sizeof *c->v);
  if (!c->v && !c->text) return NULL;
  for (size_t i = 0; c->v && i < n; i++) c->v[i] = (double)NAN;
  d->ncols++;
  return c;
}

void report_panel_data_free(report_panel_data *d) {
  for (int i = 0; i < d->ncols; i++) {
    free(d->col[i].v);
    for (size_t k = 0; d->col[i].text && k < d->col[i].n; k++)
      free(d->col[i].text[k]);
    free(d->col[i].text);
  }
  d->ncols = 0;
}

void report_figure_data_free(report_figure_data *d) {
  for (int i = 0; i < d->npanels; i++) report_panel_data_free(&d->p[i]);
  d->npanels = 0;
}

/* An RFC 4180 field: quoted (quotes doubled) when it holds a comma, a
 * quote or a line break, else as it is. */
static void write_field(FILE *fp, const char *s) {
  if (!strpbrk(s, ",\"\r\n")) {
    fputs(s, fp);
    return;
  }
  fputc('"', fp);
  for (; *s; s++) {
    if (*s == '"') fputc('"', fp);
    fputc(*s, fp);
  }
  fputc('"', fp);
}

/* A header name holds no comma: numpy's genfromtxt(names=True) knows no
 * quotes.  "2 W, x_c" -> "2 W - x_c", "α^T_{6,DM}" -> "α^T_{6 DM}". */
static void name_without_commas(const char *in, char *out, size_t len) {
  size_t n = 0;
  for (; *in && n + 3 < len; in++) {
    if (*in != ',') {
      out[n++] = *in;
    } else if (in[1] == ' ') {
      memcpy(out + n, " -", 2);
      n += 2;
    } else {
      out[n++] = ' ';
    }
  }
  out[n] = '\0';
}

/* "a) name [unit]" ("a) name (2) [unit]" for the second of that name):
 * a dimensionless number says [1]; a table's values carry their units in
 * its "unit" column. */
static void column_title(const report_figure *f, const report_panel_data *pd,
                         const report_column *c, int copy, char *out,
                         size_t len) {
  const report_panel *pn = &f->panels[pd->panel];
  const char *tag = f->npanels > 1 ? pn->tag : "";
  int unitless = c->role == REPORT_COL_TEXT || pn->type == REPORT_TABLE;
  char nth[16] = "", name[2 * REPORT_STR];
  if (copy > 1) snprintf(nth, sizeof nth, " (%d)", copy);
  name_without_commas(c->name, name, sizeof name);
  snprintf(out, len, "%s%s%s%s%s%s%s", tag, tag[0] ? " " : "", name, nth,
           unitless ? "" : " [", unitless ? "" : c->unit[0] ? c->unit : "1",
           unitless ? "" : "]");
}

typedef char column_title_buf[2 * REPORT_STR + 32];

static int title_seen(const column_title_buf *seen, int n, const char *t) {
  for (int j = 0; j < n; j++)
    if (strcmp(seen[j], t) == 0) return 1;
  return 0;
}

/* Column titles, each unique. */
static int write_header(FILE *fp, const report_figure_data *d,
                        const report_figure *f) {
  column_title_buf *seen = calloc((size_t)report_data_columns(d) + 1,
                                  sizeof *seen);
  int nseen = 0;
  if (!seen) return -1;
  for (int i = 0; i < d->npanels; i++)
    for (int k = 0; k < d->p[i].ncols; k++) {
      int copy = 1;
      do
        column_title(f, &d->p[i], &d->p[i].col[k], copy++, seen[nseen],
                     sizeof seen[0]);
      while (title_seen(seen, nseen, seen[nseen]));
      if (nseen) fputc(',', fp);
      write_field(fp, seen[nseen++]);
    }
  fputc('\n', fp);
  free(seen);
  return 0;
}

static size_t rows_of(const report_figure_data *d) {
  size_t rows = 0;
  for (int i = 0; i < d->npanels; i++)
    for (int k = 0; k < d->p[i].ncols; k++)
      if (d->p[i].col[k].n > rows) rows = d->p[i].col[k].n;
  return rows;
}

/* One NaN spelling: the empty field (also past a column's end). */
static void write_cell(FILE *fp, const report_column *c, size_t row) {
  char num[40];
  if (row >= c->n) return;
  if (c->text) {
    write_field(fp, c->text[row] ? c->text[row] : "");
  } else if (isfinite(c->v[row])) {
    cfg_format_exact(c->v[row], num, sizeof num);
    fputs(num, fp);
  }
}

/* A figure that is one heat map is written as gnuplot's pm3d reads it:
 * a blank line after each scan (each y value).  pandas and numpy skip
 * blank lines. */
static size_t scan_length(const report_figure_data *d) {
  if (d->npanels != 1) return 0;
  for (int k = 0; k < d->p[0].ncols; k++)
    if (d->p[0].col[k].role < REPORT_COL_MAP_X ||
        d->p[0].col[k].role > REPORT_COL_MAP_Z)
      return 0;
  return d->p[0].nx;
}

static void write_rows(FILE *fp, const report_figure_data *d) {
  size_t rows = rows_of(d), scan = scan_length(d);
  for (size_t r = 0; r < rows; r++) {
    if (scan && r > 0 && r % scan == 0) fputc('\n', fp);
    int first = 1;
    for (int i = 0; i < d->npanels; i++)
      for (int k = 0; k < d->p[i].ncols; k++) {
        if (!first) fputc(',', fp);
        write_cell(fp, &d->p[i].col[k], r);
        first = 0;
      }
    fputc('\n', fp);
  }
}

int report_data_columns(const report_figure_data *d) {
  int n = 0;
  for (int i = 0; i < d->npanels; i++) n += d->p[i].ncols;
  return n;
}

int report_write_csv(const report_figure_data *d, const report_figure *f,
                     const char *path, char *err, size_t errlen) {
  atomic_file a;
  if (atomic_file_open(&a, path, err, errlen) != 0) return REPORT_EFAIL;
  if (write_header(a.fp, d, f) != 0) {
    atomic_file_abort(&a);
    snprintf(err, errlen, "%s: out of memory", path);
    return REPORT_EFAIL;
  }
  write_rows(a.fp, d);
  return atomic_file_commit(&a, err, errlen) == 0 ? 0 : REPORT_EFAIL;
}

/* A JSON string: quotes, backslashes and control characters escaped. */
static void json_string(FILE *fp, const char *s) {
  fputc('"', fp);
  for (; *s; s++) {
    unsigned char ch = (unsigned char)*s;
    if (ch == '"' || ch == '\\')
      fprintf(fp, "\\%c", ch);
    else if (ch < 0x20)
      fprintf(fp, "\\u%04x", ch);
    else
      fputc(ch, fp);
  }
  fputc('"', fp);
}

static void json_member(FILE *fp, const char *key, const char *value) {
  fputs(",\n  ", fp);
  json_string(fp, key);
  fputs(": ", fp);
  json_string(fp, value);
}

int report_write_csv_meta(const report *r, const report_figure *f,
                          double points_scale, double sim_scale,
                          const char *path, char *err, size_t errlen) {
  atomic_file a;
  char title[2 * REPORT_STR], csv[REPORT_ID_LEN + 8], num[40];
  if (atomic_file_open(&a, path, err, errlen) != 0) return REPORT_EFAIL;
  snprintf(csv, sizeof csv, "%s.csv", f->id);
  fputs("{\n  \"csv\": ", a.fp);
  json_string(a.fp, csv);
  json_member(a.fp, "figure", f->id);
  report_markup_plain(f->title, title, sizeof title);
  json_member(a.fp, "title", title);
  json_member(a.fp, "report", r->name);
  report_markup_plain(r->title, title, sizeof title);
  json_member(a.fp, "report_title", title);
  json_member(a.fp, "mission", "../mission.cfg");
  fputs(",\n  \"figure_set\": [", a.fp);
  for (int i = 0; i < f->set.n; i++) {
    fputs(i ? ", " : "", a.fp);
    json_string(a.fp, f->set.s[i]);
  }
  fputs("]", a.fp);
  cfg_format_exact(points_scale > 0 ? points_scale : 1, num, sizeof num);
  fprintf(a.fp, ",\n  \"points_scale\": %s", num);
  cfg_format_exact(sim_scale > 0 ? sim_scale : 1, num, sizeof num);
  fprintf(a.fp, ",\n  \"sim3d_scale\": %s", num);
  json_member(a.fp, "georeport", PACKAGE_VERSION);
  fputs("\n}\n", a.fp);
  return atomic_file_commit(&a, err, errlen) == 0 ? 0 : REPORT_EFAIL;
}
