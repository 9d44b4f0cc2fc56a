#!/usr/bin/env bash
# Configures and builds spall (Release) in build/.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "${SPALL_JOBS:-2}"
