#!/usr/bin/env bash
# `spall study sweep` ([study]) on a short scene:
# - three time step factors give study.csv with a completed row each, a plot per
#   result, and errors against the finest run (zero for the finest itself);
# - a second call reuses the three runs instead of running them again;
# - a misspelt --vary entry stops the study before any run, naming the setting;
# - --ranks 2 runs each point under mpirun on two ranks.
# usage: study_sweep.sh SPALL SCENE WORKDIR
set -uo pipefail
spall=$1 scene=$2 work=$3
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fail () { echo "$1"; [ $# -gt 1 ] && cat "$2"; exit 1; }
rm -rf "$work" && mkdir -p "$work"
sweep=(study sweep "$scene" --vary "Simulation/Time step factor=0.4,0.2,0.1"
       --result "peak = max(energy balance error)" --result "steps = summary(steps)")

"$spall" "${sweep[@]}" --output "$work/s" > "$work/first.log" 2>&1 || fail "the sweep failed" "$work/first.log"
python3 - "$work/s/study.csv" << 'PY' || exit 1
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
if len(rows) != 3 or any(r["status"] != "completed" for r in rows):
    sys.exit(f"expected 3 completed runs, got {[r['status'] for r in rows]}")
steps = [float(r["steps"]) for r in rows]
# Halving the factor doubles the steps (to one step, the end time being reached at or past it).
if not all(abs(steps[k + 1] - 2 * steps[k]) <= 2 for k in range(2)):
    sys.exit(f"steps {steps} do not double as the factor halves")
if float(rows[2]["steps error"]) != 0 or abs(float(rows[0]["steps error"]) + 0.75) > 0.01:
    sys.exit(f"errors against the finest run: {[r['steps error'] for r in rows]}")
if not all(float(r["wall time [s]"]) > 0 and float(r["peak memory [B]"]) > 1e6 for r in rows):
    sys.exit("wall time or peak memory missing")
print(f"3 runs, steps {steps}")
PY
for f in result_1.svg result_2.svg study.json run_003/summary.json; do
  [ -s "$work/s/$f" ] || fail "no $f" "$work/first.log"
done

"$spall" "${sweep[@]}" --output "$work/s" > "$work/again.log" 2>&1 || fail "the second sweep failed" "$work/again.log"
[ "$(grep -c '(reused)' "$work/again.log")" -eq 3 ] || fail "the second sweep did not reuse the 3 runs" "$work/again.log"
echo "second call: 3 runs reused"

"$spall" study sweep "$scene" --output "$work/bad" --vary "Simulation/Time step facter=0.1,0.2" \
  --result "x = max(time)" > "$work/bad.log" 2>&1
status=$?
[ "$status" -eq 2 ] || fail "misspelt --vary: exit status $status, expected 2" "$work/bad.log"
grep -q -- "--set 'Simulation/Time step facter=0.1'" "$work/bad.log" || fail "the message names no setting" "$work/bad.log"
[ ! -e "$work/bad/run_001" ] || fail "a run started despite the misspelt entry"
echo "misspelt entry: refused before any run"

"$spall" study sweep "$scene" --output "$work/np2" --vary "Simulation/Time step factor=0.2,0.1" \
  --result "ranks = summary(ranks)" --ranks 2 --mpirun "mpirun --oversubscribe" > "$work/np2.log" 2>&1 ||
  fail "the sweep on 2 ranks failed" "$work/np2.log"
[ "$(grep -c '^run_00[12] .*completed *[0-9.]* *[0-9.]* [kMG]B *2 ' "$work/np2.log")" -eq 2 ] ||
  fail "the runs did not run on 2 ranks" "$work/np2.log"
echo "--ranks 2: both runs on 2 ranks"
