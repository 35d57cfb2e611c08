"""docs/ci/github-actions.yml, run as GitHub Actions would run it: its jobs in
`needs` order, the shard job once per matrix value, each step's `if:` decided
as GitHub does (no `if` = success(); always(), !cancelled(), hashFiles(...)),
its `run:` commands in `bash -e` in a checkout-like folder, and the actions it
uses (checkout, upload/download-artifact, upload-sarif) done on local folders.
The steps that install packages and build tierlint are replaced by this
build (/opt/tierlint -> a folder whose build/analyzer/tierlint is it).

On a tree where one shader does not compile, the workflow must still upload
the SARIF (with the compile error as an alert) and the merged report, and end
red; on a clean tree it must end green. Either way every command it documents
really runs. A push runs without the pull-request diff job; a pull request
(a base tree checked out at the base SHA, the head tree as the checkout) runs
it: the Markdown diff lands in $GITHUB_STEP_SUMMARY, and the job is red only
when a shader got slower beyond the threshold."""
import fnmatch
import glob
import json
import os
import re
import shutil
import subprocess
import sys

from cli_util import SKIP, SOURCE, TIERLINT, check, fail, finish, temp_dir

try:
    import yaml
except ImportError:
    print("skipped: no PyYAML (Debian: python3-yaml)")
    sys.exit(SKIP)

WORKFLOW = os.path.join(SOURCE, "docs", "ci", "github-actions.yml")
STATUS_FUNCTIONS = ("always()", "cancelled()", "success()", "failure()")

tmp = temp_dir()
opt = os.path.join(tmp, "opt-tierlint")  # stands for /opt/tierlint, the built clone
os.makedirs(os.path.join(opt, "build", "analyzer"))
os.symlink(TIERLINT, os.path.join(opt, "build", "analyzer", "tierlint"))


def is_setup(step):
    """Installing packages and cloning/building tierlint: done by this build."""
    text = step.get("run", "")
    return text.startswith("apt-get ") or "scripts/build.sh" in text


BASE_SHA = "b" * 40  # github.event.pull_request.base.sha: checks out the base tree
HEAD_SHA = "h" * 40
SERVER_URL, REPOSITORY = "https://github.example", "owner/game"


def substitute(text, matrix, context=None):
    def value(m):
        expr = m.group(1).strip()
        if expr.startswith("matrix.") and expr[len("matrix."):] in matrix:
            return str(matrix[expr[len("matrix."):]])
        if context and expr in context:
            return str(context[expr])
        fail(f"the test does not know the expression ${{{{ {expr} }}}} in the workflow")
    return re.sub(r"\$\{\{(.*?)\}\}", value, str(text))


def condition(expr, failed, workspace, event="push"):
    """A step's or job's `if:` as GitHub evaluates it; `failed`: so far."""
    if expr is None:
        return not failed
    expr = str(expr).strip()
    if expr.startswith("${{") and expr.endswith("}}"):
        expr = expr[3:-2].strip()
    value = True
    for term in (t.strip() for t in expr.split("&&")):
        hashed = re.fullmatch(r"hashFiles\('([^']+)'\) != ''", term)
        event_is = re.fullmatch(r"github\.event_name == '([a-z_]+)'", term)
        if term in ("always()", "!cancelled()"):
            continue  # nothing is cancelled here
        elif event_is:
            value = value and event == event_is.group(1)
        elif term == "success()":
            value = value and not failed
        elif term == "failure()":
            value = value and failed
        elif hashed:
            value = value and bool(glob.glob(os.path.join(workspace, hashed.group(1))))
        else:
            fail(f"the test does not know the condition {term!r} in the workflow")
    # Without a status function GitHub adds success().
    if not any(f in expr for f in STATUS_FUNCTIONS):
        value = value and not failed
    return value


class Run:
    """One run of the workflow on a copy of `tree`."""

    def __init__(self, name, tree, base_tree=None):
        """`base_tree`: a pull request's target (then the event is pull_request)."""
        self.root = os.path.join(tmp, name)
        self.tree = tree
        self.base_tree = base_tree
        self.event = "pull_request" if base_tree else "push"
        self.context = {"github.event_name": self.event}
        if base_tree:
            self.context.update({"github.event.pull_request.base.sha": BASE_SHA,
                                 "github.event.pull_request.head.sha": HEAD_SHA})
        self.summaries = {}  # job id -> what its steps wrote to $GITHUB_STEP_SUMMARY
        self.artifacts = os.path.join(self.root, "artifacts")
        self.sarif_uploads = []
        self.job_failed = {}  # job id -> whether any instance failed
        self.step_log = []    # (job, matrix, step name, "ok" | "failed" | "skipped")

    def uses(self, step, workspace, matrix):
        action = step["uses"].split("@")[0]
        args = {k: substitute(v, matrix, self.context) for k, v in (step.get("with") or {}).items()}
        if action == "actions/checkout":
            if args.get("ref", BASE_SHA) != BASE_SHA:
                fail(f"the test checks out the base SHA or the head, not {args['ref']}")
            tree = self.base_tree if "ref" in args else self.tree
            shutil.copytree(tree, os.path.join(workspace, args.get("path", "")), dirs_exist_ok=True)
            return True
        if action == "actions/upload-artifact":
            files = [f for p in args["path"].split("\n") if p.strip()
                     for f in glob.glob(os.path.join(workspace, p.strip()))]
            if not files:
                return args.get("if-no-files-found", "warn") != "error"
            folder = os.path.join(self.artifacts, args["name"])
            os.makedirs(folder, exist_ok=True)
            for f in files:
                shutil.copy(f, folder)
            return True
        if action == "actions/download-artifact":
            names = sorted(os.listdir(self.artifacts)) if os.path.isdir(self.artifacts) else []
            if "name" in args:  # one artifact, into the workspace
                if args["name"] not in names:
                    return False
                shutil.copytree(os.path.join(self.artifacts, args["name"]), workspace,
                                dirs_exist_ok=True)
                return True
            for name in fnmatch.filter(names, args["pattern"]):
                merge = args.get("merge-multiple", "").lower() == "true"
                target = workspace if merge else os.path.join(workspace, name)
                shutil.copytree(os.path.join(self.artifacts, name), target, dirs_exist_ok=True)
            return True
        if action == "github/codeql-action/upload-sarif":
            path = os.path.join(workspace, args["sarif_file"])
            if not os.path.isfile(path):
                return False
            self.sarif_uploads.append(path)
            return True
        fail(f"the test does not know the action {step['uses']}")

    def run_job(self, job_id, job, matrix):
        workspace = os.path.join(self.root, job_id + "".join(f"-{v}" for v in matrix.values()))
        os.makedirs(workspace)
        failed = False
        for i, step in enumerate(job["steps"]):
            name = step.get("name") or step.get("uses") or step["run"].split("\n")[0]
            if not condition(step.get("if"), failed, workspace, self.event):
                self.step_log.append((job_id, matrix, name, "skipped"))
                continue
            if "uses" in step:
                ok = self.uses(step, workspace, matrix)
            elif is_setup(step):
                ok = True
            else:
                script = os.path.join(self.root, f"{os.path.basename(workspace)}-step{i}.sh")
                with open(script, "w") as f:
                    f.write(substitute(step["run"], matrix, self.context)
                            .replace("/opt/tierlint", opt))
                summary = workspace + ".summary.md"
                env = dict(os.environ, GITHUB_WORKSPACE=workspace,
                           XDG_CACHE_HOME=os.path.join(self.root, "cache"),
                           GITHUB_STEP_SUMMARY=summary, GITHUB_SERVER_URL=SERVER_URL,
                           GITHUB_REPOSITORY=REPOSITORY, GITHUB_EVENT_NAME=self.event)
                env.update({k: substitute(v, matrix, self.context)
                            for k, v in (step.get("env") or {}).items()})
                env.pop("NO_COLOR", None)
                cwd = os.path.join(workspace, step.get("working-directory", ""))
                proc = subprocess.run(["bash", "-e", script], cwd=cwd, env=env,
                                      capture_output=True, text=True, timeout=600)
                if os.path.isfile(summary):
                    with open(summary) as f:
                        self.summaries[job_id] = f.read()
                ok = proc.returncode == 0
                if not ok:
                    print(f"({self.root}: {job_id} {matrix} '{name}' exited {proc.returncode}; "
                          f"stderr: {proc.stderr.strip()[-300:]})")
            self.step_log.append((job_id, matrix, name, "ok" if ok else "failed"))
            failed = failed or (not ok and not step.get("continue-on-error"))
        return failed, workspace

    def run(self):
        workflow = yaml.safe_load(open(WORKFLOW))
        jobs = workflow["jobs"]
        done = []
        self.workspaces = {}
        while len(done) < len(jobs):
            ready = [j for j in jobs if j not in done and
                     all(n in done for n in _needs(jobs[j]))]
            if not ready:
                fail("the workflow's `needs` form a cycle")
            job_id = ready[0]
            job = jobs[job_id]
            done.append(job_id)
            needs_failed = any(self.job_failed.get(n) is not False for n in _needs(job))
            if not condition(job.get("if"), needs_failed, self.root, self.event):
                self.job_failed[job_id] = None  # skipped: jobs that need it are skipped too
                continue
            strategy = job.get("strategy") or {}
            matrix = strategy.get("matrix") or {}
            if len(matrix) > 1:
                fail("the test runs a one-key matrix only")
            instances = [{k: v} for k, values in matrix.items() for v in values] or [{}]
            results = []
            for m in instances:
                # fail-fast (GitHub's default) cancels the instances still running
                # when one fails: here, all that come after it.
                if strategy.get("fail-fast", True) and any(f for f, _ in results):
                    self.step_log.append((job_id, m, "(cancelled by fail-fast)", "skipped"))
                    continue
                results.append(self.run_job(job_id, job, m))
            self.job_failed[job_id] = len(results) < len(instances) or any(f for f, _ in results)
            self.workspaces[job_id] = [w for _, w in results]
        return self


def _needs(job):
    needs = job.get("needs") or []
    return [needs] if isinstance(needs, str) else needs


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


# A repository whose shaders have no error-level finding (the workflow's last
# check fails on those too).
clean = os.path.join(tmp, "clean-tree")
for shader in ("brdf/old_school_blinn_phong.frag", "brdf/low_tier_lut.frag",
               "brdf/mid_tier_per_vertex.vert", "fp16/epsilon_1e5.frag"):
    os.makedirs(os.path.dirname(os.path.join(clean, "shaders", shader)), exist_ok=True)
    shutil.copy(os.path.join(SOURCE, "shaders", shader), os.path.join(clean, "shaders", shader))
shutil.copytree(os.path.join(SOURCE, "shaders", "include"), os.path.join(clean, "shaders", "include"))
broken_tree = os.path.join(tmp, "broken-tree")
shutil.copytree(clean, broken_tree)
write(os.path.join(broken_tree, "shaders", "broken.frag"),
      "#version 300 es\nprecision mediump float;\nout vec4 o;\n"
      "void main() { o = vec4(undefined_thing); }\n")

# --- One shader does not compile.
broken = Run("broken", broken_tree).run()
check(broken.job_failed.get("tierlint") is True,
      f"the shard with the broken shader is red: {broken.step_log}")
shards = sorted(os.listdir(broken.artifacts)) if os.path.isdir(broken.artifacts) else []
check(len([s for s in shards if s.startswith("tierlint-shard-")]) == 4,
      f"every shard's report is uploaded, the failed one's too: {shards}")
check("report" in broken.workspaces, f"the report job runs after a failed shard: {broken.step_log}")
check(len(broken.sarif_uploads) == 1, f"the SARIF is uploaded to code scanning: {broken.step_log}")
if broken.sarif_uploads:
    with open(broken.sarif_uploads[0]) as f:
        sarif = json.load(f)
    alerts = [(r["locations"][0]["physicalLocation"]["artifactLocation"]["uri"],
               r["locations"][0]["physicalLocation"].get("region", {}).get("startLine"))
              for r in sarif["runs"][0]["results"] if r["ruleId"] == "compile-error"]
    check(alerts == [("shaders/broken.frag", 4)],
          f"the uploaded SARIF has the compile error as an alert at its line: {alerts}")
    check(any(r["ruleId"] != "compile-error" for r in sarif["runs"][0]["results"]),
          "the uploaded SARIF has the other shaders' findings too")
merged = os.path.join(broken.artifacts, "tierlint-report", "tierlint.json")
check(os.path.isfile(merged), f"the merged report is uploaded: {shards}")
if os.path.isfile(merged):
    with open(merged) as f:
        report = json.load(f)
    statuses = {i["file"]: i.get("status") for i in report["inputs"]}
    check(statuses.get("shaders/broken.frag") == "error" and
          sum(1 for s in statuses.values() if s == "ok") >= 4,
          f"the merged report has every shader, the broken one as an error: {statuses}")
check(broken.job_failed.get("report") is True,
      f"the report job ends red when a shader does not compile: {broken.step_log}")

# --- Nothing wrong: green, and the SARIF is still uploaded.
good = Run("clean", clean).run()
check(good.job_failed == {"tierlint": False, "report": False, "diff": None},
      f"a clean tree passes every job, a push has no pull-request diff: "
      f"{good.job_failed} {good.step_log}")
check(len(good.sarif_uploads) == 1, "a clean run uploads its SARIF")
check(not any(status == "skipped" for _, _, _, status in good.step_log),
      f"a clean run runs every step: {good.step_log}")


# --- A pull request that makes a shader slower: the diff is in the job summary, the job red.
slower_tree = os.path.join(tmp, "slower-tree")
shutil.copytree(clean, slower_tree)
SLOWER = "shaders/brdf/low_tier_lut.frag"
with open(os.path.join(slower_tree, SLOWER)) as f:
    source = f.read()
anchor = "  gl_FragColor = vec4(direct + indirect, 1.0);\n"
if anchor not in source:
    fail(f"{SLOWER} no longer has the line the test adds its math before: {anchor!r}")
sheen = "  direct *= exp2(sin(NoL * 6.0)) * inversesqrt(RoL + 0.5) * log2(warpedRoL + 2.0);\n"
with open(os.path.join(slower_tree, SLOWER), "w") as f:
    f.write(source.replace(anchor, sheen + anchor, 1))
pr = Run("pull-request", slower_tree, base_tree=clean).run()
check(pr.job_failed == {"tierlint": False, "report": False, "diff": True},
      f"a slower shader turns only the diff job red: {pr.job_failed} {pr.step_log}")
summary = pr.summaries.get("diff", "")
check("| shader | GPU | cycles |" in summary and f"`{SLOWER}`" in summary,
      f"the job summary has the Markdown diff with the slower shader's rows:\n{summary[:2000]}")
check(f"({SERVER_URL}/{REPOSITORY}/blob/{HEAD_SHA}/{SLOWER})" in summary,
      f"its shader cells link to the pull request's head commit:\n{summary[:2000]}")
check(os.path.isfile(os.path.join(pr.artifacts, "tierlint-diff", "tierlint-diff.md")),
      "the Markdown diff is uploaded as an artifact too")
try:
    import markdown
    page = markdown.markdown(summary, extensions=["tables"])
    rows = re.findall(r"<tr>\s*<td[^>]*>(.*?)</td>\s*<td[^>]*>(.*?)</td>", page, re.S)
    check(any(SLOWER in cell for cell, _ in rows),
          f"the summary renders as a table with a row for {SLOWER}:\n{page[:2000]}")
except ImportError:
    print("(no python3-markdown: the summary's rendering is not checked)")

# --- A pull request that changes no shader: the diff job is green and says so.
same = Run("pull-request-unchanged", clean, base_tree=clean).run()
check(same.job_failed == {"tierlint": False, "report": False, "diff": False},
      f"an unchanged tree passes the diff job: {same.job_failed} {same.step_log}")
check("No regression" in same.summaries.get("diff", ""),
      f"its job summary says there is no regression:\n{same.summaries.get('diff', '')[:1000]}")

finish("the documented GitHub Actions workflow, run step by step")
