#!/usr/bin/env bash
# The three projectile models of doc/impact.md on the RC slab of rc_slab.prm: the rigid
# sphere (rigid_drop.prm), the same mass on a crushable pad (pad_drop.prm) and as a
# Riera load (riera_drop.prm), 4.11 kg at 10 m/s each. Runs them two at a time, draws
# each run's damage (spall report) and the three force and deflection histories in one
# plot with a table of what each costs (compare_projectiles.py). About a minute on two
# cores.
# usage: examples/impact/projectile_models.sh [SPALL] [OUTPUT]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
spall=${1:-$here/../../build/spall}
out=${2:-projectile_models}
mkdir -p "$out"
run () { "$spall" run "$here/$1.prm" --output "$out/$1" --force > "$out/$1.log" 2>&1; }
run rigid_drop & first=$!
run pad_drop & second=$!
wait "$first"
wait "$second"
run riera_drop
for model in rigid_drop pad_drop riera_drop; do
  "$spall" report "$out/$model" > /dev/null
done
/usr/bin/python3 "$here/compare_projectiles.py" "$out/rigid_drop" "$out/pad_drop" "$out/riera_drop" "$out"
echo "damage: $out/MODEL/report_damage.png"
