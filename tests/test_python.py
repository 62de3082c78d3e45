# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The georeport developers
"""Checks of the Python module against the georeport program (run by
tests/test_python.sh, which sets GEOREPORT_PROG, GEOREPORT_LIBRARY and
PYTHONPATH).  Exact equality where both print every digit (JSON);
relative 1e-10 against --spectrum --csv, which prints 11 significant
digits (half an ulp of the 11th: 5e-11)."""

import csv
import ctypes
import io
import json
import math
import os
import subprocess
import sys

import numpy as np

import georeport

PROG = os.environ["GEOREPORT_PROG"]
failures = 0
passes = 0


def check(ok, what):
    global failures, passes
    if ok:
        passes += 1
        print("ok:", what)
    else:
        failures += 1
        print("FAIL:", what)


def run(*args):
    p = subprocess.run([PROG, *args], capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


def cli_json(*args):
    st, out, err = run(*args, "--print", "--json")
    assert st == 0, err
    return json.loads(out)


def diff(a, b, where=""):
    """Paths where two JSON-shaped values differ (numbers exactly)."""
    if isinstance(a, dict) and isinstance(b, dict):
        out = []
        for k in sorted(set(a) | set(b)):
            if k not in a or k not in b:
                out.append("%s/%s: only in one" % (where, k))
            else:
                out += diff(a[k], b[k], "%s/%s" % (where, k))
        return out
    if a != b or type(a) is bool and type(b) is not bool:
        return ["%s: %r != %r" % (where, a, b)]
    return []


def same_json(what, got, want):
    d = diff(got, want)
    check(not d, what + ("" if not d else ": " + "; ".join(d[:5])))


# --- evaluate equals --print --json, every number ----------------------
m = georeport.Mission(preset="grace-fo", a0=1e-12)
m.set("L", "300 km")
same_json("grace-fo, a0 = 1e-12, L = 300 km: evaluate('T3')",
          m.evaluate("T3"),
          cli_json("--preset", "grace-fo", "--set", "a0=1e-12", "--set",
                   "L=300 km", "--formation", "T3"))
same_json("defaults: evaluate() (every built-in)",
          georeport.Mission().evaluate(), cli_json())
same_json("quantum-limited: evaluate()",
          georeport.Mission(preset="quantum-limited").evaluate(),
          cli_json("--preset", "quantum-limited"))
text = 'version = 1;\nmission = { h = 350e3; lpn_model = "requirement"; };\n' \
       'formations = ( "O2", "S2" );\n'
path = os.path.join(os.environ.get("TMPDIR", "/tmp"),
                    "georeport-test-python-%d.cfg" % os.getpid())
with open(path, "w") as fp:
    fp.write(text)
try:
    same_json("mission file: its formations list",
              georeport.Mission(file=path).evaluate(), cli_json("-c", path))
finally:
    os.remove(path)
same_json("mission text equals the same file",
          georeport.Mission(text=text).evaluate(),
          georeport.Mission(text=text).evaluate("O2", "S2"))
check(m.mdm("T3") == m.evaluate("T3")["formations"]["T3"]["mdm_kg"],
      "mdm() equals evaluate()'s mdm_kg")

# --- spectra ----------------------------------------------------------
st, out, err = run("--preset", "grace-fo", "--set", "a0=1e-12", "--set",
                   "L=300 km", "--spectrum", "T3", "--csv")
rows = list(csv.reader(io.StringIO(out)))[1:]
want = np.array([[float(x) if x else math.nan for x in r] for r in rows])
s = m.spectrum("T3")
got = np.column_stack([s[k] for k in ("f", "signal", "an", "lpn", "qn", "ng",
                                      "total")])
check(got.shape == want.shape, "spectrum: --spectrum's grid (%s)" %
      (got.shape,))
close = np.isclose(got, want, rtol=1e-10, atol=0)
nz = want != 0
check(close.all() and (got[~nz] == 0).all(),
      "spectrum equals --spectrum --csv to 1e-10 (worst %.2g)" %
      np.max(np.abs(got[nz] / want[nz] - 1)))
one = m.spectrum("T3", [s["f"][57]])
check(one["total"][0] == s["total"][57], "spectrum at caller frequencies")

# --- sweeps: the points --print gives at each value -------------------
Ls = np.array([100e3, 250e3, 1000e3])
sw = m.sweep("T3", "mdm", "L", Ls)
want = [cli_json("--preset", "grace-fo", "--set", "a0=1e-12", "--set",
                 "L=%r" % L, "--formation", "T3")["formations"]["T3"]
        ["mdm_kg"] for L in Ls]
check(np.allclose(sw, want, rtol=1e-8, atol=0),
      "sweep mdm over L equals --print's MDM to ANALYSIS_TOL 1e-8: %s vs %s"
      % (sw, want))
g = m.sweep("T3", "tdi_gain", "a0", [1e-12])[0]
check(g == m.evaluate("T3")["tdi_gain"] or
      abs(g / m.evaluate("T3")["tdi_gain"] - 1) < 1e-8,
      "sweep tdi_gain equals evaluate's tdi_gain")

# --- field spectra ----------------------------------------------------
st, out, err = run("--field", "--degree", "6", "--days", "1", "--step", "120",
                   "--formation", "T3", "--json")
fj = json.loads(out)
f = georeport.Mission().field("T3", degree=6, days=1, step=120)
want = fj["formations"]["T3"]
check(list(f["degree"]) == fj["degree"], "field: degrees 2..6")
same_json("field: every curve and figure equals --field --json",
          {k: (list(f[k]) if isinstance(f[k], np.ndarray) else f[k])
           for k in want}, want)

# --- field defaults: georeport_field_defaults reads --field's settings
# table, so they are the defaults --field --json reports (white_asd 0 is
# the formation's own noise, which the JSON writes as null)
st, out, err = run("--field", "--method", "quick", "--formation", "T3", "--json")
fj = json.loads(out)
d = georeport._FieldSettings()
georeport._lib.georeport_field_defaults(ctypes.byref(d))
cli = fj["field"]
same_json("georeport_field_defaults equal --field --json's defaults",
          {"degree": d.degree, "arc_s": d.arc_s, "step_s": d.step_s,
           "days": d.days, "noise": "formation" if d.white_asd == 0 else
           "white", "white_asd": d.white_asd or None,
           "ewh_threshold_m": d.ewh_threshold_m},
          {"degree": fj["degree"][-1], "arc_s": cli["arc_s"],
           "step_s": cli["step_s"], "days": cli["days"], "noise": cli["noise"],
           "white_asd": cli["white_asd"],
           "ewh_threshold_m": cli["ewh_threshold_m"]})

# and its checks are --field's: the program's words for an arc above
# --arc's limit
try:
    georeport.Mission().field("T3", arc=400 * 86400.0, days=400)
    check(False, "field: an arc of 400 days raises")
except georeport.GeoreportError as e:
    st, out, err = run("--field", "--arc", "34560000", "--days", "400")
    cli = err.strip().replace("georeport: ", "", 1)
    check(st == 2 and cli and cli in str(e),
          "field: an arc of 400 days raises with --field's words: %s" % e)

# --- bad names and values raise with the library's (the program's) words
def raises(what, fn, status, cli_args):
    try:
        fn()
    except georeport.GeoreportError as e:
        st, out, err = run(*cli_args)
        check(e.status == status and str(e) and str(e) in err,
              "%s raises (status %d) with the program's message: %s"
              % (what, e.status, e))
        return
    check(False, what + " raises")


raises("unknown parameter", lambda: m.set("Lx", "3 km"),
       georeport.ENOTFOUND, ["--set", "Lx=3 km", "--print"])
raises("unit that does not fit", lambda: m.set("L", "3 kg"),
       georeport.EINVAL, ["--set", "L=3 kg", "--print"])
raises("value out of range", lambda: m.set("a0", -1),
       georeport.EINVAL, ["--set", "a0=-1", "--print"])
raises("unknown choice", lambda: m.set("lpn_model", "loud"),
       georeport.EINVAL, ["--set", "lpn_model=loud", "--print"])
raises("unknown preset", lambda: georeport.Mission(preset="nope"),
       georeport.ENOTFOUND, ["--preset", "nope", "--print"])
raises("unknown formation", lambda: m.evaluate("X9"),
       georeport.ENOTFOUND, ["--formation", "X9", "--print"])
band = m.copy()
band.set("fmax", "1 mHz")
try:
    band.set("fmin", "10 mHz")
    check(False, "a broken band (fmin above fmax) is refused")
except georeport.GeoreportError as e:
    check("fmin" in str(e), "a broken band is refused: %s" % e)
check(band.get("fmin") == 1e-12, "a refused value changes nothing")
check(m.get("fmax") == 0, "a copy is independent")
for what, fn in (("sweep: unknown quantity",
                  lambda: m.sweep("T3", "mass", "L", [1.0])),
                 ("sweep: value out of range",
                  lambda: m.sweep("T3", "mdm", "L", [-5.0])),
                 ("spectrum: frequency 0",
                  lambda: m.spectrum("T3", [0.0])),
                 ("field: degree 1", lambda: m.field("T3", degree=1))):
    try:
        fn()
        check(False, what + " raises")
    except georeport.GeoreportError as e:
        check(bool(str(e)), "%s raises: %s" % (what, e))

# --- lists --------------------------------------------------------------
st, out, err = run("--list-presets")
check([n for n, h in georeport.presets()] ==
      [line.split()[0] for line in out.splitlines() if line.strip()],
      "presets() lists --list-presets")
st, out, err = run("--list-formations")
check(all(f["id"] in out for f in georeport.formations()),
      "formations() are those of --list-formations")
names = {p["name"] for p in georeport.params()}
check(names >= set(m.parameters()["parameters"]), "params() covers the mission")

print("%d passed, %d failed" % (passes, failures))
sys.exit(1 if failures else 0)
