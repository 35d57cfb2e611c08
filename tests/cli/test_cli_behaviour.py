"""Exit codes, bad input that does not stop the run, determinism, and the commands."""
import os

from cli_util import SOURCE, check, finish, run, run_json, temp_dir

tmp = temp_dir()
bad = os.path.join(tmp, "bad.frag")
with open(bad, "w") as f:
    f.write("#version 100\nprecision mediump float;\nvoid main() {\n  gl_FragColor = vec4(x);\n}\n")
good = os.path.join(SOURCE, "shaders/brdf/old_school_blinn_phong.frag")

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

# Determinism: the same input gives byte-identical output.
outputs = [run("analyze", "shaders", "--format", "json")[1] for _ in range(2)]
check(outputs[0] == outputs[1], "analyze JSON is byte-identical across runs")
outputs = [run("lint", "shaders", "--format", "sarif", "--fail-on", "never")[1] for _ in range(2)]
check(outputs[0] == outputs[1], "SARIF is byte-identical across runs")

# models lists every family of the seed's tables.
rc, models, _ = run_json("models", "--format", "json")
ids = {m["id"] for m in models}
for wanted in ["sgx-535", "sgx-54x", "sgx-554", "g6x30", "g6x50", "tegra-2", "tegra-3", "tegra-4",
               "tegra-k1", "tegra-x1", "adreno-2xx", "adreno-305", "adreno-3x0", "adreno-4x0",
               "mali-400-mp", "mali-t604", "mali-t628", "mali-t760"]:
    check(wanted in ids, f"models lists {wanted}")

# --tier selects models of that tier only.
rc, report, _ = run_json("analyze", good, "--tier", "low", "--format", "json")
check(all(m["tier"] == "low" for m in report["models"]) and report["models"], "--tier low")

# report writes one file per model plus index.json.
out = os.path.join(tmp, "out")
rc, _, _ = run("report", "shaders/brdf", "--out", out)
check(rc == 0, f"report exits 0 (got {rc})")
files = set(os.listdir(out))
check("index.json" in files, "report writes index.json")
check(all(f"{m}.json" in files for m in ids), "report writes a file per model")
check(not any(f.endswith(".tmp") for f in files), "no temporary files left")

# lint exit policy: errors fail by default, --fail-on never passes.
rc, out_text, _ = run("lint", "shaders/brdf/old_school_blinn_phong.frag", "--tier", "mid")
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

finish("CLI behaviour")
