#!/usr/bin/env bash
# report.html (docs/bench.md) opened in headless Chromium (Debian's chromium): every table has
# rows, every figure drew, every run thumbnail decoded; and a missing thumbnail is reported, so
# the check can fail. Chromium runs in a network namespace of its own where unshare allows it:
# the page must need no network. The figures table.md links resolve, and every figure's PNG is
# its SVG rendered (docs/bench.md): same size, not blank.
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
missing=$(cd "$T/b" && grep -o '](figures/[^)]*)' table.md | sed 's/^](//; s/)$//' |
  while read -r f; do [ -s "$f" ] || echo "$f"; done)
check "every figure table.md links exists (missing: ${missing:-none})" [ -z "$missing" ]
figures_png=$(python3 - "$T/b/figures" <<'PY'
import re, struct, sys, zlib, pathlib
bad, n = [], 0
for svg in sorted(pathlib.Path(sys.argv[1]).glob("*.svg")):
    n += 1
    w, h = (int(float(v)) for v in re.search(r'<svg[^>]* width="([\d.]+)" height="([\d.]+)"', svg.read_text()).groups())
    png, at, idat = svg.with_suffix(".png").read_bytes(), 8, b""
    while at < len(png):  # the chunks: length, type, data, CRC
        size, kind = struct.unpack(">I4s", png[at:at + 8])
        if kind == b"IHDR": pw, ph = struct.unpack(">II", png[at + 8:at + 16])
        if kind == b"IDAT": idat += png[at + 8:at + 8 + size]
        at += 12 + size
    if (pw, ph) != (w, h) or len(set(zlib.decompress(idat))) < 16: bad.append(svg.stem)
print(n, " ".join(bad) or "none")
PY
)
check "every figure's PNG has its SVG's size and is not blank (figures and failures: $figures_png)" \
  bash -c "[ '${figures_png#* }' = none ] && [ '${figures_png%% *}' -ge 4 ]"
rm "$T/b/runs/env-1/nearest/trial-0/trajectory.png"
got=$(rendered)
check "a missing thumbnail is reported (got: $got)" bash -c "echo '$got' | grep -q 'broken=1'"
check_summary
