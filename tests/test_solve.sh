#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The georeport developers
# --solve (issue 13): the value found reproduces the target through
# --print --json to 1e-6; a target the range cannot reach exits 1 naming
# the range and what it gives; bad names exit 2 with a suggestion.

set -u
need="grep sed awk"
. "${srcdir:-.}/tests/testlib.sh"

# json_value KEY FILE: the first number after "KEY": in FILE
json_value() { sed -n "s/^ *\"$1\": \([-+0-9.eE]*\),*$/\1/p" "$2" | head -n 1; }

# within A B TOL: |A/B - 1| <= TOL
within() { awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a / b - 1; if (d < 0) d = -d; exit !(d <= t) }'; }

# solve_check DESC PRINT_KEY FORMATION TARGET SOLVE_ARGS...: solve, then
# --print --json --set PARAM=VALUE gives PRINT_KEY of FORMATION = TARGET.
solve_check() {
  desc=$1 key=$2 form=$3 target=$4 param=$5; shift 5
  run 0 "$desc: --solve" --solve "$param" --json "$@" || return
  value=$(json_value value "$out")
  achieved=$(json_value achieved "$out")
  [ -n "$value" ] || { fail "$desc: no value in the JSON"; return; }
  within "$achieved" "$target" 1e-6 || { fail "$desc: achieved $achieved"; return; }
  run 0 "$desc: --print at the value" --print --json --formation "$form" \
    --preset grace-next --set "$param=$value" || return
  got=$(json_value "$key" "$out")
  if within "$got" "$target" 1e-6; then
    pass "$desc: $param=$value gives $key = $got"
  else
    fail "$desc: $param=$value gives $key = $got, want $target"
  fi
}

solve_check "QN share of O2" qn O2 0.5 P0 --preset grace-next \
  --for "qn_share(O2)=0.5"
solve_check "MDM of T3 in Gt" mdm_kg T3 3e11 L --preset grace-next \
  --for "mdm_kg(T3)=0.3 Gt"
solve_check "SNR of O2 by a0" snr O2 1000 a0 --preset grace-next \
  --for "snr(O2)=1000"

# the text form names the parameter, the value and the result
if run 0 "text output" --preset grace-next --solve P0 --for "qn_share(O2)=0.5" &&
   grep -q '^P0 = [0-9.e+-]* (4.3[0-9]* pW): qn_share(O2) = 0.5' "$out"; then
  pass "text output names P0 in pW and the result"
else
  fail "text output"
fi

# unreachable: the QN share of O2 at the default a0 never reaches 0.5
if run 1 "unreachable target" --solve P0 --for "qn_share(O2)=0.5" &&
   grep -q 'no value from 1 pW to 1 kW reaches the target 0.5; the range gives' "$err" &&
   [ ! -s "$out" ]; then
  pass "unreachable target exits 1 with the range and what it gives"
else
  fail "unreachable target"
fi

# the field resolution (quick-look, --field's defaults): the a0 found,
# fed back to --field --method quick, gives the target to 1e-6
if run 0 "field resolution: --solve" --solve a0 --json \
     --for "field_resolution_km(O2)=1500"; then
  value=$(json_value value "$out")
  if [ -n "$value" ] &&
     run 0 "field resolution: --field at the value" --field --method quick \
       --formation O2 --json --set "a0=$value"; then
    got=$(json_value resolution_km "$out")
    if within "$got" 1500 1e-6; then
      pass "field resolution: a0=$value gives resolution_km = $got"
    else
      fail "field resolution: a0=$value gives resolution_km = $got, want 1500"
    fi
  else
    fail "field resolution: no value, or --field failed"
  fi
fi
# degree 30 resolves 667 km at best: 100 km is out of reach, exit 1
if run 1 "field resolution out of reach" --solve a0 \
     --for "field_resolution_km(T3)=100 km" &&
   grep -q 'reaches the target 100; the range gives < 667 km to 1e+04 km' "$err"; then
  pass "field resolution out of reach exits 1 with what the range gives"
else
  fail "field resolution out of reach"
fi

# refused DESC PATTERN ARGS...: exit 2 with PATTERN on stderr
refused() {
  desc=$1 pattern=$2; shift 2
  run 2 "$desc" "$@" || return
  if grep -q "$pattern" "$err"; then pass "$desc"; else fail "$desc: message"; fi
}

# bad names: exit 2, one line, with a suggestion
refused "unknown parameter suggests P0" "unknown parameter 'P1'; did you mean P0?" \
  --solve P1 --for "qn_share(O2)=0.5"
refused "unknown result suggests qn_share" "unknown result 'qn_shar'; did you mean qn_share?" \
  --solve P0 --for "qn_shar(O2)=0.5"
refused "unknown formation" "unknown formation 'Q2'" --solve P0 --for "qn_share(Q2)=0.5"
refused "a per-formation result needs its formation" "qn_share needs a formation" \
  --solve P0 --for "qn_share=0.5"
refused "a choice parameter is refused" "lpn_model is a choice" \
  --solve lpn_model --for "snr(O2)=5"
refused "a target in a wrong unit" "unit 'W' does not fit" --solve L --for "mdm_kg(T3)=3 W"
refused "--for needs --solve" "applies to --solve only" --print --for "snr(O2)=5"
refused "--solve needs --for" "needs --for" --solve P0
finish
