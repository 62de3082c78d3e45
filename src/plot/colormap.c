/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Heat-map colour maps: piecewise-linear through sampled control points. */
#include <math.h>
#include <string.h>

#include "plot/theme.h"

typedef struct {
  const char *name;
  int n;
  const unsigned *pts;
} colormap_def;

static const unsigned viridis[] = {0x440154, 0x482878, 0x3e4989, 0x31688e,
                                   0x26828e, 0x1f9e89, 0x35b779, 0x6ece58,
                                   0xb5de2b, 0xfde725};
static const unsigned magma[] = {0x000004, 0x180f3d, 0x440f76, 0x721f81,
                                 0x9e2f7f, 0xcd4071, 0xf1605d, 0xfd9668,
                                 0xfeca8d, 0xfcfdbf};
static const unsigned gray[] = {0x141414, 0xf0f0f0};
static const unsigned coolwarm[] = {0x3b4cc0, 0x6f92f3, 0xaac7fd, 0xdddcdc,
                                    0xf7b89c, 0xe7755b, 0xb40426};
static const unsigned cividis[] = {0x00224e, 0x123570, 0x3b496c, 0x575d6d,
                                   0x707173, 0x8a8779, 0xa69d75, 0xc4b56c,
                                   0xe4cf5b, 0xfee838};

static const colormap_def maps[] = {
    {"viridis", 10, viridis}, {"magma", 10, magma},     {"gray", 2, gray},
    {"grey", 2, gray},        {"coolwarm", 7, coolwarm}, {"cividis", 10, cividis},
};

static const colormap_def *find(const char *name) {
  for (size_t i = 0; i < sizeof maps / sizeof maps[0]; i++)
    if (name && strcmp(name, maps[i].name) == 0) return &maps[i];
  return NULL;
}

int theme_colormap_valid(const char *name) { return find(name) != NULL; }

static double chan(unsigned v, int shift) {
  return ((v >> shift) & 0xff) / 255.0;
}

theme_color theme_colormap(const char *name, double v) {
  const colormap_def *m = find(name);
  if (!m) m = &maps[0];
  if (!(v >= 0.0)) v = 0.0; /* NaN too */
  if (v > 1.0) v = 1.0;
  double s = v * (m->n - 1);
  int i = (int)floor(s);
  if (i >= m->n - 1) i = m->n - 2;
  double f = s - i;
  unsigned a = m->pts[i], b = m->pts[i + 1];
  theme_color c;
  c.r = chan(a, 16) + f * (chan(b, 16) - chan(a, 16));
  c.g = chan(a, 8) + f * (chan(b, 8) - chan(a, 8));
  c.b = chan(a, 0) + f * (chan(b, 0) - chan(a, 0));
  c.a = 1.0;
  return c;
}
