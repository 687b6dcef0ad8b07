#!/usr/bin/env bash
# Every case of cases/ through every command that applies to it, into one folder, for comparing
# two builds number by number (scripts/compare_outputs.py):
#
#   bash scripts/run_all_cases.sh BINARY OUT_DIR [CASE ...]
#   python3 scripts/compare_outputs.py OLD_OUT/barge/run NEW_OUT/barge/run
#
# OUT_DIR/<case>/<command>/ holds what `BINARY <command> cases/<case> --out ...` wrote, and
# OUT_DIR/<case>/<command>.log its output and exit code; a command that does not apply to a case
# (hydrostatics and transfer on a rigid case) exits non-zero and is recorded as such, so two builds
# are also compared on which commands fail.
set -uo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bin=$(realpath "$1")
out=$(realpath -m "$2")
shift 2
cases=("$@")
if [ ${#cases[@]} -eq 0 ]; then
  for d in "$here"/cases/*/; do cases+=("$(basename "$d")"); done
fi
mkdir -p "$out"
for c in "${cases[@]}"; do
  for cmd in run hydro hydrostatics transfer; do
    dir="$out/$c/$cmd"
    rm -rf "$dir"
    mkdir -p "$out/$c"
    start=$(date +%s)
    "$bin" "$cmd" "$here/cases/$c" --quiet --out "$dir" >"$dir.log" 2>&1
    rc=$?
    echo "exit $rc" >>"$dir.log"
    echo "$c $cmd: exit $rc, $(($(date +%s) - start)) s"
  done
done
