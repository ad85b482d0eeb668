#!/usr/bin/env python3
"""Runs exploration methods over the built-in environments from 5 starts each and tabulates them.

Starts per environment: the environment's default start, then 4 random free cells whose centre
has only ground-truth free cells within 0.5 m (clearance >= 0.5 m), drawn with a seeded
random.Random(f"{env}/{k}") from the map itself, with a random yaw. Run k (0-based) uses
`--seed k+1`. Every run is `gvdx explore --deterministic`, so reruns give the same numbers.

    python3 scripts/baselines.py --methods greedy,mexplore,rrt --out baselines-out --jobs 2

writes baselines-out/<method>/<env>/<k>/result.json, baselines-out/runs.csv (one line a run) and
prints a Markdown table (per method and environment: mean time, path, coverage over the runs,
and the failures: runs that did not end `finished` or ended below --min-coverage).
Standard library only.
"""

import argparse
import concurrent.futures
import csv
import json
import math
import os
import random
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def load_envs(maps_dir):
    envs = []
    with open(os.path.join(maps_dir, "envs.yaml")) as f:
        for line in f:
            m = re.match(r"- \{name: ([^,]+), map: ([^,]+), start: \[([^\]]+)\]", line.strip())
            if m:
                start = [float(v) for v in m.group(3).split(",")]
                envs.append((m.group(1), os.path.join(maps_dir, m.group(2)), start))
    return envs


def read_pgm(path):
    with open(path, "rb") as f:
        data = f.read()
    tokens, pos = [], 0
    while len(tokens) < 4:  # magic, width, height, maxval (comments skipped)
        while data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b"#":
            pos = data.index(b"\n", pos) + 1
            continue
        end = pos
        while not data[end:end + 1].isspace():
            end += 1
        tokens.append(data[pos:end])
        pos = end
    pos += 1
    assert tokens[0] == b"P5" and int(tokens[3]) < 256, "only 8-bit P5 maps are supported"
    w, h = int(tokens[1]), int(tokens[2])
    return w, h, data[pos:pos + w * h]


def load_free_cells(map_yaml):
    """Ground-truth free cells as a set of (x, y), y = 0 the bottom row, plus the geometry."""
    meta = {}
    with open(map_yaml) as f:
        for line in f:
            line = line.split("#")[0].strip()
            if ":" in line:
                k, v = line.split(":", 1)
                meta[k.strip()] = v.strip()
    image = os.path.join(os.path.dirname(map_yaml), meta["image"])
    res = float(meta["resolution"])
    origin = [float(v) for v in meta["origin"].strip("[]").split(",")]
    negate = int(meta.get("negate", "0"))
    free_t = float(meta.get("free_thresh", "0.196"))
    w, h, pix = read_pgm(image)
    free = set()
    for row in range(h):
        for x in range(w):
            v = pix[row * w + x]
            p = v / 255.0 if negate else (255 - v) / 255.0
            if p < free_t:
                free.add((x, h - 1 - row))
    return free, res, origin


def random_starts(name, map_yaml, count, clearance_m=0.5):
    free, res, origin = load_free_cells(map_yaml)
    r = int(math.ceil(clearance_m / res))
    disc = [(dx, dy) for dy in range(-r, r + 1) for dx in range(-r, r + 1)
            if dx * dx + dy * dy <= (clearance_m / res) ** 2 + 1e-9]
    ok = sorted(c for c in free if all((c[0] + dx, c[1] + dy) in free for dx, dy in disc))
    starts = []
    for k in range(count):
        rng = random.Random(f"{name}/{k + 1}")
        x, y = rng.choice(ok)
        yaw = rng.uniform(-math.pi, math.pi)
        starts.append([round(origin[0] + (x + 0.5) * res, 3), round(origin[1] + (y + 0.5) * res, 3),
                       round(yaw, 4)])
    return starts


def run_one(binary, method, env, k, start, out_dir, max_time):
    run_dir = os.path.join(out_dir, method, env, str(k))
    os.makedirs(run_dir, exist_ok=True)
    cmd = [binary, "explore", "--env", env, "--method", method, "--deterministic", "--quiet",
           "--seed", str(k + 1), "--start", ",".join(str(v) for v in start), "--out", run_dir]
    if max_time:
        cmd += ["--max-time", str(max_time)]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    try:
        with open(os.path.join(run_dir, "result.json")) as f:
            r = json.load(f)
    except (OSError, ValueError):
        r = {"termination": "error", "error": proc.stderr.strip()}
    prof = r.get("profile_ms", {})
    return {
        "method": method, "env": env, "run": k, "start": " ".join(str(v) for v in start),
        "rc": proc.returncode, "termination": r.get("termination", "error"),
        "time_s": r.get("time_s", float("nan")), "path_m": r.get("path_m", float("nan")),
        "coverage": r.get("coverage", 0.0), "collisions": r.get("collisions", 0),
        "decisions": r.get("decisions", 0), "goals_failed": r.get("goals_failed", 0),
        "decision_median_ms": prof.get("decision", {}).get("median", float("nan")),
        "decision_p95_ms": prof.get("decision", {}).get("p95", float("nan")),
        "decision_max_ms": prof.get("decision", {}).get("max", float("nan")),
        "frontiers_median_ms": prof.get("frontiers", {}).get("median", float("nan")),
        "frontiers_p95_ms": prof.get("frontiers", {}).get("p95", float("nan")),
        "frontiers_max_ms": prof.get("frontiers", {}).get("max", float("nan")),
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--methods", default="nearest,greedy,mexplore,rrt")
    ap.add_argument("--envs", default="all", help="comma-separated names, or all")
    ap.add_argument("--starts", type=int, default=5, help="default start + (starts - 1) random")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--out", default="baselines-out")
    ap.add_argument("--bin", default=os.path.join(ROOT, "build", "bin", "gvdx"))
    ap.add_argument("--max-time", type=float, default=0.0, help="time cap (0: the config's)")
    ap.add_argument("--min-coverage", type=float, default=0.97)
    args = ap.parse_args()

    envs = load_envs(os.path.join(ROOT, "maps"))
    if args.envs != "all":
        wanted = args.envs.split(",")
        envs = [e for e in envs if e[0] in wanted]
    methods = args.methods.split(",")
    jobs = []
    for name, map_yaml, default_start in envs:
        starts = [default_start] + random_starts(name, map_yaml, args.starts - 1)
        for method in methods:
            for k, s in enumerate(starts):
                jobs.append((args.bin, method, name, k, s, args.out, args.max_time))
    rows = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futures = [pool.submit(run_one, *j) for j in jobs]
        for i, fut in enumerate(concurrent.futures.as_completed(futures)):
            rows.append(fut.result())
            if sys.stderr.isatty():
                print(f"\r{i + 1}/{len(jobs)} runs", end="", file=sys.stderr)
    if sys.stderr.isatty():
        print(file=sys.stderr)
    rows.sort(key=lambda r: (methods.index(r["method"]), [e[0] for e in envs].index(r["env"]),
                             r["run"]))
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "runs.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)

    print("| method | env | runs | mean time [s] | mean path [m] | mean coverage | min coverage "
          "| failures | decision median / p95 [ms] |")
    print("|---|---|---|---|---|---|---|---|---|")
    for method in methods:
        for name, _, _ in envs:
            rs = [r for r in rows if r["method"] == method and r["env"] == name]
            if not rs:
                continue
            fails = [r for r in rs if r["termination"] != "finished"
                     or r["coverage"] < args.min_coverage or r["collisions"] > 0]
            why = ", ".join(f"#{r['run']} {r['termination']} {r['coverage']:.3f}" for r in fails)
            mean = lambda key: sum(r[key] for r in rs) / len(rs)
            med = sorted(r["decision_median_ms"] for r in rs)[len(rs) // 2]
            p95 = max(r["decision_p95_ms"] for r in rs)
            print(f"| {method} | {name} | {len(rs)} | {mean('time_s'):.0f} | {mean('path_m'):.0f} "
                  f"| {mean('coverage'):.3f} | {min(r['coverage'] for r in rs):.3f} "
                  f"| {len(fails)}{' (' + why + ')' if why else ''} | {med:.1f} / {p95:.1f} |")


if __name__ == "__main__":
    main()
