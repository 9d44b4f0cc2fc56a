#!/usr/bin/env bash
# Strong scaling of the DEM step from np = 1 to np = 2 on this machine ([mpi] bench):
# runs the same scene with both, then prints the loop time of each (initialisation
# excluded), the speed-up, the parallel efficiency t1 / (2 t2), and the cost of the
# ghost exchange per step. As a control it also runs two serial copies at once: their
# slow-down is what sharing the machine's memory system costs any two processes, the
# ceiling of the efficiency on this machine whatever the parallel code does.
# usage: bench/mpi_scaling.sh [SPALL [SCENE [WORKDIR]]]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
spall=${1:-$here/../build/spall}
scene=${2:-$here/mpi/bonded_block.prm}
work=${3:-/tmp/spall-mpi-scaling}
rm -rf "$work" && mkdir -p "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
for np in 1 2; do
  mpirun -np $np --oversubscribe "$spall" run "$scene" --output "$work/np$np" > "$work/np$np.log"
done
"$spall" run "$scene" --output "$work/pair_a" > "$work/pair_a.log" &
"$spall" run "$scene" --output "$work/pair_b" > "$work/pair_b.log"
wait
python3 - "$work" <<'PY'
import json, sys
work = sys.argv[1]
def run(name):
    s = json.load(open("%s/%s/summary.json" % (work, name)))
    return s, sum(v for k, v in s["wall time per phase"].items() if k != "initialize")
s1, t1 = run("np1")
s2, t2 = run("np2")
t_pair = max(run("pair_a")[1], run("pair_b")[1])
dem, steps = s1["dem"], s1["steps"]
par = s2["dem"]["parallel"]
ghost = par["seconds: ghost refresh (slowest rank)"]
fastest = par["seconds: ghost refresh (fastest rank)"]
print("scene: %d DEs, %d cohesive links, %d steps" % (dem["DEs"], dem["cohesive links"], steps))
print("np = 1: %.2f s loop, %.3g link updates per second" % (t1, s1["link updates per second"]))
print("np = 2: %.2f s loop, %.3g link updates per second" % (t2, s2["link updates per second"]))
print("speed-up %.2f, parallel efficiency %.0f %%" % (t1 / t2, 100. * t1 / (2. * t2)))
print("control: two serial runs at once, %.2f s loop for the slower: ceiling %.0f %%"
      % (t_pair, 100. * t1 / t_pair))
print("np = 2: load imbalance %.3f; ghost refresh %.2f s on the slowest rank, %.2f s on the "
      "fastest (the difference is waiting)" % (par["load imbalance (max/mean)"], ghost,
                                             par["seconds: ghost refresh (fastest rank)"]))
print("np = 2: %d ghost DEs (%.1f %% of the DEs), ghost exchange %.2f ms per step = %.1f %% "
      "of the step; %d redistributions (%.2f s), %d repartitions"
      % (par["ghost DEs"], 100. * par["ghost DEs"] / dem["DEs"], 1e3 * fastest / steps,
         100. * fastest / t2, par["redistributions"],
         par["seconds: redistribution (slowest rank)"], par["repartitions"]))
PY
