/* The data behind a figure: named columns, and their CSV file.  One
 * column per plotted curve with "name [unit]" headers; numbers in the C
 * locale with the shortest digits that read back exactly; written to a
 * temporary file and renamed, so no half-written CSV is ever left. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "georeport/atomic_file.h"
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

static void write_header(FILE *fp, const report_figure_data *d,
                         const report_figure *f) {
  int first = 1;
  for (int i = 0; i < d->npanels; i++) {
    const report_panel_data *pd = &d->p[i];
    const char *tag = f->npanels > 1 ? f->panels[pd->panel].tag : "";
    for (int k = 0; k < pd->ncols; k++) {
      const report_column *c = &pd->col[k];
      fprintf(fp, "%s%s%s%s", first ? "" : ",", tag, tag[0] ? " " : "",
              c->name);
      if (c->unit[0]) fprintf(fp, " [%s]", c->unit);
      first = 0;
    }
  }
  fputc('\n', fp);
}

static size_t rows_of(const report_figure_data *d) {
  size_t rows = 0;
  for (int i = 0; i < d->npanels; i++)
    for (int k = 0; k < d->p[i].ncols; k++)
      if (d->p[i].col[k].n > rows) rows = d->p[i].col[k].n;
  return rows;
}

static void write_cell(FILE *fp, const report_column *c, size_t row) {
  char num[40];
  if (row >= c->n) return;
  if (c->text) {
    fputs(c->text[row] ? c->text[row] : "", fp);
  } else if (isfinite(c->v[row])) {
    cfg_format_exact(c->v[row], num, sizeof num);
    fputs(num, fp);
  } else {
    fputs("nan", fp);
  }
}

static void write_rows(FILE *fp, const report_figure_data *d) {
  size_t rows = rows_of(d);
  for (size_t r = 0; r < rows; r++) {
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

int report_write_csv(const report_figure_data *d, const report_figure *f,
                     const char *path, char *err, size_t errlen) {
  atomic_file a;
  if (atomic_file_open(&a, path, err, errlen) != 0) return REPORT_EFAIL;
  write_header(a.fp, d, f);
  write_rows(a.fp, d);
  return atomic_file_commit(&a, err, errlen) == 0 ? 0 : REPORT_EFAIL;
}
