#!/usr/bin/env bash
# Runs a scene with np = 1 and np = 2 and requires the same result: histories equal to
# 1e-10 relative, the same counts of DEs, links and fragments (compare_runs.py).
# usage: same_history.sh SPALL SCENE WORKDIR [options of compare_runs.py]
set -euo pipefail
spall=$1 scene=$2 work=$3
shift 3
rm -rf "$work" && mkdir -p "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mpirun -np 1 --oversubscribe "$spall" run "$scene" --output "$work/np1" > "$work/np1.log"
mpirun -np 2 --oversubscribe "$spall" run "$scene" --output "$work/np2" > "$work/np2.log"
python3 "$(dirname "$0")/compare_runs.py" "$work/np1" "$work/np2" "$@"
