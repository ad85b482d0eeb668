#!/usr/bin/env bash
# layers_test.py can fail: on a tree whose lower layer includes the upper one it exits 1 naming
# the include, and on the same tree without it exits 0.
set -euo pipefail
checker=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/src/gvdx/low" "$tmp/src/gvdx/high"
printf 'low:\nhigh: low\n' > "$tmp/layers.txt"
echo '#include "gvdx/low/a.h"' > "$tmp/src/gvdx/high/b.h"
echo '#include <vector>' > "$tmp/src/gvdx/low/a.h"
python3 "$checker" "$tmp" "$tmp/layers.txt" > /dev/null
echo '#include "gvdx/high/b.h"' >> "$tmp/src/gvdx/low/a.h"
if out=$(python3 "$checker" "$tmp" "$tmp/layers.txt"); then
  echo "an upward include passed"; exit 1
fi
grep -q "src/gvdx/low/a.h includes gvdx/high/" <<< "$out" || { echo "not named: $out"; exit 1; }
echo "ok"
