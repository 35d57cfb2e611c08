"""Golden end-to-end outputs (as Tint's end-to-end tests): every output format
of the bundled shaders/ and of ../shared/corpus/, byte for byte, against
tests/golden/*.expected.* files reviewed in the diff. A change in any number,
finding, message or format shows up here.

Each rule fixture (tests/rules/<rule-id>.frag) has its lint output beside it,
tests/rules/<rule-id>.frag.expected.txt, so a change to one rule shows in its
own file.

Regenerate after an intended change, then review the diff:
  TIERLINT_UPDATE_GOLDEN=1 python3 tests/cli/test_golden.py build/analyzer/tierlint .

The corpus is other people's code: its outputs quote their source lines, so for
it the repository keeps a SHA-256 per output (tests/golden/corpus.expected.sha256)
rather than the outputs themselves; on a mismatch the new output is written to
a temporary folder to compare against one made by the older build.
"""
import hashlib
import json
import os
import shutil
import sys

from cli_util import SHARED, SOURCE, check, finish, run, temp_dir

GOLDEN = os.path.join(SOURCE, "tests", "golden")
UPDATE = os.environ.get("TIERLINT_UPDATE_GOLDEN") == "1"
CORPUS = os.path.join(SHARED, "corpus")

# Every run is single-threaded and uncached: the outputs must not depend on
# either (other tests check that), and the golden files must not depend on a
# cache left by another test.
COMMON = ["--no-cache", "-j1", "-q"]

# (name, arguments, expected exit status, what the file holds)
BUNDLED = [
    ("shaders.analyze.txt", ["analyze", "shaders", *COMMON], 0),
    ("shaders.analyze.json", ["analyze", "shaders", "--format", "json", *COMMON], 0),
    ("shaders.compare.txt",
     ["compare", "shaders/brdf", "--baseline", "shaders/brdf/baseline_normalized_blinn_phong.frag",
      *COMMON], 0),
    ("shaders.compare.json",
     ["compare", "shaders/brdf", "--baseline", "shaders/brdf/baseline_normalized_blinn_phong.frag",
      "--format", "json", *COMMON], 0),
    ("shaders.lint.txt", ["lint", "shaders", "--fail-on", "never", "--color", "never", *COMMON], 0),
    ("shaders.lint.json", ["lint", "shaders", "--format", "json", "--fail-on", "never", *COMMON],
     0),
    ("shaders.lint.sarif",
     ["lint", "shaders", "--format", "sarif", "--fail-on", "never", *COMMON], 0),
    ("shaders.lint-low-tier.txt",
     ["lint", "shaders", "--tier", "low", "--color", "never", *COMMON], 1),
    ("models.txt", ["models"], 0),
    ("models.json", ["models", "--format", "json"], 0),
    ("rules.txt", ["rules"], 0),
    ("rules.json", ["rules", "--format", "json"], 0),
]

# Run from inside the corpus so that its paths are relative (the same on every
# machine), on the files it had when the goldens were made (corpus.files): a
# shader added to ../shared later does not change them. malformed/ is left out:
# compile crashes and time-outs depend on the machine's load, and
# tests/cli/test_malformed_corpus.py covers it.
CORPUS_RUNS = [
    ("corpus.analyze.txt", ["analyze", *COMMON]),
    ("corpus.analyze.json", ["analyze", "--format", "json", *COMMON]),
    ("corpus.lint.txt", ["lint", "--fail-on", "never", "--color", "never", *COMMON]),
    ("corpus.lint.json", ["lint", "--format", "json", "--fail-on", "never", *COMMON]),
    ("corpus.lint.sarif", ["lint", "--format", "sarif", "--fail-on", "never", *COMMON]),
]


def read(path):
    with open(path, "rb") as f:
        return f.read()


def write(path, data):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as f:
        f.write(data)


def output_of(args, cwd):
    """stdout, then stderr under a marker line when there is any: both are output users read."""
    rc, out, err = run(*args, cwd=cwd, env={"NO_COLOR": "1"})
    data = out
    if err:
        data += "\n== stderr ==\n" + err
    return rc, data.encode()


def first_difference(expected, actual):
    e, a = expected.decode(errors="replace").split("\n"), actual.decode(errors="replace").split("\n")
    for i, (x, y) in enumerate(zip(e, a)):
        if x != y:
            return f"line {i + 1}:\n  expected: {x[:200]}\n  actual:   {y[:200]}"
    return f"lengths differ: {len(e)} expected lines, {len(a)} actual"


def compare_golden(path, data, what):
    """Checks `data` against the golden file at `path` (rewrites it when updating)."""
    if UPDATE:
        write(path, data)
        return
    label = os.path.relpath(path, SOURCE)
    if not os.path.exists(path):
        check(False, f"{label}: no golden file (run with TIERLINT_UPDATE_GOLDEN=1)")
        return
    expected = read(path)
    if expected != data:
        check(False, f"{what} differs from {label} at {first_difference(expected, data)}")


def check_bundled():
    for name, args, want_rc in BUNDLED:
        rc, data = output_of(args, SOURCE)
        check(rc == want_rc, f"tierlint {' '.join(args)}: exit {rc}, wanted {want_rc}")
        compare_golden(os.path.join(GOLDEN, name), data, f"tierlint {' '.join(args)}")


def check_rule_fixtures():
    """Each rule fixture's findings in text, beside it, with the built-in defaults."""
    fixtures = os.path.join(SOURCE, "tests", "rules")
    config = os.path.join(temp_dir(), "defaults.json")
    with open(config, "w") as f:
        f.write("{}\n")
    for name in sorted(os.listdir(fixtures)):
        if not name.endswith((".frag", ".vert")):
            continue
        args = ["lint", f"tests/rules/{name}", "--config", config, "--fail-on", "never",
                "--color", "never", *COMMON]
        rc, data = output_of(args, SOURCE)
        check(rc == 0, f"tierlint {' '.join(args)}: exit {rc}")
        compare_golden(os.path.join(fixtures, name + ".expected.txt"), data,
                       f"tierlint {' '.join(args)}")


def check_report_folder():
    """`report --out DIR`: index.json and one file per model, in one golden file."""
    out_dir = os.path.join(temp_dir(), "report")
    rc, _, err = run("report", "shaders", "--out", out_dir, *COMMON)
    check(rc == 0, f"tierlint report: exit {rc}\n{err}")
    data = b""
    for name in sorted(os.listdir(out_dir)):
        data += f"== {name} ==\n".encode() + read(os.path.join(out_dir, name))
    compare_golden(os.path.join(GOLDEN, "shaders.report-folder.txt"), data, "report --out")


def check_html():
    """The HTML page of the lint report (its data block, styles and script)."""
    tmp = temp_dir()
    report = os.path.join(tmp, "lint.json")
    run("lint", "shaders", "--format", "json", "--fail-on", "never", "-o", report, *COMMON)
    rc, data = output_of(["html", report], SOURCE)
    check(rc == 0, f"tierlint html: exit {rc}")
    compare_golden(os.path.join(GOLDEN, "shaders.lint.html"), data, "tierlint html")


def corpus_files():
    """The corpus files the goldens cover: as tierlint walks the corpus when
    updating (its own choice of shader files), else the recorded list."""
    list_file = os.path.join(GOLDEN, "corpus.files")
    if UPDATE:
        rc, out, err = run("analyze", ".", "--exclude", "malformed", "--format", "json", *COMMON,
                           cwd=CORPUS)
        files = []
        for entry in json.loads(out)["inputs"]:
            if entry["file"] not in files:
                files.append(entry["file"])
        write(list_file, ("\n".join(files) + "\n").encode())
        return files
    files = [line.rstrip("\n") for line in open(list_file) if line.strip()]
    missing = [f for f in files if not os.path.exists(os.path.join(CORPUS, f))]
    check(not missing, f"{len(missing)} corpus file(s) of tests/golden/corpus.files are gone "
          f"from {CORPUS} (e.g. {missing[:3]}): regenerate the goldens")
    return [f for f in files if f not in missing]


def check_corpus():
    if not os.path.isdir(CORPUS):
        print(f"note: {CORPUS} is absent; the corpus goldens are skipped")
        return
    files = corpus_files()
    digest_file = os.path.join(GOLDEN, "corpus.expected.sha256")
    lines = []
    actual_dir = temp_dir()
    expected = {}
    if not UPDATE and os.path.exists(digest_file):
        for line in open(digest_file):
            digest, name = line.split()
            expected[name] = digest
    for name, args in CORPUS_RUNS:
        rc, data = output_of([*args, *files], CORPUS)
        shown = f"tierlint {' '.join(args)} FILES (tests/golden/corpus.files, in {CORPUS})"
        check(rc in (0, 2), f"{shown}: exit {rc}")
        digest = hashlib.sha256(data).hexdigest()
        lines.append(f"{digest}  {name}\n")
        if UPDATE:
            continue
        if expected.get(name) != digest:
            write(os.path.join(actual_dir, name), data)
            check(False, f"{name} ({shown}) changed: sha256 {digest}, expected "
                  f"{expected.get(name)}; the new output is {os.path.join(actual_dir, name)}: "
                  "compare it with the same run of the previous build")
    if UPDATE:
        write(digest_file, "".join(lines).encode())
    if not os.listdir(actual_dir):  # kept only when it holds an output to look at
        shutil.rmtree(actual_dir, ignore_errors=True)


check_bundled()
check_rule_fixtures()
check_report_folder()
check_html()
check_corpus()
finish("golden outputs of shaders/ and the corpus" + (" regenerated" if UPDATE else ""))
