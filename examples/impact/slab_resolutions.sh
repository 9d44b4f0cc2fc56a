#!/usr/bin/env bash
# The rigid drop on the RC slab (rigid_drop.prm) at three DE radii: the damage, the
# energy the slab took and the sphere's rebound, for the [fracture] work to be judged
# on (doc/impact.md). Two runs at a time; about 1.5 minutes on two cores.
# usage: examples/impact/slab_resolutions.sh [SPALL] [OUTPUT]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
spall=${1:-$here/../../build/spall}
out=${2:-slab_resolutions}
"$spall" study sweep "$here/rigid_drop.prm" --output "$out" --jobs 2 \
  --vary 'DEM/Packing/Radius=0.008,0.006,0.004' \
  --result 'DEs = summary(dem/DEs)' \
  --result 'broken links = summary(dem/link states/broken)' \
  --result 'damaged links = summary(dem/link states/damaged)' \
  --result 'intact links = summary(dem/link states/intact)' \
  --result 'dissipated [J] = final(dissipated)' \
  --result 'peak force [kN] = absmax(contact: Contact force z) * 1e-3' \
  --result 'impulse [N s] = final(rigid: Rigid body impulse z)' \
  --result 'rebound [m/s] = final(rigid: Rigid body velocity z)'
echo "table: $out/study.csv"
