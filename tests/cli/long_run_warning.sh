#!/usr/bin/env bash
# A run of more than a million steps (a time step factor far below what it needs) is
# warned about before its loop, with the wall time it would take ([ux]); stopped at once.
# usage: long_run_warning.sh SPALL WORKDIR
set -euo pipefail
spall=$1
work=$2
rm -rf "$work" && mkdir -p "$work"
cat > "$work/slow.prm" <<'PRM'
subsection Simulation
  set Time step factor = 1e-5
  set End time         = 1e-3
end
subsection Mesh
  set Upper corner = 0.1, 0.1, 0.1
end
subsection DEM
  subsection Packing
    set Radius = 0.01
  end
end
PRM
"$spall" run "$work/slow.prm" --output "$work/out" > "$work/log" 2>&1 &
pid=$!
for _ in $(seq 1 1200); do  # up to 2 minutes: CI runs heavy tests beside it
  grep -q "steps of" "$work/log" && break
  sleep 0.1
done
kill -TERM "$pid" 2> /dev/null || true
wait "$pid" || true
if ! grep -Eq "^warning: [0-9.e+]+ steps of [0-9.e-]+ s \('Time step factor' = 1e-05 of the critical step\): about [0-9.]+ (min|h) of wall time" "$work/log"; then
  echo "no long-run warning in the log:"
  cat "$work/log"
  exit 1
fi
echo "ok: $(grep '^warning:' "$work/log")"
