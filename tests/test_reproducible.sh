#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The georeport developers
# Issue 14: no path of the build is compiled into the program (the
# installed binary must not search the build's source tree); the build
# tree's program finds its data through src/georeport-srcdir.txt.
set -u
need="objcopy grep"
. "${srcdir:-.}/tests/testlib.sh"

src_abs=$(cd "$srcdir" && pwd)
build_abs=$(cd "$top_builddir" && pwd)
exe=$top_builddir/src/georeport
# libtool's wrapper script runs the real binary from src/.libs.
for f in "$top_builddir"/src/.libs/georeport "$top_builddir"/src/.libs/lt-georeport; do
  [ -f "$f" ] && exe=$f
done
objcopy -O binary --only-section=.rodata "$exe" "$tmp/rodata" 2>"$err" ||
  { fail "objcopy could not read .rodata of $exe"; finish; }
[ -s "$tmp/rodata" ] || { fail "empty .rodata in $exe"; finish; }
# Under the sanitizers UBSan's diagnostics carry each instrumented
# file's path (configure is run by its absolute path there): only the
# build path is georeport's own then.
paths="$src_abs $build_abs"
[ -n "${sanitized:-}" ] && paths=$build_abs
# The installed data folder ($(pkgdatadir), which the program links
# from src/config/datadir.c) is the one path compiled in on purpose;
# under make distcheck the prefix lies inside the source tree, so its
# occurrences are taken out first.
holds() {
  tr '\000' '\n' <"$tmp/rodata" | awk -v p="$1" -v d="${pkgdatadir:-}" '
    { while (d != "" && (i = index($0, d)) > 0)
        $0 = substr($0, 1, i - 1) substr($0, i + length(d))
      if (index($0, p)) found = 1 }
    END { exit !found }'
}
for path in $paths; do
  if holds "$path"; then
    fail "$path is compiled into $exe"
  else
    pass "no '$path' in the program's constants"
  fi
done

# The build tree's program finds the shipped data without $srcdir.
grep -q -F -x -- "$src_abs" "$top_builddir/src/georeport-srcdir.txt" 2>/dev/null ||
  [ "$(cat "$top_builddir/src/georeport-srcdir.txt")" -ef "$src_abs" ] &&
  pass "src/georeport-srcdir.txt names the sources" ||
  fail "src/georeport-srcdir.txt does not name $src_abs"
if (cd "$tmp" && env -u srcdir "$OLDPWD/$prog" --print --preset grace-next >"$out" 2>"$err"); then
  pass "the build tree's program finds presets without \$srcdir"
else
  fail "--preset grace-next from another directory without \$srcdir"
fi
finish
