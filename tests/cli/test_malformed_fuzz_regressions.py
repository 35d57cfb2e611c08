"""The fuzzers' regression inputs (tests/data/fuzz-regressions/) through the CLI: no crash,
no hang, exit 0 or 2, a complete JSON report, and a message naming the file on failure.
Inputs named contained-* crash glslang or SPIRV-Tools themselves: they must be reported
'crashed' (the isolated worker died, tierlint did not) with the rest of the run intact."""
import json
import os
import shutil
import subprocess

from cli_util import SOURCE, TIERLINT, check, finish, temp_dir

tmp = temp_dir()
root = os.path.join(SOURCE, "tests/data/fuzz-regressions")
ENV = dict(os.environ, XDG_CACHE_HOME=os.path.join(tmp, "cache"))
ENV.pop("TIERLINT_FAULT_INJECT", None)
GOOD = os.path.join(SOURCE, "shaders/brdf/old_school_blinn_phong.frag")


def tierlint(*args):
    try:
        proc = subprocess.run([TIERLINT, *args], cwd=SOURCE, env=ENV, capture_output=True,
                              timeout=120)
    except subprocess.TimeoutExpired:
        return None, "", "(hung)"
    return proc.returncode, proc.stdout.decode("utf-8", "replace"), proc.stderr.decode("utf-8", "replace")


def regression_files(kind):
    folder = os.path.join(root, kind)
    if not os.path.isdir(folder):
        return []
    return sorted(os.path.join(folder, f) for f in os.listdir(folder) if f != "README.md")


count = 0
for kind in ("source", "spirv"):
    for path in regression_files(kind):
        count += 1
        with open(path, "rb") as f:
            data = f.read()
        if kind == "spirv":
            name = "input.spv"
        elif b"gl_Position" in data:
            name = "input.vert"
        elif b"local_size_x" in data:
            name = "input.comp"
        else:
            name = "input.frag"
        copy = os.path.join(tmp, f"{count}-{name}")
        shutil.copyfile(path, copy)
        rc, out, err = tierlint("analyze", copy, GOOD, "--format", "json", "--timeout", "20")
        label = f"{os.path.relpath(path, SOURCE)}: "
        check(rc in (0, 2), label + f"exit 0 or 2 (got {rc}): {err[-400:]!r}")
        report = None
        try:
            report = json.loads(out)
            good = [e for e in report["inputs"] if e["file"] == os.path.relpath(GOOD, SOURCE)]
            check(good and good[0]["status"] == "ok", label + "the good shader is still 'ok'")
        except (json.JSONDecodeError, KeyError):
            check(False, label + "a complete JSON report")
        if rc == 2:
            check(copy in err, label + f"the message names the file: {err[:300]!r}")
        if os.path.basename(path).startswith("contained-"):
            bad = [e for e in (report or {}).get("inputs", []) if e.get("file") == copy]
            check(rc == 2 and bad and all(e["status"] == "crashed" for e in bad),
                  label + f"contained: reported 'crashed' with exit 2 (got {rc}, "
                  f"{[e['status'] for e in bad]})")

for path in regression_files("config"):
    count += 1
    folder = os.path.join(tmp, f"config-{count}")
    os.makedirs(folder)
    shutil.copyfile(path, os.path.join(folder, ".tierlint.json"))
    shutil.copyfile(GOOD, os.path.join(folder, "a.frag"))
    label = f"{os.path.relpath(path, SOURCE)}: "
    rc, _, err = tierlint("analyze", os.path.join(folder, "a.frag"))
    check(rc in (0, 2), label + f"as .tierlint.json: exit 0 or 2 (got {rc}): {err[-400:]!r}")
    models = os.path.join(tmp, f"models-{count}")
    os.makedirs(models)
    shutil.copyfile(path, os.path.join(models, "fuzz-model.json"))
    rc, _, err = tierlint("models", "--models", models)
    check(rc in (0, 2), label + f"as a model file: exit 0 or 2 (got {rc}): {err[-400:]!r}")

finish(f"{count} fuzz regression inputs")
