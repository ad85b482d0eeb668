#!/usr/bin/env bash
# Regenerates docs/results.md and its figures (docs/results/) from the full results bench: every
# built-in environment x the methods of both comparisons (docs/bench.md, "Comparisons") x 20
# paired starts, seed 1, with compute time charged as in the paper (no --deterministic), and the
# path-planning experiment of Fig. 6 (10 start/goal pairs per map; planning table and figure).
# Resumable: rerun after an interruption and finished runs are read back (docs/bench.md).
# Extra arguments go to gvdx bench after these (for example --jobs 2, or --fresh for a clean
# timing: the page states the bench's wall time only when no run was read back).
# GVDX_RESULTS_TRIALS sets the number of paired starts (default 20).
set -euo pipefail
cd "$(dirname "$0")/.."
started_s=$(date +%s)
# A results page must name the commit that produced it: refuse any change to a tracked file and
# any untracked file where the code, maps and configuration live. The page and its figures are
# what this script writes, so an interrupted run's leftovers there do not count.
results=(docs/results.md docs/results)
if ! git diff --quiet HEAD -- . ':!docs/results.md' ':!docs/results' ||
   [ -n "$(git ls-files --others --exclude-standard -- src apps scripts maps config cmake)" ]; then
  echo "make_results.sh: the tree has uncommitted changes or untracked files; commit them first" >&2
  git status --short -- . ':!docs/results.md' ':!docs/results' >&2
  exit 2
fi
# Back to the committed page, so that the build below records the revision without -dirty.
git checkout -q HEAD -- "${results[@]}" 2>/dev/null || true
git clean -fdq -- docs/results
revision=$(git rev-parse --short=12 HEAD)
# Always build: a binary left from another commit would record that commit's revision.
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target gvdx
rm -rf docs/results
build/bin/gvdx bench --out build/results-bench --results-md docs/results.md \
  --trials "${GVDX_RESULTS_TRIALS:-20}" \
  --methods gvd-paper,gvd,rrt,rrt-nearest,rrt-greedy,nearest,greedy,mexplore,mexplore-original \
  "$@"
if ! grep -q "^- git_revision: \`${revision}\`$" docs/results.md; then
  echo "make_results.sh: docs/results.md does not name revision ${revision}" >&2
  exit 1
fi
# Where and how long, for a reader who wants to rerun it: the bench's own line above counts only
# the bench, and only when nothing was resumed.
cpu=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//' || true)
printf '\nThis page: `scripts/make_results.sh %s` at revision `%s` took %d s of wall-clock time (build included) on host `%s`: %s, %s cores, %s.\n' \
  "$*" "$revision" "$(($(date +%s) - started_s))" "$(uname -n)" "${cpu:-unknown CPU}" \
  "$(nproc)" "$(uname -sr)" >> docs/results.md
# The discussion of where gvdx differs from the paper is written by hand against a given run
# (docs/results-discussion.md names the revision it discusses); the page links to it.
if [ -f docs/results-discussion.md ]; then
  printf '\n## Discussion\n\nWhere and why these numbers differ from the paper'"'"'s, written by hand for the run above: [results-discussion.md](results-discussion.md).\n' >> docs/results.md
fi
