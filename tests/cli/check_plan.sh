#!/usr/bin/env bash
# `spall check` prints what a run prints before its loop ([ux]): the parts, the time step
# and the step count (the same as the run's), the memory and the loop's wall time.
# usage: check_plan.sh SPALL SCENE WORKDIR
set -euo pipefail
spall=$1
scene=$2
work=$3
rm -rf "$work" && mkdir -p "$work"
"$spall" check "$scene" > "$work/check.log"
"$spall" run "$scene" --output "$work/run" --set "Simulation/End time=1e-6" > "$work/run.log"
fail() {
  echo "$1"
  echo "--- check:"
  cat "$work/check.log"
  exit 1
}
for expected in "^dem: [0-9]+ DEs" "^time step: dt = " "^memory: .* resident after set-up" "loop: about .* of wall time" ": ok$"; do
  grep -Eq "$expected" "$work/check.log" || fail "no line matching '$expected'"
done
# The time step the check announces is the one the run takes.
check_dt=$(grep -o "^time step: dt = [^ ]* s" "$work/check.log")
run_dt=$(grep -o "^time step: dt = [^ ]* s" "$work/run.log")
[ "$check_dt" = "$run_dt" ] || fail "check says '$check_dt', the run '$run_dt'"
# The parts' lines are the run's.
diff <(grep "^dem: " "$work/check.log") <(grep "^dem: " "$work/run.log") || fail "the parts are described differently"
echo "ok: $check_dt, as the run"
