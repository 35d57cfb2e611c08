"""Notes and advice follow what caused the finding: alu-tex-imbalance's note
gives the cycles it decided on (not ops per fetch, which can point the other
way)."""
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
finish("rule advice")
