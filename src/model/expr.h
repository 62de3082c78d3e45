/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Small arithmetic expressions used by formation definitions for
 * positions, masses, coefficients and delays: numbers, symbols, + - * /
 * and parentheses.  Compiled once, evaluated whenever parameters change. */
#ifndef GEOREPORT_EXPR_H
#define GEOREPORT_EXPR_H
#include <stddef.h>

#define EXPR_MAX_OPS 48
#define EXPR_MAX_SYMBOL 24

typedef struct {
  int n;                   /* number of ops                     */
  struct {
    int op;                /* EXPR_OP_* (see expr.c)            */
    double value;          /* constant                          */
    int symbol;            /* symbol index for a load           */
  } ops[EXPR_MAX_OPS];
} expr_program;

/* Resolves a symbol name to an index in the caller's value table, or -1. */
typedef int (*expr_resolver)(const char *name, void *ctx);

/* Compiles text; an empty string compiles to the constant empty_value.
 * Returns 0, or -1 with a message in err. */
int expr_compile(const char *text, double empty_value, expr_resolver resolve,
                 void *ctx, expr_program *out, char *err, size_t errlen);
double expr_eval(const expr_program *prog, const double *symbols);
/* 1 when prog loads the symbol, else 0. */
int expr_reads(const expr_program *prog, int symbol);

#endif
