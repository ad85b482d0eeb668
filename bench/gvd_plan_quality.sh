#!/usr/bin/env bash
# GVD path quality on every built-in and real map: `gvdx plan --random-pairs N --seed S` (N seeded
# start/goal pairs in the region of the roomiest cell, each planned by the GVD planner and by
# grid A*). Prints a Markdown table of the keys it reports.
# Usage: bench/gvd_plan_quality.sh [build/bin/gvdx] [real maps dir] [pairs] [seed]
set -euo pipefail
GVDX=${1:-build/bin/gvdx}
REAL=${2:-maps/real}
PAIRS=${3:-100}
SEED=${4:-1}
echo "| map | pairs | on graph | fallback | ratio median | ratio p95 | ratio max | query ms (median) |"
echo "|---|---|---|---|---|---|---|---|"
for map in maps/*.yaml "$REAL"/*.yaml; do
  [ -f "$map" ] && [ "$(basename "$map")" != envs.yaml ] || continue
  j=$("$GVDX" plan --map "$map" --random-pairs "$PAIRS" --seed "$SEED" --json) || true
  python3 - "$map" "$j" <<'PY'
import json, os, sys
j = json.loads(sys.argv[2])
name = os.path.basename(sys.argv[1])[:-5]
print(f"| {name} | {j['pairs']} | {j['success']} | {j['fallback']} | {j['ratio_median']:.3f} | "
      f"{j['ratio_p95']:.3f} | {j['ratio_max']:.3f} | {j['query_ms_median']:.3f} |")
PY
done
