/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Expressions of formation definitions, compiled to a stack program by a
 * recursive-descent parser.  Grammar:
 *   expr   := term (('+' | '-') term)*
 *   term   := unary (('*' | '/') unary)*
 *   unary  := '-' unary | '+' unary | primary
 *   primary:= number | symbol | '(' expr ')'
 * Numbers are parsed by hand so that the result does not depend on the
 * process locale. */
#include "model/expr.h"

#include <ctype.h>
#include <gsl/gsl_errno.h>
#include <math.h>

#include "model/constants.h"
#include <stdio.h>
#include <string.h>

enum { OP_CONST, OP_LOAD, OP_ADD, OP_SUB, OP_MUL, OP_DIV, OP_NEG };

typedef struct {
  const char *s;
  size_t pos;
  expr_resolver resolve;
  void *ctx;
  expr_program *out;
  char *err;
  size_t errlen;
  int failed;
} parser;

static void fail_at(parser *ps, size_t pos, const char *what) {
  if (!ps->failed)
    snprintf(ps->err, ps->errlen, "%s at column %zu of \"%s\"", what,
             pos + 1, ps->s);
  ps->failed = 1;
}

static void fail(parser *ps, const char *what) { fail_at(ps, ps->pos, what); }

static void emit(parser *ps, int op, double value, int symbol) {
  if (ps->out->n >= EXPR_MAX_OPS) {
    fail(ps, "expression too long");
    return;
  }
  ps->out->ops[ps->out->n].op = op;
  ps->out->ops[ps->out->n].value = value;
  ps->out->ops[ps->out->n].symbol = symbol;
  ps->out->n++;
}

static void skip_space(parser *ps) {
  while (isspace((unsigned char)ps->s[ps->pos])) ps->pos++;
}

static int digits(parser *ps, double *acc, int *count) {
  int n = 0;
  while (isdigit((unsigned char)ps->s[ps->pos])) {
    *acc = *acc * 10.0 + (ps->s[ps->pos++] - '0');
    n++;
  }
  *count = n;
  return n;
}

/* Locale-independent decimal number: digits [. digits] [e [+-] digits].
 * Mantissa digits are accumulated exactly as an integer then scaled once,
 * which is exact for the short literals formations use. */
static void number(parser *ps) {
  size_t start = ps->pos;
  double mant = 0.0;
  int nint, nfrac = 0, exp10 = 0;
  digits(ps, &mant, &nint);
  if (ps->s[ps->pos] == '.') {
    ps->pos++;
    digits(ps, &mant, &nfrac);
  }
  if (nint + nfrac == 0) {
    fail(ps, "malformed number");
    return;
  }
  if (ps->s[ps->pos] == 'e' || ps->s[ps->pos] == 'E') {
    int sign = 1, ne;
    double e = 0.0;
    ps->pos++;
    if (ps->s[ps->pos] == '+' || ps->s[ps->pos] == '-')
      sign = ps->s[ps->pos++] == '-' ? -1 : 1;
    if (!digits(ps, &e, &ne)) {
      fail(ps, "malformed exponent");
      return;
    }
    exp10 = sign * (int)fmin(e, 9999.0); /* beyond any double either way */
  }
  int scale = exp10 - nfrac;
  double v = scale >= 0 ? mant * pow(10.0, scale) : mant / pow(10.0, -scale);
  if (!isfinite(v)) {
    fail_at(ps, start, "number too large for a double");
    return;
  }
  emit(ps, OP_CONST, v, 0);
}

static double apply(int op, double a, double b) {
  return op == OP_ADD   ? a + b
         : op == OP_SUB ? a - b
         : op == OP_MUL ? a * b
                        : a / b;
}

/* Emits op, folding it when its operands are constants: the value is
 * the one expr_eval would compute, and a constant part that is not
 * finite ("1/0", "0/0", "1e300*1e300") is refused here rather than
 * poisoning every result computed from it. */
static void emit_op(parser *ps, int op, size_t at) {
  expr_program *p = ps->out;
  int unary = op == OP_NEG, need = unary ? 1 : 2;
  int folds = !ps->failed && p->n >= need;
  for (int k = 1; folds && k <= need; k++) folds = p->ops[p->n - k].op == OP_CONST;
  if (!folds) {
    emit(ps, op, 0.0, 0);
    return;
  }
  double b = p->ops[p->n - 1].value;
  double v = unary ? -b : apply(op, p->ops[p->n - 2].value, b);
  if (!isfinite(v)) {
    fail_at(ps, at, op == OP_DIV && b == 0.0
                        ? "division by zero"
                        : "the result is not a finite number");
    return;
  }
  p->n -= need;
  emit(ps, OP_CONST, v, 0);
}

static void symbol(parser *ps) {
  size_t start = ps->pos;
  char name[EXPR_MAX_SYMBOL];
  size_t n = 0;
  while (isalnum((unsigned char)ps->s[ps->pos]) || ps->s[ps->pos] == '_') {
    if (n + 1 >= sizeof name) {
      fail(ps, "symbol name too long");
      return;
    }
    name[n++] = ps->s[ps->pos++];
  }
  name[n] = '\0';
  int idx = ps->resolve(name, ps->ctx);
  if (idx < 0) {
    char msg[64];
    snprintf(msg, sizeof msg, "unknown symbol '%s'", name);
    fail_at(ps, start, msg);
    return;
  }
  emit(ps, OP_LOAD, 0.0, idx);
}

static void expr(parser *ps);

static void primary(parser *ps) {
  skip_space(ps);
  char c = ps->s[ps->pos];
  if (c == '(') {
    ps->pos++;
    expr(ps);
    skip_space(ps);
    if (ps->s[ps->pos] != ')') {
      fail(ps, "missing ')'");
      return;
    }
    ps->pos++;
  } else if (isdigit((unsigned char)c) || c == '.') {
    number(ps);
  } else if (isalpha((unsigned char)c) || c == '_') {
    symbol(ps);
  } else {
    fail(ps, c ? "unexpected character" : "unexpected end");
  }
}

static void unary(parser *ps) {
  skip_space(ps);
  char c = ps->s[ps->pos];
  if (c == '-' || c == '+') {
    size_t at = ps->pos++;
    unary(ps);
    if (c == '-') emit_op(ps, OP_NEG, at);
  } else {
    primary(ps);
  }
}

static void term(parser *ps) {
  unary(ps);
  for (;;) {
    skip_space(ps);
    char c = ps->s[ps->pos];
    if (ps->failed || (c != '*' && c != '/')) return;
    size_t at = ps->pos++;
    unary(ps);
    emit_op(ps, c == '*' ? OP_MUL : OP_DIV, at);
  }
}

static void expr(parser *ps) {
  term(ps);
  for (;;) {
    skip_space(ps);
    char c = ps->s[ps->pos];
    if (ps->failed || (c != '+' && c != '-')) return;
    size_t at = ps->pos++;
    term(ps);
    emit_op(ps, c == '+' ? OP_ADD : OP_SUB, at);
  }
}

int expr_compile(const char *text, double empty_value, expr_resolver resolve,
                 void *ctx, expr_program *out, char *err, size_t errlen) {
  parser ps = {text, 0, resolve, ctx, out, err, errlen, 0};
  out->n = 0;
  skip_space(&ps);
  if (text[ps.pos] == '\0') {
    emit(&ps, OP_CONST, empty_value, 0);
    return GSL_SUCCESS;
  }
  expr(&ps);
  skip_space(&ps);
  if (!ps.failed && text[ps.pos] != '\0') fail(&ps, "unexpected character");
  return ps.failed ? GSL_EINVAL : GSL_SUCCESS;
}

int expr_reads(const expr_program *prog, int symbol) {
  for (int i = 0; i < prog->n; i++)
    if (prog->ops[i].op == OP_LOAD && prog->ops[i].symbol == symbol) return 1;
  return 0;
}

double expr_eval(const expr_program *prog, const double *symbols) {
  double stack[EXPR_MAX_OPS];
  int top = 0;
  for (int i = 0; i < prog->n; i++) {
    int op = prog->ops[i].op;
    if (op == OP_CONST) {
      stack[top++] = prog->ops[i].value;
    } else if (op == OP_LOAD) {
      stack[top++] = symbols[prog->ops[i].symbol];
    } else if (op == OP_NEG) {
      stack[top - 1] = -stack[top - 1];
    } else {
      double b = stack[--top];
      stack[top - 1] = apply(op, stack[top - 1], b);
    }
  }
  return top == 1 ? stack[0] : GR_NAN;
}
