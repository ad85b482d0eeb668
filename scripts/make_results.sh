#!/usr/bin/env bash
# Regenerates the results pages and their figures from one clean commit:
# - docs/results.md (docs/results/): every built-in environment x the methods of both comparisons
#   (docs/bench.md, "Comparisons") x 20 paired starts, seed 1, with compute time charged as in the
#   paper (no --deterministic), and the path-planning experiment of Fig. 6 (the bench's 100
#   start/goal pairs per map, Informed RRT* on the first 10; planning table and figure);
# - docs/results-buildings.md (docs/results-buildings/): the third table, every method on the
#   shipped real buildings of maps/lists/buildings.yaml (GVDX_BUILDINGS_LIST sets another
#   list), each with the robot it was made for, 10 paired starts.
# Resumable: rerun after an interruption and finished runs are read back (docs/bench.md).
# Extra arguments go to both gvdx bench runs after these (for example --jobs 2, or --fresh for a
# clean timing: a page states its bench's wall time only when no run was read back).
# GVDX_RESULTS_TRIALS and GVDX_BUILDINGS_TRIALS set the numbers of paired starts (20 and 10);
# GVDX_RESULTS_PAGES=results or =buildings regenerates one page only (the other stays as
# committed, naming its own revision).
set -euo pipefail
cd "$(dirname "$0")/.."
started_s=$(date +%s)
pages=${GVDX_RESULTS_PAGES:-results,buildings}
methods=gvd-paper,gvd,rrt,rrt-nearest,rrt-greedy,nearest,greedy,mexplore,mexplore-original
# A results page must name the commit that produced it: refuse any change to a tracked file and
# any untracked file where the code, maps and configuration live. The pages and their figures are
# what this script writes, so an interrupted run's leftovers there do not count.
results=(docs/results.md docs/results docs/results-buildings.md docs/results-buildings)
excluded=()
for r in "${results[@]}"; do excluded+=(":!$r"); done
if ! git diff --quiet HEAD -- . "${excluded[@]}" ||
   [ -n "$(git ls-files --others --exclude-standard -- src apps scripts maps config cmake)" ]; then
  echo "make_results.sh: the tree has uncommitted changes or untracked files; commit them first" >&2
  git status --short -- . "${excluded[@]}" >&2
  exit 2
fi
# Back to the committed pages, so that the build below records the revision without -dirty.
git checkout -q HEAD -- "${results[@]}" 2>/dev/null || true
git clean -fdq -- docs/results docs/results-buildings
revision=$(git rev-parse --short=12 HEAD)
# Always build: a binary left from another commit would record that commit's revision.
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target gvdx
cpu=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//' || true)

# One page: the bench into build/NAME-bench, the page docs/NAME.md with its figures, checked to
# name this revision, then where and how long.
page() {
  local name=$1 page_started_s
  shift
  page_started_s=$(date +%s)
  rm -rf "docs/$name"
  build/bin/gvdx bench --out "build/$name-bench" --results-md "docs/$name.md" \
    --methods "$methods" "$@"
  # The pages show the PNGs (rendered from the SVGs); the SVGs stay in the bench's figures/: a
  # trajectory drawing of a real building is megabytes of path points.
  rm -f "docs/$name"/*.svg
  if ! grep -q "^- git_revision: \`${revision}\`$" "docs/$name.md"; then
    echo "make_results.sh: docs/$name.md does not name revision ${revision}" >&2
    exit 1
  fi
  # The bench's own line counts only the bench, and only when nothing was resumed.
  printf '\nThis page: `scripts/make_results.sh %s` at revision `%s` took %d s of wall-clock time (%s) on host `%s`: %s, %s cores, %s.\n' \
    "$extra" "$revision" "$(($(date +%s) - page_started_s))" \
    "$([ "$name" = results ] && echo "its bench; the whole script $(($(date +%s) - started_s)) s with the build" || echo "its bench")" \
    "$(uname -n)" "${cpu:-unknown CPU}" "$(nproc)" "$(uname -sr)" >> "docs/$name.md"
}
extra="$*"

if [[ ",$pages," == *",results,"* ]]; then
  page results --trials "${GVDX_RESULTS_TRIALS:-20}" "$@"
  printf '\n## Table III: real buildings\n\nEvery method on the shipped real buildings, each with the robot it was made for: [results-buildings.md](results-buildings.md).\n' >> docs/results.md
  # The discussion of where gvdx differs from the paper is written by hand against a given run
  # (docs/results-discussion.md names the revision it discusses); the page links to it.
  if [ -f docs/results-discussion.md ]; then
    printf '\n## Discussion\n\nWhere and why these numbers differ from the paper'"'"'s, written by hand for the run above: [results-discussion.md](results-discussion.md).\n' >> docs/results.md
  fi
fi
if [[ ",$pages," == *",buildings,"* ]]; then
  # No planning experiment here: the built-in maps' page has it.
  page results-buildings --maps "${GVDX_BUILDINGS_LIST:-maps/lists/buildings.yaml}" \
    --trials "${GVDX_BUILDINGS_TRIALS:-10}" --planning-pairs 0 "$@"
fi
