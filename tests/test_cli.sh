#!/bin/sh
# The command line of georeport: exit statuses and one-line errors, the
# JSON schema of --print --json, one reference number, the CSV shape of
# --spectrum, the parameter list, and that README.md's parameter table is
# what --list-params prints.
#
# Run by `make check` with srcdir and top_builddir set; parts that need
# python3 are skipped (with a note) when it is absent.  Exit 77 (skip)
# only when a tool every part needs is missing.

set -u
need="grep sed wc cmp"
. "${srcdir:-.}/tests/testlib.sh"
if command -v python3 >/dev/null 2>&1; then have_python=1; else
  have_python=0; echo "note: python3 absent, JSON checks skipped"
fi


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
   head -n 1 "$out" | grep -q '^georeport [0-9][0-9.]*$'; then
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

# --- JSON -----------------------------------------------------------------
if [ "$have_python" -eq 1 ]; then
  cat >"$tmp/schema.py" <<'EOF'
import json, sys
doc = json.load(open(sys.argv[1]))
names = set(sys.argv[2].split()) - {"L"}
errors = []
def need(obj, keys, where):
    for k in keys:
        if k not in obj:
            errors.append("%s lacks %s" % (where, k))
need(doc, ["parameters", "conventions", "formations", "tdi_gain",
           "snr_ratio_at_peak", "quantum"], "top level")
got = set(doc.get("parameters", {})) | set(doc.get("conventions", {}))
if not names <= got:
    errors.append("parameters lack " + " ".join(sorted(names - got)))
if "L" in got:
    errors.append("the alias L is listed")
need(doc.get("conventions", {}), ["tdi_noise", "leftover_lpn", "drift_delay",
                                  "an_model"], "conventions")
for v in doc.get("conventions", {}).values():
    if not isinstance(v, str):
        errors.append("convention value %r is not a string" % (v,))
forms = doc.get("formations", {})
need(forms, ["O2", "T3"], "formations")
for fid, f in forms.items():
    need(f, ["mdm_kg", "snr", "optimal_separation_m", "mdm_at_optimum_kg",
             "dominant_noise", "noise_share", "qn_limit_xT", "qn_limit_a0"],
         fid)
    ok = f.get("dominant_noise") in ("an", "lpn", "qn", "ng")
    if not ok and not (f.get("dominant_noise") is None and "error" in f):
        errors.append("%s dominant_noise %r" % (fid, f.get("dominant_noise")))
need(doc.get("quantum", {}), ["received_power_w", "delta_qn_m_rthz",
                              "effective_squeezing_db"], "quantum")
print("\n".join(errors))
sys.exit(1 if errors else 0)
EOF
  cat >"$tmp/o2.py" <<'EOF'
import json, sys
print(json.load(open(sys.argv[1]))["formations"]["O2"]["mdm_kg"])
EOF
  # rel_close X EXPECTED TOL: |X - EXPECTED| <= TOL |EXPECTED|
  rel_close() {
    python3 -c 'import sys; x, e, t = map(float, sys.argv[1:]); sys.exit(0 if abs(x - e) <= t * abs(e) else 1)' "$@"
  }
  if run 0 "--print --json" --print --json; then
    if python3 -m json.tool "$out" >/dev/null 2>&1; then pass "JSON parses"
    else fail "--print --json is not JSON"; fi
    if python3 "$tmp/schema.py" "$out" "$names" >"$tmp/schema.log" 2>&1; then
      pass "JSON has every key of the schema"
    else fail "JSON schema: $(cat "$tmp/schema.log")"; fi
    python3 "$tmp/o2.py" "$out" >"$tmp/o2-default"
  fi
  if run 0 "--json alone implies --print" --json; then
    python3 -m json.tool "$out" >/dev/null 2>&1 && pass "--json alone" ||
      fail "--json alone is not JSON"
  fi
  if run 0 "--set a0=1e-12" --print --json --set a0=1e-12; then
    m=$(python3 "$tmp/o2.py" "$out")
    rel_close "$m" 5.68e9 0.005 && pass "O2 MDM at a0 = 1e-12 is $m kg" ||
      fail "O2 MDM at a0 = 1e-12 is $m kg, want 5.68e9 within 0.5%"
  fi
  # Order of application: defaults, --preset, -c FILE, then --set.
  printf 'version = 1;\nmission = { a0 = 1e-12; };\n' >"$tmp/a0.cfg"
  if run 0 "-c then --set" --print --json -c "$tmp/a0.cfg" --set a0=1e-10; then
    [ "$(python3 "$tmp/o2.py" "$out")" = "$(cat "$tmp/o2-default")" ] &&
      pass "--set overrides -c" || fail "--set does not override -c"
  fi
  # If -c applied before --preset, grace-next's a0 would win here.
  printf 'version = 1;\nmission = { a0 = 1e-10; };\n' >"$tmp/a0-10.cfg"
  if run 0 "--preset then --set" --print --json --preset grace-next --set a0=1e-10 &&
     python3 "$tmp/o2.py" "$out" >"$tmp/o2-set" &&
     run 0 "--preset then -c" --print --json --preset grace-next -c "$tmp/a0-10.cfg"; then
    [ "$(python3 "$tmp/o2.py" "$out")" = "$(cat "$tmp/o2-set")" ] &&
      pass "-c overrides --preset" || fail "-c does not override --preset"
  fi
  if run 0 "--formation O2" --print --json --formation O2; then
    python3 -c 'import json,sys; sys.exit(0 if list(json.load(open(sys.argv[1]))["formations"]) == ["O2"] else 1)' "$out" &&
      pass "--formation selects" || fail "--formation O2 reports others"
  fi
fi

finish
