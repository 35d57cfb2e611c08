"""`diff OLD NEW --format markdown` as a pull request shows it, and `--format json`
against docs/schema/diff.schema.json. A bundled shader is copied to a base
and a head tree, the head's copy made slower with complex math, both trees
linted to JSON reports as CI would, and the diff parsed with a Markdown parser
from Debian (python3-markdown): a table with the documented columns, a
regressed row per GPU the shader got slower on beyond the threshold, links
only with --link-base."""
import html.parser
import os
import re
import shutil
import sys

from cli_util import SKIP, SOURCE, check, fail, finish, run, run_json, temp_dir, validator

try:
    import markdown
except ImportError:
    print("skipped: no Python-Markdown (Debian: python3-markdown)")
    sys.exit(SKIP)

GPUS = "mali-400-mp,sgx-535,adreno-305,g6x30,mali-t760"
SLOWER = "shaders/brdf/proposed.frag"
UNCHANGED = "shaders/brdf/low_tier_lut.frag"
HEADER = ["shader", "GPU", "cycles", "change", "registers", "bound", "budget share"]

tmp = temp_dir()
base = os.path.join(tmp, "base")
for shader in (SLOWER, UNCHANGED):
    os.makedirs(os.path.dirname(os.path.join(base, shader)), exist_ok=True)
    shutil.copy(os.path.join(SOURCE, shader), os.path.join(base, shader))
shutil.copytree(os.path.join(SOURCE, "shaders", "include"), os.path.join(base, "shaders", "include"))
head = os.path.join(tmp, "head")
shutil.copytree(base, head)
with open(os.path.join(head, SLOWER)) as f:
    source = f.read()
anchor = "  specTerm = min(specTerm, 100.0);\n"
if anchor not in source:
    fail(f"{SLOWER} no longer has the line the test adds its math after: {anchor!r}")
sheen = ("  // A sheen lobe: complex math per pixel.\n"
         "  specTerm += exp2(sin(NoV * 6.0)) * inversesqrt(NoL + 0.5) * pow(LoH, 5.0) * "
         "log2(r + 2.0);\n")
with open(os.path.join(head, SLOWER), "w") as f:
    f.write(source.replace(anchor, anchor + sheen, 1))


def lint(tree, name):
    path = os.path.join(tmp, name)
    run("lint", "shaders", "--gpu", GPUS, "--format", "json", "-o", path, "--fail-on", "never",
        "--no-cache", cwd=tree, check_rc=0)
    return path


old, new = lint(base, "base.json"), lint(head, "head.json")


class Tables(html.parser.HTMLParser):
    """The <table>s of an HTML text: per table its rows, a row its cells
    (text, and the links in it)."""

    def __init__(self):
        super().__init__()
        self.tables, self.cell, self.links = [], None, None

    def handle_starttag(self, tag, attrs):
        if tag == "table":
            self.tables.append([])
        elif tag == "tr" and self.tables:
            self.tables[-1].append([])
        elif tag in ("td", "th") and self.tables:
            self.cell, self.links = "", []
        elif tag == "a" and self.cell is not None:
            self.links.append(dict(attrs).get("href"))

    def handle_endtag(self, tag):
        if tag in ("td", "th") and self.cell is not None:
            self.tables[-1][-1].append((self.cell.strip(), self.links))
            self.cell = None

    def handle_data(self, data):
        if self.cell is not None:
            self.cell += data


def rendered(*args):
    rc, text, err = run("diff", old, new, "--format", "markdown", *args, cwd=head)
    page = markdown.markdown(text, extensions=["tables"])
    parser = Tables()
    parser.feed(page)
    return rc, text, page, parser.tables


def cost_table(tables):
    found = [t for t in tables if t and [c for c, _ in t[0]] == HEADER]
    return found[0] if found else None


rc, data, _ = run_json("diff", old, new, "--format", "json", "--fail-above", "5", cwd=head)
regressed = [c for c in data["changes"] if c["regressed"]]
check(regressed and all(c["input"].startswith(SLOWER) for c in regressed),
      f"the shader made slower regressed beyond 5% on some GPU (the case being tested): {regressed}")
check(not any(c["input"].startswith(UNCHANGED) for c in data["changes"]),
      "the unchanged shader has no cost change")

# --- The regressions render as a table: one row per regressed variant x GPU, worst first.
rc, text, page, tables = rendered("--fail-above", "5")
check(rc == 1, f"a regression beyond --fail-above exits 1 in markdown as in text (got {rc})")
table = cost_table(tables)
check(table is not None, f"the Markdown renders a table with the columns {HEADER}:\n{page[:3000]}")
if table:
    rows = [[c for c, _ in row] for row in table[1:]]
    check(len(rows) == len(regressed),
          f"one row per regression ({len(regressed)}), the others collapsed:\n{rows}")
    for change in regressed:
        row = next((r for r in rows if r[0] == change["input"] and r[1] == change["model"]), None)
        check(row is not None, f"a row for {change['input']} on {change['model']}: {rows}")
        if row:
            before, after = (float(x) for x in row[2].split("→"))
            check(abs(before - change["cycles_before"]) < 0.01 and
                  abs(after - change["cycles_after"]) < 0.01,
                  f"its cycles are old → new: {row[2]} for {change}")
            check(re.match(r"\+\d", row[3]) and float(re.findall(r"[\d.]+", row[3])[0]) > 5,
                  f"its change is the slowdown in percent, above the threshold: {row[3]}")
            check(row[5] and row[6], f"it names the bound unit and the budget share: {row}")
    shown = [float(re.findall(r"[\d.]+", r[3])[0]) for r in rows]
    check(shown == sorted(shown, reverse=True), f"the worst regression comes first: {shown}")
    check(not any(link for row in table for _, links in row for link in links),
          "without --link-base no cell links anywhere (a relative link leads nowhere in a PR)")
check("<details>" in text and "other cost change(s)" in text,
      "the changes within the threshold are collapsed in <details>")
headline = text.splitlines()[2]
check(f"{data['regressed']} regression(s)" in headline and
      f"{data['compared']['variants']} variant(s) of {data['compared']['files']} shader(s)"
      in headline, f"the headline counts the regressions and what was compared: {headline!r}")
tier_table = [t for t in tables if t and t[0][0][0] == "tier"]
check(tier_table and {r[0][0] for r in tier_table[0][1:]} == {t["tier"] for t in data["tiers"]},
      f"the helped/hurt table has a row per tier: {tier_table}")
rc2, text2, _, _ = rendered("--fail-above", "5")
check(text2 == text, "the Markdown is the same on a rerun, byte for byte")

# --- With --link-base: shaders and findings link to URL/PATH#LLINE.
url = "https://github.com/example/game/blob/0123abc"
_, linked_text, linked_page, linked_tables = rendered("--fail-above", "5", "--link-base", url + "/")
table = cost_table(linked_tables)
check(table and all(links == [f"{url}/{SLOWER}"] for (_, links) in (row[0] for row in table[1:])),
      f"each row's shader links to the file under the link base: {table}")
for finding in data["findings"]:
    # New findings are in the page; moved ones in <details>, whose Markdown
    # GitHub renders and Python-Markdown leaves as it is.
    target = f'{url}/{finding["file"]}#L{finding["line"]}'
    if finding["kind"] == "new":
        check(f'href="{target}"' in linked_page, f"the new finding links to its line: {target}")
    if finding["kind"] == "moved":
        check(f"]({target})" in linked_text, f"the moved finding links to its new line: {target}")
check(any(f["kind"] in ("new", "moved") for f in data["findings"]),
      f"the change adds or moves a finding (the case being tested): {data['findings']}")

# --- --fail-on: new findings gate the diff too.
_, all_new, _ = run_json("diff", old, new, "--format", "json", "--fail-on", "note", cwd=head)
new_findings = [f for f in all_new["findings"] if f["kind"] == "new"]
rc, _, _ = run("diff", old, new, "--fail-on", "note", cwd=head)
check(rc == (1 if new_findings else 0) and all_new["regressed"] == len(new_findings),
      f"--fail-on note exits 1 on the new findings ({len(new_findings)}), got {rc}")
rc, _, _ = run("diff", old, new, cwd=head)
check(rc == 0, f"without --fail-above or --fail-on diff does not fail (got {rc})")

# --- --format json matches its schema, with and without a gate, with added and removed shaders.
schema = validator(os.path.join(SOURCE, "docs", "schema", "diff.schema.json"))
for args in ([], ["--fail-above", "5", "--fail-on", "warning"]):
    for a, b in ((old, new), (new, old)):
        _, doc, _ = run_json("diff", a, b, "--format", "json", *args, cwd=head)
        errors = [e.message for e in schema.iter_errors(doc)]
        check(not errors, f"diff --format json {' '.join(args)} matches diff.schema.json: {errors[:3]}")
only_lut = os.path.join(tmp, "lut.json")
run("analyze", UNCHANGED, "--gpu", "mali-400-mp,tegra-k1", "--format", "json", "-o", only_lut,
    "--no-cache", cwd=head, check_rc=0)
_, doc, _ = run_json("diff", only_lut, new, "--format", "json", "--fail-above", "5", cwd=head)
errors = [e.message for e in schema.iter_errors(doc)]
check(not errors and doc["added"] and doc["models_only_in_old"] == ["tegra-k1"] and
      doc["findings"] == [],
      f"a diff with added shaders and a lone model matches the schema too: {errors[:3]}")
_, md, _ = run("diff", only_lut, new, "--format", "markdown", cwd=head)
check("only in the old report: tegra-k1" in md, f"the Markdown names the lone model:\n{md}")

finish("diff --format markdown renders a regressions table; --format json matches its schema")
