"""scripts/new-rule.py on a copy of rules/ and tests/rules/: it writes the rule file,
the sorted registry line and the fixture, the rule file compiles, and it refuses an
existing id, a bad id and an id whose file exists."""
import os
import re
import shutil
import subprocess
import sys

from cli_util import SOURCE, check, finish, temp_dir

SCRIPT = os.path.join(SOURCE, "scripts", "new-rule.py")

tmp = temp_dir()
root = os.path.join(tmp, "checkout")
shutil.copytree(os.path.join(SOURCE, "rules"), os.path.join(root, "rules"))
shutil.copytree(os.path.join(SOURCE, "tests", "rules"), os.path.join(root, "tests", "rules"))


def scaffold(*args):
    proc = subprocess.run([sys.executable, SCRIPT, *args, "--root", root],
                          capture_output=True, text=True, timeout=60)
    return proc.returncode, proc.stdout, proc.stderr


def registry_entries():
    with open(os.path.join(root, "rules", "registry.cpp")) as f:
        return re.findall(r"^\s*RULE\((\w+)\)", f.read(), re.M)


def snapshot():
    """Every file under the copy, with its contents."""
    files = {}
    for folder, _, names in os.walk(root):
        for name in names:
            path = os.path.join(folder, name)
            with open(path, "rb") as f:
                files[os.path.relpath(path, root)] = f.read()
    return files


before = registry_entries()
rc, out, err = scaffold("hypot-length", "--severity", "note")
check(rc == 0, f"the scaffold succeeds (exit {rc}): {err}")
rule_file = os.path.join(root, "rules", "hypot_length.cpp")
fixture = os.path.join(root, "tests", "rules", "hypot-length.frag")
check(os.path.isfile(rule_file), "rules/hypot_length.cpp is written")
check(os.path.isfile(fixture), "tests/rules/hypot-length.frag is written")
with open(rule_file) as f:
    rule_text = f.read()
for needle in ('rule.info.id = "hypot-length";', "Rule HypotLengthRule()", "Severity::kNote",
               "rule.info.what_it_flags", "rule.info.why", "rule.info.example",
               "rule.info.instead", "rule.info.models_affected", "rule.check = [](RuleContext& ctx)"):
    check(needle in rule_text, f"the rule file has {needle!r}")
with open(fixture) as f:
    fixture_text = f.read()
check(re.search(r"^\s*// expect: hypot-length$", fixture_text, re.M) is not None,
      f"the fixture expects a finding of its rule: {fixture_text}")
# Every other comment line that mentions expect would be an unreadable expectation.
stray = [line for line in fixture_text.splitlines()
         if re.search(r"//\s*expect", line) and "// expect: hypot-length" not in line]
check(not stray, f"the fixture has no other expect comments: {stray}")

after = registry_entries()
check(after.index("HypotLengthRule") == after.index("PerPixelLodRule") - 1 and
      after.index("HypotLengthRule") == after.index("HighpOnFp16OnlyPipeRule") + 1,
      f"between highp-on-fp16-only-pipe and per-pixel-lod: {after}")
check(len(after) == len(before) + 1, "exactly one registry line is added")
for step in ("TIERLINT_UPDATE_DOCS=1", "ninja", "--gtest_filter"):
    check(step in out, f"the next steps mention {step!r}: {out}")

# First and last positions keep the macro's continuation lines well-formed.
check(scaffold("aaa-first")[0] == 0, "an id sorting first is accepted")
check(scaffold("zzz-last")[0] == 0, "an id sorting last is accepted")
entries = registry_entries()
check(entries[0] == "AaaFirstRule" and entries[-1] == "ZzzLastRule", f"first and last: {entries}")

clang_format = shutil.which("clang-format")
if clang_format:
    for path in (os.path.join(root, "rules", "registry.cpp"), rule_file):
        proc = subprocess.run([clang_format, "--dry-run", "--Werror",
                               "--style=file:" + os.path.join(SOURCE, ".clang-format"), path],
                              capture_output=True, text=True)
        check(proc.returncode == 0, f"{path} is clang-formatted: {proc.stderr[:2000]}")

# Refusals change nothing.
files = snapshot()
for args, why in ((["hypot-length"], "an existing id"),
                  (["pow-gamma-conversion"], "a registered rule"),
                  (["helpers"], "a file under rules/ (helpers.cpp)"),
                  (["HypotLength"], "a CamelCase id"),
                  (["hypot_length"], "a snake_case id"),
                  (["-hypot"], "a leading dash"),
                  (["hypot--length"], "an empty word"),
                  (["1hypot"], "a leading digit")):
    rc, _, err = scaffold(*args)
    check(rc != 0, f"{why} is refused (exit {rc})")
    check("error" in err, f"{why}: the refusal says why: {err!r}")
check(snapshot() == files, "a refusal writes nothing")

# The generated rule compiles against the real headers, and the registry with it.
compiler = shutil.which("g++") or shutil.which("c++")
if compiler:
    include = ["-I" + os.path.join(SOURCE, "analyzer"), "-I" + SOURCE, "-I/usr/include/glslang"]
    for path in (rule_file, os.path.join(root, "rules", "registry.cpp")):
        proc = subprocess.run([compiler, "-std=c++17", "-fsyntax-only", "-Wall", "-Wextra",
                               "-Wno-unused-parameter", "-Werror", *include, path],
                              capture_output=True, text=True, timeout=300)
        check(proc.returncode == 0, f"{os.path.basename(path)} compiles: {proc.stderr[:3000]}")

finish("new-rule.py scaffolds, inserts sorted, refuses duplicates and bad ids")
