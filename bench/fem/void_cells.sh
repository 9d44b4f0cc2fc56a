#!/usr/bin/env bash
# What void cells cost (Solid/Region): the FE solid on half of a 24^3 host mesh against
# the same solid on its own 24 x 24 x 12 mesh, 274 steps each, one rank. Prints the
# wall time of the internal forces, of the velocity update and of the loop.
# usage: bench/fem/void_cells.sh [SPALL [WORKDIR]]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
spall=${1:-$here/../../build/spall}
work=${2:-/tmp/spall_void_cells}
mkdir -p "$work"
for scene in void_half void_whole; do
  "$spall" run "$here/$scene.prm" --output "$work/$scene" --force > "$work/$scene.log" 2>&1
  echo "$scene: $(grep -E '^solid:' "$work/$scene.log" | grep -oE '[0-9]+ cells|[0-9]+ dofs' | tr '\n' ' ')"
  grep -E 'done:|forces: internal|update velocities' "$work/$scene.log" | sed 's/^/  /'
done
