/* SPDX-License-Identifier: GPL-3.0-or-later
 * Copyright (C) 2026 The georeport developers */
/* --field --shard K/N -o FILE: the normal equations of a share of the
 * arcs written to a shard file (atomically); --field --merge FILE...: the
 * shards checked against each other and the command line, added, solved.
 * The file format is src/field/field_shard.c's; this file does the I/O
 * and words the refusals (exit 2, nothing written, both files named). */
#include "config.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "cli.h"
#include "config/atomic_file.h"

static void free_mats(double **nmat, int n) {
  for (int f = 0; f < n; f++) free(nmat[f]);
  free(nmat);
}

/* One zeroed normal matrix per formation. */
static double **alloc_mats(const cli_field_run *fr) {
  int n = fr->su.nforms;
  size_t u = fr->pb[0].nunknowns;
  double **nmat = calloc((size_t)n, sizeof *nmat);
  for (int f = 0; nmat && f < n; f++)
    if (!(nmat[f] = calloc(u * u, sizeof **nmat))) {
      free_mats(nmat, n);
      return NULL;
    }
  return nmat;
}

static int accumulate_all(const cli_field_run *fr, int k, int n, double **nmat) {
  for (int f = 0; f < fr->su.nforms; f++) {
    cli_progress pr;
    char label[64];
    snprintf(label, sizeof label, "--field %s shard %d/%d", fr->ids[f], k, n);
    cli_progress_init(&pr, label, "arc");
    field_timing tm = {0, 0, 0, 0};
    int st = field_accumulate(&fr->pb[f], k, n, nmat[f],
                              pr.tty ? cli_field_progress : NULL, &pr, &tm);
    if (st) {
      cli_error("--formation %s: %s", fr->ids[f], gsl_strerror(st));
      return CLI_EXIT_FAILURE;
    }
  }
  return 0;
}

static void describe(const cli_field_run *fr, int k, int n, field_shard_info *h) {
  memset(h, 0, sizeof *h);
  h->degree = fr->s.degree;
  h->order = FIELD_ORDER_LMCS;
  h->shard = k;
  h->nshards = n;
  h->narcs = fr->pb[0].narcs;
  h->shard_arcs = field_shard_arcs(k, n, h->narcs);
  h->mission = field_mission_hash(&fr->su.m.p, fr->pb, fr->ids, fr->su.nforms);
  h->nforms = fr->su.nforms;
  h->nunknowns = fr->pb[0].nunknowns;
  for (int f = 0; f < h->nforms; f++) {
    snprintf(h->id[f], sizeof h->id[f], "%s", fr->ids[f]);
    h->observations[f] = (unsigned long long)h->shard_arcs * fr->pb[f].nsamples;
  }
}

static int write_shard(const char *path, const field_shard_info *h, double **nmat,
                       atomic_file *af) {
  char err[ATOMIC_PATH_MAX + 200];
  size_t size = field_shard_size(h);
  unsigned char *buf = malloc(size);
  if (!buf) {
    atomic_file_abort(af);
    cli_error("%s: out of memory for %zu bytes", path, size);
    return CLI_EXIT_FAILURE;
  }
  field_shard_encode(h, (const double *const *)nmat, buf);
  int ok = fwrite(buf, 1, size, af->fp) == size;
  free(buf);
  if (!ok) {
    cli_error("%s: %s", path, strerror(errno));
    atomic_file_abort(af);
    return CLI_EXIT_FAILURE;
  }
  if (atomic_file_commit(af, err, sizeof err)) {
    cli_error("%s", err);
    return CLI_EXIT_FAILURE;
  }
  return 0;
}

int cli_field_shard(const cli_options *o, const cli_field_run *fr) {
  size_t k, n;
  int st = cli_parse_shard(o->sim3d_shard, &k, &n);
  if (st) return st;
  if ((int)n > fr->pb[0].narcs) {
    cli_error("--shard %zu/%zu: the run has only %d arcs (--days, --arc) to share",
              k, n, fr->pb[0].narcs);
    return CLI_EXIT_USAGE;
  }
  /* The target's directory is checked before the arcs are computed. */
  atomic_file af;
  char err[ATOMIC_PATH_MAX + 200];
  if (atomic_file_open(&af, o->outdir, err, sizeof err)) {
    cli_error("%s", err);
    return CLI_EXIT_USAGE;
  }
  double **nmat = alloc_mats(fr);
  st = nmat ? accumulate_all(fr, (int)k, (int)n, nmat) : CLI_EXIT_FAILURE;
  if (!nmat) cli_error("out of memory");
  if (st) {
    atomic_file_abort(&af);
  } else {
    field_shard_info h;
    describe(fr, (int)k, (int)n, &h);
    st = write_shard(o->outdir, &h, nmat, &af);
  }
  if (nmat) free_mats(nmat, fr->su.nforms);
  return st;
}

static int refuse(const char *path, int st, size_t len, const field_shard_info *h) {
  if (st == GSL_EINVAL)
    cli_error("--merge: %s: not a georeport --field shard of format version %d "
              "(or its header is damaged)",
              path, FIELD_SHARD_VERSION);
  else if (st == GSL_EBADLEN && len >= FIELD_SHARD_HEADER)
    cli_error("--merge: %s: truncated or extended: %zu bytes, its header gives %zu",
              path, len, field_shard_size(h));
  else if (st == GSL_EBADLEN)
    cli_error("--merge: %s: truncated: %zu bytes, less than the %d-byte header",
              path, len, FIELD_SHARD_HEADER);
  else if (st)
    cli_error("--merge: %s: checksum mismatch: the file is corrupted", path);
  return st ? CLI_EXIT_USAGE : 0;
}

/* The header read and checked against the file's size, so that a file
 * whose header does not give its size is refused before its size is
 * allocated; 0 (fp at the start), or the exit status (message given). */
static int check_header(const char *path, FILE *fp, size_t len, field_shard_info *h) {
  unsigned char head[FIELD_SHARD_HEADER];
  size_t n = len < sizeof head ? len : sizeof head;
  if (fread(head, 1, n, fp) != n || fseek(fp, 0, SEEK_SET) != 0) {
    cli_error("--merge: %s: %s", path, errno ? strerror(errno) : "cannot be read");
    return CLI_EXIT_USAGE;
  }
  return refuse(path, field_shard_check_header(head, len, h), len, h);
}

/* The whole shard in memory, checked (h set); NULL (message given) when
 * it cannot be read or is refused. */
static unsigned char *slurp(const char *path, size_t *len, field_shard_info *h) {
  errno = 0;
  FILE *fp = fopen(path, "rb");
  unsigned char *buf = NULL;
  long size = -1;
  if (fp && fseek(fp, 0, SEEK_END) == 0) size = ftell(fp);
  if (fp && size >= 0 && fseek(fp, 0, SEEK_SET) == 0) {
    *len = (size_t)size;
    if (check_header(path, fp, *len, h)) {
      fclose(fp);
      return NULL;
    }
    if ((buf = malloc(*len)) && fread(buf, 1, *len, fp) != *len) {
      free(buf);
      buf = NULL;
    }
  }
  if (!buf) cli_error("%s: %s", path, errno ? strerror(errno) : "cannot be read");
  if (fp) fclose(fp);
  if (buf && refuse(path, field_shard_decode(buf, *len, h), *len, h)) {
    free(buf);
    buf = NULL;
  }
  return buf;
}

/* What two shards of one run share; NULL when they do. */
static const char *difference(const field_shard_info *a, const field_shard_info *b) {
  if (a->degree != b->degree) return "different degrees";
  if (a->order != b->order) return "different parameter orders";
  if (a->nforms != b->nforms) return "different formations";
  for (int f = 0; f < a->nforms; f++)
    if (strcmp(a->id[f], b->id[f]) != 0) return "different formations";
  if (a->nshards != b->nshards) return "different shard counts N";
  if (a->narcs != b->narcs) return "different numbers of arcs";
  if (a->mission != b->mission) return "different missions";
  return NULL;
}

static void name_info(const field_shard_info *h, char *buf, size_t len) {
  snprintf(buf, len, "degree %d, %d/%d of %d arcs, %s%s, mission %016llx", h->degree,
           h->shard, h->nshards, h->narcs, h->id[0], h->nforms > 1 ? ", ..." : "",
           h->mission);
}

/* A shard against the first one: 0, or the exit status with both named. */
static int consistent(const char *first, const field_shard_info *h0,
                      const char *path, const field_shard_info *h) {
  char a[160], b[160];
  const char *why = difference(h0, h);
  if (!why) return 0;
  name_info(h0, a, sizeof a);
  name_info(h, b, sizeof b);
  cli_error("--merge: %s and %s: %s (%s; %s)", first, path, why, a, b);
  return CLI_EXIT_USAGE;
}

/* The shards (consistent among themselves) against the command line's
 * run cmd, whose problem the merge solves: NULL when it is theirs. */
static const char *against(const field_shard_info *h, const field_shard_info *cmd) {
  field_shard_info c = *cmd;
  c.nshards = h->nshards;
  return difference(&c, h);
}

static int mismatch(const char *path, const field_shard_info *h, const char *why) {
  char a[160];
  name_info(h, a, sizeof a);
  cli_error("--merge: %s and the command line: %s (%s): give --merge the "
            "options the --shard runs had", path, why, a);
  return CLI_EXIT_USAGE;
}

/* Every K of 1..N exactly once. */
static int complete(const cli_options *o, const field_shard_info *h) {
  int n = h[0].nshards;
  for (int k = 1; k <= n; k++) {
    int seen = -1;
    for (int i = 0; i < o->noperands; i++) {
      if (h[i].shard != k) continue;
      if (seen >= 0) {
        cli_error("--merge: %s and %s: both are shard %d/%d (duplicate)",
                  o->operands[seen], o->operands[i], k, n);
        return CLI_EXIT_USAGE;
      }
      seen = i;
    }
    if (seen < 0) {
      cli_error("--merge: shard %d/%d is in none of the %d files (gap)", k, n,
                o->noperands);
      return CLI_EXIT_USAGE;
    }
  }
  return 0;
}

/* Every file checked and compared with the first before the command
 * line is, so that a mixed set is refused with two file names; the
 * normals are added only from shards of the command line's run. */
static int read_all(const cli_options *o, const cli_field_run *fr,
                    field_shard_info *h, double **nmat) {
  field_shard_info cmd;
  describe(fr, 1, 1, &cmd);
  int st = 0;
  const char *foreign = NULL;
  for (int i = 0; i < o->noperands && !st; i++) {
    size_t len;
    unsigned char *buf = slurp(o->operands[i], &len, &h[i]);
    if (!buf) return CLI_EXIT_USAGE;
    st = consistent(o->operands[0], &h[0], o->operands[i], &h[i]);
    if (!st && i == 0) foreign = against(&h[0], &cmd);
    for (int f = 0; f < h[i].nforms && !st && !foreign; f++)
      field_shard_add(buf, &h[i], f, nmat[f]);
    free(buf);
  }
  if (!st && foreign) st = mismatch(o->operands[0], &h[0], foreign);
  return st ? st : complete(o, h);
}

int cli_field_merge(const cli_options *o, const cli_field_run *fr,
                    field_result *res) {
  if (o->noperands < 1) {
    cli_error("--merge: give the shard files; try 'georeport --help'");
    return CLI_EXIT_USAGE;
  }
  field_shard_info *h = calloc((size_t)o->noperands, sizeof *h);
  double **nmat = h ? alloc_mats(fr) : NULL;
  if (!nmat) {
    free(h);
    cli_error("out of memory");
    return CLI_EXIT_FAILURE;
  }
  int st = read_all(o, fr, h, nmat);
  for (int f = 0; f < fr->su.nforms && !st; f++) {
    int fs = field_finish(&fr->pb[f], nmat[f], fr->love, fr->threshold, &res[f]);
    st = cli_field_status(fr->ids[f], fr->s.degree, fs, &res[f]);
  }
  free_mats(nmat, fr->su.nforms);
  free(h);
  return st;
}
