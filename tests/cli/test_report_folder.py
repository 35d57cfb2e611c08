"""`report --out DIR`: the folder a CI step globs. Its files validate against the
published schemas, each model's file has that model's findings and the failed
inputs' errors, index.json a summary per model; a rerun with fewer models leaves
no stale file behind, and a file tierlint did not write is never replaced."""
import json
import os
import shutil

from cli_util import SOURCE, check, finish, run, run_json, temp_dir, validator

SCHEMAS = os.path.join(SOURCE, "docs", "schema")
ALL = [os.path.join(SCHEMAS, n) for n in
       ("report.schema.json", "report-index.schema.json", "model-report.schema.json")]
index_validator = validator(ALL[1], also=ALL)
model_validator = validator(ALL[2], also=ALL)


def load(path):
    with open(path) as f:
        return json.load(f)


def schema_errors(v, document):
    errors = sorted(v.iter_errors(document), key=lambda e: list(e.path))
    for e in errors[:5]:
        print("schema:", list(e.path), e.message[:300])
    return errors


def folder(path):
    """{name: bytes} of the files in a folder."""
    out = {}
    for name in sorted(os.listdir(path)):
        with open(os.path.join(path, name), "rb") as f:
            out[name] = f.read()
    return out


tmp = temp_dir()
bad = os.path.join(tmp, "bad.frag")
with open(bad, "w") as f:
    f.write("#version 100\nprecision mediump float;\nvoid main() { gl_FragColor = vec4(nope); }\n")
models = ["sgx-535", "mali-400-mp", "g6x30", "tegra-k1"]

# --- The files validate, and hold what the lint run has, model by model.
out = os.path.join(tmp, "out")
rc, _, err = run("report", "shaders/brdf", bad, "--gpu", ",".join(models), "--out", out, "-q",
                 "--no-cache")
check(rc == 2, f"a failed input makes report exit 2, as lint does (got {rc}: {err[-500:]})")
check(sorted(os.listdir(out)) == sorted([m + ".json" for m in models] + ["index.json"]),
      f"one file per model plus index.json: {sorted(os.listdir(out))}")
index = load(os.path.join(out, "index.json"))
check(not schema_errors(index_validator, index), "index.json matches report-index.schema.json")
_, linted, _ = run_json("lint", "shaders/brdf", bad, "--gpu", ",".join(models), "--format", "json",
                        "--fail-on", "never", "--no-cache")
check(linted["findings"], "the bundled BRDF shaders have findings (the case being tested)")
for entry in index["models"]:
    model_id = entry["id"]
    per_model = load(os.path.join(out, entry["file"]))
    check(not schema_errors(model_validator, per_model),
          f"{entry['file']} matches model-report.schema.json")
    check(per_model["model"]["id"] == model_id and per_model["summary"] == entry["summary"],
          f"{entry['file']} is {model_id}'s, with the summary index.json gives it")
    # Findings: exactly the lint run's that fire on this model, with its note.
    wanted = [f for f in linted["findings"] if not f["models"] or model_id in f["models"]]
    got = per_model["findings"]
    check([(f["rule"], f["fingerprint"]) for f in got] ==
          [(f["rule"], f["fingerprint"]) for f in wanted],
          f"{model_id}: the findings are the lint run's on this model ({len(got)} vs {len(wanted)})")
    for f, w in zip(got, wanted):
        if w["models"] and model_id in w.get("model_notes", {}):
            check(f.get("note") == w["model_notes"][model_id],
                  f"{model_id}: {f['rule']} has this model's note: {f.get('note')!r}")
    # The summary counts what the file holds.
    summary = per_model["summary"]
    severities = [f["severity"] for f in got]
    check(summary["findings"] == {s: severities.count(s) for s in ("error", "warning", "note")},
          f"{model_id}: summary.findings counts the file's findings: {summary['findings']}")
    scores = [i["score"] for i in per_model["inputs"] if i["score"]]
    over = [s for s in scores if s["budget"] and not s["budget"]["pass"]]
    check(summary["budget_failures"] == len(over) and
          summary["budget_checked"] == len([s for s in scores if s["budget"]]),
          f"{model_id}: summary.budget_failures counts the inputs over budget: {summary}")
    check(summary["failed_inputs"] == 1 and summary["inputs"] == len(linted["inputs"]),
          f"{model_id}: summary counts the inputs and the failed one: {summary}")
    # The failed input carries the compiler's error.
    failed = [i for i in per_model["inputs"] if i["file"] == bad]
    check(len(failed) == 1 and failed[0]["status"] == "error" and failed[0]["score"] is None and
          any("nope" in d["message"] and d["severity"] == "error" for d in failed[0]["diagnostics"]),
          f"{model_id}: the failed input has its error message: {failed}")
over_any = [m for m in index["models"] if m["summary"]["budget_failures"]]
check(over_any, "some model has a budget failure on the BRDF shaders (the summary is exercised)")

# --- Same input, same bytes.
again = os.path.join(tmp, "again")
run("report", "shaders/brdf", bad, "--gpu", ",".join(models), "--out", again, "-q", "--no-cache")
check(folder(out) == folder(again), "report --out is byte-identical across runs")

# --- A rerun with fewer models removes the earlier run's other model files, and
# only those: a user's files in the folder stay.
with open(os.path.join(out, "notes.txt"), "w") as f:
    f.write("mine\n")
with open(os.path.join(out, "thresholds.json"), "w") as f:
    f.write('{"schema": {"name": "my-thresholds"}}\n')
rc, _, err = run("report", "shaders/brdf", "--gpu", "mali-400-mp", "--out", out, "-q")
check(rc == 0, f"the rerun exits 0 (got {rc}: {err})")
check(sorted(os.listdir(out)) == ["index.json", "mali-400-mp.json", "notes.txt", "thresholds.json"],
      f"the stale model files are gone, the user's files stay: {sorted(os.listdir(out))}")
check("removed 3 stale model report(s)" in err and "sgx-535.json" in err,
      f"the rerun says which stale files it removed: {err!r}")
check([m["id"] for m in load(os.path.join(out, "index.json"))["models"]] == ["mali-400-mp"],
      "index.json lists this run's models only")

# --- A file tierlint did not write, in the way: refused, the folder untouched.
for name in ("g6x30.json", "index.json"):
    clash = os.path.join(tmp, "clash_" + name)
    shutil.copytree(again, clash)
    with open(os.path.join(clash, name), "w") as f:
        f.write('{"hand": "written"}\n')
    before = folder(clash)
    rc, _, err = run("report", "shaders/brdf", "--gpu", "g6x30", "--out", clash, "-q")
    check(rc == 2 and os.path.join(clash, name) in err and "did not write" in err,
          f"a foreign {name} in the way is refused, naming it: {rc} {err!r}")
    check(folder(clash) == before, f"a refused run leaves the folder as it was ({name})")

# --- --out a file: refused with the reason.
rc, _, err = run("report", "shaders/brdf", "--gpu", "g6x30", "--out", bad, "-q")
check(rc == 2 and bad in err, f"--out naming a file is refused: {err!r}")

finish("report --out: schemas, findings per model, stale files, foreign files")
