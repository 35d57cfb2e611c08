#!/usr/bin/env python3
"""Runs Mesa's standalone compilers (built by build.sh) over shaders and writes
the shader-db CSV that `tierlint calibrate --against` reads, with the columns
of ../shared/calibration/stats.csv.

Inputs are shader files or folders (every .vert/.frag/.vs/.fs below them), or,
with --manifest, the shader corpus' manifest.json: each vertex and fragment
shader there, and each of its variants, compiled as the manifest says (-I, -D,
text preparation). Vulkan GLSL and GLSL ES 3.10+ (which the standalone GLSL
front ends reject or crash on) go through SPIR-V: glslangValidator, then
spirv-cross back to ESSL 3.00.

One row per (shader, variant, target); `status` is ok, crash (the compiler
aborted or died of a signal), rejected (it refused the shader, or the shader
could not be turned into ESSL), or timeout; `error` holds the message.
"""

import argparse
import concurrent.futures
import csv
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

# The columns of ../shared/calibration/stats.csv, in its order; see
# ../shared/calibration/README.md for what each statistic means.
COLUMNS = [
    "set", "path", "variant", "stage", "target", "status", "error", "shaderdb_stage",
    "inst", "loops", "spills", "fills", "pp_regs", "bundles", "quadwords", "registers",
    "threads", "nops", "non_nops", "mov", "cov", "dwords", "last_baryf", "half", "full",
    "constlen", "cat0", "cat1", "cat2", "cat3", "cat4", "cat5", "cat6", "cat7", "stp",
    "ldp", "sstall", "ss", "systall", "sy", "waves", "pvtmem",
]

# target -> (executable, extra arguments, stages it compiles). ir3's -g is the
# GPU id freedreno's device table knows (320 = Adreno 320, ...).
TARGETS = {
    "lima-pp": ("lima_compiler", [], {"frag"}),
    "lima-gp": ("lima_compiler", [], {"vert"}),
    "midgard-t760": ("midgard_compiler", ["--id=0x750"], {"vert", "frag"}),
    "ir3-a320": ("ir3_compiler", ["-g", "320"], {"vert", "frag"}),
    "ir3-a330": ("ir3_compiler", ["-g", "330"], {"vert", "frag"}),
    "ir3-a420": ("ir3_compiler", ["-g", "420"], {"vert", "frag"}),
    # Extra targets for the next families (not in stats.csv).
    "ir3-a630": ("ir3_compiler", ["-g", "630"], {"vert", "frag"}),
}
DEFAULT_TARGETS = ["lima-pp", "lima-gp", "midgard-t760", "ir3-a320", "ir3-a330", "ir3-a420"]

STAGE_OF_EXTENSION = {".vert": "vert", ".vs": "vert", ".frag": "frag", ".fs": "frag"}

# Statistic names as the compilers print them -> CSV column.
STAT_NAMES = {
    "inst": "inst", "loops": "loops", "bundles": "bundles", "quadwords": "quadwords",
    "registers": "registers", "threads": "threads", "nops": "nops", "non-nops": "non_nops",
    "mov": "mov", "cov": "cov", "dwords": "dwords", "last-baryf": "last_baryf",
    "half": "half", "full": "full", "constlen": "constlen", "stp": "stp", "ldp": "ldp",
    "sstall": "sstall", "(ss)": "ss", "systall": "systall", "(sy)": "sy", "waves": "waves",
    "pvtmem": "pvtmem",
    **{f"cat{i}": f"cat{i}" for i in range(8)},
}

SHADERDB_LINE = re.compile(r"SHADER-DB: (\S+) shader: (.*)")


def parse_shaderdb(line_rest):
    """'134 inst, 0 loops, 3:5 spills:fills' -> {'inst': '134', ...}."""
    stats = {}
    for item in line_rest.split(","):
        item = item.strip()
        pair = re.fullmatch(r"(\d+):(\d+) spills:fills", item)
        if pair:
            stats["spills"], stats["fills"] = pair.group(1), pair.group(2)
            continue
        value = re.fullmatch(r"(-?\d+) (\S+)", item)
        if value and value.group(2) in STAT_NAMES:
            stats[STAT_NAMES[value.group(2)]] = value.group(1)
    return stats


PP_REGISTER_FILE = 6  # Mali-400 PP: $0-$5 (../shared/calibration/README.md)


def highest_pp_register(stdout):
    """Highest $N in lima's PP disassembly (the codegen block), plus one.

    A branch that compares against a constant carries a register field the
    hardware ignores, and lima leaves it unset: on a few spilling shaders it
    disassembles as e.g. `branch.eq $8.x ^const0.x`, a different number from
    run to run. Such out-of-file numbers on branch lines are not registers the
    shader uses, so they are left out, which keeps the column deterministic."""
    block = stdout.split("========ppir codegen========", 1)
    if len(block) < 2:
        return ""
    code = block[1].split("-----------------------", 1)[0]
    registers = []
    for line in code.splitlines():
        numbers = [int(n) for n in re.findall(r"\$(\d+)", line)]
        if line.lstrip().startswith("branch"):
            numbers = [n for n in numbers if n < PP_REGISTER_FILE]
        registers += numbers
    return str(max(registers) + 1) if registers else "0"


def first_error(stdout, stderr):
    """The compiler's own message: the first line that says error/unsupported,
    else the last line it printed. One line, so the CSV stays readable."""
    lines = [l.strip() for l in (stderr + "\n" + stdout).splitlines() if l.strip()]
    lines = [l for l in lines if not l.startswith("SHADER-DB:")]
    for line in lines:
        if re.search(r"error|unsupported|assert|failed|abort", line, re.IGNORECASE):
            return line[:300]
    return lines[-1][:300] if lines else ""


class Job:
    """One shader (with one variant) to compile: where its ESSL text comes from."""

    def __init__(self, set_name, source, stage, variant="", defines=(), include_dirs=(),
                 prep=(), route="direct", spirv_args=()):
        self.set_name = set_name
        self.source = source
        self.stage = stage
        self.variant = variant
        self.defines = list(defines)
        self.include_dirs = list(include_dirs)
        self.prep = list(prep)
        self.route = route  # direct | preprocess | spirv
        self.spirv_args = list(spirv_args)


def run_tool(args, timeout, env=None, cwd=None):
    try:
        done = subprocess.run(args, capture_output=True, text=True, errors="replace",
                              timeout=timeout, env=env, cwd=cwd)
        return done.returncode, done.stdout, done.stderr
    except subprocess.TimeoutExpired as expired:
        out = expired.stdout.decode(errors="replace") if isinstance(expired.stdout, bytes) else (expired.stdout or "")
        return None, out, ""


def prepared_text(job, text):
    """The manifest's text preparation steps, as corpus/README.md describes them."""
    for step in job.prep:
        name = step["step"] if isinstance(step, dict) else step
        if name.startswith("prepend_version:"):
            text = f"#version {name.split(':', 1)[1]}\n" + text
        elif name == "angle_includes":
            text = re.sub(r"#include\s*<([^>]+)>", r'#include "\1"', text)
        elif name == "include_ext":
            text = re.sub(r"^(#version[^\n]*\n)",
                          r"\1#extension GL_GOOGLE_include_directive : require\n", text,
                          count=1, flags=re.MULTILINE)
        elif name == "version_300_to_310":
            text = text.replace("#version 300 es", "#version 310 es")
    return text


def copy_includes_with_angle_fix(job, scratch):
    """angle_includes applies to the included files too: copy the include
    folders into the scratch folder with <x> rewritten, and use the copies."""
    if not any((s["step"] if isinstance(s, dict) else s) == "angle_includes" for s in job.prep):
        return job.include_dirs
    copies = []
    for index, folder in enumerate(job.include_dirs):
        copy = os.path.join(scratch, f"inc{index}")
        os.makedirs(copy, exist_ok=True)
        for name in os.listdir(folder):
            path = os.path.join(folder, name)
            if os.path.isfile(path):
                with open(path, encoding="utf-8", errors="replace") as f:
                    fixed = re.sub(r"#include\s*<([^>]+)>", r'#include "\1"', f.read())
                with open(os.path.join(copy, name), "w", encoding="utf-8") as f:
                    f.write(fixed)
        copies.append(copy)
    return copies


def essl_for_mesa(job, scratch, timeout, es_version):
    """(ESSL text the standalone front ends read, None) or (None, error).
    es_version is what SPIR-V goes back to: 100 for lima (a GLES 2 GPU, whose
    front end crashes on ES 3.00 constructs), 300 for the others."""
    with open(job.source, encoding="utf-8", errors="replace") as f:
        text = prepared_text(job, f.read())
    if job.route == "direct":
        # The front ends read a file without #version as desktop GLSL 1.10
        # (lima's context); the shaders are ES 1.00 by the ES rules.
        if not re.search(r"^\s*#\s*version", text, re.MULTILINE):
            text = "#version 100\n" + text
        return text, None

    include_dirs = copy_includes_with_angle_fix(job, scratch)
    prepared = os.path.join(scratch, "prepared." + job.stage)
    with open(prepared, "w", encoding="utf-8") as f:
        f.write(text)
    flags = [f"-I{d}" for d in include_dirs] + [f"-D{d}" for d in job.defines]

    if job.route == "preprocess":
        # glslangValidator -E resolves #include and -D; Mesa's preprocessor
        # then sees one self-contained file.
        rc, out, err = run_tool(["glslangValidator", "-E", "-S", job.stage, *flags, prepared],
                                timeout)
        if rc != 0:
            return None, "preprocessing failed: " + first_error(out, err)
        lines = [l for l in out.splitlines()
                 if not l.startswith("#line") and "GL_GOOGLE_include_directive" not in l
                 and "GL_GOOGLE_cpp_style_line_directive" not in l]
        return "\n".join(lines) + "\n", None

    # route == "spirv": GLSL -> SPIR-V (as the manifest compiles it) -> ESSL 3.00.
    spv = os.path.join(scratch, "shader.spv")
    rc, out, err = run_tool(["glslangValidator", *job.spirv_args, "-S", job.stage, *flags,
                             "-o", spv, prepared], timeout)
    if rc != 0:
        return None, "glslangValidator failed: " + first_error(out, err)
    essl = os.path.join(scratch, "cross." + job.stage)
    rc, out, err = run_tool(["spirv-cross", "--es", "--version", str(es_version), spv,
                             "--output", essl], timeout)
    if rc != 0:
        return None, "spirv-cross failed: " + first_error(out, err)
    with open(essl, encoding="utf-8", errors="replace") as f:
        return f.read(), None


def compile_job(job, targets, compilers, timeout, path_base):
    rel = os.path.relpath(os.path.abspath(job.source), path_base)
    base = {"set": job.set_name, "path": rel, "variant": job.variant, "stage": job.stage}
    rows = []
    wanted = [t for t in targets if job.stage in TARGETS[t][2]]
    if not wanted:
        return rows
    scratch = tempfile.mkdtemp(prefix="refcc-")
    try:
        prepared = {}  # ES version -> (shader file, error)
        for target in wanted:
            version = 100 if target.startswith("lima") else 300
            if version not in prepared:
                text, error = essl_for_mesa(job, scratch, timeout, version)
                shader = None
                if text is not None:
                    # The compilers take the stage from the extension
                    # (.vert/.frag only).
                    shader = os.path.join(scratch, f"es{version}", "shader." + job.stage)
                    os.makedirs(os.path.dirname(shader), exist_ok=True)
                    with open(shader, "w", encoding="utf-8") as f:
                        f.write(text)
                prepared[version] = (shader, error)
            shader, error = prepared[version]
            if shader is None:
                rows.append({**base, "target": target, "status": "rejected", "error": error})
                continue
            exe, extra, _ = TARGETS[target]
            env = dict(os.environ)
            if target == "lima-pp":
                env["LIMA_STANDALONE_PP_DISASM"] = "1"
            rc, out, err = run_tool([os.path.join(compilers, exe), *extra, shader], timeout,
                                    env=env, cwd=os.path.dirname(shader))
            row = {**base, "target": target}
            match = None
            for line in err.splitlines():
                match = match or SHADERDB_LINE.search(line)
            if rc is None:
                row.update(status="timeout", error=f"no result after {timeout} s")
            elif rc == 0 and match:
                row.update(status="ok", shaderdb_stage=match.group(1))
                row.update(parse_shaderdb(match.group(2)))
                if target == "lima-pp":
                    row["pp_regs"] = highest_pp_register(out)
            elif rc < 0 or rc in (134, 136, 139):
                row.update(status="crash", error=first_error(out, err) or f"signal {-rc}")
            else:
                row.update(status="rejected", error=first_error(out, err) or f"exit {rc}")
            rows.append(row)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    return rows


def jobs_from_paths(paths, set_name):
    jobs = []
    for path in paths:
        files = [path]
        if os.path.isdir(path):
            files = [os.path.join(d, n) for d, _, names in os.walk(path) for n in names]
        for file in sorted(files):
            stage = STAGE_OF_EXTENSION.get(os.path.splitext(file)[1])
            if stage:
                name = set_name or os.path.basename(os.path.dirname(os.path.abspath(file)))
                jobs.append(Job(name, file, stage))
    return jobs


def spirv_args_of(command):
    """The SPIR-V flags of the manifest's exact command (-V/-G, --target-env, auto-map)."""
    words = command.split()
    keep = []
    for i, word in enumerate(words):
        if word in ("-V", "-G", "--auto-map-locations", "--auto-map-bindings"):
            keep.append(word)
        elif word == "--target-env" and i + 1 < len(words):
            keep += [word, words[i + 1]]
    return keep


def jobs_from_manifest(manifest_path, set_filter):
    with open(manifest_path, encoding="utf-8") as f:
        manifest = json.load(f)
    root = os.path.dirname(os.path.abspath(manifest_path))
    jobs = []
    for entry in manifest["files"]:
        if entry.get("role") != "shader" or entry.get("stage") not in ("vert", "frag"):
            continue
        if not entry.get("compiles"):
            continue  # glslang rejects it too (e.g. pixel local storage)
        set_name = entry["path"].split("/", 1)[0]
        if set_filter and set_name not in set_filter:
            continue
        needs = entry.get("needs") or {}
        language = entry.get("language", "")
        command = (entry.get("compile") or {}).get("command", "")
        if "-V" in command.split() or "-G" in command.split():
            route, spirv = "spirv", spirv_args_of(command)
        elif needs.get("include_dirs") or needs.get("defines"):
            route, spirv = "preprocess", []
        else:
            route, spirv = "direct", []
        if route == "direct" and not language.startswith("glsl es"):
            route, spirv = "spirv", ["-V", "--target-env", "vulkan1.0"]
        include_dirs = [os.path.join(root, d) for d in needs.get("include_dirs", [])]
        source = os.path.join(root, entry["path"])
        variants = entry.get("variants") or []
        if not variants:
            jobs.append(Job(set_name, source, entry["stage"], " ".join(needs.get("defines", [])),
                            needs.get("defines", []), include_dirs, needs.get("prep", []),
                            route, spirv))
        for variant in variants:
            defines = variant.get("defines") or variant.get("define_set") or []
            if isinstance(defines, dict):
                defines = [f"{k}={v}" for k, v in defines.items()]
            jobs.append(Job(set_name, source, entry["stage"], " ".join(defines), defines,
                            include_dirs, needs.get("prep", []), route, spirv))
    return jobs


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("inputs", nargs="*", help="shader files or folders")
    parser.add_argument("--manifest", help="a corpus manifest.json instead of inputs")
    parser.add_argument("--only-sets", default="",
                        help="with --manifest: comma-separated top folders to keep")
    parser.add_argument("-o", "--output", required=True, help="CSV to write")
    parser.add_argument("--compilers",
                        default=os.path.join(os.environ.get("REFCC_DIR", "/var/tmp/tierlint-refcc"),
                                             "bin"),
                        help="folder of the built compilers (default $REFCC_DIR/bin)")
    parser.add_argument("--targets", default=",".join(DEFAULT_TARGETS),
                        help=f"comma-separated, of {', '.join(TARGETS)}")
    parser.add_argument("--set", default="", help="`set` column (default: the shader's folder)")
    parser.add_argument("--paths-relative-to", default="",
                        help="folder the `path` column is relative to (default: the CSV's, "
                             "which is what calibrate expects)")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--timeout", type=float, default=60.0, help="seconds per compile")
    args = parser.parse_args()

    targets = [t for t in args.targets.split(",") if t]
    unknown = [t for t in targets if t not in TARGETS]
    if unknown:
        parser.error(f"unknown target(s) {', '.join(unknown)}; known: {', '.join(TARGETS)}")
    for exe in {TARGETS[t][0] for t in targets}:
        if not os.access(os.path.join(args.compilers, exe), os.X_OK):
            parser.error(f"{os.path.join(args.compilers, exe)} not found: run build.sh first")
    if args.manifest:
        jobs = jobs_from_manifest(args.manifest, [s for s in args.only_sets.split(",") if s])
    elif args.inputs:
        jobs = jobs_from_paths(args.inputs, args.set)
    else:
        parser.error("give shader files/folders or --manifest")
    path_base = os.path.abspath(args.paths_relative_to or os.path.dirname(os.path.abspath(args.output)))

    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        results = list(pool.map(lambda j: compile_job(j, targets, args.compilers, args.timeout,
                                                      path_base), jobs))
    rows = [row for rows in results for row in rows]
    # Same input, same bytes: rows in job order (sorted paths), targets in the
    # order given.
    with open(args.output, "w", newline="", encoding="utf-8") as f:
        writer = csv.DictWriter(f, fieldnames=COLUMNS, lineterminator="\n")
        writer.writeheader()
        for row in rows:
            writer.writerow({c: row.get(c, "") for c in COLUMNS})
    statuses = {}
    for row in rows:
        statuses[row["status"]] = statuses.get(row["status"], 0) + 1
    print(f"{len(jobs)} shaders, {len(rows)} rows: "
          + ", ".join(f"{n} {s}" for s, n in sorted(statuses.items())), file=sys.stderr)


if __name__ == "__main__":
    main()
