#!/usr/bin/env bash
# Runs a scene with np = 1 and np = 2 and requires identical history.csv files (the
# result of a scene must not depend on the number of ranks).
# usage: same_history.sh SPALL SCENE WORKDIR
set -euo pipefail
spall=$1 scene=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mpirun -np 1 --oversubscribe "$spall" run "$scene" --output "$work/np1" > "$work/np1.log"
mpirun -np 2 --oversubscribe "$spall" run "$scene" --output "$work/np2" > "$work/np2.log"
if cmp -s "$work/np1/history.csv" "$work/np2/history.csv"; then
  echo "np = 1 and np = 2 give identical histories ($(wc -l < "$work/np1/history.csv") lines)"
else
  echo "histories differ between np = 1 and np = 2" >&2
  diff <(head -5 "$work/np1/history.csv") <(head -5 "$work/np2/history.csv") >&2 || true
  exit 1
fi
