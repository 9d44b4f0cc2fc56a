#!/usr/bin/env bash
# Runs a scene with np = 1, np = 2 and np = 3 (or the rank counts of --ranks) and
# requires the same result from each: histories equal to 1e-10 relative, the same
# counts of DEs, links and fragments (compare_runs.py). A sum over two ranks is the
# same in either order; over three it is not, so np = 3 sees order-dependent sums.
# usage: same_history.sh SPALL SCENE WORKDIR [--ranks N,M,...] [options of compare_runs.py]
set -euo pipefail
spall=$1 scene=$2 work=$3
shift 3
ranks=2,3
if [ "${1:-}" = "--ranks" ]; then
  ranks=$2
  shift 2
fi
rm -rf "$work" && mkdir -p "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mpirun -np 1 --oversubscribe "$spall" run "$scene" --output "$work/np1" > "$work/np1.log"
python=python3
[ -x /usr/bin/python3 ] && python=/usr/bin/python3
status=0
for n in ${ranks//,/ }; do
  mpirun -np "$n" --oversubscribe "$spall" run "$scene" --output "$work/np$n" > "$work/np$n.log"
  echo "np = $n against np = 1:"
  "$python" "$(dirname "$0")/compare_runs.py" "$work/np1" "$work/np$n" "$@" || status=1
done
exit $status
