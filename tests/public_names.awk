# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The georeport developers
# The names a header declares, from `cc -E -dD` of it (tests/test_install.sh):
# only the lines of the file whose path ends in the variable `header`,
# each printed as KIND NAME with KIND macro, tag, enumerator, function or
# typedef (typedef also stands for an object).  Struct members and
# parameter names are not declarations of the header's namespace.
/^# [0-9]+ "/ {
  file = $3; gsub(/"/, "", file)
  mine = substr(file, length(file) - length(header) + 1) == header
  next
}
!mine { next }
/^#define / { sub(/\(.*/, "", $2); print "macro", $2; next }
/^#/ { next }
{
  line = $0
  gsub(/[{}();,=*\[\]]/, " & ", line)
  n = split(line, tok, /[ \t]+/)
  for (i = 1; i <= n; i++) if (tok[i] != "") see(tok[i])
}
function ident(t) { return t ~ /^[A-Za-z_][A-Za-z0-9_]*$/ }
function see(t) {
  if (prev == "struct" || prev == "enum" || prev == "union") {
    if (ident(t)) print "tag", t
    if (prev == "enum") pending_enum = 1
  }
  if (t == "{") {
    depth++
    in_enum[depth] = pending_enum
    pending_enum = 0
  } else if (t == "}") {
    depth--
  } else if (t == "(") {
    if (depth == 0 && parens == 0 && ident(prev) && !typedef_stmt) print "function", prev
    parens++
  } else if (t == ")") {
    # a pointer to function: typedef int (*name)(int);
    if (depth == 0 && parens == 1 && ident(prev) && prev2 == "*" && prev3 == "(") print "typedef", prev
    parens--
  } else if (t == ";") {
    if (depth == 0 && parens == 0 && ident(prev)) print "typedef", prev
    if (depth == 0) typedef_stmt = 0
    pending_enum = 0
  } else if (ident(t)) {
    if (depth > 0 && in_enum[depth] && (prev == "{" || prev == ",")) print "enumerator", t
    if (depth == 0 && t == "typedef") typedef_stmt = 1
  }
  prev3 = prev2
  prev2 = prev
  prev = t
}
