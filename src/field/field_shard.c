/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* Shard files of the normal equations (doc/field.md, "Shard files"):
 * encoded byte by byte in little-endian order, whatever the host's, so
 * that a shard written on one machine merges on any other; the CRC-32
 * (zlib) covers every byte before it.  Pure: memory buffers only. */
#include "field/field.h"

#include <gsl/gsl_errno.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <zlib.h>

#include "config/registry.h"

#define BYTE_ORDER_MARK 0x01020304u
#define FORM_ENTRY (FIELD_SHARD_ID_LEN + 8)

static void put_u32(unsigned char *b, uint32_t v) {
  for (int i = 0; i < 4; i++) b[i] = (unsigned char)(v >> (8 * i));
}

static void put_u64(unsigned char *b, uint64_t v) {
  for (int i = 0; i < 8; i++) b[i] = (unsigned char)(v >> (8 * i));
}

static uint32_t get_u32(const unsigned char *b) {
  uint32_t v = 0;
  for (int i = 3; i >= 0; i--) v = v << 8 | b[i];
  return v;
}

static uint64_t get_u64(const unsigned char *b) {
  uint64_t v = 0;
  for (int i = 7; i >= 0; i--) v = v << 8 | b[i];
  return v;
}

static size_t packed(size_t u) { return u * (u + 1) / 2; }

static size_t payload_offset(const field_shard_info *h) {
  return FIELD_SHARD_HEADER + (size_t)h->nforms * FORM_ENTRY;
}

size_t field_shard_size(const field_shard_info *h) {
  return payload_offset(h) + (size_t)h->nforms * packed(h->nunknowns) * 8 + 4;
}

static uint32_t crc(const unsigned char *buf, size_t len) {
  uLong c = crc32(0L, Z_NULL, 0);
  /* zlib takes uInt lengths: feed large buffers in pieces. */
  for (size_t off = 0; off < len;) {
    size_t n = len - off > (1u << 30) ? (1u << 30) : len - off;
    c = crc32(c, buf + off, (uInt)n);
    off += n;
  }
  return (uint32_t)c;
}

void field_shard_encode(const field_shard_info *h, const double *const *nmat,
                        unsigned char *buf) {
  memset(buf, 0, payload_offset(h));
  memcpy(buf, FIELD_SHARD_MAGIC, 8);
  uint32_t head[12] = {FIELD_SHARD_VERSION, BYTE_ORDER_MARK,
                       (uint32_t)h->degree, (uint32_t)h->order,
                       (uint32_t)h->shard, (uint32_t)h->nshards,
                       (uint32_t)h->narcs, (uint32_t)h->shard_arcs};
  for (int i = 0; i < 8; i++) put_u32(buf + 8 + 4 * i, head[i]);
  put_u64(buf + 40, h->mission);
  put_u32(buf + 48, (uint32_t)h->nforms);
  put_u32(buf + 52, (uint32_t)h->nunknowns);
  /* 56: flags, 0 (no right-hand side); 60: reserved, 0. */
  for (int f = 0; f < h->nforms; f++) {
    unsigned char *e = buf + FIELD_SHARD_HEADER + (size_t)f * FORM_ENTRY;
    strncpy((char *)e, h->id[f], FIELD_SHARD_ID_LEN - 1);
    put_u64(e + FIELD_SHARD_ID_LEN, h->observations[f]);
  }
  unsigned char *p = buf + payload_offset(h);
  size_t u = h->nunknowns;
  for (int f = 0; f < h->nforms; f++)
    for (size_t j = 0; j < u; j++)
      for (size_t i = 0; i <= j; i++, p += 8) {
        uint64_t bits;
        memcpy(&bits, &nmat[f][i + j * u], 8);
        put_u64(p, bits);
      }
  size_t body = field_shard_size(h) - 4;
  put_u32(buf + body, crc(buf, body));
}

static int header_ok(const field_shard_info *h) {
  if (h->order != FIELD_ORDER_LMCS) return 0;
  if (h->degree < FIELD_MIN_DEGREE || h->degree > FIELD_MAX_DEGREE) return 0;
  if (h->nunknowns != (size_t)(h->degree + 1) * (size_t)(h->degree + 1) - 4) return 0;
  if (h->nforms < 1 || h->nforms > FIELD_SHARD_MAX_FORMS) return 0;
  if (h->nshards < 1 || h->shard < 1 || h->shard > h->nshards) return 0;
  return h->narcs >= 1 &&
         h->shard_arcs == field_shard_arcs(h->shard, h->nshards, h->narcs);
}

int field_shard_check_header(const unsigned char *buf, size_t len,
                             field_shard_info *h) {
  memset(h, 0, sizeof *h);
  if (len < FIELD_SHARD_HEADER || memcmp(buf, FIELD_SHARD_MAGIC, 8) != 0)
    return len >= 8 && memcmp(buf, FIELD_SHARD_MAGIC, 8) == 0 ? GSL_EBADLEN
                                                               : GSL_EINVAL;
  if (get_u32(buf + 8) != FIELD_SHARD_VERSION || get_u32(buf + 12) != BYTE_ORDER_MARK)
    return GSL_EINVAL;
  h->degree = (int)get_u32(buf + 16);
  h->order = (int)get_u32(buf + 20);
  h->shard = (int)get_u32(buf + 24);
  h->nshards = (int)get_u32(buf + 28);
  h->narcs = (int)get_u32(buf + 32);
  h->shard_arcs = (int)get_u32(buf + 36);
  h->mission = get_u64(buf + 40);
  h->nforms = (int)get_u32(buf + 48);
  h->nunknowns = get_u32(buf + 52);
  if (!header_ok(h) || get_u32(buf + 56) != 0) return GSL_EINVAL;
  return len == field_shard_size(h) ? GSL_SUCCESS : GSL_EBADLEN;
}

int field_shard_decode(const unsigned char *buf, size_t len, field_shard_info *h) {
  int st = field_shard_check_header(buf, len, h);
  if (st) return st;
  for (int f = 0; f < h->nforms; f++) {
    const unsigned char *e = buf + FIELD_SHARD_HEADER + (size_t)f * FORM_ENTRY;
    memcpy(h->id[f], e, FIELD_SHARD_ID_LEN);
    h->id[f][FIELD_SHARD_ID_LEN - 1] = '\0';
    h->observations[f] = get_u64(e + FIELD_SHARD_ID_LEN);
  }
  return get_u32(buf + len - 4) == crc(buf, len - 4) ? GSL_SUCCESS : GSL_ESANITY;
}

void field_shard_add(const unsigned char *buf, const field_shard_info *h, int f,
                     double *nmat) {
  size_t u = h->nunknowns;
  const unsigned char *p = buf + payload_offset(h) + (size_t)f * packed(u) * 8;
  for (size_t j = 0; j < u; j++)
    for (size_t i = 0; i <= j; i++, p += 8) {
      uint64_t bits = get_u64(p);
      double v;
      memcpy(&v, &bits, 8);
      nmat[i + j * u] += v;
    }
}

unsigned long long field_fnv1a(unsigned long long h, const char *text) {
  for (const unsigned char *c = (const unsigned char *)text; *c; c++) {
    h ^= *c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

/* One line of the canonical text, hashed. */
static unsigned long long line(unsigned long long h, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));
static unsigned long long line(unsigned long long h, const char *fmt, ...) {
  char buf[256];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  return field_fnv1a(h, buf);
}

static unsigned long long problem_hash(unsigned long long h, const field_problem *pb) {
  const field_settings *s = &pb->s;
  h = line(h, "degree=%d arc=%.17g step=%.17g days=%.17g white=%.17g\n", s->degree,
           s->arc, s->step, s->days, s->white_asd);
  h = line(h, "gm=%.17g radius=%.17g omega=%.17g\n", s->gm, s->radius, s->omega);
  h = line(h, "a=%.17g i=%.17g n=%zu arcs=%d\n", pb->semi_major, pb->inclination,
           pb->nsamples, pb->narcs);
  for (int k = 0; k < pb->nsats; k++) h = line(h, "lag %d=%.17g\n", k, pb->lag[k]);
  for (int k = 0; k < pb->nlinks; k++)
    h = line(h, "link %d=%d,%d\n", k, pb->links[k].at, pb->links[k].from);
  for (int k = 0; k < pb->nterms; k++)
    h = line(h, "term %d=%.17g,%.17g\n", pb->terms[k].link, pb->terms[k].coef,
             pb->terms[k].delay);
  for (size_t k = 1; k <= pb->nbins; k++) h = line(h, "psd %zu=%.17g\n", k, pb->psd[k]);
  return h;
}

unsigned long long field_mission_hash(const georeport_params *p,
                                      const field_problem *pbs,
                                      const char *const *ids, int n) {
  unsigned long long h = field_fnv1a(FIELD_FNV_OFFSET, "georeport field normals 1\n");
  for (size_t i = 0; i < registry_count(); i++) {
    const registry_param *r = registry_at(i);
    h = line(h, "%s=%.17g\n", r->name, registry_get(p, r));
  }
  for (int f = 0; f < n; f++) {
    h = line(h, "formation %s\n", ids[f]);
    h = problem_hash(h, &pbs[f]);
  }
  return h;
}
