#!/usr/bin/env bash
# Whole-run benchmark of issue 6: `flexwave run` on the barge at the seed's meshes with 60 periods
# (2-18 s) x 4 headings. Prints the wall time, the peak memory and the share of each stage from
# summary.json. Usage: bench/run_barge_pipeline.sh [build-dir] [repeats]
set -euo pipefail
build=${1:-build}
repeats=${2:-3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
periods=$(python3 -c "print(', '.join(f'{2 + 16 * i / 59:.4f}' for i in range(60)))")
"$build/flexwave" default-case | sed -e "s/^periods = .*/periods = [$periods]/" > "$work/case.toml"
echo "OPENBLAS_CORETYPE=${OPENBLAS_CORETYPE:-unset}, $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
for r in $(seq "$repeats"); do
  /usr/bin/time -f "%e s wall, %M kB peak" "$build/flexwave" run "$work" --quiet --out "$work/out" \
    > "$work/log.txt" 2> "$work/time.txt"
  python3 - "$work/out/summary.json" "$(tail -1 "$work/time.txt")" <<'PY'
import json, sys
s = json.load(open(sys.argv[1])); t = s["timing_s"]; r = s["response"]["timing_s"]
total = t["total"]
parts = {"modes": t["modes"], "hydrostatics": t.get("hydrostatics", 0),
         "transfer set-up": r["transfer_setup"]["modes"] + r["transfer_setup"]["pressure_setup"],
         "Rankine": r["rankine_influence"], "fluid (60 periods)": r["fluid"],
         "pressure transfer": r["pressure_transfer"], "motions + recovery": r["motions_and_recovery"]}
print(sys.argv[2], "| total %.1f s |" % total,
      ", ".join("%s %.1f s (%.0f %%)" % (k, v, 100 * v / total) for k, v in parts.items()))
PY
done
