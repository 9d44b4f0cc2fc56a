#!/usr/bin/env bash
# `spall report RUN_DIR` ([ux]): on a short quickstart run it writes the energy plot, one
# plot per part of the history, the damage picture and report.html, which shows each of
# them with the summary's figures; `Output/Report = true` makes a run draw itself; a
# directory without a run is refused (status 2).
# usage: report.sh SPALL SCENE WORKDIR
set -euo pipefail
spall=$1
scene=$2
work=$3
rm -rf "$work" && mkdir -p "$work"
fail() {
  echo "$1"
  exit 1
}
"$spall" run "$scene" --output "$work/run" --set "Simulation/End time=2e-4" --set "Output/Frame interval=1e-4" \
  > "$work/run.log"
"$spall" report "$work/run" > "$work/report.log" || fail "spall report failed: $(cat "$work/report.log")"
for image in report_energy.png report_dem.png report_damage.png; do
  [ -s "$work/run/$image" ] || fail "no $image"
  [ "$(stat -c %s "$work/run/$image")" -gt 10000 ] || fail "$image is almost empty"
  grep -q "src=\"$image\"" "$work/run/report.html" || fail "report.html does not show $image"
done
grep -q "<td>dem: DEs</td><td>2240</td>" "$work/run/report.html" || fail "report.html lacks the summary's DE count"
# Asked for by the scene: the run draws itself at its end.
"$spall" run "$scene" --output "$work/asked" --set "Simulation/End time=2e-4" --set "Output/Report=true" \
  > "$work/asked.log"
grep -q "src=\"report_energy.png\"" "$work/asked/report.html" || fail "Output/Report = true drew no report"
set +e
"$spall" report "$work" > /dev/null 2> "$work/err"
status=$?
set -e
[ $status -eq 2 ] && grep -q "holds no history.csv" "$work/err" || fail "a directory without a run: status $status"
echo "ok: $(cat "$work/report.log")"
