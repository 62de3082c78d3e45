/* All-or-nothing standard output and the one error format.
 *
 * A view renders into an open_memstream buffer; stdout sees the bytes
 * only once the whole rendering succeeded, so a computation that fails
 * halfway never leaves half a table or half a JSON object behind. */
#define _POSIX_C_SOURCE 200809L /* open_memstream */
#include "config.h"

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

void cli_error(const char *fmt, ...) {
  va_list ap;
  fputs("georeport: ", stderr);
  va_start(ap, fmt);
  vfprintf(stderr, fmt, ap);
  va_end(ap);
  fputc('\n', stderr);
}

int cli_output_open(cli_output *o) {
  o->buf = NULL;
  o->len = 0;
  o->fp = open_memstream(&o->buf, &o->len);
  if (!o->fp) {
    cli_error("cannot buffer the output: %s", strerror(errno));
    return CLI_EXIT_FAILURE;
  }
  return CLI_EXIT_OK;
}

int cli_output_close(cli_output *o, int ok) {
  int status = CLI_EXIT_OK;
  /* fclose finalises buf and len; a failure here means lost output. */
  if (fclose(o->fp) != 0 && ok) {
    cli_error("cannot buffer the output: %s", strerror(errno));
    status = CLI_EXIT_FAILURE;
    ok = 0;
  }
  if (ok && fwrite(o->buf, 1, o->len, stdout) != o->len) {
    cli_error("write error: %s", strerror(errno));
    status = CLI_EXIT_FAILURE;
  }
  free(o->buf);
  o->buf = NULL;
  o->fp = NULL;
  return ok ? status : CLI_EXIT_FAILURE;
}
