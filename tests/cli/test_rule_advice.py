"""Notes and advice follow what caused the finding: alu-tex-imbalance's note
gives the cycles it decided on (not ops per fetch, which can point the other
way), and complex-op-pressure's advice names the ops that are there (the GGX
remark answers a specular pow, not a gamma pow or exp2/log2 written out)."""
import os
import re

from cli_util import check, finish, run_json, temp_dir

tmp = temp_dir()


def lint(name, body):
    path = os.path.join(tmp, name)
    with open(path, "w") as f:
        f.write("#version 100\nprecision mediump float;\nuniform sampler2D uA;\n"
                "uniform sampler2D uB;\nvarying vec2 vUV;\nvoid main() {\n" + body + "\n}\n")
    rc, report, err = run_json("lint", path, "--format", "json", "--fail-on", "never", "--no-cache")
    return report["findings"]


# Two fetches, four complex ops: 1.5 ALU ops per fetch, below Mali-400's
# balance of 4, yet 7 ALU cycles against 2 texture cycles: math-bound.
findings = lint("few_ops_many_cycles.frag",
                "  float a = texture2D(uA, vUV).r;\n  float b = texture2D(uB, vUV).r;\n"
                "  gl_FragColor = vec4(inversesqrt(a) + sqrt(b) + exp2(a) + log2(b));")
imbalance = [f for f in findings if f["rule"] == "alu-tex-imbalance"]
check(imbalance, "the math-bound shader is reported")
for f in imbalance:
    math_bound = f["message"].startswith("math-bound")
    for model, note in f["model_notes"].items():
        m = re.match(r"([\d.]+) ALU vs ([\d.]+) texture cycles", note)
        check(m is not None and "per fetch" not in note, f"{model}: the note gives cycles: {note!r}")
        if m:
            alu, tex = float(m.group(1)), float(m.group(2))
            check(alu > tex if math_bound else tex > alu,
                  f"{model}: the note's cycles support {f['message']!r}: {note!r}")
messages = {f["message"] for f in findings if f["rule"] == "complex-op-pressure"}
check(messages and not any("GGX" in m or "pow" in m for m in messages),
      f"exp2/log2 written out get no pow/GGX advice: {messages}")

findings = lint("gamma.frag", "  vec3 c = texture2D(uA, vUV).rgb;\n"
                "  gl_FragColor = vec4(pow(c, vec3(2.2)) + pow(c, vec3(1.0 / 2.2)), 1.0);")
messages = {f["message"] for f in findings if f["rule"] == "complex-op-pressure"}
check(messages and all("gamma" in m and "GGX" not in m for m in messages),
      f"a gamma pow gets gamma advice, not GGX's: {messages}")

findings = lint("specular.frag", "  float n = texture2D(uB, vUV).r * 64.0;\n"
                "  float NoH = texture2D(uA, vUV).r;\n"
                "  gl_FragColor = vec4(pow(NoH, n) * pow(NoH * 0.5, n + 1.0));")
messages = {f["message"] for f in findings if f["rule"] == "complex-op-pressure"}
check(messages and all("GGX" in m for m in messages),
      f"a specular pow(NoH, n) keeps the GGX advice: {messages}")
finish("rule advice")
