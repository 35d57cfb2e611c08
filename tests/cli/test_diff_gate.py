"""`diff OLD NEW --fail-above PCT` as a pull-request gate, and `lint --baseline`
on a run with more GPUs: what a reviewer is told must be what changed."""
import os
import re

from cli_util import check, finish, run, run_json, temp_dir

tmp = temp_dir()


def write(name, text):
    path = os.path.join(tmp, name)
    with open(path, "w") as f:
        f.write(text)
    return path


HEADER = "#version 300 es\nprecision highp float;\nin vec4 v;\nout vec4 o;\n"
shader = write("s.frag", HEADER + "void main() { o = v * v.yzwx; }\n")
light = os.path.join(tmp, "light.frag")
heavy = os.path.join(tmp, "heavy.frag")


def report(name, *paths, gpus):
    path = os.path.join(tmp, name)
    run("analyze", *paths, "--gpu", gpus, "--format", "json", "-o", path, "--no-cache", check_rc=0)
    return path


old = report("old.json", shader, gpus="sgx-535,mali-400-mp,g6x30")
write("s.frag", HEADER + "void main() { o = pow(v * v.yzwx, vec4(2.2)) / v.x; }\n")
write("light.frag", HEADER + "void main() { o = v; }\n")
body = "".join(f"  c = exp2(sin(c * {i}.5) + log2(abs(c) + 1.0));\n" for i in range(12))
write("heavy.frag", HEADER + "void main() {\n  vec4 c = v;\n" + body + "  o = c;\n}\n")
slower = report("slower.json", shader, gpus="sgx-535,mali-400-mp,g6x30")
slower_plus_light = report("light.json", shader, light, gpus="sgx-535,mali-400-mp,g6x30")
with_heavy = report("heavy.json", shader, heavy, gpus="sgx-535,mali-400-mp,tegra-k1")

# --- Models in one report only are named, not skipped silently.
rc, text, _ = run("diff", old, with_heavy)
check("models only in the old report (not compared): g6x30" in text and
      "models only in the new report (not compared): tegra-k1" in text,
      f"diff names the models only one report has:\n{text}")
rc, data, _ = run_json("diff", old, with_heavy, "--format", "json")
check(data["models_only_in_old"] == ["g6x30"] and data["models_only_in_new"] == ["tegra-k1"],
      f"diff --format json lists them too: {data['models_only_in_old']} {data['models_only_in_new']}")
check(not any(c["model"] in ("g6x30", "tegra-k1") for c in data["changes"]),
      "no change is reported on a model one report lacks")

# --- Rows over the threshold are marked; the closing line counts them; the exit follows.
rc, data, _ = run_json("diff", old, slower, "--format", "json")
percents = [c["percent"] for c in data["changes"]]
check(len(percents) == 3 and min(percents) > 0, f"the slower shader is slower on each model: {percents}")
threshold = sorted(percents)[1] - 0.05  # between the smallest and the others: some rows over, one not
over = [p for p in percents if p > threshold]
rc, text, _ = run("diff", old, slower, "--fail-above", f"{threshold:.2f}")
rows = [l for l in text.splitlines() if " on " in l and "cycles" in l]
marked = [l for l in rows if l.endswith("!")]
check(rc == 1, f"a cost up more than --fail-above exits 1 (got {rc})")
check(len(rows) == 3 and len(marked) == len(over) == 2,
      f"the rows above the threshold are marked, the others not:\n{text}")
closing = text.splitlines()[-1]
check(re.search(rf"\b{len(over)} regressed\b", closing) and "3 cost change(s) (3 slower, 0 faster)" in closing,
      f"the closing line says how many changed and how many regressed: {closing!r}")
rc, text, _ = run("diff", old, slower, "--fail-above", "100000")
check(rc == 0 and not any(l.endswith("!") for l in text.splitlines()) and
      "0 regressed" in text.splitlines()[-1],
      f"below the threshold nothing is marked and diff exits 0 ({rc}):\n{text}")
rc, text, _ = run("diff", old, slower)
check(rc == 0 and "regressed" not in text and "3 cost change(s)" in text.splitlines()[-1],
      f"without --fail-above the closing line counts the changes only:\n{text}")

# --- A new shader over budget counts for --fail-above; a new one within budget does not.
rc, heavy_report, _ = run_json("analyze", heavy, "--gpu", "sgx-535,mali-400-mp,tegra-k1",
                               "--format", "json")
heavy_over = [g["id"] for g in heavy_report["inputs"][0]["gpus"]
              if g["budget"] and not g["budget"]["pass"]]
check(heavy_over, f"heavy.frag is over budget somewhere (the case being tested): {heavy_over}")
rc, text, _ = run("diff", slower, with_heavy, "--fail-above", "100000")
added = [l for l in text.splitlines() if l.startswith("added: ")]
check(rc == 1, f"a new shader over budget fails --fail-above however high (got {rc}):\n{text}")
check(added == [f"added: {heavy} (over budget on {', '.join(heavy_over)})  !"],
      f"the added shader's line names the models it is over budget on, marked: {added}")
check("1 regressed" in text.splitlines()[-1], f"and the closing line counts it: {text.splitlines()[-1]!r}")
rc, data, _ = run_json("diff", slower, with_heavy, "--format", "json", "--fail-above", "100000")
check(data["new_over_budget"] == [{"input": heavy, "models": heavy_over}] and data["regressed"] == 1,
      f"diff --format json has it in new_over_budget: {data['new_over_budget']}")
rc, text, _ = run("diff", slower, slower_plus_light, "--fail-above", "100000")
check(rc == 0 and f"added: {light}\n" in text,
      f"a new shader within every budget is listed and does not fail the gate ({rc}):\n{text}")

# --- A shader that compiled before and fails now fails the gate too.
write("s.frag", HEADER + "void main() { o = v * undefined_thing; }\n")
broken = os.path.join(tmp, "broken.json")
run("analyze", shader, "--gpu", "sgx-535,mali-400-mp,g6x30", "--format", "json", "-o", broken,
    "--no-cache")
rc, text, _ = run("diff", old, broken, "--fail-above", "100000")
check(rc == 1 and f"fails now: {shader}  !" in text,
      f"a shader that fails now is named and fails the gate ({rc}):\n{text}")

# --- lint --baseline: a known finding that fires on more GPUs reports only the new ones.
lut = "shaders/brdf/low_tier_lut.frag"
known = os.path.join(tmp, "known.json")
run("lint", lut, "--gpu", "sgx-535", "--format", "json", "--fail-on", "never", "-o", known,
    check_rc=0)
_, both, _ = run_json("lint", lut, "--gpu", "sgx-535,mali-400-mp", "--format", "json",
                      "--fail-on", "never")
_, mali_only, _ = run_json("lint", lut, "--gpu", "mali-400-mp", "--format", "json",
                           "--fail-on", "never")
_, filtered, _ = run_json("lint", lut, "--gpu", "sgx-535,mali-400-mp", "--format", "json",
                          "--fail-on", "never", "--baseline", known)
grown = [f for f in both["findings"] if f["models"] == ["sgx-535", "mali-400-mp"]]
check(grown, "a finding fires on both GPUs (the case being tested)")
by_print = {f["fingerprint"]: f for f in filtered["findings"]}
alone = {f["fingerprint"]: f for f in mali_only["findings"]}
for f in grown:
    g = by_print.get(f["fingerprint"])
    check(g is not None and g["models"] == ["mali-400-mp"],
          f"{f['rule']}: the grown finding is reported on the new GPU only: {g and g['models']}")
    if g is not None and f["fingerprint"] in alone:
        a = alone[f["fingerprint"]]
        for key in ("notes", "model_notes", "data", "variants", "model_variants"):
            check(g[key] == a[key], f"{f['rule']}: its {key} are what a run on the new GPU alone gives:"
                  f"\n{g[key]}\n{a[key]}")
_, known_report, _ = run_json("lint", lut, "--gpu", "sgx-535", "--format", "json", "--fail-on", "never")
same = [f for f in known_report["findings"]
        if any(b["fingerprint"] == f["fingerprint"] and b["models"] == ["sgx-535"] for b in both["findings"])]
check(same and not any(f["fingerprint"] in by_print for f in same),
      "a known finding on the same GPUs as before is still dropped")
rc, text, _ = run("lint", lut, "--gpu", "sgx-535,mali-400-mp", "--fail-on", "never", "--baseline",
                  known, "--color", "never")
check(rc == 0 and "note: on mali-400-mp:" in text and "note: on sgx-535" not in text,
      f"the text findings name only the new GPU's numbers:\n{text}")

finish("diff gates new shaders, names lone models, marks regressions; --baseline keeps new GPUs")
