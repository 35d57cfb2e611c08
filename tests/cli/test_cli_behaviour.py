"""Exit codes, bad input that does not stop the run, determinism, and the commands."""
import os

from cli_util import SOURCE, check, finish, run, run_json, temp_dir

tmp = temp_dir()
bad = os.path.join(tmp, "bad.frag")
with open(bad, "w") as f:
    f.write("#version 100\nprecision mediump float;\nvoid main() {\n  gl_FragColor = vec4(x);\n}\n")
good = "shaders/brdf/old_school_blinn_phong.frag"  # as reported: relative to the working folder

# A compile error: file:line: error, exit 2, the other input still reported.
rc, report, err = run_json("analyze", bad, good, "--format", "json")
check(rc == 2, f"a compile error exits 2 (got {rc})")
check(f"{bad}:4:" in err and "error:" in err, f"the error names file and line: {err!r}")
statuses = {e["file"]: e["status"] for e in report["inputs"]}
check(statuses.get(bad) == "error", "the bad input is marked error")
check(statuses.get(good) == "ok", "the good input is still analyzed")

# Missing file: a message naming it, exit 2.
rc, _, err = run("analyze", os.path.join(tmp, "missing.frag"))
check(rc == 2 and "missing.frag" in err, "a missing file exits 2 and is named")

# Usage errors exit 2.
rc, _, _ = run("analyze", good, "--gpu", "no-such-gpu")
check(rc == 2, "an unknown GPU id exits 2")
rc, _, _ = run("analyze", good, "--format", "yaml")
check(rc == 2, "a bad option value exits 2")

# List options take one value each, as a compiler's -D and -I do: the path after
# them is still a path, and repeating the option adds values.
rc, report, err = run_json("analyze", "--gpu", "mali-400-mp", good, "-D", "UNUSED=1", bad,
                           "--format", "json")
check({e["file"] for e in report["inputs"]} == {good, bad} and
      [m["id"] for m in report["models"]] == ["mali-400-mp"],
      f"--gpu ID and -D X take one value and leave the paths after them alone: {err!r}")
rc, report, _ = run_json("analyze", good, "--gpu", "mali-400-mp", "--gpu", "sgx-54x,g6x30",
                         "--format", "json")
check([m["id"] for m in report["models"]] == ["mali-400-mp", "sgx-54x", "g6x30"],
      "--gpu repeats and takes comma-separated ids")

# A diagnostic that every variant of a file gives is printed once; one that only
# some variants give names them.
everywhere = os.path.join(tmp, "everywhere.frag")
fast_only = os.path.join(tmp, "fast_only.frag")
with open(everywhere, "w") as f:
    f.write("#version 100\n#pragma multi_compile _ FAST\nprecision mediump float;\nvoid main() {\n"
            "  gl_FragColor = vec4(everywhere);\n#ifdef FAST\n  gl_FragColor *= 0.5;\n#endif\n}\n")
with open(fast_only, "w") as f:
    f.write("#version 100\n#pragma multi_compile _ FAST\nprecision mediump float;\nvoid main() {\n"
            "  gl_FragColor = vec4(1.0);\n"
            "#ifdef FAST\n  gl_FragColor = vec4(fast_only);\n#endif\n}\n")
rc, _, err = run("analyze", everywhere, fast_only, "--gpu", "mali-400-mp", "--format", "json")
check(rc == 2 and err.count("'everywhere'") == 1 and "(2 of 2)" not in err,
      f"an error every variant gives is printed once, without a variant note: {err!r}")
check(err.count("'fast_only'") == 1 and "in variant FAST (1 of 2)" in err,
      f"an error only one variant gives names that variant: {err!r}")

# Each input's .tierlint.json chooses the GPUs it is judged on: the run scores the
# union, findings of A only on A's GPUs; a folder argument finds the config in it.
import shutil  # noqa: E402
for name, gpu in (("A", "g6x30"), ("B", "mali-400-mp")):
    os.makedirs(os.path.join(tmp, "cfg", name))
    shutil.copy(os.path.join(SOURCE, "shaders/fp16/ggx_unclamped_mediump.frag"),
                os.path.join(tmp, "cfg", name, "w.frag"))
    with open(os.path.join(tmp, "cfg", name, ".tierlint.json"), "w") as f:
        f.write('{"models": ["%s"]}' % gpu)
rc, report, err = run_json("analyze", "A", "--format", "json", cwd=os.path.join(tmp, "cfg"))
check([m["id"] for m in report["models"]] == ["g6x30"],
      f"a folder argument's own config chooses its models: {err!r}")
rc, report, err = run_json("lint", "B/w.frag", "A/w.frag", "--format", "json", "--fail-on", "never",
                           cwd=os.path.join(tmp, "cfg"))
check(sorted(m["id"] for m in report["models"]) == ["g6x30", "mali-400-mp"],
      "two configs: the run scores the union of their models")
judged = {(f["file"], m) for f in report["findings"] for m in f["models"]}
check(judged and all((file, m) in {("A/w.frag", "g6x30"), ("B/w.frag", "mali-400-mp")}
                     for file, m in judged),
      f"each input is judged only on its config's models: {sorted(judged)}")
rc, report, err = run_json("lint", "B/w.frag", "A/w.frag", "--gpu", "sgx-54x", "--format", "json",
                           "--fail-on", "never", cwd=os.path.join(tmp, "cfg"))
check({m for f in report["findings"] for m in f["models"]} == {"sgx-54x"},
      "--gpu on the command line overrides every config's models")

# One spelling per file: ./x, a//x and the absolute path below the working folder
# all report as the relative path, with the same fingerprints (baselines hold).
epsilon = "shaders/fp16/epsilon_1e5.frag"
spellings = ["./" + epsilon, "shaders//fp16/epsilon_1e5.frag", os.path.join(SOURCE, epsilon)]
seen = []
for spelling in spellings + [epsilon]:
    rc, report, _ = run_json("lint", spelling, "--format", "json", "--fail-on", "never")
    seen.append(({e["file"] for e in report["inputs"]},
                 sorted(f["fingerprint"] for f in report["findings"])))
check(all(s == ({epsilon}, seen[-1][1]) for s in seen),
      f"every spelling of a path reports as {epsilon} with the same fingerprints: {seen}")
rc, report, _ = run_json("analyze", epsilon, "./" + epsilon, "--format", "json")
check(len(report["inputs"]) == 1, "a file named twice is analyzed once")
# Outside the working folder: an absolute file URI in SARIF, never %SRCROOT%-relative "../x".
rc, sarif, _ = run_json("lint", os.path.join("..", epsilon), "--format",
                        "sarif", "--fail-on", "never", cwd=os.path.join(SOURCE, "shaders"))
uris = {loc["physicalLocation"]["artifactLocation"].get("uri")
        for r in sarif["runs"][0]["results"] for loc in r["locations"]}
check(uris == {"fp16/epsilon_1e5.frag"}, f"a path below the working folder is relative: {uris}")
rc, sarif, _ = run_json("lint", os.path.join(SOURCE, epsilon), "--format", "sarif", "--fail-on",
                        "never", cwd=tmp)
locations = [loc["physicalLocation"]["artifactLocation"]
             for r in sarif["runs"][0]["results"] for loc in r["locations"]]
check(locations and all(a["uri"].startswith("file:///") and "uriBaseId" not in a
                        for a in locations),
      f"a file outside the working folder has an absolute file URI: {locations[:1]}")
check("originalUriBaseIds" not in sarif["runs"][0],
      "without --sarif-root, SARIF says nothing of where %SRCROOT% is (the checkout)")

# --sarif-root: run in a subfolder of the repository, the URIs are still relative
# to its root (code scanning maps them to the files), and the run says where that is.
outside = os.path.join(tmp, "outside.frag")
shutil.copy(os.path.join(SOURCE, epsilon), outside)
subfolder = os.path.join(SOURCE, "shaders")
rc, sarif, _ = run_json("lint", os.path.join("fp16", "epsilon_1e5.frag"), outside, "--format",
                        "sarif", "--fail-on", "never", "--sarif-root", "..", cwd=subfolder)
run0 = sarif["runs"][0]
check(run0.get("originalUriBaseIds") == {"%SRCROOT%": {"uri": "file://" + os.path.realpath(SOURCE) + "/"}},
      f"--sarif-root: originalUriBaseIds gives the root as a file URI: {run0.get('originalUriBaseIds')}")
locations = [loc["physicalLocation"]["artifactLocation"]
             for r in run0["results"] for loc in r["locations"]]
inside = [a for a in locations if "uriBaseId" in a]
check(inside and all(a == {"uri": epsilon, "uriBaseId": "%SRCROOT%"} for a in inside),
      f"--sarif-root: a file below the root is relative to it, not to the working folder: "
      f"{inside[:1]}")
check([a for a in locations if "uriBaseId" not in a] and
      all(a == {"uri": "file://" + outside} for a in locations if "uriBaseId" not in a),
      f"--sarif-root: a file outside the root keeps its absolute file URI: {locations}")
# render of the saved report: the same, the report's paths taken from the working folder.
saved = os.path.join(tmp, "sub.json")
run("lint", os.path.join("fp16", "epsilon_1e5.frag"), outside, "--format", "json", "--fail-on",
    "never", "-o", saved, cwd=subfolder)
rc, rendered, _ = run_json("render", saved, "--format", "sarif", "--sarif-root", "..",
                           cwd=subfolder)
check(rendered == sarif, "render --sarif-root of the saved report equals lint --sarif-root")
rc, _, err = run("lint", epsilon, "--sarif-root", ".")
check(rc == 2 and "--sarif-root is for --format sarif" in err,
      f"--sarif-root without --format sarif is refused: {rc} {err.strip()}")
rc, _, err = run("lint", epsilon, "--format", "sarif", "--sarif-root", os.path.join(tmp, "nope"))
check(rc == 2 and "--sarif-root takes an existing folder" in err,
      f"a --sarif-root that is no folder is refused: {rc} {err.strip()}")

# --stage is for names that do not say: a .vert in the folder stays a vertex shader.
rc, report, err = run_json("analyze", "shaders/brdf", "--stage", "frag", "--format", "json")
stages = {e["file"]: e["stage"] for e in report["inputs"]}
check(rc == 0 and stages.get("shaders/brdf/standard.vert") == "vertex",
      f"--stage does not override a .vert's stage: rc {rc}, {err[:200]!r}")

# A folder without shaders is an error (a wrong path in CI must not pass).
os.makedirs(os.path.join(tmp, "empty"))
rc, _, err = run("lint", os.path.join(tmp, "empty"))
check(rc == 2 and "no shader files in this folder" in err, f"an empty folder exits 2: {err!r}")

# Command-line shapes wrapper scripts produce: options before the path with no
# subcommand (= lint), a repeated option (the last wins), spaces after commas.
rc, out_text, err = run("--gpu", "g6x30", "-q", epsilon, "--fail-on", "never")
check(rc == 0 and "[" in out_text and "g6x30" in out_text,
      f"`tierlint OPTIONS PATH` lints: rc {rc} {err[:200]!r}")
rc, _, err = run("lint", epsilon, "--tier", "low", "--fail-on", "error", "--fail-on", "never")
check(rc == 0, f"a repeated --fail-on: the last value wins (rc {rc}, {err[:200]!r})")
rc, report, err = run_json("analyze", epsilon, "--gpu", "g6x30, mali-400-mp", "--format", "json")
check(rc == 0 and [m["id"] for m in report["models"]] == ["g6x30", "mali-400-mp"],
      f"--gpu 'a, b' ignores the space after the comma: {err[:200]!r}")

# The summary's worst variant per tier is never on a GPU that cannot run it
# (proposed.frag is ES 3.00: no low-tier GPU runs it).
rc, out_text, _ = run("lint", "shaders/brdf/proposed.frag", "--fail-on", "never")
check("worst low-tier" not in out_text and "worst high-tier variant" in out_text,
      f"the summary skips GPUs that cannot run the shader: {out_text[-400:]!r}")

# --exclude as in .gitignore: a bare name matches any name in the path, a pattern
# with '/' the path or a leading folder; explicitly named files are excluded too.
rc, report, _ = run_json("analyze", "shaders", epsilon, "--exclude", "*.vert", "--exclude", "brdf",
                         "--exclude", "shaders/cube_lod", "--exclude", "*1e5*", "--format", "json")
check(rc == 0 and sorted({e["file"] for e in report["inputs"]}) ==
      ["shaders/fp16/epsilon_1e4.frag", "shaders/fp16/ggx_clamped_mediump.frag",
       "shaders/fp16/ggx_unclamped_mediump.frag"],
      f"--exclude leaves out matching files: {sorted({e['file'] for e in report['inputs']})}")
# A saved report with a failed input renders as the run did: exit 2 and the
# same diagnostics on stderr (a CI step that renders the artifact must fail too).
saved = os.path.join(tmp, "failed.json")
missing = os.path.join(tmp, "missing.frag")
rc, _, run_err = run("lint", everywhere, fast_only, good, missing, "--gpu", "mali-400-mp",
                     "--format", "json", "--fail-on", "never", "--no-cache", "-o", saved)
check(rc == 2, f"lint with failed inputs exits 2 (got {rc})")
for fmt in ("text", "matrix", "sarif"):
    rc, _, err = run("render", saved, "--format", fmt)
    check(rc == 2, f"render --format {fmt} of a report with a failed input exits 2 (got {rc})")
    check(err == run_err, f"render --format {fmt} prints the run's diagnostics:\n{err}\nwanted:\n{run_err}")
page = os.path.join(tmp, "failed.html")
rc, _, err = run("html", saved, "-o", page)
# Then one warning: the shaders in tmp are outside the source root (the working
# folder), so the page does not embed them (tests/cli/test_source_root.py).
extra = err[len(run_err):].splitlines() if err.startswith(run_err) else [err]
check(rc == 2 and err.startswith(run_err) and os.path.getsize(page) > 0 and len(extra) == 1 and
      "outside the source root" in extra[0] and everywhere in extra[0],
      f"html of a report with a failed input writes the page, says what failed, exits 2 ({rc}): {extra}")
clean = os.path.join(tmp, "clean.json")
run("lint", good, "--format", "json", "--fail-on", "never", "-o", clean, check_rc=0)
rc, _, err = run("render", clean)
check(rc == 0 and err == "", f"render of a clean report exits 0 quietly (got {rc}: {err!r})")

# compare --baseline is the shader that costs 100%: a JSON report there, or a
# baseline that does not compile, is refused before any table is printed.
brdf_baseline = "shaders/brdf/baseline_normalized_blinn_phong.frag"
rc, out, err = run("compare", "shaders/brdf", "--baseline", clean)
check(rc == 2 and out == "" and clean in err and "JSON report" in err and "tierlint diff" in err,
      f"compare --baseline REPORT.json is refused up front, pointing at diff: {rc} {out[:200]!r} {err!r}")
rc, out, err = run("compare", "shaders/brdf", "--baseline", bad)
check(rc == 2 and out == "" and f"{bad}:4:" in err and "baseline" in err,
      f"a baseline that does not compile is refused before the table: {rc} {out[:200]!r} {err!r}")
rc, out, _ = run("compare", "shaders/brdf", "--baseline", brdf_baseline, "--gpu", "mali-400-mp")
check(rc == 0 and "100%" in out, "compare with a shader baseline still prints the table")

# lint --baseline is an earlier JSON report (known findings are dropped): a
# shader there changes no finding, so text and SARIF refuse it rather than
# ignore it; JSON keeps its percent_of_baseline (the HTML report's chart).
# Each command's --help says what --baseline is there.
for fmt in ("text", "sarif"):
    rc, out, err = run("lint", "shaders/fp16", "--baseline", "shaders/fp16/epsilon_1e5.frag",
                       "--format", fmt)
    check(rc == 2 and out == "" and "epsilon_1e5.frag" in err and "JSON report" in err and
          "compare" in err, f"lint --format {fmt} --baseline SHADER is refused with the reason: {rc} {err!r}")
rc, with_percent, _ = run_json("lint", "shaders/fp16", "--baseline", "shaders/fp16/epsilon_1e5.frag",
                               "--format", "json", "--fail-on", "never")
check(rc == 0 and all("percent_of_baseline" in g for e in with_percent["inputs"] for g in e["gpus"]),
      f"lint --format json --baseline SHADER gives percent_of_baseline (exit {rc})")
rc, linted_all, _ = run_json("lint", "shaders/fp16", "--format", "json", "--fail-on", "never")
known = os.path.join(tmp, "known.json")
run("lint", "shaders/fp16", "--format", "json", "--fail-on", "never", "-o", known)
rc, linted_new, _ = run_json("lint", "shaders/fp16", "--format", "json", "--baseline", known)
check(rc == 0 and linted_all["findings"] and not linted_new["findings"],
      f"lint --baseline REPORT.json drops the known findings (exit {rc})")
for command, wanted in (("lint", "report"), ("compare", "100%"), ("analyze", "100%")):
    rc, out, _ = run(command, "--help")
    line = next((l for l in out.splitlines() if l.strip().startswith("--baseline")), "")
    check(wanted in line, f"{command} --help says what --baseline is there: {line.strip()!r}")

# Text tables: every row as wide as its header, however long the labels (the
# label column is as wide as the longest label), and a variant identical to
# another shows that variant's numbers on every GPU.


def tables(text):
    """The tables of a text output: runs of lines from a header to a blank line."""
    blocks, block = [], []
    for line in text.splitlines() + [""]:
        if line.strip():
            block.append(line)
        elif block:
            blocks.append(block)
            block = []
    found = []
    for b in blocks:
        header = next((i for i, l in enumerate(b) if l.split()[-1] in ("mali-400-mp", "tegra-k1")), None)
        if header is not None and len(b) > header + 1:
            found.append(b[header:])
    return found


rc, out, _ = run("compare", "shaders/brdf", "--baseline", brdf_baseline,
                 "--gpu", "mali-400-mp,sgx-54x,g6x30,tegra-k1")
found = tables(out)
check(rc == 0 and len(found) == 2, f"compare prints two tables: {out[:300]!r}")
check(any(len(l.split("  ")[0]) > 60 for t in found for l in t[1:]),
      "the BRDF labels run past 60 characters (the case being tested)")
for t in found:
    widths = {len(l) for l in t}
    check(len(widths) == 1, f"compare rows are as wide as the header: {sorted(widths)}\n" + "\n".join(t[:3]))
axes = os.path.join(tmp, "var.frag")
with open(axes, "w") as f:
    f.write("#version 100\nprecision mediump float;\nuniform sampler2D t;\nvarying vec2 uv;\n"
            "void main() { gl_FragColor = texture2D(t, uv) * 0.5; }\n")
rc, out, _ = run("analyze", axes, "--gpu", "g6x30,mali-400-mp", "--variant", "_,UNUSED", "--no-cache")
rows = tables(out)[0] if tables(out) else []
check(rc == 0 and len(rows) == 3, f"analyze prints the header and two variant rows: {out!r}")
if len(rows) == 3:
    check(len({len(l) for l in rows}) == 1, f"the identical variant's row is aligned:\n{out}")
    check(rows[2].startswith(axes + " [UNUSED]") and rows[1].split()[1:] == rows[2].split()[2:],
          f"the identical variant shows its twin's numbers on every GPU:\n{out}")

# An output that cannot be written says which path and why, whichever command.
nowhere = os.path.join(tmp, "no_such_dir", "x")
for args in (("analyze", good), ("lint", good, "--fail-on", "never"), ("render", clean),
             ("merge", clean), ("html", clean)):
    rc, _, err = run(*args, "-o", nowhere)
    check(rc == 2 and nowhere in err and "no_such_dir" in err and "does not exist" in err,
          f"{args[0]} -o into a missing folder names the path and the reason: {err!r}")
readonly = os.path.join(tmp, "a_file")
with open(readonly, "w") as f:
    f.write("")
rc, _, err = run("analyze", good, "-o", os.path.join(readonly, "x"))
check(rc == 2 and "Not a directory" in err, f"-o under a file gives the system's reason: {err!r}")

# A loop of unknown trip count is counted once: the matrix marks the number a floor.
loop = os.path.join(tmp, "loop.frag")
with open(loop, "w") as f:
    f.write("#version 300 es\nprecision mediump float;\nuniform int uN;\nuniform sampler2D uT;\n"
            "in vec2 v;\nout vec4 o;\nvoid main() {\n  vec4 c = vec4(0.0);\n"
            "  for (int i = 0; i < uN; ++i) c += texture(uT, v * float(i));\n  o = c;\n}\n")
rc, out_text, _ = run("analyze", loop, epsilon, "--gpu", "g6x30")
rows = {line.split()[0]: line.split()[1] for line in out_text.splitlines()[1:3]}
check(rows.get(loop, "").endswith("+") and not rows.get(epsilon, "+").endswith("+") and
      "+ = at least: a loop with an unknown trip count" in out_text,
      f"the matrix marks a cost with an unknown-trip loop as a floor: {out_text!r}")

# Determinism: the same input gives byte-identical output.
outputs = [run("analyze", "shaders", "--format", "json")[1] for _ in range(2)]
check(outputs[0] == outputs[1], "analyze JSON is byte-identical across runs")
outputs = [run("lint", "shaders", "--format", "sarif", "--fail-on", "never")[1] for _ in range(2)]
check(outputs[0] == outputs[1], "SARIF is byte-identical across runs")

# models lists every bundled model file, and so every family of the seed's tables.
rc, models, _ = run_json("models", "--format", "json")
ids = {m["id"] for m in models}
bundled = {f[:-len(".json")] for f in os.listdir(os.path.join(SOURCE, "gpu_models"))
           if f.endswith(".json") and f != "tiers.json"}
check(ids == bundled, f"models lists the files of gpu_models/: {sorted(ids ^ bundled)} differ")
for wanted in ["sgx-535", "sgx-54x", "sgx-554", "g6x30", "g6x50", "tegra-2", "tegra-3", "tegra-4",
               "tegra-k1", "tegra-x1", "adreno-2xx", "adreno-305", "adreno-3x0", "adreno-4x0",
               "mali-400-mp", "mali-t604", "mali-t628", "mali-t760"]:
    check(wanted in ids, f"models lists {wanted}")

# --tier selects models of that tier only.
rc, report, _ = run_json("analyze", good, "--tier", "low", "--format", "json")
check(all(m["tier"] == "low" for m in report["models"]) and report["models"], "--tier low")

# report writes one file per model plus index.json.
out = os.path.join(tmp, "out")
rc, _, err = run("report", "shaders/brdf", "--out", out, "-q")
check(rc == 0, f"report exits 0 (got {rc})")
check(f"wrote {len(bundled)} model reports and index.json to {out}/" in err, f"report says where: {err!r}")
files = set(os.listdir(out))
check("index.json" in files, "report writes index.json")
check(all(f"{m}.json" in files for m in ids), "report writes a file per model")
check(not any(f.endswith(".tmp") for f in files), "no temporary files left")

# lint exit policy: errors fail by default, --fail-on never passes.
# (An over-budget estimate is an error once the shader's coverage is declared.)
shutil.copytree(os.path.join(SOURCE, "shaders"), os.path.join(tmp, "covered"))
covered = os.path.join(tmp, "covered", "brdf", "old_school_blinn_phong.frag")
with open(covered) as f:
    covered_text = f.read()
with open(covered, "w") as f:
    f.write(covered_text + "// tierlint: coverage(1.0)\n")
# (The copy's includes are outside this checkout: --include-root allows them.)
rc, out_text, _ = run("lint", covered, "--tier", "mid", "--include-root", tmp)
check(rc == 1, f"an error-level finding exits 1 (got {rc})")
check("[tier-budget-exceeded]" in out_text, "findings print with their rule id")

# A GPU that cannot run the shader (ES 3.00 on the ES 2.0 mid tier) gets the
# incompatibility and nothing else: its cost findings would be noise; its
# scores stay, marked with the reason.
rc, es3_on_es2, _ = run_json("lint", "shaders/brdf/proposed.frag", "--tier", "mid", "--format", "json")
check(rc == 1, f"an ES 3.00 shader on ES 2.0 GPUs exits 1 (got {rc})")
es2 = {"mali-400-mp", "sgx-54x", "tegra-3"}
judged = {"essl-version-unsupported", "cube-lod-unsupported"}
for f in es3_on_es2["findings"]:
    on_es2 = es2 & set(f["models"])
    check(not on_es2 or f["rule"] in judged,
          f"{f['rule']} at line {f['line']} is not reported on {sorted(on_es2)}, which cannot run the shader")
check(any(f["rule"] == "essl-version-unsupported" for f in es3_on_es2["findings"]),
      "essl-version-unsupported reports the ES 2.0 GPUs")
for entry in es3_on_es2["inputs"]:
    for g in entry.get("gpus", []):
        if g["id"] in es2:
            check(g["unsupported"] == "needs OpenGL ES 3.0; the GPU has 2.0",
                  f"{g['id']}'s score says why it cannot run the shader (got {g['unsupported']!r})")
        else:
            check(g["unsupported"] is None, f"{g['id']} runs the shader")
rc, _, _ = run("shaders/brdf/proposed.frag", "--tier", "mid", "--fail-on", "never")
check(rc == 0, "lint is the default command and --fail-on never exits 0")

# rules / explain.
rc, text, _ = run("rules")
check(rc == 0 and "tier-budget-exceeded" in text, "rules lists the rules")
rc, text, _ = run("explain", "pow-gamma-conversion")
check(rc == 0 and "## Why it costs on these GPUs" in text, "explain prints the docs")
rc, _, _ = run("explain", "no-such-rule")
check(rc == 2, "explain of an unknown rule exits 2")

finish("CLI behaviour")# --time-stages: where the time went, the compile workers' stages included, on
# stderr only (the report is the same bytes), the exit status unchanged.
vulkan = os.path.join(tmp, "stages.frag")
with open(vulkan, "w") as f:
    f.write("#version 450\nlayout(location = 0) out vec4 o;\nvoid main() { o = vec4(1.0); }\n")
plain_rc, plain_out, _ = run("analyze", good, vulkan, "--no-cache", "-j2", "--format", "json")
rc, out, err = run("analyze", good, vulkan, "--no-cache", "-j2", "--format", "json",
                   "--time-stages")
check(rc == plain_rc == 0 and out == plain_out,
      f"--time-stages changes neither the report nor the exit status (rc {rc}, {plain_rc})")
rows = {}
for line in err.splitlines():
    parts = line.split()
    if "calls" in parts:
        at = parts.index("calls")
        rows[" ".join(parts[:at - 1])] = (int(parts[at - 1]), float(parts[at + 1]))
check(rows.get("glslang parse", (0, 0))[0] >= 2 and rows.get("spirv-opt", (0, 0))[0] == 2,
      f"the workers' stages come back: a parse and an optimizer run per file: {err!r}")
check("analyses + scores + rules" in rows and "staged total" in err,
      f"the parent's stages and the total are printed: {err!r}")


