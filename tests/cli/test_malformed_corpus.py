"""Every input of ../shared/corpus/malformed/ (see its manifest.json) together with a good
shader: a clear diagnostic naming the bad file, exit 2, no crash, no hang, and the good
shader still analyzed. Timings go to malformed_corpus_timings.json in the working folder.
"""
import json
import os
import subprocess
import sys
import time

from cli_util import SHARED, SKIP, SOURCE, TIERLINT, check, finish, temp_dir

CORPUS = os.path.join(SHARED, "corpus")
MANIFEST = os.path.join(CORPUS, "malformed", "manifest.json")
if not os.path.exists(MANIFEST):
    print(f"skipped: {MANIFEST} is absent")
    sys.exit(SKIP)

TIMEOUT = 10  # --timeout: what an input the limits do not catch may take
GOOD = os.path.join(SOURCE, "shaders/brdf/old_school_blinn_phong.frag")
tmp = temp_dir()
ENV = dict(os.environ, XDG_CACHE_HOME=os.path.join(tmp, "cache"))
ENV.pop("TIERLINT_FAULT_INJECT", None)

# Inputs tierlint may accept: the manifest says a front end may (legal or tolerated input,
# or valid GLSL), or the error is Vulkan-only and tierlint's front end compiles the file as
# the OpenGL GLSL it also is (loose uniforms and location-less varyings are legal there).
ACCEPTABLE_BY_GLSL_FRONT_ENDS = {
    "malformed/glslang-tests/spv.looseUniformNoLoc.vert",
    "malformed/glslang-tests/spv.noLocation.vert",
}


def may_be_accepted(entry):
    expected = entry.get("expected", "")
    return (expected.startswith("may be accepted") or expected.startswith("valid")
            or entry["path"] in ACCEPTABLE_BY_GLSL_FRONT_ENDS)


def analyze(paths):
    start = time.monotonic()
    try:
        proc = subprocess.run([TIERLINT, "analyze", *paths, "--format", "json", "--timeout",
                               str(TIMEOUT)], cwd=CORPUS, env=ENV, capture_output=True,
                              timeout=TIMEOUT * 6)
    except subprocess.TimeoutExpired:
        return None, None, "", time.monotonic() - start
    seconds = time.monotonic() - start
    err = proc.stderr.decode("utf-8", "replace")
    try:
        report = json.loads(proc.stdout)
    except (json.JSONDecodeError, UnicodeDecodeError):
        report = None
    return proc.returncode, report, err, seconds


with open(MANIFEST) as f:
    entries = json.load(f)["files"]

timings = []
print(f"{'file':52} {'exit':>4} {'status':8} {'seconds':>7}  first diagnostic")
for entry in entries:
    bad = entry["path"]
    rc, report, err, seconds = analyze([bad, GOOD])
    status = None
    if report:
        statuses = {e["file"]: e["status"] for e in report.get("inputs", [])}
        status = statuses.get(bad)
    first = next((line for line in err.splitlines() if bad in line and "error:" in line), "")
    print(f"{bad[len('malformed/'):]:52} {str(rc):>4} {str(status):8} {seconds:7.2f}  {first[:110]}")
    timings.append({"file": bad, "exit": rc, "status": status, "seconds": round(seconds, 3),
                    "diagnostic": first})
    label = f"{bad}: "
    check(rc is not None, label + f"tierlint finished (it hung past {TIMEOUT * 6} s)")
    if rc is None:
        continue
    check(rc >= 0 and "terminate called" not in err and "Segmentation" not in err,
          label + f"tierlint did not crash (exit {rc}): {err[-300:]!r}")
    check(report is not None, label + "the JSON report is complete")
    if not report:
        continue
    good_entries = [e for e in report["inputs"] if e["file"] == GOOD]
    check(good_entries and all(e["status"] == "ok" for e in good_entries),
          label + "the good shader of the same run is 'ok'")
    check(status is not None, label + "the bad file is in the report")
    if may_be_accepted(entry):
        check(rc in (0, 2), label + f"exit 0 or 2 (got {rc})")
        if rc == 2:
            check(bool(first), label + f"the diagnostic names the file: {err[:300]!r}")
    else:
        check(rc == 2, label + f"exit 2 (got {rc})")
        check(status in ("error", "crashed", "timeout"), label + f"status is a failure ({status})")
        check(bool(first) and "error:" in first,
              label + f"an error naming the file: {err[:300]!r}")
    check(seconds < TIMEOUT * 3, label + f"bounded time ({seconds:.1f} s)")
    if "macro_ex" in entry["path"]:
        # The expansion bombs are refused from their #define lines, before glslang
        # spends the timeout (or gigabytes) expanding them.
        check(status == "error" and "--max-macro-expansion" in err and seconds < TIMEOUT / 2,
              label + f"refused by the macro expansion limit in {seconds:.1f} s: {err[:300]!r}")

# All of them in one run: the good shader after 64 bad inputs is still analyzed.
rc, report, err, seconds = analyze([e["path"] for e in entries] + [GOOD])
print(f"all {len(entries)} files + the good shader in one run: exit {rc} in {seconds:.1f} s")
check(rc == 2, f"one run over the whole corpus exits 2 (got {rc})")
check(report is not None, "one run over the whole corpus prints a complete report")
if report:
    files = {e["file"] for e in report["inputs"]}
    check(all(e["path"] in files for e in entries), "every bad file is in the combined report")
    check(any(e["file"] == GOOD and e["status"] == "ok" for e in report["inputs"]),
          "the good shader is 'ok' after all the bad ones")
timings.append({"file": "<all files + good shader>", "exit": rc, "seconds": round(seconds, 3)})

with open("malformed_corpus_timings.json", "w") as f:
    json.dump({"timeout_seconds": TIMEOUT, "runs": timings}, f, indent=1)
print(f"timings: {os.path.abspath('malformed_corpus_timings.json')}")
finish(f"{len(entries)} malformed inputs")
