#!/usr/bin/env bash
# The RC beam three ways (examples/coupling/README.md): all DEM
# (examples/rebar/rc_beam_static.prm), DEM in the middle third with an FE far field
# (rc_beam_coupled.prm), all FE with the bar welded (rc_beam_fe.prm); then the table.
# usage: rc_beam_three_ways.sh SPALL OUTPUT_DIR   (about 10 minutes on one core)
set -euo pipefail
spall=$1 out=$2
here="$(cd "$(dirname "$0")" && pwd)"
mkdir -p "$out"
"$spall" run "$here/../rebar/rc_beam_static.prm" --output "$out/dem" --force > "$out/dem.log"
"$spall" run "$here/rc_beam_coupled.prm" --output "$out/coupled" --force > "$out/coupled.log"
"$spall" run "$here/rc_beam_fe.prm" --output "$out/fe" --force > "$out/fe.log"
/usr/bin/python3 "$here/rc_beam_table.py" "$out/dem" "$out/coupled" "$out/fe"
