#!/usr/bin/env python3
"""Scaffolds a new lint rule, as clang-tidy's add_new_check.py does.

    scripts/new-rule.py RULE-ID [--severity note|warning|error] [--root DIR]

writes the three things a rule is (rules/rule.h):

  rules/<rule_id>.cpp         the rule: RuleInfo metadata with the docs' fixed
                              headings to fill in, and an empty check
  rules/registry.cpp          one line RULE(<RuleId>Rule) in TIERLINT_RULES,
                              in sorted position
  tests/rules/<rule-id>.frag  its fixture, with a placeholder expectation

and prints the next steps. It refuses an id that is not kebab-case or that a
rule, a file under rules/ or a fixture already has. Nothing is written unless
all three can be.
"""
import argparse
import os
import re
import sys

KEBAB = re.compile(r"[a-z][a-z0-9]*(-[a-z0-9]+)*")
REGISTRY_START = "#define TIERLINT_RULES(RULE)"
ENTRY = re.compile(r"^\s*RULE\((\w+)\)\s*\\?\s*$")
SEVERITIES = {"note": "kNote", "warning": "kWarning", "error": "kError"}

RULE_TEMPLATE = """\
// {id}: TODO: the pattern this rule flags, and in a few words why it costs on
// the GPUs it affects (this comment is for readers of the code; the docs come
// from the fields below).
#include "rules/rules.h"

namespace tierlint {{

Rule {factory}() {{
  Rule rule;
  rule.info.id = "{id}";
  // One line, lower-case, naming the pattern (`tierlint explain`, SARIF).
  rule.info.summary = "TODO: one-line summary";
  rule.info.default_severity = Severity::{severity};
  // The docs, with the fixed headings of docs/rules/{id}.md, which is generated
  // from them (TIERLINT_UPDATE_DOCS=1; see the rule-docs test).
  // "What it flags": the exact condition, and where the finding goes.
  rule.info.what_it_flags = "TODO: what it flags";
  // "Why it costs on these GPUs": the hardware reason, citing the seed slide.
  rule.info.why = "TODO: why it costs";
  // "Example": GLSL that triggers the rule.
  rule.info.example = "TODO: GLSL example";
  // "Instead": what to write instead.
  rule.info.instead = "TODO: what to write instead";
  // "Models affected": which models, by which field of the model data.
  rule.info.models_affected = "TODO: models affected";
  // "Options": each with its default, read in the check with ctx.option("name"):
  // rule.info.options = {{{{"name", 1.0, "what the option changes"}}}};
  rule.check = [](RuleContext& ctx) {{
    // TODO: read the shared analyses (ctx.analysis(): op counts, register
    // pressure, lane usage, value ranges, FP16 hazards) and the scores
    // (ctx.scores()), and report each finding at its source line:
    //   ctx.Report(ctx.Locate(instruction.line), "lower-case message", model,
    //              "the numbers for this model", Json{{...}});
  }};
  return rule;
}}

}}  // namespace tierlint
"""

FIXTURE_TEMPLATE = """\
#version 100
// Fixture for {id}: TODO: what this shader shows. Each line the rule must
// report has an expect comment on the line above (the format is in
// tests/unit/rule_fixtures_test.cpp); look-alike lines the rule must not
// report have none. Rename to .vert for a vertex-stage rule.
precision mediump float;

varying vec2 vUV;

void main() {{
  // expect: {id}
  gl_FragColor = vec4(vUV, 0.0, 1.0);  // TODO: the pattern the rule flags
}}
"""


def factory_of(rule_id):
    """fp16-constant-overflow -> Fp16ConstantOverflowRule."""
    return "".join(part[0].upper() + part[1:] for part in rule_id.split("-")) + "Rule"


def id_of(factory):
    """Fp16ConstantOverflowRule -> fp16-constant-overflow (the registry's sort key)."""
    name = factory[: -len("Rule")] if factory.endswith("Rule") else factory
    return re.sub(r"(?<!^)(?=[A-Z])", "-", name).lower()


def render_registry_block(factories):
    """The TIERLINT_RULES macro with its backslashes aligned as clang-format aligns them."""
    lines = [REGISTRY_START] + [f"  RULE({f})" for f in factories]
    width = max(len(line) for line in lines)
    return [line.ljust(width) + " \\" for line in lines[:-1]] + [lines[-1]]


def insert_registry_line(text, factory, rule_id):
    """`text` (registry.cpp) with RULE(factory) in sorted position; raises ValueError."""
    lines = text.split("\n")
    try:
        start = next(i for i, line in enumerate(lines) if line.startswith(REGISTRY_START))
    except StopIteration:
        raise ValueError(f"no '{REGISTRY_START}' list in rules/registry.cpp")
    end = start
    while lines[end].rstrip().endswith("\\"):
        end += 1
    factories = []
    for line in lines[start + 1 : end + 1]:
        match = ENTRY.match(line)
        if not match:
            raise ValueError(f"unexpected line in the TIERLINT_RULES list: {line.strip()!r}")
        factories.append(match.group(1))
    if factory in factories:
        raise ValueError(f"rules/registry.cpp already lists {factory}")
    position = sum(1 for f in factories if id_of(f) < rule_id)
    factories.insert(position, factory)
    return "\n".join(lines[:start] + render_registry_block(factories) + lines[end + 1 :])


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("rule_id", metavar="RULE-ID",
                        help="kebab-case, named after the pattern flagged (fp16-epsilon-underflow)")
    parser.add_argument("--severity", choices=sorted(SEVERITIES), default="warning",
                        help="the rule's default severity (default: warning)")
    parser.add_argument("--root", default=os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                        help="the checkout to add the rule to (default: the one this script is in)")
    args = parser.parse_args()
    rule_id = args.rule_id

    def refuse(message):
        print(f"new-rule.py: error: {message}", file=sys.stderr)
        return 1

    if not KEBAB.fullmatch(rule_id):
        return refuse(f"'{rule_id}' is not a kebab-case id (lower-case words and digits "
                      "joined by '-', starting with a letter: fp16-epsilon-underflow)")
    rule_file = os.path.join(args.root, "rules", rule_id.replace("-", "_") + ".cpp")
    registry = os.path.join(args.root, "rules", "registry.cpp")
    fixture_dir = os.path.join(args.root, "tests", "rules")
    fixture = os.path.join(fixture_dir, rule_id + ".frag")
    if not os.path.isfile(registry):
        return refuse(f"{registry} not found (is --root a tierlint checkout?)")
    for existing in (rule_file, fixture, os.path.join(fixture_dir, rule_id + ".vert")):
        if os.path.exists(existing):
            return refuse(f"{os.path.relpath(existing, args.root)} already exists")
    factory = factory_of(rule_id)
    with open(registry, encoding="utf-8") as f:
        registry_text = f.read()
    try:
        new_registry = insert_registry_line(registry_text, factory, rule_id)
    except ValueError as e:
        return refuse(str(e))

    with open(rule_file, "w", encoding="utf-8") as f:
        f.write(RULE_TEMPLATE.format(id=rule_id, factory=factory,
                                     severity=SEVERITIES[args.severity]))
    os.makedirs(fixture_dir, exist_ok=True)
    with open(fixture, "w", encoding="utf-8") as f:
        f.write(FIXTURE_TEMPLATE.format(id=rule_id))
    with open(registry, "w", encoding="utf-8") as f:
        f.write(new_registry)

    rel = lambda path: os.path.relpath(path, args.root)  # noqa: E731
    print(f"""created {rel(rule_file)} ({factory}, default severity {args.severity})
created {rel(fixture)}
added RULE({factory}) to {rel(registry)}

Next steps:
  1. Fill in the TODOs of {rel(rule_file)}: the docs fields and the check.
  2. Write the fixture {rel(fixture)}: shader lines the rule must report, each
     under an `// expect: {rule_id}` comment, and look-alikes it must not report.
  3. Build (the rule file is picked up by the glob in analyzer/CMakeLists.txt):
       cmake -S . -B build -G Ninja && ninja -C build tierlint tierlint_tests
  4. Generate docs/rules/{rule_id}.md and the rule list in docs/rules/README.md:
       TIERLINT_UPDATE_DOCS=1 ./build/tests/tierlint_tests --gtest_filter='RuleDocs.*'
  5. Run the fixture and registry tests (the fixture fails until the check reports):
       ./build/tests/tierlint_tests --gtest_filter='RuleFixtures*:RuleRegistry.*:RuleDocs.*'
  6. clang-format -i {rel(rule_file)}""")
    return 0


if __name__ == "__main__":
    sys.exit(main())
