#!/usr/bin/env python3
"""Where the time after 99 % coverage goes, from gvdx bench folders (docs/method.md, "End game").

For every run of every bench folder given: the finish time, T99 (the first time coverage reached
0.99), the share of the run after T99, and the time and path after T99 split by the strategy of
the goal the robot was driving to (decisions.csv; the path from curves.csv). Prints one markdown
row per method (sums over the runs that reached 0.99) and, with --maps, one row per map and
method.

  scripts/endgame_table.py BENCH_DIR [BENCH_DIR ...] [--maps]

Standard library only.
"""
import argparse
import bisect
import csv
import math
import os
import sys
from collections import defaultdict


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def path_at(curves, t):
    """Path length [m] at time t, linear between curve samples."""
    ts = [c[0] for c in curves]
    i = bisect.bisect_right(ts, t)
    if i == 0:
        return curves[0][1]
    if i >= len(curves):
        return curves[-1][1]
    (t0, p0), (t1, p1) = curves[i - 1], curves[i]
    return p0 if t1 <= t0 else p0 + (p1 - p0) * (t - t0) / (t1 - t0)


def after_t99(run_dir, t99, finish_s):
    """{strategy: [time_s, path_m, goals]} over the part of the run after t99."""
    curves = [(float(r["t"]), float(r["path_m"])) for r in read_csv(os.path.join(run_dir, "curves.csv"))]
    rows = [r for r in read_csv(os.path.join(run_dir, "decisions.csv")) if r["kind"] == "goal"]
    out = defaultdict(lambda: [0.0, 0.0, 0])
    for i, r in enumerate(rows):
        t0 = float(r["time_s"])
        t1 = float(rows[i + 1]["time_s"]) if i + 1 < len(rows) else finish_s
        a, b = max(t0, t99), min(t1, finish_s)
        if b <= a:
            continue
        s = out[r["strategy"]]
        s[0] += b - a
        s[1] += path_at(curves, b) - path_at(curves, a)
        s[2] += 1 if t0 >= t99 else 0
    return out


def runs(bench_dirs):
    for d in bench_dirs:
        for r in read_csv(os.path.join(d, "runs.csv")):
            run_dir = os.path.join(d, "runs", r["env"], r["method"], "trial-" + r["trial"])
            t99 = float(r["t99"]) if r["t99"] not in ("", "nan") else math.nan
            finish = float(r["time_s"])
            split = after_t99(run_dir, t99, finish) if math.isfinite(t99) else {}
            yield r, finish, t99, split


def fmt_split(split, total):
    parts = sorted(split.items(), key=lambda kv: -kv[1][0])
    return " ".join(f"{k} {v[0]:.0f} s / {v[1]:.0f} m / {v[2]}" for k, v in parts if v[0] >= 0.5 or v[2])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("bench", nargs="+")
    ap.add_argument("--maps", action="store_true", help="also one row per map and method")
    args = ap.parse_args()
    per_method = defaultdict(lambda: {"finish": 0.0, "t99": 0.0, "n": 0, "n99": 0, "over30": 0,
                                      "collisions": 0, "not_finished": 0,
                                      "split": defaultdict(lambda: [0.0, 0.0, 0])})
    per_map = defaultdict(lambda: [0.0, 0.0, 0, 0])
    for r, finish, t99, split in runs(args.bench):
        m = per_method[r["method"]]
        m["n"] += 1
        m["collisions"] += int(r["collisions"])
        m["not_finished"] += r["termination"] != "finished"
        per_map[(r["env"], r["method"])][0] += finish
        per_map[(r["env"], r["method"])][2] += 1
        if not math.isfinite(t99):
            continue
        per_map[(r["env"], r["method"])][1] += t99
        per_map[(r["env"], r["method"])][3] += 1
        m["n99"] += 1
        m["finish"] += finish
        m["t99"] += t99
        m["over30"] += (finish - t99) > 0.3 * finish
        for k, v in split.items():
            for j in range(3):
                m["split"][k][j] += v[j]
    print("| method | runs (reaching 0.99) | summed finish [s], runs reaching 0.99 | summed T99 [s] | after T99 | runs > 30 % after T99 | "
          "after T99 by strategy: time / path / goals started | not finished | collisions |")
    print("|---|---|---|---|---|---|---|---|---|")
    for name, m in sorted(per_method.items()):
        after = m["finish"] - m["t99"]
        share = after / m["finish"] if m["finish"] > 0 else 0.0
        print(f"| {name} | {m['n']} ({m['n99']}) | {m['finish']:.0f} | {m['t99']:.0f} | {share:.1%} | "
              f"{m['over30']} | {fmt_split(m['split'], after)} | {m['not_finished']} | {m['collisions']} |")
    if args.maps:
        print()
        print("| map | method | mean finish [s] | mean T99 [s] (runs reaching 0.99) |")
        print("|---|---|---|---|")
        for (env, method), (f, t, n, n99) in sorted(per_map.items()):
            t99 = f"{t / n99:.1f}" if n99 else "-"
            print(f"| {env} | {method} | {f / n:.1f} | {t99} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
