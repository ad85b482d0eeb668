#!/usr/bin/env bash
# scripts/lead_table.py: each map's mean finish time and T99 over the best baseline that
# finished every run there (a baseline's early stop is no time to beat), a variant's runs as
# their own column (columns in label order), and the geometric mean over the maps.
set -u
S="$(dirname "$0")/../../scripts/lead_table.py"
T="$(mktemp -d)"; trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
H="env,method,trial,seed,start,termination,time_s,path_m,coverage,known_coverage,t90,t95,t99,decisions,goals_failed,collisions,wall_s,error"
mkdir -p "$T/a" "$T/v"
cat > "$T/a/runs.csv" <<CSV
$H
m1,gvd,0,1,0 0 0,finished,120,1,1,1,,,100,1,0,0,1,
m1,gvd,1,2,0 0 0,finished,80,1,1,1,,,60,1,0,0,1,
m1,nearest,0,1,0 0 0,finished,100,1,1,1,,,90,1,0,0,1,
m1,nearest,1,2,0 0 0,finished,100,1,1,1,,,70,1,0,0,1,
m1,mexplore,0,1,0 0 0,early_stop,10,1,0.5,0.5,,,,1,0,0,1,
m1,mexplore,1,2,0 0 0,finished,10,1,1,1,,,5,1,0,0,1,
m2,gvd,0,1,0 0 0,finished,50,1,1,1,,,,1,0,0,1,
m2,mexplore,0,1,0 0 0,finished,200,1,1,1,,,,1,0,0,1,
CSV
cat > "$T/v/runs.csv" <<CSV
$H
m1,gvd,0,1,0 0 0,finished,50,1,1,1,,,40,1,0,0,1,
m1,gvd,1,2,0 0 0,finished,50,1,1,1,,,40,1,0,0,1,
m2,gvd,0,1,0 0 0,stuck,100,1,1,1,,,,1,0,0,1,
CSV
out=$(python3 "$S" "$T/a" --variant "fast=$T/v") || fail "exit $?"
echo "$out" | grep -q '^| m1 | 0.50, 0.50 | 1.00, 1.00 | 100 (nearest), 80 (nearest) |$' ||
  { echo "$out"; fail "m1: gvd 100 s and T99 80 s against nearest's, the variant half"; }
echo "$out" | grep -q '^| m2 | 0.50, - (1 not finished) | 0.25, - | 200 (mexplore), - (-) |$' ||
  { echo "$out"; fail "m2: the ratios to mexplore, no T99, the variant's stuck run named"; }
echo "$out" | grep -q '^| gvd | 2 | 0.500 | 1.000 | 0 | m1 (1.00) |$' ||
  { echo "$out"; fail "gvd's summary: geometric mean of 1.00 and 0.25"; }
echo "$out" | grep -q '^| fast | 2 | 0.500 | 0.500 | 0 | m2 (0.50) |$' ||
  { echo "$out"; fail "the variant's summary"; }
python3 "$S" "$T/a" --variant "broken" >/dev/null 2>&1 && fail "a --variant without =DIR passed"
echo "lead_table: ok"
