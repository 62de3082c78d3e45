#!/bin/sh
# The interactive view end to end: georeport runs in a detached tmux
# session of fixed size, the screen is read with capture-pane and checked
# against what --print --json computes for the same mission.
# Skips (77) only when tmux is not installed.
set -u
command -v tmux >/dev/null 2>&1 || { echo "tmux not installed: skipped"; exit 77; }

srcdir=${srcdir:-.}
top_builddir=${top_builddir:-.}
bin=$(cd "$top_builddir" && pwd)/src/georeport
mission=$(cd "$srcdir" && pwd)/tests/data/tui/mission.cfg
work=$(mktemp -d "${TMPDIR:-/tmp}/tui-test.XXXXXX") || exit 99
sock="georeport-test-$$"
session=tui
LC_ALL=C.UTF-8
export LC_ALL
unset LC_NUMERIC
fail=0

cleanup() {
  tmux -L "$sock" kill-server >/dev/null 2>&1
  rm -rf "$work"
}
trap cleanup EXIT

die() {
  echo "FAIL: $*"
  echo "--- screen ---"
  screen
  exit 1
}
ok() { echo "ok: $*"; }

screen() { tmux -L "$sock" capture-pane -p -t "$session" 2>/dev/null; }

# Waits up to 10 s for the screen to match a grep pattern.
wait_for() {
  i=0
  while [ $i -lt 100 ]; do
    screen | grep -q -- "$1" && return 0
    sleep 0.1
    i=$((i + 1))
  done
  return 1
}

keys() { tmux -L "$sock" send-keys -t "$session" "$@"; }

# The number of a JSON key in the block of formation $2 (or top level).
json_mdm() { awk -v id="\"$2\": {" 'index($0, id) {f = 1} f && /"mdm_kg"/ {gsub(/[",]/, ""); print $2; exit}' "$1"; }
json_top() { awk -v k="\"$2\":" '$1 == k {gsub(/[",]/, ""); print $2; exit}' "$1"; }
# What the screen shows in the O2 row's MDM column.
screen_mdm() { screen | awk '$1 == "O2" || $1 == ">O2" {print $2; exit}'; }
screen_gain() { screen | sed -n 's/.*TDI gain MDM(O2)\/MDM(T3): \([^ ]*\).*/\1/p' | head -n 1; }

# --- not a terminal: the table and a hint, status 0 ---
"$bin" -c "$mission" </dev/null >"$work/table" 2>"$work/hint"
st=$?
[ $st -eq 0 ] || { echo "FAIL: non-TTY start exited $st"; exit 1; }
grep -q '^O2 ' "$work/table" || { echo "FAIL: non-TTY start printed no table"; exit 1; }
grep -q 'not a terminal' "$work/hint" || { echo "FAIL: non-TTY start gave no hint"; exit 1; }
ok "non-TTY start prints the table and exits 0"

# --- expected numbers ---
"$bin" --print --json -c "$mission" >"$work/base.json" || exit 99
"$bin" --print --json -c "$mission" --set a0=1e-13 >"$work/a0.json" || exit 99
mdm0=$(printf '%.2e' "$(json_mdm "$work/base.json" O2)")
mdm1=$(printf '%.2e' "$(json_mdm "$work/a0.json" O2)")
gain1=$(printf '%.3g' "$(json_top "$work/a0.json" tdi_gain)")
[ "$mdm0" != "$mdm1" ] || { echo "FAIL: the test mission does not react to a0"; exit 1; }

# --- start in tmux, 120x40 ---
cp "$mission" "$work/m.cfg"
tmux -L "$sock" -f /dev/null new-session -d -s "$session" -x 120 -y 40 \
  "cd '$work' && '$bin' -c m.cfg; echo \$? > status; sleep 60" || exit 99
wait_for 'TDI gain' || die "the view did not start"
[ "$(screen_mdm)" = "$mdm0" ] || die "O2 MDM shown '$(screen_mdm)', --print gives $mdm0"
ok "O2 MDM on screen = --print ($mdm0)"

# --- type a0 = 1e-13 ---
keys / a 0 Enter
keys Enter 1 e - 1 3 Enter
wait_for '1.0e-13 m s^-2' || die "a0 did not take 1e-13"
wait_for "O2 *$mdm1" || die "O2 MDM shown '$(screen_mdm)', --set a0=1e-13 gives $mdm1"
[ "$(screen_gain)" = "$gain1" ] || die "TDI gain shown '$(screen_gain)', --set a0=1e-13 gives $gain1"
ok "after a0 = 1e-13: O2 MDM $mdm1 and TDI gain $gain1 as --print"

# --- resize below the minimum and back ---
tmux -L "$sock" resize-window -t "$session" -x 60 -y 20
wait_for 'needs at least 80x24' || die "no size message at 60x20"
ok "60x20 shows the size message"
tmux -L "$sock" resize-window -t "$session" -x 120 -y 40
wait_for 'TDI gain' || die "the layout did not come back at 120x40"
[ "$(screen_mdm)" = "$mdm1" ] || die "after the resize O2 MDM shows '$(screen_mdm)'"
screen | grep -q 'needs at least' && die "the size message stayed"
ok "back at 120x40 the layout is restored"

# --- F2 saves a mission that loads back to the same values ---
keys F2
wait_for 'Save mission' || die "F2 opened no save dialog"
keys C-u
keys -l "$work/saved.cfg"
keys Enter
wait_for "saved $work/saved.cfg" || die "no 'saved' message"
"$bin" --print --json -c "$work/saved.cfg" >"$work/saved.json" || die "the saved file does not load"
cmp -s "$work/saved.json" "$work/a0.json" || {
  diff "$work/saved.json" "$work/a0.json" | head
  die "the saved mission differs from the one on screen"
}
ok "F2 wrote a mission that loads back to the same values"

# --- q quits with status 0 ---
keys q
i=0
while [ ! -s "$work/status" ] && [ $i -lt 100 ]; do sleep 0.1; i=$((i + 1)); done
[ -s "$work/status" ] || die "q did not quit"
[ "$(cat "$work/status")" = 0 ] || die "exit status $(cat "$work/status")"
ok "q exits with status 0"

# --- a non-UTF-8 locale and --no-color: ASCII plot, still readable ---
tmux -L "$sock" kill-session -t "$session" >/dev/null 2>&1
rm -f "$work/status"
tmux -L "$sock" -f /dev/null new-session -d -s "$session" -x 100 -y 30 \
  "cd '$work' && LC_ALL=C '$bin' -c m.cfg --no-color; echo \$? > status; sleep 60" || exit 99
wait_for 'S=signal' || die "no ASCII legend in the C locale"
screen | grep -q "^>O2 *$mdm0" || die "no O2 row in the monochrome layout"
ok "C locale and --no-color give the ASCII plot"
keys F10
i=0
while [ ! -s "$work/status" ] && [ $i -lt 100 ]; do sleep 0.1; i=$((i + 1)); done
[ "$(cat "$work/status" 2>/dev/null)" = 0 ] || die "F10 did not quit with status 0"
ok "F10 quits with status 0"
exit $fail
