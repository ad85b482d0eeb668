#!/usr/bin/env bash
# Runs each fuzz target for SECONDS (default 60) on its corpus, one after the other, and prints
# one line per target with its executions. Usage: fuzz/run.sh [SECONDS] [TARGET...]
# FUZZ_RUNS=N stops a target after N executions instead, if that comes first.
# Crashes, leaks and sanitizer reports stop the target and leave the input in fuzz-out/<target>/;
# the script then exits non-zero. Needs fuzz/build.sh first.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_map fuzz_config fuzz_set fuzz_start)
status=0
for t in "${targets[@]}"; do
  bin=build-fuzz/bin/$t
  [ -x "$bin" ] || { echo "$bin missing: run fuzz/build.sh" >&2; exit 2; }
  work=build-fuzz/work/$t       # the corpus grows here (new coverage), seeds stay untouched
  out=fuzz-out/$t               # crash-/leak-/timeout- inputs land here
  mkdir -p "$work" "$out"
  dict=(); [ -f "build-fuzz/corpus/$t.dict" ] && dict=(-dict="build-fuzz/corpus/$t.dict")
  max_len=65536; [ "$t" = fuzz_map ] || max_len=4096  # text inputs: a config file is ~3 KB
  runs=(); [ -n "${FUZZ_RUNS:-}" ] && runs=(-runs="$FUZZ_RUNS")
  log=build-fuzz/$t.log
  set +e
  # malloc_context_size=2 keeps each allocation's stack to operator new and its caller. ASan
  # stores that stack for every allocation, walking frame pointers; from a caller in Debian's
  # uninstrumented yaml-cpp or libstdc++ (no frame pointers) the walk reads stack garbage, so
  # deeper stacks were new every execution: the stack depot grew by ~50 per execution and, with
  # its hash chains, made fuzz_set and fuzz_config slower the longer they ran (1,250/s to
  # 170/s). Detection is unchanged; to see full allocation stacks for a saved input, rerun it
  # with ASAN_OPTIONS=malloc_context_size=30 build-fuzz/bin/TARGET FILE.
  ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1:malloc_context_size=2 \
    UBSAN_OPTIONS=print_stacktrace=1 \
    "$bin" "$work" "build-fuzz/corpus/$t" "${dict[@]}" "${runs[@]}" -max_total_time="$seconds" \
    -max_len=$max_len -rss_limit_mb=2048 -timeout=10 -artifact_prefix="$out/" \
    -print_final_stats=1 >"$log" 2>&1
  rc=$?
  set -e
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  if [ $rc -eq 0 ]; then
    secs=$(sed -n 's/^Done [0-9]* runs in \([0-9]*\) second.*/\1/p' "$log" | tail -1)
    echo "$t: ${execs:-?} executions in ${secs:-$seconds} s (${rate:-?}/s), no crash, leak or sanitizer report"
  else
    echo "$t: FAILED (exit $rc) after ${execs:-?} executions; input in $out/, log $log" >&2
    echo "(full allocation stacks: ASAN_OPTIONS=malloc_context_size=30 $bin INPUT)" >&2
    grep -m20 -E "ERROR|SUMMARY|runtime error|invariant|#[0-9]+ 0x" "$log" >&2 || true
    status=1
  fi
done
exit $status
