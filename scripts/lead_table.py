#!/usr/bin/env python3
"""How far an explorer leads the best baseline, map by map (docs/method.md, "Against the best baseline").

Reads gvdx bench folders. For every map and every candidate, the mean finish time (runs.csv's
time_s over the map's runs) and the mean T99 (over the runs that reach 0.99) are divided by the
lowest such mean among the baselines (--against, default nearest,mexplore) on the same map
that finished every run there (a baseline that stopped early on a map is no time to beat).
Prints one row per map and a summary per candidate: the geometric mean of the ratios, the
worst map, and how many maps are more than 5 % behind the best baseline in finish time.

  scripts/lead_table.py BENCH_DIR... [--variant LABEL=DIR[,DIR...]]... [--against M,M]
                        [--candidates LABEL,...]

Every run of the positional folders is labelled by its method. A --variant's runs of method
--method (default gvd) are labelled LABEL instead: the same method under another config, or
another binary. Standard library only.
"""
import argparse
import csv
import math
import os
import sys
from collections import defaultdict


def read_runs(folder):
    with open(os.path.join(folder, "runs.csv"), newline="") as f:
        return list(csv.DictReader(f))


def collect(args):
    """{(label, map): [finish_s...], ...}, {(label, map): [t99_s...]}, {(label, map): not finished}."""
    finish, t99, unfinished = defaultdict(list), defaultdict(list), defaultdict(int)

    def add(label, r):
        key = (label, r["env"])
        finish[key].append(float(r["time_s"]))
        unfinished[key] += r["termination"] != "finished"
        if r["t99"] not in ("", "nan"):
            t99[key].append(float(r["t99"]))

    for folder in args.bench:
        for r in read_runs(folder):
            add(r["method"], r)
    for spec in args.variant:
        label, _, folders = spec.partition("=")
        if not folders:
            sys.exit(f"--variant {spec!r}: expected LABEL=DIR[,DIR...]")
        for folder in folders.split(","):
            for r in read_runs(folder):
                if r["method"] == args.method:
                    add(label, r)
    return finish, t99, unfinished


def fmt(x, spec):
    return format(x, spec) if math.isfinite(x) else "-"


def mean(xs):
    return sum(xs) / len(xs) if xs else math.nan


def geometric_mean(xs):
    xs = [x for x in xs if math.isfinite(x) and x > 0]
    return math.exp(sum(math.log(x) for x in xs) / len(xs)) if xs else math.nan


def best_baseline(means, unfinished, against, env):
    values = [(means[(b, env)], b) for b in against
              if (b, env) in means and math.isfinite(means[(b, env)]) and not unfinished[(b, env)]]
    return min(values) if values else (math.nan, "-")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("bench", nargs="*")
    ap.add_argument("--variant", action="append", default=[])
    ap.add_argument("--method", default="gvd")
    ap.add_argument("--against", default="nearest,mexplore")
    ap.add_argument("--candidates", default="", help="labels to compare (default: all but --against)")
    args = ap.parse_args()
    against = args.against.split(",")
    finish, t99, unfinished = collect(args)
    finish_mean = {k: mean(v) for k, v in finish.items()}
    t99_mean = {k: mean(v) for k, v in t99.items()}
    labels = sorted({label for label, _ in finish})
    candidates = args.candidates.split(",") if args.candidates else [l for l in labels if l not in against]
    envs = sorted({env for _, env in finish})
    print("| map | " + " | ".join(f"{c}: finish / best, T99 / best" for c in candidates) + " | best baseline: finish [s], T99 [s] |")
    print("|---|" + "---|" * len(candidates) + "---|")
    ratios = {c: ([], []) for c in candidates}
    for env in envs:
        bf, bf_name = best_baseline(finish_mean, unfinished, against, env)
        bt, bt_name = best_baseline(t99_mean, unfinished, against, env)
        cells = []
        for c in candidates:
            rf = finish_mean.get((c, env), math.nan) / bf
            rt = t99_mean.get((c, env), math.nan) / bt
            ratios[c][0].append((rf, env))
            ratios[c][1].append(rt)
            stop = f" ({unfinished[(c, env)]} not finished)" if unfinished[(c, env)] else ""
            cells.append(f"{fmt(rf, '.2f')}, {fmt(rt, '.2f')}{stop}")
        best = f"{fmt(bf, '.0f')} ({bf_name}), {fmt(bt, '.0f')} ({bt_name})"
        print(f"| {env} | " + " | ".join(cells) + f" | {best} |")
    print()
    print("| candidate | maps | finish / best (geometric mean) | T99 / best | maps > 1.05 in finish | worst map |")
    print("|---|---|---|---|---|---|")
    for c in candidates:
        rf = [r for r in ratios[c][0] if math.isfinite(r[0])]
        worst = max(rf) if rf else (math.nan, "-")
        behind = sum(1 for r, _ in rf if r > 1.05)
        print(f"| {c} | {len(rf)} | {geometric_mean([r for r, _ in rf]):.3f} | "
              f"{geometric_mean(ratios[c][1]):.3f} | {behind} | {worst[1]} ({worst[0]:.2f}) |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
