/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* libFuzzer harness: --field shard files (--merge FILE...), read from
 * memory by field_shard_decode and, when it accepts them, added by
 * field_shard_add as the merge does.  Any input must decode or be
 * refused, without a crash, a read out of bounds or an allocation the
 * file's own size does not justify.
 *
 * A mutated byte almost always breaks the CRC-32, which would stop the
 * fuzzer at the checksum; an input refused only for its checksum is
 * therefore decoded once more with the CRC rewritten, so that the
 * mutations reach the header's consistency checks and the payload. */
#include "fuzz_input.h"

#include <gsl/gsl_errno.h>
#include <stdlib.h>
#include <string.h>
#include <zlib.h>

#include "field/field.h"

/* The merge's matrices are u x u per formation: above this degree the
 * harness stops after the decode, so a run stays fast (the decoder
 * itself is exercised at every degree). */
#define FUZZ_MAX_DEGREE 8

static void add_all(const unsigned char *buf, const field_shard_info *h) {
  if (h->degree > FUZZ_MAX_DEGREE) return;
  size_t u = h->nunknowns;
  double *nmat = calloc(u * u, sizeof *nmat);
  if (!nmat) return;
  for (int f = 0; f < h->nforms; f++) field_shard_add(buf, h, f, nmat);
  free(nmat);
}

static void put_crc(unsigned char *buf, size_t len) {
  uLong c = crc32(crc32(0L, Z_NULL, 0), buf, (uInt)(len - 4));
  for (int i = 0; i < 4; i++) buf[len - 4 + i] = (unsigned char)(c >> (8 * i));
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  field_shard_info h;
  int st = field_shard_decode(data, size, &h);
  if (st == GSL_SUCCESS) add_all(data, &h);
  if (st != GSL_ESANITY) return 0;
  unsigned char *copy = malloc(size);
  if (!copy) return 0;
  memcpy(copy, data, size);
  put_crc(copy, size);
  if (field_shard_decode(copy, size, &h) == GSL_SUCCESS) add_all(copy, &h);
  free(copy);
  return 0;
}
