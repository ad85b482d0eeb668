#!/usr/bin/env python3
"""The robustness table of docs/simulator.md: every method under every sensor profile.

usage: scripts/robustness_table.py ROOT [PROFILE ...]

ROOT holds one `gvdx bench` output folder per sensor profile, named after it (ROOT/worst/runs.csv
from `gvdx bench --sensor worst --out ROOT/worst`). Prints a markdown table: per method (rows)
and profile (columns), the mean known coverage, the mean simulated time, and how many runs did
not finish (early stops / timeouts or stuck / errors, of all runs); collisions if any.
"""
import csv
import os
import sys

DEFAULT_PROFILES = ["ideal", "paper", "turtlebot3-lds", "rplidar-a1", "worst"]


def read_runs(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def cell(runs):
    if not runs:
        return "-"
    ok = [r for r in runs if r["termination"] != "error"]
    known = [float(r["known_coverage"]) for r in ok]
    times = [float(r["time_s"]) for r in ok]
    early = sum(r["termination"] == "early_stop" for r in runs)
    other = sum(r["termination"] in ("timeout", "stuck") for r in runs)
    errors = len(runs) - len(ok)
    collisions = sum(int(r["collisions"] or 0) for r in ok)
    text = "%.3f (min %.3f), %.0f s" % (sum(known) / len(known), min(known),
                                        sum(times) / len(times)) if ok else "-"
    text += ", %d/%d/%d of %d" % (early, other, errors, len(runs))
    if collisions:
        text += ", **%d collisions**" % collisions
    return text


def main(argv):
    if len(argv) < 2:
        sys.exit(__doc__)
    root, profiles = argv[1], argv[2:] or DEFAULT_PROFILES
    table = {}
    for p in profiles:
        path = os.path.join(root, p, "runs.csv")
        if not os.path.exists(path):
            sys.exit("%s: no runs.csv (run gvdx bench --sensor %s --out %s)" %
                     (path, p, os.path.join(root, p)))
        for r in read_runs(path):
            table.setdefault(r["method"], {}).setdefault(p, []).append(r)
    print("| method | " + " | ".join(profiles) + " |")
    print("|---|" + "---|" * len(profiles))
    for method in table:
        print("| %s | %s |" % (method, " | ".join(cell(table[method].get(p, [])) for p in profiles)))


if __name__ == "__main__":
    main(sys.argv)
