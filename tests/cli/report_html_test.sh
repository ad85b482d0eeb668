#!/usr/bin/env bash
# report.html (docs/bench.md) opened in headless Chromium (Debian's chromium): every table has
# rows, every figure drew, every run thumbnail decoded; and a missing thumbnail is reported, so
# the check can fail. Chromium runs in a network namespace of its own where unshare allows it:
# the page must need no network.
# usage: report_html_test.sh path/to/gvdx
set -u
G="$1"
source "$(dirname "$0")/check.sh"
"$G" bench --envs env-1 --methods nearest --robots 1,2 --trials 1 --jobs 2 --deterministic \
  --no-reference --planning-pairs 2 --quiet --out "$T/b" >/dev/null 2>&1; rc=$?
check "the bench runs (exit $rc)" [ "$rc" = 0 ]
check "report.html is written" [ -s "$T/b/report.html" ]
check "it loads nothing from the network" bash -c "! grep -Eq '(src|href)=\"(https?:)?//' '$T/b/report.html'"
isolated=(unshare -n)
unshare -n true 2>/dev/null || isolated=()
rendered() {  # what the page's own check wrote into <body data-rendered>
  "${isolated[@]}" timeout 120 chromium --headless --no-sandbox --disable-gpu \
    --user-data-dir="$T/profile" --virtual-time-budget=10000 --dump-dom \
    "file://$T/b/report.html" 2>/dev/null | grep -o 'data-rendered="[^"]*"'
}
tables=$(grep -c '<table>' "$T/b/report.html")
figures=$(grep -c '<figure><svg' "$T/b/report.html")
thumbnails=$(grep -c '<img ' "$T/b/report.html")
check "the page has tables, figures and thumbnails ($tables, $figures, $thumbnails)" \
  bash -c "[ $tables -ge 8 ] && [ $figures -ge 4 ] && [ $thumbnails = 2 ]"
got=$(rendered)
check "Chromium rendered all of it (got: $got)" \
  [ "$got" = "data-rendered=\"tables=$tables figures=$figures thumbnails=$thumbnails broken=0\"" ]
rm "$T/b/runs/env-1/nearest/trial-0/trajectory.png"
got=$(rendered)
check "a missing thumbnail is reported (got: $got)" bash -c "echo '$got' | grep -q 'broken=1'"
check_summary
