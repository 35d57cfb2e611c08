#!/usr/bin/env python3
"""The folder-level include graph of tierlint's library, checked against the
pipeline: a folder may include only folders before it in LAYERS (and itself).
An arrow up the pipeline, or a folder missing from LAYERS, fails with the file
and line of the #include.

  scripts/check-layering.py          check; print the graph
  scripts/check-layering.py --dot    the graph in Graphviz dot

ir/ comes before frontend/: it is the SPIR-V module in memory that both the
front end's loop unroller (which loops to unroll, by trip count) and every
analysis read; it depends on nothing but core/.
"""
import os
import re
import sys
from collections import Counter, defaultdict

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# The pipeline, first to last; each folder may include the ones before it.
LAYERS = [
    "core",         # diagnostics, results, JSON, hashing, paths, file reading
    "ir",           # the SPIR-V module in memory, its loops
    "frontend",     # source -> SPIR-V: preprocessing, lifting, variants, glslang, spirv-opt
    "analyses",     # op counts, control flow, registers, lanes, ranges, FP16 hazards
    "models",       # the GPU model data
    "cost",         # a variant's score on one model
    "rules",        # the lint rules (rules/ at the repository root)
    "findings",     # merged findings, suppressions, fingerprints
    "reports",      # JSON, text, SARIF, HTML, report tools
    "driver",       # the orchestration: plan, inputs, configs, cache, run
    "calibration",  # comparing models with real compilers' statistics
    "lsp",          # the language server: JSON-RPC framing, documents, editor features
    "cli",          # flags in, text out
]
RANK = {name: i for i, name in enumerate(LAYERS)}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def folder_of(path):
    """The layer of a source file (relative to ROOT), or None outside the library."""
    parts = path.split(os.sep)
    if parts[0] == "analyzer" and len(parts) > 2:
        return parts[1]
    if parts[0] == "rules":
        return "rules"
    return None


def sources():
    for top in ("analyzer", "rules"):
        for dirpath, _, names in os.walk(os.path.join(ROOT, top)):
            for name in sorted(names):
                if name.endswith((".h", ".cpp", ".inc")):
                    yield os.path.relpath(os.path.join(dirpath, name), ROOT)


def main():
    edges = defaultdict(Counter)
    problems = []
    for path in sorted(sources()):
        src = folder_of(path)
        if src is None:
            continue
        if src not in RANK:
            problems.append(f"{path}: error: folder '{src}' is not in the pipeline "
                            "(add it to LAYERS in scripts/check-layering.py)")
            continue
        with open(os.path.join(ROOT, path), encoding="utf-8", errors="replace") as f:
            for number, line in enumerate(f, 1):
                m = INCLUDE.match(line)
                if not m or "/" not in m.group(1):
                    continue
                dst = m.group(1).split("/")[0]
                if dst not in RANK or dst == src:
                    continue
                edges[src][dst] += 1
                if RANK[dst] > RANK[src]:
                    problems.append(
                        f"{path}:{number}: error: {src}/ includes {m.group(1)}, a later stage "
                        f"({' -> '.join(LAYERS[RANK[src]:RANK[dst] + 1])})")
    if "--dot" in sys.argv:
        print("digraph tierlint {\n  rankdir=LR;")
        for src in LAYERS:
            for dst, count in sorted(edges[src].items(), key=lambda e: RANK[e[0]]):
                print(f'  "{src}" -> "{dst}" [label={count}];')
        print("}")
    else:
        print("folder include graph (includes per arrow):")
        for src in LAYERS:
            if edges[src]:
                arrows = ", ".join(f"{dst} ({count})" for dst, count in
                                   sorted(edges[src].items(), key=lambda e: RANK[e[0]]))
                print(f"  {src} -> {arrows}")
    for p in problems:
        print(p, file=sys.stderr)
    if problems:
        print(f"{len(problems)} include(s) against the pipeline", file=sys.stderr)
        return 1
    print("ok: every include points down the pipeline " + " -> ".join(LAYERS))
    return 0


if __name__ == "__main__":
    sys.exit(main())
