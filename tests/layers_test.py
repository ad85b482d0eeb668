#!/usr/bin/env python3
"""The layers point one way: every #include "gvdx/<module>/..." in src/gvdx/<layer>/ names the
layer itself or one below it, as the build's layer graph (layers.txt, written by
src/gvdx/CMakeLists.txt from the libraries' links) says. The ROS bridge's explorer side stays
below the simulator, its simulator side below the bench.

Usage: layers_test.py REPO_ROOT LAYERS_TXT. Exit 1 naming every include that points up."""
import pathlib
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s+"gvdx/([a-z_]+)/', re.M)

# Files outside src/gvdx with a layer of their own: the ROS explorer node reads the configuration
# tree but runs no simulator; the ROS sim node runs the simulator but no bench.
EXTRA = {
    "ros/gvdx_ros/src/bridge/explorer_core.cpp": "config io",
    "ros/gvdx_ros/src/bridge/config.cpp": "config io",
    "ros/gvdx_ros/src/bridge/bridge_internal.h": "config io",
    "ros/gvdx_ros/src/bridge/sim_core.cpp": "sim io",
}


def read_graph(path):
    graph = {}
    for line in pathlib.Path(path).read_text().splitlines():
        if line.strip():
            name, _, deps = line.partition(":")
            graph[name.strip()] = deps.split()
    return graph


def below(graph, roots):
    """The layers roots stand on, themselves included."""
    seen, todo = set(), list(roots)
    while todo:
        layer = todo.pop()
        if layer not in seen:
            seen.add(layer)
            todo.extend(graph[layer])
    return seen


def violations(repo, graph):
    out = []
    checks = [(f, below(graph, [f.parent.relative_to(repo / "src/gvdx").parts[0]]))
              for f in sorted((repo / "src/gvdx").rglob("*")) if f.suffix in (".h", ".cpp")]
    checks += [(repo / f, below(graph, roots.split())) for f, roots in EXTRA.items()
               if (repo / f).exists()]
    for path, allowed in checks:
        for module in INCLUDE.findall(path.read_text()):
            if module not in allowed:
                out.append("%s includes gvdx/%s/, which is not below it (allowed: %s)"
                           % (path.relative_to(repo), module, " ".join(sorted(allowed))))
    return out


def main():
    repo, graph = pathlib.Path(sys.argv[1]), read_graph(sys.argv[2])
    missing = [d for deps in graph.values() for d in deps if d not in graph]
    layers = {p.name for p in (repo / "src/gvdx").iterdir() if p.is_dir()}
    if missing or layers != set(graph):
        print("layers.txt and src/gvdx/ disagree: %s" % sorted(set(missing) | (layers ^ set(graph))))
        return 1
    bad = violations(repo, graph)
    for line in bad:
        print(line)
    print("%d includes point up" % len(bad) if bad else "every include points down")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
