#!/usr/bin/env bash
# A run on several ranks with fewer than 500 DEs a rank is warned about ([ux]): on two
# ranks of this machine 397 DEs ran slower than on one (doc/parallel.md, "How many
# ranks"); on one rank, and with enough DEs a rank, there is no warning.
# usage: few_des_per_rank.sh SPALL SOURCE_DIR
set -euo pipefail
spall=$1
source_dir=$2
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
small=$source_dir/tests/verification/bonded_block.prm # 520 DEs
large=$source_dir/prm/quickstart.prm                   # 2240 DEs
fail() {
  echo "$1"
  exit 1
}
mpirun -np 2 --oversubscribe "$spall" check "$small" | grep -q "^dem: warning: 260 DEs per rank: below about 500" ||
  fail "no warning for 520 DEs on 2 ranks"
if "$spall" check "$small" | grep -q "DEs per rank"; then fail "a warning on one rank"; fi
if mpirun -np 2 --oversubscribe "$spall" check "$large" | grep -q "DEs per rank"; then
  fail "a warning for 2240 DEs on 2 ranks"
fi
echo "ok: warned for 260 DEs a rank only"
