#!/usr/bin/env bash
# Full-step throughput of the DEM ([perf]): bench/dem/full_step.prm (dense packing,
# nonlinear law, contacts, random velocities) on cubes of growing side, one rank and
# two, through `spall study sweep` (one run at a time, so that runs do not share the
# cores). Prints, per run, the cohesive links, link updates and DE-steps per
# core-second of the time loop (set-up excluded) and where the time goes; then the
# Meppen-scale projection: 1000 real steps of the 0.55 m cube (about 308,000 DEs) on
# the two cores (two ranks), extrapolated to the 40,000 steps of the thesis's run.
# usage: bench/dem_full_step.sh [SPALL [WORKDIR [SIDES]]]
#   SIDES: comma-separated cube sides in m (default 0.165,0.355,0.55: about 1e4, 1e5
#   and 3e5 DEs; 0.82 gives 1e6 DEs, about 4 minutes of packing and 2 GB per run).
set -euo pipefail
spall=${1:-build/spall} work=${2:-/tmp/spall_full_step} sides=${3:-0.165,0.355,0.55}
scene=$(dirname "$0")/dem/full_step.prm
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
corners=$(python3 -c "import sys; print(';'.join(f'{s},{s},{s}' for s in sys.argv[1].split(',')))" "$sides")
results=(--result "DEs = summary(dem/DEs)" --result "links = summary(dem/cohesive links)"
         --result "steps = summary(steps)" --result "loop = summary(loop wall time)"
         --result "link updates/s = summary(link updates per second)"
         --result "prepare = summary(wall time per phase/prepare)"
         --result "internal = summary(wall time per phase/forces: internal)"
         --result "predict = summary(wall time per phase/predict)"
         --result "velocities = summary(wall time per phase/update velocities)"
         --result "observers = summary(wall time per phase/observers)"
         --result "cohesive = summary(dem/wall time per kernel/cohesive links)"
         --result "contacts = summary(dem/wall time per kernel/contacts)")
for ranks in 1 2; do
  "$spall" study sweep "$scene" --output "$work/np$ranks" --vary "Mesh/Upper corner=$corners" \
    "${results[@]}" --jobs 1 --ranks "$ranks" --mpirun "mpirun --oversubscribe" > "$work.np$ranks.log" 2>&1 ||
    { cat "$work.np$ranks.log"; exit 1; }
done
mpirun -np 2 --oversubscribe "$spall" run "$scene" --output "$work/meppen" --force \
  --set "Simulation/End time=3.31e-4" > "$work.meppen.log" 2>&1 ||
  { cat "$work.meppen.log"; exit 1; }
python3 - "$work" << 'PY'
import json, sys
work = sys.argv[1]
# "internal": the phases "prepare" (ghost refresh, redistributions) and "forces: internal".
print("ranks  DEs       links      steps  loop [s]  link updates/core-s  DE-steps/core-s  internal "
      "(cohesive links, contacts)  predict+velocities  observers")
for ranks in (1, 2):
    study = json.load(open(f"{work}/np{ranks}/study.json"))
    for name, run in study["runs"].items():
        if run["status"] != "completed":
            print(f"{ranks}  {name}: {run['status']}"); continue
        loop = run["loop"]
        print(f"{ranks:<6} {run['DEs']:<9.0f} {run['links']:<10.0f} {run['steps']:<6.0f} {loop:<9.2f} "
              f"{run['link updates/s'] / ranks:<20.3g} {run['DEs'] * run['steps'] / loop / ranks:<16.3g} "
              f"{100 * (run['prepare'] + run['internal']) / loop:5.1f} % ({100 * run['cohesive'] / loop:4.1f} %, "
              f"{100 * run['contacts'] / loop:4.1f} %)   {100 * (run['predict'] + run['velocities']) / loop:5.1f} %"
              f"             {100 * run['observers'] / loop:5.1f} %")
m = json.load(open(f"{work}/meppen/summary.json"))
print(f"Meppen scale: {m['dem']['DEs']:.0f} DEs, {m['dem']['cohesive links']:.0f} links, {m['steps']:.0f} steps in "
      f"{m['loop wall time']:.1f} s of loop on {m['ranks']:.0f} ranks: 40,000 steps would take "
      f"{m['loop wall time'] * 40000 / m['steps'] / 3600:.2f} h")
PY
