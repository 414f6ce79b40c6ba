#!/usr/bin/env bash
# Prints the graph of Lintel's own library targets as a Mermaid block for docs/architecture.md,
# generated from CMake (cmake --graphviz) so that it cannot drift from the build:
#   scripts/architecture-graph.sh [BUILD_DIR]
# Edges are the direct links between our targets, without the ones implied by others
# (a transitive reduction), so that each arrow says something.
set -euo pipefail
build="${1:-build}"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
cmake --graphviz="$out/g.dot" "$build" >/dev/null
python3 - "$out/g.dot" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
names = dict(re.findall(r'"(node\d+)" \[ label = "([^"]+)"', text))
ours = lambda n: n.startswith("lintel_") and not re.search(r"test|bench", n)
edges = {}
for a, b in re.findall(r'"(node\d+)" -> "(node\d+)"', text):
    x, y = names[a], names[b]
    if ours(x) and ours(y) and x != y:
        edges.setdefault(x, set()).add(y)
# lintel_core is an interface target (all of core): a link to it is a link to each part.
core = edges.pop("lintel_core", set())
for x in edges:
    if "lintel_core" in edges[x]:
        edges[x] = (edges[x] - {"lintel_core"}) | core
nodes = sorted(set(edges) | {y for v in edges.values() for y in v})
def reach(x, seen=None):
    seen = set() if seen is None else seen
    for y in edges.get(x, ()):
        if y not in seen:
            seen.add(y)
            reach(y, seen)
    return seen
print("```mermaid")
print("graph BT")
for x in nodes:
    for y in sorted(edges.get(x, ())):
        implied = any(y in reach(z) for z in edges[x] if z != y)
        if not implied:
            print(f"  {x.removeprefix('lintel_')} --> {y.removeprefix('lintel_')}")
print("```")
PY
