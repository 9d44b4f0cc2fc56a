#!/usr/bin/env bash
# Installs, builds and runs the default scene prm/quickstart.prm (output in output/quickstart).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-dependencies.sh
scripts/build.sh
build/spall run prm/quickstart.prm --output output/quickstart --force
