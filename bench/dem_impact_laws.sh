#!/usr/bin/env bash
# The impact laws' cost in a full DEM step ([perf]): bench/dem/full_step.prm (dense
# packing, nonlinear law, contacts, random velocities of 1 m/s) run four times on one
# cube, with the nonlinear law alone, with the strain-rate effect (MODEL §2.5), with
# rolling resistance (§2.4), and with both (each at its defaults). Prints, per run, the
# link updates per core-second of the time loop, its ratio to the law alone (same
# machine, same binary, one run after the other) and the cohesive links' share of the
# loop.
# usage: bench/dem_impact_laws.sh [SPALL [WORKDIR [SIDE [RANKS]]]]
#   SIDE: the cube's side in m (default 0.3: about 50,000 DEs; 0.55: about 308,000)
set -euo pipefail
spall=${1:-build/spall} work=${2:-/tmp/spall_impact_laws} side=${3:-0.3} ranks=${4:-1}
scene=$(realpath "$(dirname "$0")/dem/full_step.prm")
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mkdir -p "$work"
laws=(alone rate_effect rolling both)
for law in "${laws[@]}"; do
  {
    echo "include $scene"
    echo "subsection DEM"
    [[ $law == rate_effect || $law == both ]] && printf '  subsection Strain rate effect\n  end\n'
    [[ $law == rolling || $law == both ]] && printf '  subsection Rolling resistance\n  end\n'
    echo "end"
  } > "$work/$law.prm"
  mpirun -np "$ranks" --oversubscribe "$spall" run "$work/$law.prm" --output "$work/$law" --force \
    --set "Mesh/Upper corner=$side,$side,$side" > "$work/$law.log" 2>&1 || { cat "$work/$law.log"; exit 1; }
done
# Debian's interpreter: the script imports nothing beyond the standard library.
/usr/bin/python3 - "$work" "$ranks" "${laws[@]}" << 'PY'
import json, sys
work, ranks, laws = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
runs = {law: json.load(open(f"{work}/{law}/summary.json")) for law in laws}
alone = runs["alone"]["link updates per second"]
print(f"{runs['alone']['dem']['DEs']:.0f} DEs, {runs['alone']['dem']['cohesive links']:.0f} links, "
      f"{runs['alone']['steps']:.0f} steps, {ranks} rank(s)")
print("law                          link updates/core-s  ratio to the law alone  cohesive links' share of the loop")
names = {"alone": "nonlinear law", "rate_effect": "+ strain-rate effect", "rolling": "+ rolling resistance",
         "both": "+ both"}
for law, run in runs.items():
    rate = run["link updates per second"]
    share = run["dem"]["wall time per kernel"]["cohesive links"] / run["loop wall time"]
    print(f"{names[law]:<28} {rate / ranks:<20.3g} {rate / alone:<23.2f} {100 * share:.1f} %")
PY
