/* Locale-independent formatting: snprintf under a private "C" locale. */
#include <locale.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdio.h>

#include "plot_internal.h"

static locale_t c_locale;
static pthread_once_t c_once = PTHREAD_ONCE_INIT;

static void make_c_locale(void) {
  c_locale = newlocale(LC_NUMERIC_MASK, "C", (locale_t)0);
}

static int vcfmt(char *buf, size_t len, const char *fmt, va_list ap)
    __attribute__((format(printf, 3, 0)));
static int vcfmt(char *buf, size_t len, const char *fmt, va_list ap) {
  pthread_once(&c_once, make_c_locale);
  locale_t old = (locale_t)0;
  if (c_locale) old = uselocale(c_locale);
  int n = vsnprintf(buf, len, fmt, ap);
  if (c_locale) uselocale(old);
  return n;
}

int plot_cfmt(char *buf, size_t len, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  int n = vcfmt(buf, len, fmt, ap);
  va_end(ap);
  return n;
}

void plot_seterr(char *err, size_t errlen, const char *fmt, ...) {
  if (!err || errlen == 0) return;
  va_list ap;
  va_start(ap, fmt);
  vcfmt(err, errlen, fmt, ap);
  va_end(ap);
}
