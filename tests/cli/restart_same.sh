#!/usr/bin/env bash
# Checkpoint and restart reproduce the uninterrupted run bit for bit ([robust]): the
# scene runs to its end once; a second run gets SIGTERM a third of the way, must write
# a checkpoint and stop with exit status 4; `spall run --restart` takes it to the end.
# history.csv and every VTU piece must then be byte-identical to the uninterrupted run's.
# usage: restart_same.sh SPALL SCENE WORKDIR NP
set -uo pipefail
spall=$1 scene=$2 work=$3 np=$4
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
run () { mpirun -np "$np" --oversubscribe "$spall" run "$@"; }
rm -rf "$work" && mkdir -p "$work"
run "$scene" --output "$work/full" > "$work/full.log" 2>&1 || { echo "uninterrupted run failed"; cat "$work/full.log"; exit 1; }
rows=$(wc -l < "$work/full/history.csv")

run "$scene" --output "$work/cut" > "$work/cut.log" 2>&1 &
launcher=$!
# Signal the ranks themselves, as a batch system does at its time limit.
while kill -0 "$launcher" 2> /dev/null; do
  if [ -f "$work/cut/history.csv" ] && [ "$(wc -l < "$work/cut/history.csv")" -ge $((rows / 3)) ]; then
    pkill -TERM -f -- "^$spall run $scene --output $work/cut" || true
    break
  fi
  sleep 0.02
done
wait "$launcher"
status=$?
[ "$status" -eq 4 ] || { echo "interrupted run: exit status $status, expected 4"; cat "$work/cut.log"; exit 1; }
grep -q "spall run --restart $work/cut" "$work/cut.log" || { echo "no word of --restart"; cat "$work/cut.log"; exit 1; }
cut_rows=$(wc -l < "$work/cut/history.csv")

run --restart "$work/cut" > "$work/restart.log" 2>&1 || { echo "restart failed"; cat "$work/restart.log"; exit 1; }
cmp "$work/full/history.csv" "$work/cut/history.csv" || { echo "history differs"; exit 1; }
n=0
for piece in "$work"/full/*.vtu; do
  cmp "$piece" "$work/cut/$(basename "$piece")" || { echo "$(basename "$piece") differs"; exit 1; }
  n=$((n + 1))
done
[ "$n" -gt 0 ] || { echo "no VTU piece to compare"; exit 1; }
echo "stopped after $((cut_rows - 1)) of $((rows - 1)) history rows; after the restart history.csv and $n VTU pieces are identical"
