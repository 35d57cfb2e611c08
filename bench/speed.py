#!/usr/bin/env python3
"""tierlint's speed, side by side with what it is judged against, in one run.

  bench/speed.py [--tierlint PATH] [--before OTHER_BUILD] [--baseline PATH] [--runs N] [--large]

Needs a build with the bench programs (cmake -DTIERLINT_BUILD_BENCH=ON; then
build/bench/glslang_baseline) and ../shared/corpus beside the repository (the
65 self-contained Vulkan GLSL shaders of its manifest, and raylib's shaders).
Each figure is the median of --runs runs; the machine's load average is
printed before and after, since a loaded machine (2 shared cores here) moves
wall times most. CPU times are the process's and its reaped compile workers'
(getrusage), which the load moves far less.

What it prints:
  1. cold analysis (all models, -j1, no cache), CPU: tierlint vs glslang alone
     compiling the same files to SPIR-V in one process (bench/glslang_baseline)
  2. the process-per-file pipeline users script (glslangValidator -V, then
     spirv-opt -O, per file) vs tierlint -j2, wall
  3. a cached re-run of 100 unchanged files at -j2, wall and CPU
  4. -j2 vs -j1, wall speed-up and CPU growth
  5. all models vs one model, CPU
  6. an uber-shader with 12 keyword axes (4,096 variants) at -j2: variants per
     second, and peak memory at 8, 10 and 12 axes
  7. with --large: 1,000 and 10,000 files, time and peak memory

With --before OTHER_BUILD, every figure is measured for both builds in the
same run, side by side.
"""
import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SHARED = os.path.join(os.path.dirname(ROOT), "shared")
CORPUS = os.path.join(SHARED, "corpus")


def load():
    with open("/proc/loadavg") as f:
        return " ".join(f.read().split()[:3])


def run(cmd, cwd=None):
    """Wall seconds, CPU seconds and peak RSS (KiB) of one run, its compile
    workers included (wait4: the child's own usage and its reaped children's)."""
    start = time.perf_counter()
    proc = subprocess.Popen(cmd, cwd=cwd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    stderr = proc.stderr.read()
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - start
    code = os.waitstatus_to_exitcode(status)
    if code not in (0, 1):
        sys.exit(f"speed.py: {' '.join(cmd[:3])}... failed ({code}):\n"
                 f"{stderr.decode(errors='replace')[-2000:]}")
    return wall, usage.ru_utime + usage.ru_stime, usage.ru_maxrss


def median_of(runs, fn):
    samples = [fn() for _ in range(runs)]
    return (statistics.median(s[0] for s in samples), statistics.median(s[1] for s in samples),
            max(s[2] for s in samples))


def vulkan_files():
    """The manifest's self-contained Vulkan GLSL shaders (no includes, defines or prep)."""
    with open(os.path.join(CORPUS, "manifest.json")) as f:
        manifest = json.load(f)
    out = []
    for entry in manifest["files"]:
        compile_info = entry.get("compile") or {}
        needs = entry.get("needs") or {}
        if entry.get("role") == "include":
            continue
        if not compile_info.get("command", "").startswith("glslangValidator -V --target-env vulkan1.0"):
            continue
        if needs.get("include_dirs") or needs.get("defines") or needs.get("prep"):
            continue
        out.append(os.path.join(CORPUS, entry["path"]))
    return out


def pipeline(files, work):
    """The shell loop users write: one glslangValidator and one spirv-opt process per file."""
    start = time.perf_counter()
    for i, path in enumerate(files):
        spv = os.path.join(work, f"{i}.spv")
        subprocess.run(["glslangValidator", "-V", "--target-env", "vulkan1.0", "-o", spv, path],
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        subprocess.run(["spirv-opt", "-O", spv, "-o", spv + ".opt"],
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - start, 0.0, 0


def sections(tierlint, baseline, files, hundred, work, runs, shell_seconds):
    """Every measurement of one tierlint binary: (section, [(what, value, goal, note)])."""
    analyze = [tierlint, "analyze", "-q", "--format", "json", "-o", os.devnull]
    out = []
    glslang = median_of(runs, lambda: run([baseline] + files))
    cold = median_of(runs, lambda: run(analyze + ["-j1", "--no-cache"] + files))
    out.append(("1. cold analysis vs glslang alone (CPU)", [
        ("glslang in-process compile to SPIR-V", f"{glslang[1]:.2f} s", "", ""),
        ("tierlint analyze, all models, -j1 --no-cache", f"{cold[1]:.2f} s", "", ""),
        ("ratio", f"{cold[1] / glslang[1]:.2f}x", "<= 2.0x", "")]))
    j2 = median_of(runs, lambda: run(analyze + ["-j2", "--no-cache"] + files))
    out.append(("2. process-per-file pipeline vs tierlint -j2 (wall)", [
        ("glslangValidator -V + spirv-opt -O per file", f"{shell_seconds:.2f} s", "", ""),
        ("tierlint -j2 --no-cache (analysis included)", f"{j2[0]:.2f} s", "", ""),
        ("ratio", f"{shell_seconds / j2[0]:.1f}x", ">= 15x", "")]))
    cache = os.path.join(work, "cache-" + str(abs(hash(tierlint))))
    run(analyze + ["-j2", "--cache-dir", cache] + hundred)
    cached = median_of(runs, lambda: run(analyze + ["-j2", "--cache-dir", cache] + hundred))
    out.append(("3. cached re-run, 100 unchanged files, -j2", [
        ("wall", f"{cached[0] * 1000:.0f} ms", "< 100 ms", ""),
        ("CPU", f"{cached[1] * 1000:.0f} ms", "", "")]))
    j1 = median_of(runs, lambda: run(analyze + ["-j1", "--no-cache"] + files))
    out.append(("4. -j2 vs -j1, same files, no cache", [
        ("wall -j1 / -j2", f"{j1[0]:.2f} / {j2[0]:.2f} s", "", ""),
        ("speed-up", f"{j1[0] / j2[0]:.2f}x", ">= 1.8x", ""),
        ("CPU -j2 / -j1", f"{j2[1] / j1[1]:.2f}x", "~1.0x", "")]))
    one = median_of(runs, lambda: run(analyze + ["-j1", "--no-cache", "--gpu", "mali-400-mp"]
                                      + files))
    out.append(("5. all 18 models vs one model (CPU, -j1, no cache)", [
        ("all / one", f"{cold[1] / one[1]:.2f}x", "<= 1.1x", "")]))
    rows = []
    for axes in (8, 10, 12):
        folder = os.path.join(work, f"axes{axes}")
        if not os.path.isdir(folder):
            subprocess.run([sys.executable, os.path.join(ROOT, "bench/gen_many_axes.py"), folder,
                            str(axes)], check=True)
        shader = os.path.join(folder, "many_axes.frag")
        report = os.path.join(work, f"axes{axes}.json")
        wall, _, rss = run([tierlint, "analyze", "-q", "--format", "json", "-o", report, "-j2",
                            "--no-cache", "--max-variants", "4096", shader])
        with open(report) as f:
            entries = json.load(f)["inputs"]
        compiled = sum(1 for e in entries if "identical_to" not in e)
        rows.append((f"{axes} axes, {len(entries)} variants ({compiled} compiled): variants/s",
                     f"{len(entries) / wall:.0f}", "", ""))
        rows.append((f"{axes} axes: peak RSS", f"{rss / 1024:.0f} MiB", "flat", ""))
    out.append(("6. uber-shader variants (-j2, no cache)", rows))
    return out


def large(tierlint, work):
    """1,000 and 10,000 distinct files: time and peak memory should grow linearly."""
    rows = []
    sources = sorted(os.path.join(d, f) for d, _, fs in os.walk(os.path.join(ROOT, "shaders"))
                     for f in fs if f.endswith(".frag") and "include" not in d)
    for count in (1000, 10000):
        tree = os.path.join(work, f"tree{count}")
        for i in range(count):
            with open(sources[i % len(sources)]) as f:
                text = f.read()
            sub = os.path.join(tree, f"d{i // 100}")
            os.makedirs(sub, exist_ok=True)
            text = text.replace('#include "../include/',
                                f'#include "{os.path.join(ROOT, "shaders/include/")}')
            with open(os.path.join(sub, f"s{i}.frag"), "w") as f:
                f.write(text + f"\n// copy {i}\n")
        wall, cpu, rss = run([tierlint, "analyze", "-q", "--format", "json", "-o", os.devnull,
                              "-j2", "--no-cache", "--include-root", ROOT, tree])
        rows.append((f"{count} files", f"{wall:.1f} s wall", "",
                     f"CPU {cpu:.1f} s, {count / wall:.0f} files/s, peak RSS {rss / 1024:.0f} MiB"))
        shutil.rmtree(tree)
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--tierlint", default=os.path.join(ROOT, "build/analyzer/tierlint"))
    parser.add_argument("--before", help="another tierlint build, measured in the same run "
                        "(a column before this build's)")
    parser.add_argument("--baseline", default=os.path.join(ROOT, "build/bench/glslang_baseline"))
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--large", action="store_true", help="also 1,000 and 10,000 files")
    args = parser.parse_args()
    binaries = ([args.before] if args.before else []) + [args.tierlint]
    for path in binaries + [args.baseline]:
        if not os.access(path, os.X_OK):
            sys.exit(f"speed.py: {path} is missing: build with -DTIERLINT_BUILD_BENCH=ON")
    if not os.path.isdir(CORPUS):
        sys.exit(f"speed.py: {CORPUS} is missing (../shared beside the repository)")
    files = vulkan_files()
    raylib = sorted(os.path.join(d, f) for d, _, fs in os.walk(os.path.join(CORPUS, "raylib"))
                    for f in fs if f.endswith(".fs"))
    hundred = files + raylib[:100 - len(files)]
    work = tempfile.mkdtemp(prefix="tierlint-speed-")
    try:
        ncpu = os.cpu_count()
        mem = os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES") / 2**30
        print(f"machine: {ncpu} cores, {mem:.0f} GiB; {len(files)} Vulkan GLSL files of "
              f"../shared/corpus; median of {args.runs} runs; load average before: {load()}")
        shell = pipeline(files, work)[0]
        results = []
        for binary in binaries:
            results.append(sections(binary, args.baseline, files, hundred, work, args.runs, shell))
        header = ["before", "after"] if args.before else ["tierlint"]
        print(f"  {'':<62}" + "".join(f"{h:>16}" for h in header) + "   goal")
        for s, (title, rows) in enumerate(results[-1]):
            print(title)
            for r, (what, _, goal, note) in enumerate(rows):
                values = "".join(f"{res[s][1][r][1]:>16}" for res in results)
                print(f"  {what:<62}{values}   {goal}{'  ' + note if note else ''}")
        if args.large:
            print("7. many files (-j2, no cache; the bundled shaders, each made distinct)")
            for what, value, _, note in large(args.tierlint, work):
                print(f"  {what:<62}{value:>16}   {note}")
        print(f"load average after: {load()}")
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
