/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Saving over an existing mission file without losing its comments
 * (issue 13).  libconfig 1.5 has no writer that keeps comments, so this
 * is a text edit: a small lexer of libconfig's syntax (comments #, //,
 * block comments, strings, groups, lists) finds the byte span of every
 * value in the file's mission group, checked against libconfig's own
 * parse (names in order, source lines); only the values that change are
 * rewritten, settings the file lacks are added at the end of the group.
 * The result is re-read and must give exactly the mission saved. */
#define _GNU_SOURCE /* open_memstream */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "config_internal.h"
#include "mission_save.h"

#define MAX_TOKENS 32 /* string pieces of one value ("a" "b" ...) */

typedef struct {
  size_t start, end;
} span;

/* A setting as the lexer found it. */
typedef struct {
  char name[64];
  size_t name_at;            /* offset of its name                     */
  span tok[MAX_TOKENS];      /* its value's tokens (a group/list: one)  */
  int ntok;
  int edited;
} entry;

typedef struct {
  const char *t;
  size_t n, pos;
  int ok;
} lexer;

/* Everything the edit needs to know about the file. */
typedef struct {
  entry *e;                  /* the mission group's settings           */
  int ne, cap;
  int have_group;
  size_t group_close;        /* offset of its '}'                      */
  int have_forms;
  span forms;                /* the value of `formations`              */
} layout;

/* Whitespace and the three kinds of comment. */
static void skip_blank(lexer *x) {
  while (x->pos < x->n) {
    const char *c = x->t + x->pos;
    if (*c == ' ' || *c == '\t' || *c == '\n' || *c == '\r' || *c == '\f') {
      x->pos++;
    } else if (*c == '#' || (c[0] == '/' && c[1] == '/')) {
      while (x->pos < x->n && x->t[x->pos] != '\n') x->pos++;
    } else if (c[0] == '/' && c[1] == '*') {
      const char *end = strstr(c + 2, "*/");
      x->pos = end ? (size_t)(end - x->t) + 2 : x->n;
    } else {
      return;
    }
  }
}

static int is_punct(char c) { return c && strchr("=:;,{}()[]\"", c) != NULL; }

/* The token at the cursor: a string, one punctuation character, or a
 * word (a name, number or boolean).  Its span; empty at the end. */
static span next_token(lexer *x) {
  skip_blank(x);
  span s = {x->pos, x->pos};
  if (x->pos >= x->n) return s;
  const char *t = x->t;
  if (t[x->pos] == '"') {
    for (x->pos++; x->pos < x->n && t[x->pos] != '"'; x->pos++)
      if (t[x->pos] == '\\') x->pos++;
    x->pos++;
  } else if (is_punct(t[x->pos])) {
    x->pos++;
  } else {
    while (x->pos < x->n && !is_punct(t[x->pos]) && !strchr(" \t\r\n\f#", t[x->pos]) &&
           !(t[x->pos] == '/' && (t[x->pos + 1] == '/' || t[x->pos + 1] == '*')))
      x->pos++;
  }
  s.end = x->pos > x->n ? x->n : x->pos;
  return s;
}

static char peek(lexer *x) {
  skip_blank(x);
  return x->pos < x->n ? x->t[x->pos] : '\0';
}

static void parse_settings(lexer *x, char close, layout *lo, int in_mission);

/* A value; its tokens into e (NULL: not kept). */
static void parse_value(lexer *x, entry *e, layout *lo) {
  char c = peek(x);
  span first = next_token(x);
  if (e) e->tok[e->ntok++] = first;
  if (c == '{') {
    parse_settings(x, '}', lo, 0);
    if (peek(x) != '}') x->ok = 0;
    next_token(x);
  } else if (c == '(' || c == '[') {
    char close = c == '(' ? ')' : ']';
    while (x->ok && peek(x) != close && peek(x)) {
      parse_value(x, NULL, lo);
      if (peek(x) == ',') next_token(x);
    }
    if (peek(x) != close) x->ok = 0;
    next_token(x);
  } else if (c == '"') {
    while (peek(x) == '"') { /* adjacent strings are one */
      span piece = next_token(x);
      if (e && e->ntok < MAX_TOKENS) e->tok[e->ntok++] = piece;
      else if (e) x->ok = 0;
    }
  } else if (!c || is_punct(c)) {
    x->ok = 0;
  }
  if (e && (c == '{' || c == '(' || c == '[')) e->tok[0].end = x->pos;
}

static entry *add_entry(layout *lo) {
  if (lo->ne == lo->cap) {
    int cap = lo->cap ? 2 * lo->cap : 64;
    entry *bigger = realloc(lo->e, (size_t)cap * sizeof *bigger);
    if (!bigger) return NULL;
    lo->e = bigger;
    lo->cap = cap;
  }
  entry *e = &lo->e[lo->ne++];
  memset(e, 0, sizeof *e);
  return e;
}

/* name (= or :) value [; or ,] ... up to close ('\0': the end). */
static void parse_settings(lexer *x, char close, layout *lo, int in_mission) {
  while (x->ok && peek(x) != close) {
    span name = next_token(x);
    size_t len = name.end - name.start;
    char sep = peek(x);
    if (!len || is_punct(x->t[name.start]) || (sep != '=' && sep != ':')) {
      x->ok = 0;
      return;
    }
    next_token(x);
    entry *e = NULL;
    int top_mission = !close && len == 7 && !strncmp(x->t + name.start, "mission", 7);
    if (in_mission && (e = add_entry(lo)) != NULL && len < sizeof e->name) {
      memcpy(e->name, x->t + name.start, len);
      e->name_at = name.start;
    } else if (in_mission) {
      x->ok = 0;
      return;
    }
    if (top_mission && peek(x) == '{') {
      next_token(x);
      lo->have_group = 1;
      parse_settings(x, '}', lo, 1);
      lo->group_close = x->pos;
      next_token(x);
    } else if (!close && len == 10 && !strncmp(x->t + name.start, "formations", 10)) {
      lexer at = *x;
      skip_blank(&at);
      lo->have_forms = 1;
      lo->forms.start = at.pos;
      parse_value(x, NULL, lo);
      lo->forms.end = x->pos;
    } else {
      parse_value(x, e, lo);
    }
    if (peek(x) == ';' || peek(x) == ',') next_token(x);
  }
  if (close) skip_blank(x);
}

static int line_of(const char *t, size_t at) {
  int line = 1;
  for (size_t i = 0; i < at; i++) line += t[i] == '\n';
  return line;
}

/* The lexer must have seen the settings libconfig parsed, in order, each
 * where libconfig says it is (its line lies within the setting's). */
static int agrees(const cfg_doc *d, const layout *lo) {
  const config_setting_t *g = config_lookup(&d->cfg, "mission");
  int n = g ? config_setting_length(g) : 0;
  if (!!g != lo->have_group || n != lo->ne) return 0;
  for (int i = 0; i < n; i++) {
    const config_setting_t *s = config_setting_get_elem(g, (unsigned)i);
    const entry *e = &lo->e[i];
    int line = config_setting_source_line(s);
    if (strcmp(config_setting_name(s), e->name) != 0 ||
        line < line_of(d->text, e->name_at) ||
        line > line_of(d->text, e->tok[e->ntok - 1].end))
      return 0;
  }
  return 1;
}

/* ---- the edits ---- */

typedef struct {
  size_t start, end;         /* replaced bytes                         */
  char *text;                /* malloc'd                               */
} edit;

typedef struct {
  edit *v;
  int n, cap;
  FILE *tail;                /* settings added at the end of the group */
  char *tail_text;
  size_t tail_len;
  int fail;
} edits;

static void add_edit(edits *ed, size_t start, size_t end, const char *text) {
  if (ed->n == ed->cap) {
    int cap = ed->cap ? 2 * ed->cap : 32;
    edit *bigger = realloc(ed->v, (size_t)cap * sizeof *bigger);
    if (!bigger) {
      ed->fail = 1;
      return;
    }
    ed->v = bigger;
    ed->cap = cap;
  }
  char *copy = strdup(text);
  if (!copy) ed->fail = 1;
  ed->v[ed->n++] = (edit){start, end, copy};
}

/* A value in place: its first token replaced, further string pieces
 * removed (the comments between them stay). */
static void replace_value(edits *ed, entry *e, const char *value) {
  add_edit(ed, e->tok[0].start, e->tok[0].end, value);
  for (int k = 1; k < e->ntok; k++) add_edit(ed, e->tok[k].start, e->tok[k].end, "");
  e->edited = 1;
}

static int same(double a, double b) { return memcmp(&a, &b, sizeof a) == 0; }

/* Whether setting name (a parameter or the alias L) sets r. */
static int sets(const char *name, const registry_param *r) {
  const registry_param *s = registry_find(name);
  return s && (s == r || (mission_save_is_alias(s) &&
                          (s->offset == r->offset || s->offset2 == r->offset)));
}

/* The last setting of the group that sets r: the one that wins. */
static entry *winner(layout *lo, const registry_param *r) {
  for (int i = lo->ne - 1; i >= 0; i--)
    if (sets(lo->e[i].name, r)) return &lo->e[i];
  return NULL;
}

/* An alias's fields all take v in m: it can say v for them. */
static int alias_agrees(const registry_param *a, const georeport_params *p) {
  double v1, v2;
  memcpy(&v1, (const char *)p + a->offset, sizeof v1);
  memcpy(&v2, (const char *)p + a->offset2, sizeof v2);
  return same(v1, v2);
}

static void update_param(edits *ed, layout *lo, const registry_param *r,
                         const mission *m, const char *indent) {
  double v = registry_get(&m->p, r);
  char value[64];
  entry *e = winner(lo, r);
  const registry_param *w = e ? registry_find(e->name) : NULL;
  if (e && e->edited) return; /* an alias already says it */
  if (e && (w == r || alias_agrees(w, &m->p))) {
    mission_save_value(w, v, value, sizeof value);
    replace_value(ed, e, value);
  } else if (indent) {
    mission_save_param(ed->tail, indent, r, v);
  } else { /* the group's '}' shares a line: stay on it */
    mission_save_value(r, v, value, sizeof value);
    fprintf(ed->tail, " %s = %s;", r->name, value);
  }
}

/* The indentation of the group's last setting, or NULL when the '}' is
 * not alone at the start of its line (additions then stay on that line). */
static const char *tail_indent(const char *t, const layout *lo, char *buf,
                               size_t len) {
  size_t at = lo->group_close;
  while (at > 0 && (t[at - 1] == ' ' || t[at - 1] == '\t')) at--;
  if (at > 0 && t[at - 1] != '\n') return NULL;
  snprintf(buf, len, "  ");
  if (!lo->ne) return buf;
  size_t name = lo->e[lo->ne - 1].name_at, start = name;
  while (start > 0 && (t[start - 1] == ' ' || t[start - 1] == '\t')) start--;
  if ((start == 0 || t[start - 1] == '\n') && name - start < len)
    snprintf(buf, len, "%.*s", (int)(name - start), t + start);
  return buf;
}

static int same_forms(const mission *a, const mission *b) {
  if (a->nformations != b->nformations) return 0;
  for (int i = 0; i < a->nformations; i++)
    if (strcmp(a->formations[i], b->formations[i]) != 0) return 0;
  return 1;
}

static char *forms_text(const mission *m) {
  char *buf = NULL;
  size_t len = 0;
  FILE *f = open_memstream(&buf, &len);
  if (!f) return NULL;
  mission_save_formations(f, m);
  fclose(f);
  return buf;
}

/* Every edit m needs over the file (whose mission is file). */
static void plan(edits *ed, layout *lo, const char *t, const mission *m,
                 const mission *file) {
  char indent[64];
  const char *in = lo->have_group ? tail_indent(t, lo, indent, sizeof indent) : "  ";
  for (size_t i = 0; i < registry_count(); i++) {
    const registry_param *r = registry_at(i);
    if (!mission_save_is_alias(r) &&
        !same(registry_get(&m->p, r), registry_get(&file->p, r)))
      update_param(ed, lo, r, m, in);
  }
  fflush(ed->tail);
  if (ed->tail_len && !lo->have_group) {
    char *group = NULL;
    if (asprintf(&group, "%smission = {\n%s};\n",
                 t[0] && t[strlen(t) - 1] != '\n' ? "\n" : "", ed->tail_text) < 0)
      ed->fail = 1;
    else
      add_edit(ed, strlen(t), strlen(t), group);
    free(group);
  } else if (ed->tail_len) {
    size_t at = lo->group_close; /* before the blanks before the '}' */
    while (at > 0 && (t[at - 1] == ' ' || t[at - 1] == '\t')) at--;
    add_edit(ed, at, at, ed->tail_text);
  }
  if (same_forms(m, file)) return;
  char *list = forms_text(m), *line = NULL;
  if (!list) {
    ed->fail = 1;
  } else if (lo->have_forms) {
    add_edit(ed, lo->forms.start, lo->forms.end, list);
  } else if (asprintf(&line, "%sformations = %s;\n",
                      t[0] && t[strlen(t) - 1] != '\n' ? "\n" : "", list) >= 0) {
    add_edit(ed, strlen(t), strlen(t), line);
  } else {
    ed->fail = 1;
  }
  free(line);
  free(list);
}

static int by_start(const void *a, const void *b) {
  const edit *x = a, *y = b;
  return (x->start > y->start) - (x->start < y->start);
}

/* The text with the edits applied. */
static char *apply(const char *t, edits *ed) {
  char *buf = NULL;
  size_t len = 0, at = 0;
  FILE *f = open_memstream(&buf, &len);
  if (!f) return NULL;
  if (ed->n > 1) /* no edits: v may be NULL, which qsort may not get */
    qsort(ed->v, (size_t)ed->n, sizeof *ed->v, by_start);
  for (int i = 0; i < ed->n; i++) {
    fwrite(t + at, 1, ed->v[i].start - at, f);
    fputs(ed->v[i].text, f);
    at = ed->v[i].end;
  }
  fputs(t + at, f);
  fclose(f);
  return buf;
}

static void edits_free(edits *ed) {
  for (int i = 0; i < ed->n; i++) free(ed->v[i].text);
  free(ed->v);
  if (ed->tail) fclose(ed->tail);
  free(ed->tail_text);
}

/* The new text must give m exactly. */
static int reproduces(const char *text, const char *path, const mission *m) {
  mission *back = malloc(sizeof *back); /* a few kB: off the stack */
  char why[512];
  int ok = back != NULL;
  if (ok) mission_defaults(back);
  ok = ok && mission_load_string(text, path, back, why, sizeof why) == 0;
  for (size_t i = 0; ok && i < registry_count(); i++)
    ok = same(registry_get(&back->p, registry_at(i)), registry_get(&m->p, registry_at(i)));
  ok = ok && same_forms(back, m);
  free(back);
  return ok;
}

static char *updated(const cfg_doc *d, const mission *m, const mission *file,
                     int *ok) {
  layout lo = {0};
  lexer x = {d->text, strlen(d->text), 0, 1};
  edits ed = {0};
  char *text = NULL;
  parse_settings(&x, '\0', &lo, 0);
  *ok = x.ok && agrees(d, &lo);
  ed.tail = open_memstream(&ed.tail_text, &ed.tail_len);
  if (*ok && ed.tail) {
    plan(&ed, &lo, d->text, m, file);
    text = ed.fail ? NULL : apply(d->text, &ed);
  }
  edits_free(&ed);
  free(lo.e);
  return text;
}

/* The file over the defaults (@include as the loader reads it); NULL
 * when path is no mission file. */
static mission *load_file(const char *path) {
  mission *file = malloc(sizeof *file);
  char why[512];
  if (!file) return NULL;
  mission_defaults(file);
  if (mission_load(path, file, why, sizeof why) == 0) return file;
  free(file);
  return NULL;
}

int mission_save_update(const char *path, const mission *m, char **text,
                        char *err, size_t errlen) {
  cfg_doc d;
  char why[512];
  *text = NULL;
  mission *file = load_file(path);
  if (!file) return 1;
  int ok = 0;
  if (cfg_doc_open_file(&d, path, why, sizeof why) == 0)
    *text = updated(&d, m, file, &ok);
  cfg_doc_close(&d);
  free(file);
  if (*text && ok && reproduces(*text, path, m)) return 0;
  free(*text);
  *text = NULL;
  snprintf(err, errlen, "%s: cannot update the file in place (its layout is "
                        "beyond the updater); save to another file", path);
  return 2;
}
