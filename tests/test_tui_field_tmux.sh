#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The georeport developers
# The field panel (issue 11) end to end at 80x24 and 120x40, on the
# default mission: the results table's EWH column is --print --json's
# mdm_ewh_m and its resolution column that of --field --method quick at
# the panel's settings (degree 60, 30 days, 30 s); v shows the panel with
# its log axis, quantity and unit, Kaula's rule and the degree axis; c
# cycles the six quantities and back; v returns to the spectrum; q quits
# with status 0.  The baseline curve of b, B MISSION, B MISSION:ID and
# B ID, the resolution column beside a baseline at 80x24; at 200x60 the
# panel beside the noise budget, both titles whole.  Skips (77)
# only when tmux is not installed.
. "${srcdir:-.}/tests/tmuxlib.sh"
tmux_test field

# O2's EWH as the table prints it (%.2e)
"$bin" --print --json >"$work/base.json" || exit 99
ewh=$(awk '/"O2": {/ {f = 1} f && /"mdm_ewh_m"/ {gsub(/[",]/, ""); print $2; exit}' "$work/base.json")
[ -n "$ewh" ] || { echo "FAIL: --print --json has no O2 mdm_ewh_m"; exit 1; }
ewh=$(printf '%.2e' "$ewh")
# T3's resolution as the table prints it: km, or "<333" (20000 km / 60)
# when the cumulative EWH error stays below 1 cm up to degree 60
"$bin" --field --method quick --formation T3 --degree 60 --days 30 --step 30 --json \
  >"$work/field.json" || exit 99
res_want=$(sed -n 's/.*"resolution_km": *\([^,}]*\).*/\1/p' "$work/field.json" | head -n 1)
case $res_want in
  null) res_want="<333" ;;
  [0-9]*) res_want=$(printf '%.0f' "$res_want") ;;
  *) echo "FAIL: --field --method quick gave no resolution"; exit 1 ;;
esac

# The word of row ID in the column whose header starts with HEAD (after
# SKIP characters of HEAD): masses print as "332.6 Mt", so columns are
# found by the header's position, not by counting words.
cell() {
  screen | awk -v id="$1" -v head="$2" -v skip="${3:-0}" '
    !c && index($0, head) { c = index($0, head) + skip }
    c && ($1 == id || $1 == ">" id) { split(substr($0, c), a, " "); print a[1]; exit }'
}

# One size: table, panel, quantities, back, quit.
check_size() {
  w=$1 h=$2
  rm -f "$work/status"
  start "$w" "$h" "cd '$work' && '$bin'; echo \$? > status; sleep 60"
  wait_for 'Spectrum O2' || die "${w}x$h: the view did not start"
  screen | grep -q 'noise EWH \[m\]  res' || die "${w}x$h: no EWH and res columns"
  [ "$(cell O2 'EWH [m]')" = "$ewh" ] ||
    die "${w}x$h: O2 EWH shown '$(cell O2 'EWH [m]')', --print --json gives $ewh"
  ok "${w}x$h: O2 EWH on screen = --print --json ($ewh)"
  # the resolution: kilometres, or below 20000/60 km when 1 cm is not
  # reached by degree 60; "..." while the worker computes
  i=0
  while [ $i -lt 600 ]; do
    res=$(cell T3 '  res' 2)
    case $res in [0-9]*|"<333") break ;; esac
    sleep 0.1
    i=$((i + 1))
  done
  [ "$res" = "$res_want" ] ||
    die "${w}x$h: T3 resolution shown '$res', --field --method quick gives $res_want"
  ok "${w}x$h: T3 resolution on screen = --field --method quick ($res km)"
  keys v
  wait_for 'Field O2  rms_l \[1\]' || die "${w}x$h: v did not show the field panel"
  wait_for 'Kaula' || die "${w}x$h: no Kaula's rule in the legend"
  screen | grep -Eq ' l +10 +20 +30' || die "${w}x$h: no degree axis"
  screen | grep -Eq '1e-[0-9]+ ' || die "${w}x$h: no log y labels"
  ok "${w}x$h: v shows the field panel: rms_l [1], Kaula, degree axis, log labels"
  for label in 'rms_2\.\.l \[1\]' 'N_l \[m\]' 'N_2\.\.l \[m\]' 'EWH_l \[m\]' \
    'EWH_2\.\.l \[m\]' 'rms_l \[1\]'; do
    keys c
    wait_for "Field O2  $label" || die "${w}x$h: c did not show $label"
  done
  ok "${w}x$h: c cycles rms, geoid, EWH, per degree and cumulative, and back"
  keys v
  wait_for 'Spectrum O2' || die "${w}x$h: v did not return to the spectrum"
  screen | grep -q 'Field O2' && die "${w}x$h: the field panel stayed"
  ok "${w}x$h: v returns to the spectrum"
  keys q
  i=0
  while [ ! -s "$work/status" ] && [ $i -lt 100 ]; do sleep 0.1; i=$((i + 1)); done
  [ "$(cat "$work/status" 2>/dev/null)" = 0 ] || die "${w}x$h: q did not quit with status 0"
}

# The baseline curve follows every kind of baseline (issue 13's b and
# B): named in the legend, the table keeping its resolution column and
# its row position ("rows 1-7 of 12") off the header at 80x24.
check_baseline() {
  start 80 24 "cd '$work' && '$bin'; sleep 60"
  wait_for 'Spectrum O2' || die "baseline: the view did not start"
  keys v
  wait_for '(b: baseline)' || die "baseline: no hint without a baseline"
  screen | grep -E '^ formation' | grep -q 'rows' && die "baseline: row position on the header"
  screen | grep -Eq 'rows 1-[0-9]+ of [0-9]+' || die "baseline: no row position under the table"
  keys b
  wait_for ' -pinned x1@60 ' || die "b: no pinned baseline curve (ratio x1 at degree 60)"
  ok "80x24: b pins the field panel's baseline curve"
  # a step makes the headline's ratios long ("0.444 x0.6501"): the
  # figures after them move on rather than being overwritten
  keys Right
  wait_for 'TDI gain [0-9.]* x0\.[0-9]* max(1,gain) [^ ]* x[0-9.]* SNR' ||
    die "80x24: the headline's figures overlap beside their ratios"
  keys u
  wait_for 'TDI gain [0-9.]* x1 ' || die "u did not undo the step"
  ok "80x24: the headline's figures with their ratios side by side"
  keys b B
  wait_for 'Baseline (B)' || die "B opened no dialog"
  keys grace-fo Enter
  wait_for ' -grace-fo ' || die "B grace-fo: no baseline curve of the mission"
  screen | grep -q 'MDM/grace-fo  *res' || die "B grace-fo: no res column beside MDM/grace-fo"
  [ "$(cell T3 ' res' 1)" = "$res_want" ] || die "B grace-fo: T3's resolution not $res_want"
  ok "80x24: B grace-fo: the mission's curve, the res column beside MDM/grace-fo"
  keys B
  wait_for 'Baseline (B)' || die "B opened no dialog"
  keys C-u grace-fo:T3 Enter
  wait_for ' -grace-fo:T3 ' || die "B grace-fo:T3: no baseline curve"
  keys B
  wait_for 'Baseline (B)' || die "B opened no dialog"
  keys C-u T3 Enter
  # O2's rms_60 over T3's: --field --method quick's rms(N) of both
  "$bin" --field --method quick --formation O2 --formation T3 --degree 60 --days 30 \
    --step 30 --json >"$work/both.json" || exit 99
  want=$(tr -d ' \n' <"$work/both.json" | grep -o '"rms":\[[^]]*\]' |
    awk -F'[][,]' '{ print $(NF - 1) }' | tr '\n' ' ' |
    awk '{ printf "x%.4g@60", $1 / $2 }')
  wait_for "Field O2 .* -T3 $want " || die "B T3: O2's panel has no T3 curve with $want"
  ok "80x24: B grace-fo:T3 and B T3 (a formation) give their baseline curves"
}

# 200x60: the field panel beside the noise budget, whose title keeps a
# long formation id in its 28 columns.
check_wide() {
  start 200 60 "cd '$work' && '$bin'; sleep 60"
  wait_for 'Spectrum O2' || die "200x60: the view did not start"
  keys v Tab G
  wait_for 'Field TDI-gamma  rms_l \[1\]' || die "200x60: no field panel of TDI-gamma"
  wait_for 'Budget TDI-gamma (SNR loss)' || die "200x60: the budget's title cut"
  wait_for ' -TDI-gamma -Kaula (b: baseline)' || die "200x60: legend cut"
  ok "200x60: field panel, legend and the budget's title of TDI-gamma whole"
}

check_size 80 24
check_size 120 40
check_baseline
check_wide
exit $fail
