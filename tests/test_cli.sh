#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The georeport developers
# The command line of georeport: exit statuses and one-line errors, the
# CSV shape of
# --spectrum, the parameter list, and that README.md's parameter table is
# what --list-params prints.
#
# Run by `make check` with srcdir and top_builddir set.  The checks that
# need python3 (the JSON output) are tests/test_cli_json.sh, which skips
# (77) without it.

set -u
need="grep sed wc cmp"
. "${srcdir:-.}/tests/testlib.sh"

# usage_error DESCRIPTION ARGS...: exit 2, nothing on stdout, exactly one
# line on stderr, in georeport's format.
usage_error() {
  what=$1; shift
  run 2 "$what" "$@" || return 1
  if [ -s "$out" ]; then fail "$what: wrote to stdout"; return 1; fi
  if [ "$(wc -l <"$err")" -ne 1 ] || ! grep -q '^georeport: ' "$err"; then
    fail "$what: stderr is not one 'georeport: ' line"; return 1
  fi
  pass "$what"
}

# Every registry name issue 2 asks for (L is the alias of both arms).
names="h v0 L L12 L23 M a0 fk lpn_model xT xc P0 aperture w0 wavelength
pointing squeezing_db delta_pos ng_an ng_fn pair_sep drag_factor mass_ratio
drift1 drift2 drift3 fmin fmax tdi_noise leftover_lpn drift_delay an_model"

# --- help and version --------------------------------------------------
if run 0 "--help" --help && grep -q '^Usage: georeport' "$out" &&
   grep -q -- '--batch' "$out"; then pass "--help"; else fail "--help text"; fi
if run 0 "--version" --version &&
   head -n 1 "$out" | grep -q '^georeport [0-9][0-9.]*$' &&
   grep -q '^License GPL-3.0-or-later: GNU GPL version 3 or later' "$out"; then
  pass "--version"; else fail "--version text"; fi

# --- usage errors --------------------------------------------------------
usage_error "unknown option" --no-such-option
usage_error "--batch --only unknown figure" --batch --only no-such-figure -o "$tmp/batch"
usage_error "stray argument" --print extra
usage_error "missing argument" --set
usage_error "two modes" --print --spectrum O2
usage_error "--csv without --spectrum" --print --csv
usage_error "--json with --spectrum" --spectrum O2 --json
usage_error "bad --points" --spectrum O2 --points 1x
usage_error "--list-params with mission options" --list-params --set a0=1e-12
if usage_error "--set unknown name" --print --set a00=1e-12; then
  grep -q "did you mean '*a0'*?" "$err" && pass "--set suggests a0" ||
    fail "--set a00: no suggestion of 'a0'"
fi
usage_error "--set without =" --print --set a0
usage_error "--set out of range" --print --set a0=-1
usage_error "--set NaN" --print --set a0=nan
usage_error "--set bad choice" --print --set lpn_model=bogus
usage_error "-c nonexistent file" --print -c "$tmp/no-such-file.cfg"
usage_error "unknown preset" --print --preset no-such-preset
usage_error "unknown --formation" --print --formation XX
usage_error "a formation twice" --print --formation O2 --formation O2
usage_error "--formation-file nonexistent" --print --formation-file "$tmp/none"
if usage_error "--formation-file redefining a built-in" --print \
  --formation-file "$srcdir/tests/data/reports/dup_t3.cfg"; then
  grep -q "formation 'T3' is already defined (built in)" "$err" ||
    fail "redefinition message: $(cat "$err")"
fi
example=$srcdir/formations/example-t3.cfg
if [ -f "$example" ]; then
  if run 0 "--formation-file" --print --formation-file "$example"; then
    [ "$(grep -c -E '^[A-Za-z0-9-]+ +[0-9]' "$out")" -eq 1 ] &&
      pass "--formation-file reports that formation only" ||
      fail "--formation-file table rows"
  fi
  # Issue 14: naming the file's formation as well is the same request,
  # before or after the file, and may add others.
  for order in "--formation-file $example --formation T3-file" \
               "--formation T3-file --formation-file $example"; do
    # shellcheck disable=SC2086
    if run 0 "$order" --print $order --formation O2; then
      [ "$(grep -c -E '^(T3-file|O2) +[0-9]' "$out")" -eq 2 ] &&
        pass "$order --formation O2: T3-file and O2 once each" ||
        fail "$order: table rows"
    fi
  done
fi
if usage_error "unknown --spectrum id" --spectrum XX; then
  grep -q 'O2' "$err" && pass "--spectrum lists known ids" ||
    fail "--spectrum XX does not list the known ids"
fi

printf 'version = 1;\nmission = { a0 = "x"; };\n' >"$tmp/bad.cfg"
if usage_error "mission file with a wrong type" --print -c "$tmp/bad.cfg"; then
  grep -q 'bad.cfg' "$err" && pass "mission error names the file" ||
    fail "mission error does not name the file"
fi

# --- write errors ---------------------------------------------------------
if [ -w /dev/full ]; then
  "$prog" --print >/dev/full 2>"$err"
  st=$?
  if [ "$st" -eq 1 ] && grep -q '^georeport: ' "$err"; then
    pass "write error is reported"; else fail "write error: exit $st"; fi
fi

# --- default mode ---------------------------------------------------------
if run 0 "--print" --print; then
  cp "$out" "$tmp/print"
  if run 0 "no mode option" && cmp -s "$out" "$tmp/print"; then
    pass "no mode option prints the --print table"
  else fail "no mode option differs from --print"; fi
  grep -q '^O2 ' "$tmp/print" && grep -q '^T3 ' "$tmp/print" &&
    pass "--print lists O2 and T3" || fail "--print table lacks O2/T3"
fi

# --- locale independence ------------------------------------------------
loc=$(locale -a 2>/dev/null | grep -i -m 1 -E '^(de_DE|fr_FR)\.utf-?8$')
if [ -n "$loc" ]; then
  LC_ALL=$loc "$prog" --print >"$out" 2>"$err"
  cmp -s "$out" "$tmp/print" && pass "output is locale-independent ($loc)" ||
    fail "output under $loc differs"
else
  echo "note: no de_DE/fr_FR locale, locale check skipped"
fi

# --- lists ----------------------------------------------------------------
if run 0 "--list-params" --list-params; then
  missing=
  for n in $names; do
    grep -q "^| \`$n\` |" "$out" || missing="$missing $n"
  done
  [ -z "$missing" ] && pass "--list-params lists every name" ||
    fail "--list-params lacks:$missing"
  cp "$out" "$tmp/params"
fi
if run 0 "--list-formations" --list-formations; then
  for id in O2 S2 T3 T3-L1 T3-L3 T3-DM T6-DM TDI-alpha TDI-beta TDI-gamma; do
    grep -q "^$id " "$out" || fail "--list-formations lacks $id"
  done
  pass "--list-formations"
fi
if run 0 "--list-presets" --list-presets; then
  for p in grace-fo grace-next lisa-grade quantum-limited low-orbit; do
    grep -q "^$p " "$out" || fail "--list-presets lacks $p"
  done
  pass "--list-presets"
fi

# --- README's parameter table -------------------------------------------
readme=$srcdir/README.md
if [ -f "$readme" ] && [ -f "$tmp/params" ]; then
  sed -n '/<!-- params:begin -->/,/<!-- params:end -->/p' "$readme" |
    sed '1d;$d' | grep -v '^[[:space:]]*$' >"$tmp/readme-params"
  grep -v '^[[:space:]]*$' "$tmp/params" >"$tmp/params-nb"
  if cmp -s "$tmp/readme-params" "$tmp/params-nb"; then
    pass "README parameter table is current"
  else
    fail "README.md's table differs from --list-params (regenerate it)"
  fi
else
  fail "README.md or --list-params output missing"
fi

# --- .ci/run runs exactly the README's quick start -----------------------
# (.ci is not in the tarball: distcheck skips this part.)
ci=$srcdir/.ci/run
if [ -f "$ci" ] && [ -f "$readme" ]; then
  sed -n '/^## Quick start/,/^## /p' "$readme" |
    sed -n '/^```sh$/,/^```$/p' | grep -v '^```' >"$tmp/quick"
  grep -v -e '^#' -e '^set ' -e '^cd ' -e '^root=' -e '^[[:space:]]*$' "$ci" \
    >"$tmp/ci"
  if [ "$(wc -l <"$tmp/quick")" -eq 2 ] && cmp -s "$tmp/quick" "$tmp/ci"; then
    pass ".ci/run runs the README's two commands"
  else
    fail ".ci/run and the README's quick start differ"
  fi
else
  echo "note: no .ci/run (distribution tree), quick-start check skipped"
fi

# --- --spectrum -----------------------------------------------------------
header='f [Hz],signal [m s^-2 Hz^-1],an [m s^-2 Hz^-1/2],lpn [m s^-2 Hz^-1/2],qn [m s^-2 Hz^-1/2],ng [m s^-2 Hz^-1/2],total [m s^-2 Hz^-1/2]'
if run 0 "--spectrum O2 --csv" --spectrum O2 --csv; then
  [ "$(head -n 1 "$out")" = "$header" ] && [ "$(wc -l <"$out")" -eq 201 ] &&
    pass "--spectrum O2 --csv: header and 200 rows" ||
    fail "--spectrum O2 --csv shape"
fi
if run 0 "--spectrum --points 37" --spectrum T3 --csv --points 37; then
  bad=$(sed 1d "$out" | grep -c -v -E '^([^,]+,){6}[^,]+$')
  [ "$(wc -l <"$out")" -eq 38 ] && [ "$bad" -eq 0 ] &&
    pass "--points 37: 37 rows of 7 fields" || fail "--points 37 shape"
fi
if run 0 "--spectrum aligned" --spectrum T6-DM --points 5; then
  [ "$(wc -l <"$out")" -eq 7 ] && pass "--spectrum without --csv" ||
    fail "--spectrum aligned shape"
fi

# Issue 14: -c - reads the mission from standard input; errors name it.
printf 'mission = { L = "300 km"; };\n' | "$prog" --print --json -c - >"$out" 2>"$err" &&
  grep -q '"L12": 300000' "$out" && pass "-c - reads stdin" ||
  fail "-c - did not read L = 300 km from stdin"
printf 'mission = {\n L = "3 kg"; };\n' | "$prog" --print -c - >"$out" 2>"$err"
[ $? -eq 2 ] && grep -q '^georeport: <stdin>:2: L: ' "$err" &&
  pass "-c - error names <stdin>:2" || fail "-c - error: $(cat "$err")"

# A zero prints as zero: 100 mrad pointing leaves no squeezing, which
# came out as "-0.00e+00 dB".
if run 0 "--print pointing 100 mrad" --print --set "pointing=100 mrad"; then
  grep -q -- '-0\.00e+00' "$out" && fail "--print shows -0.00e+00" ||
    pass "--print: no negative zero"
fi

finish
