"""The JSON report is the contract CI scripts parse: it validates against
docs/schema/report.schema.json, and the SARIF against the official SARIF 2.1.0 schema."""
import os

from cli_util import SHARED, SOURCE, check, finish, run_json, validator

report_validator = validator(os.path.join(SOURCE, "docs/schema/report.schema.json"))

rc, report, _ = run_json("analyze", "shaders", "--format", "json")
check(rc == 0, f"analyze shaders/ exits 0 (got {rc})")
errors = sorted(report_validator.iter_errors(report), key=lambda e: list(e.path))
for e in errors[:10]:
    print("schema:", list(e.path), e.message[:200])
check(not errors, "analyze JSON matches the report schema")

# The keys the issue promises CI scripts.
for entry in report["inputs"]:
    if "profile" not in entry:
        continue
    p = entry["profile"]
    for path in ("longest", "shortest", "total"):
        for key in ("simple", "complex"):
            check(key in p[path]["alu"], f"profile.{path}.alu.{key}")
        for key in ("rcp", "rsq", "sqrt", "exp", "log", "sincos"):
            check(key in p[path]["alu"]["by_op"], f"profile.{path}.alu.by_op.{key}")
        for key in ("total", "cube", "cube_lod", "dependent"):
            check(key in p[path]["tex"], f"profile.{path}.tex.{key}")
    check("lines" in p, "profile.lines")
    for g in entry["gpus"]:
        for key in ("alu", "tex", "total"):
            check(key in g["cycles"]["longest"] and key in g["cycles"]["shortest"], f"gpus[].cycles.*.{key}")

rc, linted, _ = run_json("lint", "shaders", "--format", "json", "--fail-on", "never")
check(rc == 0, f"lint --fail-on never exits 0 (got {rc})")
errors = list(report_validator.iter_errors(linted))
for e in errors[:10]:
    print("schema:", list(e.path), e.message[:200])
check(not errors, "lint JSON matches the report schema")
check(len(linted.get("findings", [])) > 0, "the bundled shaders have findings")
# Baselines and SARIF consumers key findings by fingerprint: two different
# findings must never share one (the corpus has many more shapes than shaders/).
fingerprint_sets = [("shaders/", linted)]
corpus = os.path.join(SHARED, "corpus")
if os.path.isdir(corpus):
    _, corpus_linted, _ = run_json("lint", corpus, "--format", "json", "--fail-on", "never", "-q")
    fingerprint_sets.append(("../shared/corpus", corpus_linted))
for name, lint_report in fingerprint_sets:
    prints = [f["fingerprint"] for f in lint_report["findings"]]
    dupes = sorted({p for p in prints if prints.count(p) > 1})
    check(not dupes, f"fingerprints are unique on {name} ({len(prints)} findings; shared: {dupes[:3]})")

sarif_schema = os.path.join(SHARED, "schemas", "sarif-schema-2.1.0.json")
if os.path.exists(sarif_schema):
    rc, sarif, _ = run_json("lint", "shaders", "--format", "sarif", "--fail-on", "never")
    errors = list(validator(sarif_schema).iter_errors(sarif))
    for e in errors[:10]:
        print("sarif:", list(e.path), e.message[:200])
    check(not errors, "SARIF validates against the SARIF 2.1.0 schema")
    results = sarif["runs"][0]["results"]
    check(len(results) == len(linted["findings"]), "one SARIF result per finding")
    check(all("partialFingerprints" in r for r in results), "every result has partialFingerprints")
    rules = [r["id"] for r in sarif["runs"][0]["tool"]["driver"]["rules"]]
    check(all(r["ruleId"] in rules for r in results), "every result's rule is described")
else:
    print("skipped SARIF schema check: no ../shared/schemas")

finish("report and SARIF schemas")
