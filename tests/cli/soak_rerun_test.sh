#!/usr/bin/env bash
# gvdx soak's rerun.sh reruns each odd run exactly: the same termination, simulated time,
# coverage and decisions as the soak recorded, under the soak's --set (a slower robot; the value
# ends in a space, which the rerun line must quote). Its runs time out by a cap that is not a
# whole number of seconds (a rounded cap, stuck time or start yaw in the line would be another
# run).
# usage: soak_rerun_test.sh path/to/gvdx
set -u
G="$1"
T="$(mktemp -d)"; trap 'rm -rf "$T"' EXIT
"$G" soak --maps 2 --seed 3 --max-side 14 --methods nearest,gvd --sensors ideal,paper --jobs 2 \
  --time-cap-base 20 --time-cap-per-m2 0.0137 --set 'robot.max_linear_mps=0.25 ' --quiet --out "$T/soak" ||
  { echo "FAIL: soak"; exit 1; }
python3 - "$G" "$T/soak" <<'PY'
import json, os, shlex, subprocess, sys
gvdx, soak = os.path.abspath(sys.argv[1]), sys.argv[2]
runs = {(r["method"], r["plan"], r["sensor"]): r for r in json.load(open(soak + "/soak.json"))["runs"]}
lines = [l for l in open(soak + "/rerun.sh").read().splitlines() if l.startswith("gvdx explore")]
if not all(l.endswith(" --set 'robot.max_linear_mps=0.25 '") for l in lines):
    sys.exit("FAIL: a rerun line does not carry the soak's --set")
if len(lines) < 4:
    sys.exit(f"FAIL: {len(lines)} rerun lines for {len(runs)} runs capped at about 22 s")
bad = 0
for n, line in enumerate(lines):
    args = shlex.split(line)[1:]
    plan = int(args[args.index("--map") + 1].split("plan-")[1].split(".")[0])
    method = args[args.index("--method") + 1]
    sensor = args[args.index("--sensor") + 1]
    out = f"{soak}/rerun-{n}"
    rc = subprocess.run([gvdx] + args + ["--out", out], cwd=soak, capture_output=True).returncode
    if rc != 1:  # 1: the run did not finish (README's exit codes)
        sys.exit(f"FAIL: {line}: exit {rc}, wanted 1 for a timeout")
    got = json.load(open(out + "/result.json"))
    want = runs[(method, plan, sensor)]
    for key in ("termination", "time_s", "coverage", "decisions"):
        if got[key] != want[key]:
            bad += 1
            print(f"FAIL: {line}: {key} {got[key]!r}, the soak's {want[key]!r}")
print(f"{len(lines)} reruns, {bad} differences")
sys.exit(1 if bad else 0)
PY
