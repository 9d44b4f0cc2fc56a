#!/usr/bin/env bash
# Packs a scene with `spall pack` on 1 rank and on each rank count of RANKS, and
# requires the same packing file, byte for byte: the same DEs, in the same order, with
# the same report, for any number of ranks.
# usage: same_packing.sh SPALL SCENE WORKDIR RANKS (e.g. 2,3,4)
set -euo pipefail
spall=$1 scene=$2 work=$3 ranks=$4
rm -rf "$work" && mkdir -p "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mpirun -np 1 --oversubscribe "$spall" pack "$scene" --output "$work/np1.pack" > "$work/np1.log"
status=0
for n in ${ranks//,/ }; do
  mpirun -np "$n" --oversubscribe "$spall" pack "$scene" --output "$work/np$n.pack" > "$work/np$n.log"
  if cmp -s "$work/np1.pack" "$work/np$n.pack"; then
    echo "np = $n: the same packing as np = 1 ($(grep -vc '^#' "$work/np1.pack") DEs)"
  else
    echo "np = $n: the packing differs from np = 1:"
    cmp "$work/np1.pack" "$work/np$n.pack" | head -3
    status=1
  fi
done
exit $status
