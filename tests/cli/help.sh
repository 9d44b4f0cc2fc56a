#!/usr/bin/env bash
# The command conventions ([ux]): `spall --help` and `spall COMMAND --help` (or -h)
# print the usage with an example on standard output and exit 0, with nothing on
# standard error; `spall` alone, or an unknown command, is a mistake: standard error,
# exit 2; `spall info --parameters` prints each default in its shortest exact form.
# usage: help.sh SPALL
set -uo pipefail
spall=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
status=0
fail () { echo "FAIL: $*"; status=1; }

expect_help () { # ARGS... : exit 0, usage and example on stdout, stderr empty
  "$spall" "$@" > "$work/out" 2> "$work/err"
  local code=$?
  [ $code -eq 0 ] || fail "spall $* exits $code, not 0"
  [ -s "$work/err" ] && fail "spall $* writes to standard error: $(head -1 "$work/err")"
  grep -q "^usage: spall ${1} " "$work/out" || fail "spall $*: no 'usage: spall $1' line"
  grep -q "^example:" "$work/out" || fail "spall $*: no example"
}

"$spall" --help > "$work/out" 2> "$work/err"
[ $? -eq 0 ] && [ ! -s "$work/err" ] && grep -q "spall run SCENE.prm" "$work/out" || fail "spall --help"
"$spall" -h > "$work/out" 2> /dev/null || fail "spall -h exits non-zero"
for command in "run" "check" "report" "pack" "info" "calibrate elastic" "calibrate fracture" "study stability" "study sweep"; do
  # shellcheck disable=SC2086
  expect_help $command --help
  # shellcheck disable=SC2086
  expect_help $command -h
done
expect_help run SCENE.prm --output DIR --help
expect_help calibrate --help
grep -q "usage: spall calibrate fracture" "$work/out" || fail "spall calibrate --help lists no 'calibrate fracture'"
expect_help run --restart DIR --help
grep -q "usage: spall run --restart DIR" "$work/out" || fail "spall run --restart DIR --help"

"$spall" > "$work/out" 2> "$work/err"
[ $? -eq 2 ] && [ ! -s "$work/out" ] && grep -q "usage:" "$work/err" || fail "spall alone: usage on stderr, exit 2"
"$spall" frobnicate > /dev/null 2> "$work/err"
[ $? -eq 2 ] && grep -q "unknown command 'frobnicate'" "$work/err" || fail "unknown command"

"$spall" info --parameters > "$work/out" || fail "spall info --parameters"
grep -q "set Tie tolerance *= 1e-06$" "$work/out" || fail "Tie tolerance is not printed as 1e-06"
grep -E "= *-?[0-9.]*[0-9]{15,}" "$work/out" | head -3 | sed 's/^/long default: /'
grep -qE "= *-?[0-9]*\.[0-9]*0000000000[0-9]" "$work/out" && fail "a default printed with 17 digits"
[ $status -eq 0 ] && echo "help conventions: all commands"
exit $status
