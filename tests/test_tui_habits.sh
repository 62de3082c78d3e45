#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The georeport developers
# Issue 13, "trust and habits", on a real terminal (tmux): the spectrum's
# curves carry their legend colours; F2 over another existing file asks
# and n leaves it untouched; keys behind the "too small" screen change
# nothing; letters do what the F-keys do.  Skips (77) without tmux.
set -u
command -v tmux >/dev/null 2>&1 || { echo "tmux not installed: skipped"; exit 77; }

. "${srcdir:-.}/tests/tmuxlib.sh"
tmux_test habits

printf '# my notes\nversion = 1;\n\nmission = {\n  h = 500e3;  # my height\n  a0 = 1e-12; // accelerometer\n  /* the rest: defaults */\n};\n' >"$work/other.cfg"
cp "$work/other.cfg" "$work/other.orig"
tmux -L "$sock" -f /dev/null new-session -d -s "$session" -x 120 -y 40 \
  "cd '$work' && TERM=xterm-256color '$bin'; sleep 60" || exit 99
wait_for 'TDI gain' || die "the view did not start"

# --- colours: a braille cell of the plot is preceded by a colour ---
wait_for "y: |a|" || die "no spectrum"
# the curves' cells: an SGR colour (30-37, 38;5;N or 90-97) right before
# a braille character (UTF-8 e2 a0..a3); polled, the first frames may
# still be filling in
coloured() {
  tmux -L "$sock" capture-pane -e -p -t "$session" >"$work/esc"
  LC_ALL=C grep -a -q "$(printf '\033')\[\(3[0-7]\|9[0-7]\|38;5;[0-9]*\)m$(printf '\342')[$(printf '\240-\243')]" "$work/esc"
}
i=0
until coloured; do
  i=$((i + 1))
  [ $i -lt 50 ] || die "no coloured braille cell in the plot"
  sleep 0.1
done
ok "the spectrum's curves are drawn in colour"

# --- F2 over another existing file asks; n leaves it as it was ---
keys Right # a change
keys w
wait_for 'Save mission' || die "w opened no save dialog"
keys C-u "other.cfg" Enter
wait_for 'other.cfg exists: save into it' || die "no question before saving into other.cfg"
keys n
wait_for 'cancelled' || die "n did not cancel"
cmp -s "$work/other.cfg" "$work/other.orig" || die "other.cfg changed after n"
ok "F2 (w) over another existing file asks; n keeps it"
keys w C-u "other.cfg" Enter
wait_for 'save into it' || die "no question the second time"
keys y
wait_for 'saved' || die "y did not save"
# the view's mission (defaults, h stepped) in place: the h and a0 lines
# take its values and keep their comments, every other byte stays
diff "$work/other.orig" "$work/other.cfg" | grep '^[<>]' >"$work/other.diff"
[ "$(grep -c '^>' "$work/other.diff")" = 2 ] && [ "$(grep -c '^<' "$work/other.diff")" = 2 ] ||
  die "y changed other lines than h and a0: $(cat "$work/other.diff")"
grep -q '^>   h = [0-9.e+]*;  # my height$' "$work/other.diff" &&
  grep -q '^>   a0 = 1e-10; // accelerometer$' "$work/other.diff" ||
  die "h and a0 not saved in place: $(cat "$work/other.diff")"
ok "y saves the mission into it, keeping its comments and layout"

# --- too small: keys change nothing behind the message ---
hline() { screen | awk '$1 == "h" || $1 == ">h" {print $2, $3, $4; exit}'; }
before=$(hline)
tmux -L "$sock" resize-window -t "$session" -x 60 -y 20
wait_for 'needs at least 80x24' || die "no size message at 60x20"
keys Right Right R u
sleep 0.5
tmux -L "$sock" resize-window -t "$session" -x 120 -y 40
wait_for 'TDI gain' || die "the view did not come back"
after=$(hline)
[ -n "$before" ] && [ "$before" = "$after" ] || die "keys behind the too-small screen changed h ($before -> $after)"
ok "keys behind the too-small screen change nothing"
# --- F3 of a mission listing T3 and S2 only: the spectrum leaves O2 ---
printf 'version = 1;\nmission = { a0 = 1e-12; };\nformations = ( "S2", "T3" );\n' >"$work/t3.cfg"
keys g # O2, the first row
wait_for 'Spectrum O2' || die "O2 is not the formation shown"
keys l C-u "t3.cfg" Enter
wait_for 'Spectrum S2' || die "after F3 the spectrum does not move to a listed row"
screen | grep -q '^.O2 ' && die "O2 still in the table after F3"
ok "after F3 the plot shows a formation of the table (S2), not the hidden O2"
keys X # every row again, for what follows

# --- persisted settings: theme (one of the user's), hidden row, baseline,
# panel, written on quit to $XDG_CONFIG_HOME/georeport/tui.cfg ---
mkdir -p "$XDG_CONFIG_HOME/georeport/themes"
cp "${srcdir:-.}/themes/dark.theme" "$XDG_CONFIG_HOME/georeport/themes/mine.theme"
i=0
until screen | grep -q 'theme mine'; do # the list was read at start: restart
  i=$((i + 1))
  [ $i -lt 2 ] || die "the user's theme is not offered"
  keys q y
  sleep 1
  session=habits2
  tmux -L "$sock" new-session -d -s "$session" -x 120 -y 40 \
    "cd '$work' && TERM=xterm-256color '$bin'; sleep 60" || exit 99
  wait_for 'TDI gain' || die "the view did not restart"
  for k in 1 2 3 4 5 6 7; do
    screen | grep -q 'theme mine' && break
    keys t
    sleep 0.3
  done
done
ok "a theme in \$XDG_CONFIG_HOME/georeport/themes is offered (t)"
keys Tab x B T 3 Enter
wait_for 'MDM/T3' || die "B T3 gave no MDM/T3 column"
keys q
sleep 0.5
screen | grep -q 'quit anyway' && keys y
i=0
while [ ! -s "$XDG_CONFIG_HOME/georeport/tui.cfg" ] && [ $i -lt 50 ]; do sleep 0.1; i=$((i + 1)); done
grep -q '^theme = mine$' "$XDG_CONFIG_HOME/georeport/tui.cfg" &&
  grep -q '^hidden = O2$' "$XDG_CONFIG_HOME/georeport/tui.cfg" &&
  grep -q '^baseline = T3$' "$XDG_CONFIG_HOME/georeport/tui.cfg" &&
  grep -q '^panel = results$' "$XDG_CONFIG_HOME/georeport/tui.cfg" ||
  { cat "$XDG_CONFIG_HOME/georeport/tui.cfg"; die "tui.cfg does not hold the settings"; }
ls "$XDG_CONFIG_HOME/georeport" | grep -q tmp && die "a temporary file was left"
session=habits3
tmux -L "$sock" new-session -d -s "$session" -x 120 -y 40 \
  "cd '$work' && TERM=xterm-256color '$bin'; sleep 60" || exit 99
wait_for 'TDI gain' || die "the view did not start again"
wait_for 'theme mine' || die "the theme did not persist"
wait_for 'MDM/T3' || die "the baseline did not persist"
screen | grep -q '^.O2 ' && die "the hidden row O2 came back"
ok "theme, hidden row and baseline persist to the next run"

# --- NO_COLOR: the monochrome view (no-color.org) ---
session=habits4
tmux -L "$sock" new-session -d -s "$session" -x 120 -y 40 \
  "cd '$work' && NO_COLOR=1 TERM=xterm-256color '$bin'; sleep 60" || exit 99
wait_for 'S=signal' || die "NO_COLOR did not give the monochrome plot"
ok "NO_COLOR gives the monochrome view"
echo "habits checked"
