#!/usr/bin/env bash
# Packs a scene with `spall pack` on 1 rank and on each rank count of RANKS, and
# requires the same packing file, byte for byte: the same DEs, in the same order, with
# the same report, for any number of ranks. Then runs the scene from that file
# (Type = file, each rank reading its piece of it) with the surface correction, whose
# factors the ranks compute from their DEs and two link lengths of copies: the same
# run at every rank count (compare_runs.py); and a bad line of the file is named by its
# line number whichever rank reads it. Last, the run from a file of a `dense` packing
# must be the run of that packing made whole on every rank (Type = dense): the same
# DEs kept, report and surface factors by either road. A lone DE is put in the middle
# of the file: it has no partner, is dropped, and the ids after it close up.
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

from_file=(--set "DEM/Packing/Type=file" --set "DEM/Packing/File=$work/np1.pack"
  --set "DEM/Surface stiffness correction=0.7" --set "Concrete/Micro-macro alpha=3.6980129002844819"
  --set "Concrete/Micro-macro beta=3.1996596956204884" --set "Concrete/Micro-macro gamma=4.9066392976653024")
python=python3
[ -x /usr/bin/python3 ] && python=/usr/bin/python3
for n in 1 ${ranks//,/ }; do
  mpirun -np "$n" --oversubscribe "$spall" run "$scene" "${from_file[@]}" --output "$work/file_np$n" \
    > "$work/file_np$n.log"
  if [ "$n" != 1 ]; then
    echo "from the file, np = $n against np = 1:"
    "$python" "$(dirname "$0")/compare_runs.py" "$work/file_np1" "$work/file_np$n" || status=1
  fi
done

# The whole road and the road in pieces, for the same DEs.
correction=("${from_file[@]:4}")
mpirun -np 1 --oversubscribe "$spall" pack "$scene" --output "$work/dense.pack" --set "DEM/Packing/Type=dense" \
  > "$work/dense.log"
mpirun -np 1 --oversubscribe "$spall" run "$scene" --set "DEM/Packing/Type=dense" "${correction[@]}" \
  --output "$work/whole" > "$work/whole.log"
sed '3000a 0.16 0.065 0.5 0.004' "$work/dense.pack" > "$work/dense_and_lone.pack"
mpirun -np 3 --oversubscribe "$spall" run "$scene" --set "DEM/Packing/Type=file" \
  --set "DEM/Packing/File=$work/dense_and_lone.pack" "${correction[@]}" --output "$work/pieces" > "$work/pieces.log"
echo "a dense packing from its file on 3 ranks against the same made whole on 1:"
"$python" "$(dirname "$0")/compare_runs.py" "$work/whole" "$work/pieces" || status=1
grep -q '"DEs dropped without link": 1,' "$work/pieces/summary.json" || { echo "the lone DE was not dropped"; status=1; }

lines=$(wc -l < "$work/np1.pack")
bad=$((lines - 1))
sed "${bad}s/.*/0.1 0.2 zero 0.004/" "$work/np1.pack" > "$work/bad.pack"
set +e
mpirun -np 3 --oversubscribe "$spall" run "$scene" --set "DEM/Packing/Type=file" \
  --set "DEM/Packing/File=$work/bad.pack" --output "$work/bad" > "$work/bad.log" 2>&1
bad_status=$?
set -e
if [ $bad_status -ne 0 ] && grep -q "bad.pack', line $bad: expected 'x y z r'" "$work/bad.log"; then
  echo "a bad line $bad of $lines, read by the last of 3 ranks: named, status $bad_status"
else
  echo "a bad line $bad: status $bad_status, message:"
  cat "$work/bad.log"
  status=1
fi
exit $status
