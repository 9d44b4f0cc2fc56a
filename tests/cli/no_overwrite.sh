#!/usr/bin/env bash
# A run never overwrites the results of an earlier one without --force ([robust]):
# the second run into the same directory stops with exit status 2 and says how to go
# on; with --force it runs.
# usage: no_overwrite.sh SPALL SCENE WORKDIR
set -uo pipefail
spall=$1 scene=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
"$spall" run "$scene" --output "$work/out" > "$work/first.log" 2>&1 || { echo "first run failed"; exit 1; }
"$spall" run "$scene" --output "$work/out" > "$work/second.log" 2>&1
status=$?
[ "$status" -eq 2 ] || { echo "second run: exit status $status, expected 2"; exit 1; }
grep -q -- "--force" "$work/second.log" || { echo "second run: no word of --force"; cat "$work/second.log"; exit 1; }
"$spall" run "$scene" --output "$work/out" --force > "$work/third.log" 2>&1 || { echo "forced run failed"; exit 1; }
echo "refused without --force, ran with it"
