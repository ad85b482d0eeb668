#!/usr/bin/env python3
# usage: compare_soak.py SOAK_DIR OTHER_DIR: exit 0 when two soaks of the same command (one of
# them a merge of shards) agree exactly where a soak is deterministic (every soak run is: it
# charges no compute time to simulated time). Compared: soak.json without the wall-clock numbers
# (wall_s, runs[].wall_s, runs[].p95_decision_ms, runs[].max_decision_ms,
# summary.*.*.max_decision_ms) and options.jobs (how many threads ran it); soak.md without its
# last column (decision times, wall clock). Both must hold at least one run.
import json, sys
def soak(d):
    j = json.load(open(f"{d}/soak.json"))
    j.pop("wall_s"); j["options"].pop("jobs")
    for r in j["runs"]:
        for k in ("wall_s", "p95_decision_ms", "max_decision_ms"): r.pop(k)
    for by_sensor in j["summary"].values():
        for s in by_sensor.values(): s.pop("max_decision_ms")
    return json.dumps(j, indent=1, sort_keys=True)
def table(d):  # the last column is decision time
    return ["|".join(l.split("|")[:-2]) for l in open(f"{d}/soak.md")]
a, b = sys.argv[1], sys.argv[2]
if not json.load(open(f"{a}/soak.json"))["runs"]: sys.exit(f"FAIL: {a}/soak.json holds no run")
bad = [n for n, f in (("soak.json", soak), ("soak.md", table)) if f(a) != f(b)]
for n in bad: print(f"FAIL: {n} of the merge differs from the unsharded soak's")
sys.exit(1 if bad else 0)
