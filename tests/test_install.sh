#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The georeport developers
# The installed tree as a user sees it: make install DESTDIR=TMP, then
# examples/mdm.c built with nothing but `pkg-config --cflags --libs
# georeport` (PKG_CONFIG_SYSROOT_DIR maps the .pc's paths into TMP) gives
# the MDM of --print --json; the library carries its SONAME and exports
# only the API; only the public header is installed, declaring only
# georeport_ names; and `import georeport` from the installed
# $(pythondir) gives the same MDM (skipped without a python3 with numpy).
set -u
need="awk pkg-config cc readelf nm cmp diff"
. "${srcdir:-.}/tests/testlib.sh"

dest=$tmp/dest
if ! ${MAKE:-make} -C "$top_builddir" install DESTDIR="$dest" >"$tmp/install.log" 2>&1; then
  cat "$tmp/install.log"; fail "make install DESTDIR"; finish
fi
pc=$(find "$dest" -name georeport.pc | head -n 1)
[ -n "$pc" ] || { fail "georeport.pc is not installed"; finish; }
libdir=$(dirname "$(dirname "$pc")")
export PKG_CONFIG_SYSROOT_DIR="$dest" PKG_CONFIG_PATH="$(dirname "$pc")" \
  PKG_CONFIG_LIBDIR="$(dirname "$pc")"

headers=$(cd "$dest" && find . -name '*.h' | sort | tr '\n' ' ')
case $headers in
  *"/georeport/georeport.h " ) [ "$(echo $headers | wc -w)" -eq 1 ] &&
    pass "one installed header: $headers" || fail "installed headers: $headers" ;;
  *) fail "installed headers: $headers" ;;
esac
# The installed header declares georeport_ / GEOREPORT_ names only, and
# the shared object exports exactly the functions it declares (the model
# inside binds locally; the linker's own _init, _fini, _edata, _end,
# __bss_start are allowed).
hdr=$(find "$dest" -path '*/georeport/georeport.h' | head -n 1)
echo '#include <georeport/georeport.h>' >"$tmp/names.c"
cc -E -dD -I"$(dirname "$(dirname "$hdr")")" "$tmp/names.c" 2>"$err" |
  awk -v header=georeport/georeport.h -f "$srcdir/tests/public_names.awk" >"$tmp/names"
foreign=$(awk '$2 !~ /^(georeport_|GEOREPORT_)/ { print $1 " " $2 }' "$tmp/names")
if [ -s "$tmp/names" ] && [ -z "$foreign" ]; then
  pass "georeport.h declares $(wc -l <"$tmp/names") names, all georeport_/GEOREPORT_"
else
  fail "georeport.h declares foreign names: ${foreign:-none found: $(cat "$err")}"
fi
awk '$1 == "function" { print $2 }' "$tmp/names" | sort >"$tmp/declared"
nm -D --defined-only "$libdir/libgeoreport.so" | awk '{ print $NF }' |
  grep -v -x -E '_init|_fini|_edata|_end|__bss_start' | sort >"$tmp/exported"
if [ -s "$tmp/exported" ] && cmp -s "$tmp/declared" "$tmp/exported"; then
  pass "libgeoreport.so exports the $(wc -l <"$tmp/exported") functions of georeport.h and nothing else"
else
  fail "libgeoreport.so exports (>) other than georeport.h declares (<): $(diff "$tmp/declared" "$tmp/exported" | grep '^[<>]' | head -n 5 | tr '\n' ' ')"
fi
if readelf -d "$libdir/libgeoreport.so" 2>/dev/null | grep -q 'SONAME.*libgeoreport\.so\.0'; then
  pass "libgeoreport.so: SONAME libgeoreport.so.0"
else
  fail "libgeoreport.so has no SONAME libgeoreport.so.0"
fi
[ -f "$libdir/libgeoreport.a" ] && pass "libgeoreport.a installed" ||
  fail "no static libgeoreport.a"
bin=$(find "$dest" -type f -path '*/bin/georeport' | head -n 1)
inst_libdir=${libdir#"$dest"}
if readelf -d "$bin" 2>/dev/null | grep -E '(RUNPATH|RPATH)' | grep -q "$inst_libdir"; then
  pass "bin/georeport finds $inst_libdir without ldconfig (run path)"
else
  fail "bin/georeport has no run path to $inst_libdir"
fi
if readelf -d "$bin" 2>/dev/null | grep -q 'NEEDED.*libgeoreport\.so\.0' &&
   LD_LIBRARY_PATH="$libdir" "$bin" --version | grep -q '^libgeoreport [0-9]'; then
  pass "bin/georeport runs on the installed libgeoreport.so.0 (--version names it)"
else
  fail "bin/georeport does not use libgeoreport.so.0"
fi

# shellcheck disable=SC2046
# (a library built with sanitizers needs them in the program too)
if cc ${sanitized:-} $(pkg-config --cflags georeport) -o "$tmp/mdm" "$srcdir/examples/mdm.c" \
     $(pkg-config --libs georeport) 2>"$err"; then
  pass "examples/mdm.c builds with pkg-config --cflags --libs georeport"
else
  fail "cc with pkg-config: $(cat "$err")"; finish
fi
"$prog" --preset grace-next --set "L=300 km" --formation T3 --print --json >"$tmp/json"
want=$(sed -n 's/.*"mdm_kg": \([^,]*\),/\1/p' "$tmp/json")
datadir=$(dirname "$(find "$dest" -type d -name presets | head -n 1)")
got=$(LD_LIBRARY_PATH="$libdir" GEOREPORT_DATADIR="$datadir" "$tmp/mdm" -p grace-next "L=300 km" T3 | awk '{ print $2 }')
if [ -n "$want" ] && awk -v a="$got" -v b="$want" 'BEGIN { exit !(a + 0 == b + 0) }'; then
  pass "installed library: T3 MDM $got kg, as --print --json"
else
  fail "installed library: T3 MDM '$got', --print --json '$want'"
fi

init=$(find "$dest" -path '*/georeport/__init__.py' | head -n 1)
if [ -z "$init" ]; then
  echo "note: the Python module is not installed (configure found no Python)"
  finish
fi
python_env_build=0
. "$srcdir/tests/python_env.sh"
python_find || { echo "note: no python3 with numpy: import not checked"; finish; }
[ -f "$(dirname "$init")/_paths.py" ] && pass "_paths.py installed beside the module" ||
  fail "_paths.py is not installed"
got=$(sanitizer_preload "$libdir/libgeoreport.so.0" &&
  GEOREPORT_LIBRARY="$libdir/libgeoreport.so.0" GEOREPORT_DATADIR="$datadir" \
  PYTHONPATH="$(dirname "$(dirname "$init")")" "$py" -c '
import georeport
print(repr(georeport.Mission(preset="grace-next", L="300 km").mdm("T3")), georeport.__file__)')
case $got in
  *"$dest"*) ;;
  *) fail "import georeport took $got, not the installed module" ;;
esac
if awk -v a="${got%% *}" -v b="$want" 'BEGIN { exit !(a + 0 == b + 0) }'; then
  pass "installed Python module: T3 MDM ${got%% *} kg, as --print --json"
else
  fail "installed Python module: '$got', --print --json '$want'"
fi
finish
