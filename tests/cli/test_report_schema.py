"""The JSON report is the contract CI scripts parse: it validates against
docs/schema/report.schema.json, and the SARIF against the official SARIF 2.1.0 schema."""
import os

from cli_util import SHARED, SOURCE, check, finish, run, run_json, temp_dir, validator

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

# A run with a missing input and a failed one: the run's own diagnostics are in
# the report too (render and SARIF read them from it), and it still validates.
failing_dir = temp_dir()
with open(os.path.join(failing_dir, "bad.frag"), "w") as f:
    f.write("#version 100\nvoid main() { gl_FragColor = vec4(x); }\n")
rc, failed_report, _ = run_json("lint", os.path.join(failing_dir, "bad.frag"),
                                os.path.join(failing_dir, "missing.frag"), "--format", "json",
                                "--no-cache")
errors = list(report_validator.iter_errors(failed_report))
for e in errors[:10]:
    print("schema:", list(e.path), e.message[:200])
check(rc == 2 and not errors, f"a report with failed inputs matches the report schema (exit {rc})")
check([d["file"] for d in failed_report.get("diagnostics", [])] ==
      [os.path.join(failing_dir, "missing.frag")],
      f"the missing input is in the report's diagnostics: {failed_report.get('diagnostics')}")

# A shard's report says which shard of which run it is (merge checks the set).
rc, shard_report, _ = run_json("lint", "shaders/brdf", "--format", "json", "--fail-on", "never",
                               "--shard", "1/2", "--no-cache")
errors = list(report_validator.iter_errors(shard_report))
for e in errors[:10]:
    print("schema:", list(e.path), e.message[:200])
check(not errors and shard_report["shard"]["count"] == 2, "a --shard report matches the report schema")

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
    driver = sarif["runs"][0]["tool"]["driver"]
    rules = [r["id"] for r in driver["rules"]]
    check(all(r["ruleId"] in rules for r in results), "every result's rule is described")
    check(all(rules[r["ruleIndex"]] == r["ruleId"] for r in results),
          "every result's ruleIndex points at its rule")
    # Code scanning links each alert to the rule's page: it must be this
    # repository's docs/rules/<id>.md, and that page must exist.
    home = driver.get("informationUri", "")
    check(home.startswith("https://"), f"the driver has an informationUri: {home!r}")
    for r in driver["rules"]:
        help_uri = r.get("helpUri", "")
        page = help_uri.split("/blob/main/", 1)[-1]
        check(help_uri.startswith(home + "/") and page == f"docs/rules/{r['id']}.md" and
              os.path.exists(os.path.join(SOURCE, page)),
              f"rule {r['id']}: helpUri {help_uri!r} is its page in docs/rules/ of {home}")
        check(r.get("name") and r["name"] != r["id"] and r["name"][0].isupper() and
              "-" not in r["name"], f"rule {r['id']}: a PascalCase name, not the id: {r.get('name')}")
    check("compile-error" in rules and
          driver["rules"][rules.index("compile-error")]["defaultConfiguration"]["level"] == "error",
          "compile-error is described among the rules, as an error")
    # A shader that fails to compile is a failed run in code scanning, not a
    # green one: invocations[0] says so and carries the compiler's message.
    tmp = temp_dir()
    broken = os.path.join(tmp, "broken.frag")
    with open(broken, "w") as f:
        f.write("#version 300 es\nprecision mediump float;\nout vec4 o;\n"
                "void main() { o = vec4(undefined_thing); }\n")
    good = os.path.join(SOURCE, "shaders/brdf/old_school_blinn_phong.frag")
    rc, sarif, _ = run_json("lint", broken, good, "--format", "sarif", "--fail-on", "never", "--no-cache")
    check(rc == 2, f"a compile error exits 2 with --format sarif (got {rc})")
    errors = list(validator(sarif_schema).iter_errors(sarif))
    for e in errors[:10]:
        print("sarif:", list(e.path), e.message[:200])
    check(not errors, "SARIF with a failed input validates against the SARIF 2.1.0 schema")
    invocations = sarif["runs"][0].get("invocations", [])
    check(len(invocations) == 1 and invocations[0].get("executionSuccessful") is False,
          f"a failed input makes executionSuccessful false: {invocations}")
    notes = invocations[0].get("toolExecutionNotifications", []) if invocations else []
    check(len(notes) == 1, f"one notification per input diagnostic: {notes}")
    if notes:
        n = notes[0]
        loc = n["locations"][0]["physicalLocation"]
        check(n["level"] == "error" and "undefined_thing" in n["message"]["text"],
              f"the notification is the compiler's error: {n}")
        # (outside the working folder: an absolute file URI, as results have)
        check(loc["artifactLocation"] == {"uri": "file://" + broken} and
              loc["region"] == {"startLine": 4, "startColumn": 24},
              f"the notification points at the file, line and column as results do: {loc}")
    # ... and an alert at the compiler's line: code scanning shows results only.
    compile_errors = [r for r in sarif["runs"][0]["results"] if r["ruleId"] == "compile-error"]
    check(len(compile_errors) == 1, f"one compile-error result for the broken shader: "
          f"{compile_errors}")
    if compile_errors:
        r = compile_errors[0]
        rule_ids = [d["id"] for d in sarif["runs"][0]["tool"]["driver"]["rules"]]
        check(r["level"] == "error" and "undefined_thing" in r["message"]["text"] and
              rule_ids[r["ruleIndex"]] == "compile-error",
              f"the compile-error result is an error with the compiler's message: {r}")
        check(r["locations"][0]["physicalLocation"] == {
                  "artifactLocation": {"uri": "file://" + broken},
                  "region": {"startLine": 4, "startColumn": 24}},
              f"the compile-error result is at the compiler's file, line and column: {r}")
        check(r.get("partialFingerprints", {}).get("tierlintFingerprint/v1"),
              "the compile-error result has a fingerprint (alerts survive re-runs)")
    check(any(r["ruleId"] != "compile-error" for r in sarif["runs"][0]["results"]),
          "the findings of the shader that compiled are still there")
    # The same SARIF from the saved JSON report (the CI artifact path).
    saved = os.path.join(tmp, "failed.json")
    run("lint", broken, good, "--format", "json", "--fail-on", "never", "--no-cache", "-o", saved)
    rc, rendered, _ = run_json("render", saved, "--format", "sarif")
    check(rendered == sarif, "render --format sarif of the saved report equals lint --format sarif")
    # A missing #include is the preprocessor's error at the #include line; the same
    # error in every variant of a file is one alert.
    with open(os.path.join(tmp, "includer.frag"), "w") as f:
        f.write("#version 300 es\n#pragma multi_compile _ FOG\nprecision mediump float;\n"
                "#include \"no_such_file.glsl\"\nout vec4 o;\nvoid main() { o = vec4(1.0); }\n")
    rc, other, _ = run_json("lint", os.path.join(tmp, "includer.frag"), "--format", "sarif",
                            "--fail-on", "never", "--no-cache")
    includes = [(r["locations"][0]["physicalLocation"].get("region"), r["message"]["text"])
                for r in other["runs"][0]["results"] if r["ruleId"] == "compile-error"]
    check(rc == 2 and len(includes) == 1 and includes[0][0] == {"startLine": 4, "startColumn": 1}
          and "no_such_file.glsl" in includes[0][1],
          f"a missing #include is one compile-error result at its line (2 variants): {includes}")
    # An error that points at no line (invalid SPIR-V) is no alert, only a notification.
    with open(os.path.join(tmp, "garbage.spv"), "wb") as f:
        f.write(b"not spir-v")
    rc, other, _ = run_json("lint", os.path.join(tmp, "garbage.spv"), "--format", "sarif",
                            "--fail-on", "never", "--no-cache")
    run0 = other["runs"][0]
    check(rc == 2 and not run0["results"] and run0["invocations"][0].get(
              "toolExecutionNotifications"),
          f"an input error without a line is a notification, not a result: {run0['results']}")
    rc, sarif, _ = run_json("lint", good, "--format", "sarif", "--fail-on", "never")
    invocations = sarif["runs"][0].get("invocations", [])
    check(len(invocations) == 1 and invocations[0].get("executionSuccessful") is True and
          not invocations[0].get("toolExecutionNotifications"),
          f"a clean run is a successful invocation without notifications: {invocations}")
else:
    print("skipped SARIF schema check: no ../shared/schemas")

finish("report and SARIF schemas")
