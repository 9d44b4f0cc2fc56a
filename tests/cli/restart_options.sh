#!/usr/bin/env bash
# What `spall run --restart` refuses, and how a run goes further ([robust]):
# - a checkpoint by simulated time is written at the first step at or past its time;
# - a finished run is taken further with --end-time: its last history row is then the
#   same bytes as that of a run made to the later time in one go;
# - a restart with another number of ranks, of a changed scene, or of a directory
#   without a checkpoint, or with --set, stops with exit status 2 and says why;
# - a run made with --set resumes with its settings.
# usage: restart_options.sh SPALL SCENE WORKDIR   (SCENE: a short FE or DE scene with
# 'End time' and a 'History interval' dividing it)
set -uo pipefail
spall=$1 scene=$2 work=$3
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fail () { echo "$1"; [ $# -gt 1 ] && cat "$2"; exit 1; }
rm -rf "$work" && mkdir -p "$work"
end=$(sed -n 's/^ *set End time *= *//p' "$scene" | head -1)
half=$(python3 -c "print($end / 2)")

# The first half, with a checkpoint every 0.3 of the whole (one, at 0.3) and none at the end.
sed "s/^\( *set End time *=\).*/\1 $half/" "$scene" > "$work/half.prm"
printf 'subsection Checkpoint\n  set Time interval = %s\n  set At end = false\nend\n' \
  "$(python3 -c "print($end * 0.3)")" >> "$work/half.prm"
"$spall" run "$work/half.prm" --output "$work/half" > "$work/half.log" 2>&1 || fail "half run failed" "$work/half.log"
python3 - "$work/half/checkpoint/checkpoint.json" "$end" << 'PY' || exit 1
import json, sys
c = json.load(open(sys.argv[1])); due = float(sys.argv[2]) * 0.3
# The time-interval checkpoint falls at the first step at or past its time.
if not due * 0.99 <= c["time"] < due * 1.05:
    sys.exit(f"checkpoint at t = {c['time']}, expected the first step at or past {due}")
print(f"time-interval checkpoint at step {c['step']}, t = {c['time']:.6g} s")
PY

# The same half with a checkpoint at its end, taken to the full end time.
sed "s/^\( *set End time *=\).*/\1 $half/" "$scene" > "$work/first.prm"
"$spall" run "$work/first.prm" --output "$work/longer" > "$work/first.log" 2>&1 || fail "first half failed" "$work/first.log"
"$spall" run --restart "$work/longer" --end-time "$end" > "$work/longer.log" 2>&1 || fail "--end-time failed" "$work/longer.log"
"$spall" run "$scene" --output "$work/whole" > "$work/whole.log" 2>&1 || fail "whole run failed" "$work/whole.log"
[ "$(tail -1 "$work/longer/history.csv")" = "$(tail -1 "$work/whole/history.csv")" ] ||
  fail "the last history row after --end-time differs from the one-go run's"
echo "--end-time: the last history row is the one-go run's"

# A run made with --set resumes with its settings: the same last row again.
"$spall" run "$scene" --output "$work/set" --set "Simulation/End time=$half" > "$work/set.log" 2>&1 ||
  fail "--set run failed" "$work/set.log"
"$spall" run --restart "$work/set" --end-time "$end" > "$work/set2.log" 2>&1 || fail "restart of a --set run failed" "$work/set2.log"
[ "$(tail -1 "$work/set/history.csv")" = "$(tail -1 "$work/whole/history.csv")" ] ||
  fail "the last history row of the restarted --set run differs from the one-go run's"
echo "a --set run resumes with its settings"

# Refusals.
expect_refusal () { # LOG WORDS...
  local log=$1; shift
  [ "$status" -eq 2 ] || fail "exit status $status, expected 2" "$log"
  for words in "$@"; do grep -q -- "$words" "$log" || fail "no '$words' in the message" "$log"; done
}
mpirun -np 2 --oversubscribe "$spall" run --restart "$work/longer" > "$work/np2.log" 2>&1
status=$?; expect_refusal "$work/np2.log" "written by 1 ranks" "mpirun -np 1"
echo "# changed" >> "$work/first.prm"
"$spall" run --restart "$work/longer" > "$work/changed.log" 2>&1
status=$?; expect_refusal "$work/changed.log" "has changed since the checkpoint"
mkdir -p "$work/empty"
"$spall" run --restart "$work/empty" > "$work/none.log" 2>&1
status=$?; expect_refusal "$work/none.log" "holds no checkpoint"
"$spall" run "$scene" --restart "$work/longer" > "$work/both.log" 2>&1
status=$?; expect_refusal "$work/both.log" "give no scene file"
"$spall" run --restart "$work/set" --set "Simulation/End time=1" > "$work/reset.log" 2>&1
status=$?; expect_refusal "$work/reset.log" "--set does not apply"
echo "refused: another number of ranks, a changed scene, no checkpoint, a scene file or --set beside --restart"
