#!/usr/bin/env bash
# gvdx floorplan --out: makes the folder it writes into, and a folder it cannot make is a bad
# input (exit 2, naming --out). usage: floorplan_test.sh path/to/gvdx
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
check_summary
