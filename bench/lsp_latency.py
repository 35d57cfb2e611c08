#!/usr/bin/env python3
"""Issue 20's speed target for `tierlint lsp`: diagnostics within 200 ms of a change
for a 300-line shader on one model set. Generates the shader, opens it in the
server, sends CHANGES edits (each a new version of the whole text, as a full-sync
client does) and measures, per edit, the time from writing didChange to reading
the publishDiagnostics of that version; the debounce is part of it. Prints the
median, 90th percentile and maximum; asserts nothing (the machine decides).

  bench/lsp_latency.py [TIERLINT [SOURCE_DIR]] [--gpus a,b] [--debounce MS] [--changes N]
"""
import argparse
import os
import statistics
import sys
import tempfile
import time

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
parser = argparse.ArgumentParser()
parser.add_argument("tierlint", nargs="?", default=os.path.join(root, "build/analyzer/tierlint"))
parser.add_argument("source", nargs="?", default=root)
parser.add_argument("--gpus", default="", help="model ids (default: every built-in model)")
parser.add_argument("--debounce", type=int, default=50, help="the server's debounceMs")
parser.add_argument("--changes", type=int, default=20)
args = parser.parse_args()
sys.argv = [sys.argv[0], args.tierlint, args.source]  # what tests/lsp/lsp_client.py reads
sys.path.insert(0, os.path.join(root, "tests", "lsp"))
from lsp_client import Server  # noqa: E402


def shader(lines, salt):
    """A fragment shader of `lines` lines: a chain of dependent ALU work with a few
    texture fetches and a division, none of it foldable (it starts from varyings)."""
    out = ["#version 100", "precision mediump float;", "uniform sampler2D uTex;",
           "varying vec2 vUV;", "varying vec3 vN;", "void main() {",
           "  vec3 acc = normalize(vN);", "  float s = vUV.x;"]
    body = lines - len(out) - 2
    for i in range(body):
        if i % 40 == 0:
            out.append(f"  acc += texture2D(uTex, vUV + vec2({i}.0 * 0.01, s)).rgb;")
        elif i % 25 == 0:
            out.append(f"  s = s / max(dot(acc, acc), {salt + 1}.0e-4);")
        else:
            out.append(f"  acc = acc * {1 + (i % 7) * 0.01:.2f} + vec3(s * {i % 5 + 1}.0, "
                       f"acc.x, sin(acc.y));")
    out += ["  gl_FragColor = vec4(acc, s);", "}"]
    return "\n".join(out) + "\n"


path = os.path.join(tempfile.mkdtemp(prefix="tierlint_lsp_bench_"), "bench.frag")
text = shader(300, 0)
with open(path, "w") as f:
    f.write(text)
options = {"debounceMs": args.debounce}
if args.gpus:
    options["gpus"] = args.gpus.split(",")
server = Server()
server.initialize(options)
server.open(path, text)
server.diagnostics(path, version=1)  # the first analysis starts the compile worker
latencies = []
for version in range(2, args.changes + 2):
    edited = shader(300, version)  # a real edit: the guard's constant changes
    start = time.perf_counter()
    server.change(path, edited, version)
    server.diagnostics(path, version=version)
    latencies.append((time.perf_counter() - start) * 1000)
server.stop()
latencies.sort()
p90 = latencies[min(len(latencies) - 1, int(round(0.9 * (len(latencies) - 1))))]
models = args.gpus or "every built-in model"
print(f"tierlint lsp: {len(text.splitlines())}-line shader, {models}, debounce {args.debounce} ms, "
      f"{len(latencies)} changes: change -> diagnostics median {statistics.median(latencies):.0f} ms, "
      f"p90 {p90:.0f} ms, max {latencies[-1]:.0f} ms (target: 200 ms)")
