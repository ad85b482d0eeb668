#!/usr/bin/env bash
# runs.db read back with the sqlite3 command-line tool: OMPL's benchmark tables with their
# columns, a map per experiment, a method per planner config, and every run's numbers equal to
# its runs.csv row (to the digits runs.csv prints) including an error row, its coverage curve
# as progress rows.
# usage: runs_db_test.sh path/to/gvdx
set -u
G="$1"
T="$(mktemp -d)"; trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
command -v sqlite3 >/dev/null || fail "the sqlite3 command-line tool is missing (scripts/install-deps.sh)"
mkdir -p "$T/maps"
{ printf 'P5\n40 30\n255\n'; python3 -c "
import sys
for y in range(30):
  sys.stdout.buffer.write(bytes(0 if x in (0,39) or y in (0,29) or (x==20 and y<20) else 254 for x in range(40)))"; } >"$T/maps/room.pgm"
printf 'image: room.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n' >"$T/maps/a-room.yaml"
printf 'image: missing.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n' >"$T/maps/b-broken.yaml"
"$G" bench --maps "$T/maps" --methods gvd,nearest --trials 2 --deterministic --planning-pairs 0 \
  --no-reference --quiet --out "$T/b" 2>/dev/null
[ $? = 1 ] || fail "a bench with a broken map: want exit 1"
db="$T/b/runs.db"
q() { sqlite3 -batch -noheader "$db" "$@"; }
for t in "experiments:id name totaltime timelimit memorylimit runcount version hostname cpuinfo date seed setup" \
         "plannerConfigs:id name settings" "enums:name value description" \
         "runs:id experimentid plannerid" "progress:runid time"; do
  cols=$(q "SELECT name FROM pragma_table_info('${t%%:*}')" | tr '\n' ' ')
  for c in ${t#*:}; do
    [[ " $cols" == *" $c "* ]] || fail "table ${t%%:*} lacks OMPL's column $c (has: $cols)"
  done
done
[ "$(q 'SELECT group_concat(name) FROM experiments ORDER BY id')" = "a-room,b-broken" ] ||
  fail "experiments are not the maps"
[ "$(q 'SELECT group_concat(name) FROM plannerConfigs ORDER BY id')" = "gvd,nearest" ] ||
  fail "planner configs are not the methods"
# runs.csv's columns but start and wall_s, printed as runs.csv prints them.
f3() { echo "CASE WHEN $1 IS NULL THEN '' ELSE printf('%.3f', $1) END"; }
f5() { echo "CASE WHEN $1 IS NULL THEN '' ELSE printf('%.5f', $1) END"; }
q -csv "SELECT e.name, p.name, r.trial, r.seed, en.description, $(f3 r.time), $(f3 r.path_m),
          $(f5 r.coverage), $(f5 r.known_coverage), $(f3 r.t90_s), $(f3 r.t95_s), $(f3 r.t99_s),
          ifnull(r.decisions, ''), ifnull(r.goals_failed, ''), ifnull(r.collisions, ''), r.error
        FROM runs r JOIN experiments e ON e.id = r.experimentid
        JOIN plannerConfigs p ON p.id = r.plannerid
        JOIN enums en ON en.name = 'status' AND en.value = r.status ORDER BY r.id" >"$T/db.csv"
python3 - "$T/b/runs.csv" "$T/db.csv" <<'PY' || exit 1
import csv, sys
want = [r[:4] + r[5:16] + r[17:] for r in list(csv.reader(open(sys.argv[1])))[1:]]
got = list(csv.reader(open(sys.argv[2])))
if len(want) != 8 or got != want:
    print("FAIL: runs.db's runs differ from runs.csv:")
    for w, g in zip(want, got):
        if w != g: print("  runs.csv", w, "\n  runs.db ", g)
    sys.exit(1)
if not any(r[4] == "error" for r in got): sys.exit("FAIL: no error row for the broken map")
PY
want=0
for c in "$T"/b/runs/a-room/*/trial-*/curves.csv; do want=$((want + $(wc -l <"$c") - 1)); done
got=$(q "SELECT count(*) FROM progress")
[ "$got" = "$want" ] && [ "$want" -gt 0 ] || fail "$got progress rows, curves.csv has $want samples"
echo "runs.db: OMPL's tables; 8 runs and $got progress rows equal runs.csv and curves.csv"
