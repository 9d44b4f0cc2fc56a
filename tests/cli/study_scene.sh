#!/usr/bin/env bash
# `spall study sweep` works on a shipped scene ([study]): two short end times, both runs
# complete, the longer one makes more steps, and the table and plot are written. The end
# times are 2e-6 and 6e-6 s, or 2.5 and 6.5 time steps where the scene's step (`spall
# check`) is longer than 1e-6 s (a shell's or a rigid body's).
# usage: study_scene.sh SPALL SCENE WORKDIR
set -uo pipefail
spall=$1 scene=$2 work=$3
fail () { echo "$1"; [ $# -gt 1 ] && cat "$2"; exit 1; }
rm -rf "$work" && mkdir -p "$work"
python=python3
[ -x /usr/bin/python3 ] && python=/usr/bin/python3
"$spall" check "$scene" > "$work/check.log" 2>&1 || fail "spall check failed" "$work/check.log"
ends=$("$python" - "$work/check.log" << 'PY'
import re, sys
found = re.search(r"time step: dt = ([0-9.e+-]+) s", open(sys.argv[1]).read())
dt = float(found.group(1)) if found else 0.
print("2e-6,6e-6" if dt <= 1e-6 else f"{2.5 * dt:.6g},{6.5 * dt:.6g}")
PY
)
"$spall" study sweep "$scene" --output "$work/s" --vary "Simulation/End time=$ends" \
  --result "steps = summary(steps)" --result "energy = final(kinetic translational)" > "$work/log" 2>&1 ||
  fail "the sweep failed" "$work/log"
"$python" - "$work/s/study.csv" << 'PY' || exit 1
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
if [r["status"] for r in rows] != ["completed"] * 2:
    sys.exit(f"statuses {[r['status'] for r in rows]}")
steps = [float(r["steps"]) for r in rows]
if not steps[1] > steps[0] >= 1:
    sys.exit(f"steps {steps}: the longer run must make more")
print(f"steps {steps}")
PY
[ -s "$work/s/result_2.svg" ] || fail "no plot" "$work/log"
