#!/usr/bin/env bash
# Per-rank figures at np = 1, 2, 4, 8 ([mpi] item 5): set-up CPU time, resident memory
# after the set-up and at its peak, messages, collective calls and bytes sent per step,
# as the mean and the largest over the ranks (summary.json, "per rank"). The runs are
# oversubscribed on this 2-core machine: the counts and the memory are what a cluster
# would see, the wall times are not.
# usage: bench/mpi_counts.sh [SPALL [SCENE [WORKDIR [RANKS [SET...]]]]]
#   default: the RC beam in free vibration (tests/validation/rc_beam_vibration_fine.prm,
#   52,196 DEs, 8 cells along) for 4e-5 s, ranks 1,2,4,8
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
spall=${1:-$here/../build/spall}
scene=${2:-$here/../tests/validation/rc_beam_vibration_fine.prm}
work=${3:-/tmp/spall-mpi-counts}
ranks=${4:-1,2,4,8}
shift $(($# < 4 ? $# : 4))
settings=("$@")
[ ${#settings[@]} -eq 0 ] && settings=("Simulation/End time=4e-5" "Output/Frame interval=0" "Output/History interval=1e-5")
set_args=()
for s in "${settings[@]}"; do set_args+=(--set "$s"); done
rm -rf "$work" && mkdir -p "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
for n in ${ranks//,/ }; do
  mpirun -np "$n" --oversubscribe "$spall" run "$scene" --output "$work/np$n" "${set_args[@]}" > "$work/np$n.log"
done
python=python3
[ -x /usr/bin/python3 ] && python=/usr/bin/python3
"$python" - "$work" "$ranks" <<'PY'
import json, sys
work, ranks = sys.argv[1], sys.argv[2].split(",")
rows = [("set-up CPU time [s]", "set-up CPU s", 1.), ("resident memory after set-up [bytes]", "MB after set-up", 1e-6),
        ("peak resident memory [bytes]", "peak MB", 1e-6),
        ("messages per step", "messages/step", 1.), ("message bytes per step", "kB/step", 1e-3),
        ("collectives per step", "collectives/step", 1.), ("collective bytes per step", "coll. kB/step", 1e-3)]
s1 = json.load(open("%s/np%s/summary.json" % (work, ranks[0])))
print("scene: %s, %d steps" % (s1["scene"], s1["steps"]))
print("| ranks | " + " | ".join(label + " (mean / largest)" for _, label, _ in rows) + " |")
print("|---" * (len(rows) + 1) + "|")
for n in ranks:
    s = json.load(open("%s/np%s/summary.json" % (work, n)))["per rank"]
    print("| %s | " % n + " | ".join("%.3g / %.3g" % (s[k]["mean"] * f, s[k]["largest"] * f) for k, _, f in rows) + " |")
PY
