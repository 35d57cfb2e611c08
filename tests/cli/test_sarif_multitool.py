"""tierlint's SARIF as a real consumer reads it: Microsoft's SARIF multitool
(npm @microsoft/sarif-multitool, `validate`) checks the schema and its SARIF1xxx /
SARIF2xxx rules (rule names, tool information, help URIs: what GitHub code
scanning relies on) and must report no warning and no error on the SARIF of the
bundled shaders/, of a run with shaders that do not compile, and of a run in a
subfolder with --sarif-root.

Exit 77 (skipped) when npx is missing or the package cannot be fetched (no
network and nothing in ~/.npm)."""
import os
import re
import shutil
import subprocess
import sys

from cli_util import SKIP, SOURCE, check, finish, run, temp_dir

PACKAGE = "@microsoft/sarif-multitool@5.7.0"
# "FILE(1,125): warning SARIF1001: ..." and "SARIF.MULTITOOL : error ERR997...".
PROBLEM = re.compile(r"\b(warning|error) ([A-Z]+[0-9]+)\b")

tmp = temp_dir()
npx = shutil.which("npx")
if not npx:
    print("skipped: no npx (npm) on PATH")
    sys.exit(SKIP)


def validate(path):
    """The multitool's (exit status, problems, whole output) for one SARIF file."""
    try:
        proc = subprocess.run([npx, "-y", PACKAGE, "validate", path], capture_output=True,
                              text=True, timeout=600)
    except subprocess.TimeoutExpired:
        return None, [], "timed out"
    output = proc.stdout + proc.stderr
    return proc.returncode, PROBLEM.findall(output), output


# The harness must see warnings where there are some, or "no warning" means
# nothing: a rule whose name is its id is SARIF1001, a driver without
# informationUri SARIF2005.
known_bad = os.path.join(tmp, "known-bad.sarif")
with open(known_bad, "w") as f:
    f.write('{"version": "2.1.0", "$schema": "https://json.schemastore.org/sarif-2.1.0.json", '
            '"runs": [{"tool": {"driver": {"name": "x", "version": "1", '
            '"rules": [{"id": "a-b", "name": "a-b"}]}}, "results": []}]}\n')
rc, problems, output = validate(known_bad)
if rc is None or "files scanned" not in output:
    print(f"skipped: {PACKAGE} could not run (offline, no npm cache?):\n{output[-1500:]}")
    sys.exit(SKIP)
codes = {code for _, code in problems}
check({"SARIF1001", "SARIF2005"} <= codes,
      f"the multitool reports the warnings of a known-bad file (else this test proves nothing): "
      f"{sorted(codes)}")


def check_clean(name, path):
    rc, problems, output = validate(path)
    check(rc == 0 and "files scanned" in output and not problems,
          f"{name}: the multitool reports no warning and no error (exit {rc}, "
          f"{len(problems)} problem(s)):\n{output[-3000:]}")
    print(f"{name}: multitool exit {rc}, {len(problems)} warning(s)/error(s)")


# The bundled shaders.
bundled = os.path.join(tmp, "shaders.sarif")
rc, _, err = run("lint", "shaders", "--format", "sarif", "--fail-on", "never", "-q", "-o", bundled)
check(rc == 0, f"lint shaders/ --format sarif exits 0: {rc} {err[-500:]}")
check_clean("shaders/", bundled)

# Shaders that do not compile: a syntax error, a missing #include; the SARIF has
# compile-error results and notifications.
tree = os.path.join(tmp, "repo")
os.makedirs(os.path.join(tree, "game", "shaders"))
with open(os.path.join(tree, "game", "shaders", "broken.frag"), "w") as f:
    f.write("#version 300 es\nprecision mediump float;\nout vec4 o;\n"
            "void main() { o = vec4(undefined_thing); }\n")
with open(os.path.join(tree, "game", "shaders", "includer.frag"), "w") as f:
    f.write("#version 300 es\nprecision mediump float;\n#include \"missing.glsl\"\n"
            "out vec4 o;\nvoid main() { o = vec4(1.0); }\n")
shutil.copy(os.path.join(SOURCE, "shaders", "fp16", "epsilon_1e5.frag"),
            os.path.join(tree, "game", "shaders"))
failing = os.path.join(tmp, "failing.sarif")
rc, _, err = run("lint", "shaders", "--format", "sarif", "--fail-on", "never", "-q", "--no-cache",
                 "-o", failing, cwd=os.path.join(tree, "game"))
check(rc == 2, f"a run with shaders that do not compile exits 2: {rc}")
with open(failing) as f:
    check(f.read().count('"ruleId": "compile-error"') == 2,
          "the failing run's SARIF has a compile-error result per broken shader")
check_clean("shaders that do not compile", failing)

# The same run from the game/ subfolder with --sarif-root at the repository root
# (relative URIs under %SRCROOT%, run.originalUriBaseIds), and a file outside it.
rooted = os.path.join(tmp, "rooted.sarif")
rc, _, err = run("lint", "shaders", os.path.join(SOURCE, "shaders", "fp16", "epsilon_1e5.frag"),
                 "--format", "sarif", "--fail-on", "never", "-q", "--no-cache",
                 "--sarif-root", "..", "-o", rooted, cwd=os.path.join(tree, "game"))
with open(rooted) as f:
    check('"originalUriBaseIds"' in f.read(), "--sarif-root gives originalUriBaseIds")
check_clean("--sarif-root from a subfolder", rooted)

finish("SARIF multitool validation")
