/* Expressions of formation definitions, compiled to a stack program by a
 * recursive-descent parser.  Grammar:
 *   expr   := term (('+' | '-') term)*
 *   term   := unary (('*' | '/') unary)*
 *   unary  := '-' unary | '+' unary | primary
 *   primary:= number | symbol | '(' expr ')'
 * Numbers are parsed by hand so that the result does not depend on the
 * process locale. */
#include "georeport/expr.h"

#include <ctype.h>
#include <gsl/gsl_errno.h>
#include <math.h>

#include "georeport/constants.h"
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

static void fail(parser *ps, const char *what) {
  if (!ps->failed)
    snprintf(ps->err, ps->errlen, "%s at column %zu of \"%s\"", what,
             ps->pos + 1, ps->s);
  ps->failed = 1;
}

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
    exp10 = sign * (int)e;
  }
  int scale = exp10 - nfrac;
  emit(ps, OP_CONST, scale >= 0 ? mant * pow(10.0, scale)
                                : mant / pow(10.0, -scale), 0);
}

static void symbol(parser *ps) {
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
    fail(ps, msg);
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
    ps->pos++;
    unary(ps);
    if (c == '-') emit(ps, OP_NEG, 0.0, 0);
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
    ps->pos++;
    unary(ps);
    emit(ps, c == '*' ? OP_MUL : OP_DIV, 0.0, 0);
  }
}

static void expr(parser *ps) {
  term(ps);
  for (;;) {
    skip_space(ps);
    char c = ps->s[ps->pos];
    if (ps->failed || (c != '+' && c != '-')) return;
    ps->pos++;
    term(ps);
    emit(ps, c == '+' ? OP_ADD : OP_SUB, 0.0, 0);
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
      double b = stack[--top], a = stack[top - 1];
      stack[top - 1] = op == OP_ADD ? a + b
                     : op == OP_SUB ? a - b
                     : op == OP_MUL ? a * b
                                    : a / b;
    }
  }
  return top == 1 ? stack[0] : GR_NAN;
}
