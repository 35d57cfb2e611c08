"""Rendering a saved report somewhere else (a CI artifact on another machine):
`render` and `html` read the sources under --source-root (default: the working
folder, which report paths are relative to), say when they cannot find them,
and never read a file outside that root. `report --format html -o FILE` writes
the page `html -o FILE` writes."""
import json
import os
import re

from cli_util import SOURCE, check, finish, run, temp_dir


def extract_data(page_path):
    with open(page_path) as f:
        page = f.read()
    m = re.search(r'<script type="application/json" id="tierlint-data">(.*?)</script>', page, re.S)
    return page, json.loads(m.group(1)) if m else None


tmp = temp_dir()
project = os.path.join(tmp, "project")
os.makedirs(os.path.join(project, "shaders", "include"))
with open(os.path.join(project, "shaders", "include", "tone.glsl"), "w") as f:
    f.write("vec3 tone(vec3 c) { return pow(c, vec3(1.0 / 2.2)); }  // TONE_MARKER\n")
with open(os.path.join(project, "shaders", "lit.frag"), "w") as f:
    f.write('#version 300 es\nprecision mediump float;\n#include "include/tone.glsl"\n'
            "uniform sampler2D uTex;\nin vec2 vUV;\nout vec4 o;\n"
            "void main() {\n  o = vec4(pow(tone(texture(uTex, vUV).rgb), vec3(2.2)), 1.0);  // LIT_MARKER\n}\n")
outside = os.path.join(tmp, "elsewhere", "outside.frag")
os.makedirs(os.path.dirname(outside))
with open(outside, "w") as f:
    f.write("#version 300 es\nprecision mediump float;\nin vec4 v;\nout vec4 o;\n"
            "void main() { o = pow(v, vec4(2.2)); }  // OUTSIDE_MARKER\n")

# The run, in the project folder: its report names the project's files by
# relative paths, the outside one by its absolute path.
saved = os.path.join(tmp, "lint.json")
rc, run_text, _ = run("lint", "shaders", "--gpu", "mali-400-mp", "--fail-on", "never",
                      "--no-cache", "--color", "never", cwd=project)
check(rc == 0 and "LIT_MARKER" in run_text, f"the run shows its source lines: {rc}\n{run_text[:500]}")
run("lint", "shaders", outside, "--gpu", "mali-400-mp", "--format", "json", "--fail-on", "never",
    "--no-cache", "-o", saved, cwd=project, check_rc=0)
project_only = os.path.join(tmp, "project_only.json")
# (its stderr: the run's own notes, which render and html repeat)
_, _, run_err = run("lint", "shaders", "--gpu", "mali-400-mp", "--format", "json", "--fail-on",
                    "never", "--no-cache", "-o", project_only, cwd=project, check_rc=0)
with open(saved) as f:
    files = {f_["file"] for f_ in json.load(f)["findings"]}
check("shaders/lit.frag" in files and outside in files,
      f"the report names the project's files relatively and the outside one absolutely: {files}")

# --- html from another folder: every source missing, said on stderr, exit as the run.
page = os.path.join(tmp, "away.html")
rc, _, err = run("html", project_only, "-o", page, cwd=SOURCE)
_, data = extract_data(page)
check(rc == 0, f"html of a clean report still exits 0 when sources are missing (got {rc})")
check("warning" in err and "not found under the source root" in err and "shaders/lit.frag" in err
      and "--source-root" in err, f"html says which sources it did not find and how to fix it: {err!r}")
check(data and all(f["source"] is None for f in data["files"]),
      "the page has no source text for them")
# --- with --source-root: no warning, the sources embedded.
rc, _, err = run("html", project_only, "-o", page, "--source-root", project, cwd=SOURCE)
text, data = extract_data(page)
check(rc == 0 and err == run_err, f"html --source-root finds the sources quietly: {rc} {err!r}")
check("LIT_MARKER" in text and "TONE_MARKER" in text and
      all(f["source"] is not None for f in data["files"]),
      "html --source-root embeds the shader and its include")
# --- a file outside the root is never embedded, even named by an absolute path.
rc, _, err = run("html", saved, "-o", page, "--source-root", project, cwd=SOURCE)
text, data = extract_data(page)
check("OUTSIDE_MARKER" not in text and "LIT_MARKER" in text,
      "html embeds only sources under its source root")
check("outside the source root" in err and outside in err and "not found" not in err,
      f"and says which file it left out and why: {err!r}")

# --- render: the same, for the source lines under each finding.
rc, text, err = run("render", project_only, "--color", "never", cwd=SOURCE)
check(rc == 0 and "LIT_MARKER" not in text and "not found under the source root" in err and
      "shaders/lit.frag" in err, f"render warns when it cannot find the sources: {rc} {err!r}")
rc, text, err = run("render", project_only, "--color", "never", "--source-root", project, cwd=SOURCE)
check(rc == 0 and err == run_err and text == run_text and "LIT_MARKER" in text,
      f"render --source-root prints what the run printed, source lines and carets:\n{text[:600]}")
rc, text, err = run("render", saved, "--color", "never", "--source-root", project, cwd=SOURCE)
check("OUTSIDE_MARKER" not in text and "outside the source root" in err and outside in err,
      f"render reads no source line outside its root: {err!r}")
rc, text, err = run("render", project_only, "--format", "matrix", cwd=SOURCE)
check(rc == 0 and err == run_err, f"the matrix needs no sources and warns about none: {err!r}")

# --- report --format html -o FILE: the page html -o writes for the same run.
direct = os.path.join(tmp, "direct.html")
via_json = os.path.join(tmp, "via_json.html")
rc, _, err = run("report", "shaders", "--gpu", "mali-400-mp", "--format", "html", "-o", direct,
                 "--no-cache", cwd=project)
check(rc == 0 and os.path.isfile(direct) and not os.path.exists(os.path.join(project, "tierlint-report")),
      f"report --format html -o FILE writes FILE, no folder: {rc} {err!r}")
run("html", project_only, "-o", via_json, cwd=project, check_rc=0)
with open(direct, "rb") as a, open(via_json, "rb") as b:
    check(a.read() == b.read(), "report --format html -o FILE is byte-identical to lint + html -o")
rc, _, err = run("report", "shaders", "--format", "html", "-o", direct, "--source-root", tmp,
                 "--gpu", "mali-400-mp", cwd=project)
check(rc == 0 and "not found under the source root" in err,
      f"report --format html takes --source-root too: {err!r}")
rc, _, err = run("report", "shaders", "--format", "html", "-o", direct, "--out", "x", cwd=project)
check(rc == 2 and "not both" in err, f"-o and --out together are refused: {err!r}")
rc, _, err = run("report", "shaders", "-o", direct, cwd=project)
check(rc == 2 and "--format html" in err and "--out" in err,
      f"report -o without --format html is refused, pointing at --out: {err!r}")

finish("render/html --source-root: sources found, warned about, confined; report --format html -o")
