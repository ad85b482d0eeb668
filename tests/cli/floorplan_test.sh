#!/usr/bin/env bash
# gvdx floorplan --out: makes the folder it writes into, and a folder it cannot make is a bad
# input (exit 2, naming --out); an unknown --style is a bad input naming it; the cave, lab and
# grid styles write the same plan for the same seed; buildings up to 200 x 200 m; explore on a
# plan prints its coverage bound. usage: floorplan_test.sh path/to/gvdx
set -u
G="$1"
source "$(dirname "$0")/check.sh"

"$G" floorplan --style office --size 20,15 --seed 3 --out "$T/new/folder/plan.yaml" >"$T/stdout"
check "floorplan into a new folder exits 0" test $? = 0
check "it wrote the map YAML" test -f "$T/new/folder/plan.yaml"
check "and the image beside it" test -f "$T/new/folder/plan.pgm"
check "the map loads" "$G" gvd --map "$T/new/folder/plan.yaml" --json --out "$T/gvd.png"

touch "$T/a_file"
"$G" floorplan --out "$T/a_file/plan.yaml" >"$T/stdout" 2>"$T/stderr"
check "a folder that cannot be made exits 2" test $? = 2
check "naming --out" grep -q -- "--out" "$T/stderr"

"$G" floorplan --style castle --out "$T/castle.yaml" >"$T/stdout" 2>"$T/stderr"
check "an unknown style exits 2" test $? = 2
check "naming the style given" grep -q "castle" "$T/stderr"
check "and the styles there are" grep -q "cave, lab, grid" "$T/stderr"
for s in cave lab grid; do
  "$G" floorplan --style $s --size 24,18 --seed 1 --out "$T/$s/a.yaml" >"$T/stdout"
  check "a $s plan exits 0" test $? = 0
  check "and says its style" grep -q "^$s 24.0 x 18.0 m" "$T/stdout"
  "$G" floorplan --style $s --size 24,18 --seed 1 --out "$T/$s/b.yaml" >/dev/null
  check "the same seed writes the same $s plan" cmp -s "$T/$s/a.pgm" "$T/$s/b.pgm"
  "$G" floorplan --style $s --size 24,18 --seed 2 --out "$T/$s/c.yaml" >/dev/null
  check "another seed another $s plan" bash -c "! cmp -s '$T/$s/a.pgm' '$T/$s/c.pgm'"
done

# gvdx explore reports the coverage bound of the run's start: printed and in result.json.
"$G" explore --map "$T/new/folder/plan.yaml" --deterministic --max-time 300 --out "$T/run" \
  >"$T/explore" 2>&1
check "explore prints the coverage bound" grep -Eq "coverage bound [01]\.[0-9]{3}" "$T/explore"
check "result.json has it, in (0, 1]" python3 -c "
import json, sys
b = json.load(open('$T/run/result.json'))['coverage_bound']
sys.exit(0 if 0 < b <= 1 else 1)"

# The largest buildings the docs measure: 200 x 200 m at 0.1 m cells.
"$G" floorplan --style office --size 200,200 --seed 5 --out "$T/big/plan.yaml" >"$T/stdout"
check "a 200 x 200 m office exits 0" test $? = 0
check "its image is 2000 x 2000 cells" grep -aq "^2000 2000$" "$T/big/plan.pgm"
check_summary
