#!/usr/bin/env python3
# usage: compare_bench.py BENCH_DIR OTHER_DIR: exit 0 when two benches of the same command
# (one of them a merge of shards) agree exactly in what a --deterministic bench makes the same.
#
# Compared exactly (--deterministic):
#  - runs.csv without its wall_s column (the run's wall clock);
#  - planning.csv without time_ms and build_ms (wall clock);
#  - table.md without the header's date_utc, host, load_average, command, jobs, wall_s, cpu_s
#    and peak_rss_mb lines (when, where and how the processes ran), without the planning
#    table's median query time and GVD build time columns and the GVD path quality table's
#    median query column (wall clock) and without the note
#    that those times were taken while other runs shared the CPU (there only with --jobs > 1,
#    which shards on one core each do not have) and without the comparisons' compute time per
#    decision tables (wall clock);
#  - summary.json without those header keys, the merge's header "shards" (which shard ran
#    where) and every wall-clock number: runs[].wall_s, reference_tours.*.wall_s,
#    planning.rows[].time_ms / build_ms, planning.maps[].gvd_build_ms,
#    planning.maps[].gvd_quality.query_ms_median and planning.maps[].cells[].time_median_ms.
#  - runs.db, every table in id order, without experiments' totaltime, hostname and date and
#    the command in their setup, and runs' wall_s (where, when and how long).
# Not compared: figures/ (a fresh run draws curves and trajectories from memory, a merge from
# curves.csv and trajectory.csv, rounded to 1 mm, as a resumed bench does) and bench.log (wall
# times).
import csv, io, json, re, sqlite3, sys
a, b = sys.argv[1], sys.argv[2]
def drop_columns(path, names):
    rows = list(csv.reader(open(path)))
    keep = [i for i, n in enumerate(rows[0]) if n not in names]
    out = io.StringIO()
    csv.writer(out, lineterminator="\n").writerows([[r[i] for i in keep] for r in rows])
    return out.getvalue()
HEADER = ("date_utc", "host", "load_average", "command", "jobs", "wall_s", "cpu_s", "peak_rss_mb")
def table(path):
    text = open(path).read()
    text = "".join(l for l in text.splitlines(True)
                   if not any(l.startswith(f"- {k}: ") for k in HEADER))
    def planning_row(m):  # | map | planner | found | median ms | build ms | ...: drop 4 and 5
        cells = m.group(0).split("|")
        return "|".join(cells[:4] + cells[6:])
    text = text.replace(", taken while other runs of the bench share the CPU", "")
    text = re.sub(r"^Compute time per decision .*\n\n(\|.*\n)+", "", text, flags=re.M)
    head, sep, rest = text.partition("## Path planning")
    rest, qsep, quality = rest.partition("GVD path quality:")
    def quality_row(m):  # | map | pairs | ... | median query ms |: drop the last
        return "|".join(m.group(0).split("|")[:-2]) + "|"
    return (head + sep + re.sub(r"^\|.*\|$", planning_row, rest, flags=re.M) + qsep +
            re.sub(r"^\|.*\|$", quality_row, quality, flags=re.M))
def summary(path):
    j = json.load(open(path))
    for k in HEADER + ("shards",):
        j["header"].pop(k, None)
    for r in j["runs"]: r.pop("wall_s", None)
    for r in j["reference_tours"].values(): r.pop("wall_s", None)
    p = j.get("planning", {})
    for r in p.get("rows", []):
        r.pop("time_ms", None); r.pop("build_ms", None)
    for m in p.get("maps", []):
        m.pop("gvd_build_ms", None)
        m.get("gvd_quality", {}).pop("query_ms_median", None)
        for c in m["cells"]: c.pop("time_median_ms", None)
    return json.dumps(j, indent=1, sort_keys=True)
def database(path):
    db = sqlite3.connect(path)
    out = []
    for table in ("experiments", "plannerConfigs", "enums", "runs", "progress"):
        cur = db.execute(f"SELECT * FROM {table} ORDER BY rowid")
        names = [c[0] for c in cur.description]
        for row in cur:
            r = dict(zip(names, row))
            if table == "experiments":
                for k in ("totaltime", "hostname", "date"): r.pop(k)
                setup = json.loads(r["setup"]); setup.pop("command"); r["setup"] = setup
            if table == "runs": r.pop("wall_s")
            out.append((table, sorted(r.items(), key=lambda kv: kv[0])))
    return repr(out)
checks = {
    "runs.csv": lambda d: drop_columns(f"{d}/runs.csv", {"wall_s"}),
    "planning.csv": lambda d: drop_columns(f"{d}/planning.csv", {"time_ms", "build_ms"}),
    "table.md": lambda d: table(f"{d}/table.md"),
    "summary.json": lambda d: summary(f"{d}/summary.json"),
    "runs.db": lambda d: database(f"{d}/runs.db"),
}
bad = 0
for name, get in checks.items():
    if get(a) != get(b):
        bad += 1
        print(f"FAIL: {name} of the merge differs from the unsharded bench's")
sys.exit(bad)
