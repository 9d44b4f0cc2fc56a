#!/usr/bin/env bash
# Installs, builds and runs the test suite: labels unit, verification, mpi (np = 2
# runs against np = 1) and validation (the long RC beam run, started first). Under mpirun as root, Open MPI needs the two variables below.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-dependencies.sh
scripts/build.sh
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cd build
ctest --output-on-failure -L "unit|verification|mpi|validation" -j 2
