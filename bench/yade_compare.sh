#!/usr/bin/env bash
# spall against Yade ([perf]), side by side on the same packing: the link updates per
# second of each code over the same number of steps, on one core.
# - installs Yade 2023.02a from Debian (apt-get, through sudo when not root) if missing;
# - packs a cube with `spall pack` (bench/dem/full_step.prm, side SIDE);
# - runs spall on it (nonlinear law of Table 4, contacts, random velocities of 1 m/s);
# - writes a Yade script with the same spheres, bonds (pairs within lambda (R_I + R_J)),
#   elastic constants, strength, velocities and time step (CPM concrete model), runs it
#   with one thread for as many steps as spall made, and prints both rates and their ratio.
# usage: bench/yade_compare.sh [SPALL [WORKDIR [SIDE]]]   (default side 0.165 m: ~1e4 DEs; 200 steps)
set -euo pipefail
spall=${1:-build/spall} work=${2:-/tmp/spall_yade} side=${3:-0.165}
here=$(cd "$(dirname "$0")" && pwd)
if ! command -v yade > /dev/null; then
  SUDO=; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get update && $SUDO apt-get install -y --no-install-recommends yade
fi
mkdir -p "$work"
corner="$side, $side, $side"
"$spall" pack "$here/dem/full_step.prm" --output "$work/cube.pack" --set "Mesh/Upper corner=$corner" > "$work/pack.log"
lambda=$(sed -n 's/^# lambda //p' "$work/cube.pack")
# spall on the packing file, the rest of the scene as in full_step.prm.
sed -e "s|set Type   = dense|set Type   = file\n    set File   = $work/cube.pack|" \
    -e "s|set Upper corner = .*|set Upper corner = $corner|" "$here/dem/full_step.prm" > "$work/spall.prm"
"$spall" run "$work/spall.prm" --output "$work/spall" --force > "$work/spall.log" 2>&1
# Yade runs as many steps as spall made, with spall's step.
read -r dt steps < <(python3 -c "import json; s = json.load(open('$work/spall/summary.json')); print(s['dt'], int(s['steps']))")
python3 "$here/yade/make_yade_script.py" "$work/cube.pack" "$lambda" "$dt" "$steps" "$work/yade_run.py"
yade -j1 -n -x "$work/yade_run.py" > "$work/yade.log" 2>&1
python3 - "$work" << 'PY'
import json, sys
work = sys.argv[1]
s = json.load(open(f"{work}/spall/summary.json"))
y = json.loads(next(l for l in open(f"{work}/yade.log") if l.startswith("YADE_RESULT")).split(" ", 1)[1])
# The same measure for both: bonds made at the start times steps, over the time of the steps.
# spall's "cohesive links" are those still bonding at the end; the bonds made are all states.
bonds = sum(s["dem"]["link states"].values())
spall_rate = bonds * s["steps"] / s["loop wall time"] / s["ranks"]
yade_rate = y["bonds"] * y["steps"] / y["seconds"] / y["threads"]
print(f"spheres: spall {s['dem']['DEs']:.0f}, Yade {y['spheres']}; bonds: spall {bonds:.0f}, "
      f"Yade {y['bonds']}; steps: spall {s['steps']:.0f}, Yade {y['steps']}")
print(f"spall: {s['loop wall time']:.2f} s, {spall_rate:.3g} bond updates per core-second (nonlinear law, contacts)")
print(f"Yade:  {y['seconds']:.2f} s, {yade_rate:.3g} bond updates per core-second (CPM, {y['threads']} thread)")
print(f"ratio spall / Yade: {spall_rate / yade_rate:.2f}")
PY
