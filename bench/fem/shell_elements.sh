#!/usr/bin/env bash
# Shell element updates per core-second ([shell]): the plate of shell_plate.prm (99,856
# cells) with 2, 3 and 5 points through the thickness, elastic, and with 5 points of J2
# steel that yields under the pulse (sigma_0 = 50 MPa), one rank. Prints the cells, the
# steps, the wall time of the internal forces (the element loop) and of the loop, and
# the element updates per second of each.
# usage: bench/fem/shell_elements.sh [SPALL [WORKDIR]]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
spall=${1:-$here/../../build/spall}
work=${2:-/tmp/spall_shell_elements}
mkdir -p "$work"
for variant in 2 3 5 5p; do
  points=${variant%p}
  scene="$work/plate_$variant.prm"
  sed "s/set Points through thickness = 3/set Points through thickness = $points/" "$here/shell_plate.prm" > "$scene"
  [ "$variant" = 5p ] && sed -i "s/set Thickness                = 0.02/set Thickness                = 0.02\n    set Yield stress             = 50e6/" "$scene"
  "$spall" run "$scene" --output "$work/plate_$variant" --force > "$work/plate_$variant.log" 2>&1
  cells=$(grep -oE '^shell: [0-9]+' "$work/plate_$variant.log" | grep -oE '[0-9]+')
  steps=$(grep -oE 'completed, [0-9]+ steps' "$work/plate_$variant.log" | grep -oE '[0-9]+')
  loop=$(grep -oE 'steps in [0-9.e+-]+ s' "$work/plate_$variant.log" | grep -oE '[0-9.e+-]+ s' | grep -oE '[0-9.e+-]+')
  forces=$(grep -E 'forces: internal' "$work/plate_$variant.log" | grep -oE '[0-9.e+-]+ s' | grep -oE '[0-9.e+-]+')
  plastic=$(grep -oE '"plasticity": [0-9.e+-]+' "$work/plate_$variant/summary.json" | grep -oE '[0-9.e+-]+$' || echo 0)
  awk -v p="$variant" -v c="$cells" -v n="$steps" -v l="$loop" -v f="$forces" -v w="$plastic" 'BEGIN {
    printf "%s points: %d cells, %d steps; element loop %.3f s (%.3g cell updates/s), whole loop %.3f s (%.3g/s); plastic work %s J\n",
           p, c, n, f, c * n / f, l, c * n / l, w }'
done
