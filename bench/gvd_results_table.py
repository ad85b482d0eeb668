#!/usr/bin/env python3
"""Markdown tables from a gvd_bench JSON run (--benchmark_repetitions=5
--benchmark_report_aggregates_only=true --benchmark_out=FILE --benchmark_out_format=json).
Times: median and standard deviation over the repetitions; for manual-time benchmarks the timed
part only (the update or rebuild), for the others the real time. CPU time is given beside."""
import json
import sys


def main(path):
    data = json.load(open(path))
    agg = {}
    for b in data["benchmarks"]:
        if b.get("run_type") != "aggregate":
            continue
        name = b["run_name"]
        agg.setdefault(name, {})[b["aggregate_name"]] = b
    ctx = data["context"]
    print(f"Host: {ctx.get('host_name', '?')}, {ctx.get('num_cpus')} CPUs at "
          f"{ctx.get('mhz_per_cpu')} MHz, load average {ctx.get('load_avg')}; "
          f"{ctx.get('date')}.\n")
    print("| benchmark | median | stddev | CPU median | counters (median) |")
    print("|---|---|---|---|---|")
    for name, a in agg.items():
        med, sd = a.get("median"), a.get("stddev")
        if not med:
            continue
        unit = med.get("time_unit", "ns")
        skip = {"name", "run_name", "run_type", "aggregate_name", "aggregate_unit", "family_index",
                "per_family_instance_index", "repetitions", "repetition_index", "threads",
                "iterations", "real_time", "cpu_time", "time_unit"}
        counters = ", ".join(f"{k}={v:.4g}" for k, v in med.items() if k not in skip)
        print(f"| {name} | {med['real_time']:.4g} {unit} | {sd['real_time']:.2g} {unit} | "
              f"{med['cpu_time']:.4g} {unit} | {counters} |")


if __name__ == "__main__":
    main(sys.argv[1])
