"""Variants at scale and the workflows: expansion, dedupe, the cap, the cache,
--jobs determinism, shard + merge identity, diff, finding baselines, config,
suppressions, and the pre-commit hook in a temporary git repository."""
import json
import os
import shutil
import subprocess
import threading

from cli_util import SOURCE, TIERLINT, check, finish, run, run_json, temp_dir

tmp = temp_dir()


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)
    return path


# --- Variants: 2 x 2 axes, and keyword B changes nothing: 4 declared, 2 compiled.
shader = write(os.path.join(tmp, "v", "axes.frag"), """#version 300 es
#pragma multi_compile _ HEAVY
#pragma shader_feature _ UNUSED_B
precision mediump float;
in vec2 vUV;
uniform sampler2D uTex;
out vec4 o;
void main() {
  vec4 c = texture(uTex, vUV);
#ifdef HEAVY
  c = vec4(pow(c.x, 2.2));
#endif
  o = c;
}
""")
rc, report, _ = run_json("analyze", shader, "--format", "json", "--no-cache")
names = [e["variant"]["name"] for e in report["inputs"]]
check(names == ["", "UNUSED_B", "HEAVY", "HEAVY+UNUSED_B"], f"variant names and order: {names}")
compiled = [e for e in report["inputs"] if "identical_to" not in e]
check(len(compiled) == 2, f"a keyword that changes nothing costs nothing: {len(compiled)} compiled of 4")
dup = [e for e in report["inputs"] if "identical_to" in e]
check(all(d["identical_to"]["variant"] in ("", "HEAVY") for d in dup), "identical_to names the twin")
heavy = [e for e in report["inputs"] if e["variant"]["name"] == "HEAVY"][0]
check(heavy["profile"]["longest"]["alu"]["by_op"]["log"] == 1, "the HEAVY variant has the pow")

# --variant adds an axis; the cap is a clear error.
rc, report, _ = run_json("analyze", shader, "--variant", "X,Y,_", "--format", "json", "--no-cache")
check(len(report["inputs"]) == 12, f"--variant multiplies the axes: {len(report['inputs'])}")
# A --variant of keywords an axis already has narrows that axis (they exclude each other).
rc, report, _ = run_json("analyze", shader, "--variant", "HEAVY", "--format", "json", "--no-cache")
names = [e["variant"]["name"] for e in report["inputs"]]
check(names == ["HEAVY", "HEAVY+UNUSED_B"], f"--variant HEAVY narrows its pragma's axis: {names}")
rc, report, _ = run_json("analyze", shader, "--variant", "_", "--variant", "_", "--format", "json",
                         "--no-cache")
check(len(report["inputs"]) == 4, "an axis of only '_' changes nothing")
rc, _, err = run("analyze", shader, "--max-variants", "3", "--no-cache")
check(rc == 2 and "4 variants" in err and "--max-variants 3" in err,
      f"the cap says how many and how to narrow: {err.strip()}")

# --- Cache: a hit gives the same bytes; a corrupt entry is recomputed.
cache = os.path.join(tmp, "cache")
first = run("lint", "shaders/brdf", "--format", "json", "--fail-on", "never", "--cache-dir", cache)[1]
second = run("lint", "shaders/brdf", "--format", "json", "--fail-on", "never", "--cache-dir", cache)[1]
check(first == second, "a cached re-run prints the same bytes")
entries = [os.path.join(d, f) for d, _, fs in os.walk(cache) for f in fs]
check(len(entries) > 0, "the cache has entries")
for e in entries:
    with open(e, "r+b") as f:
        f.seek(max(0, os.path.getsize(e) // 2))
        f.truncate()
third = run("lint", "shaders/brdf", "--format", "json", "--fail-on", "never", "--cache-dir", cache)[1]
check(third == first, "corrupt (truncated) entries are recomputed, not trusted")
# Two processes writing the same cache at once.
cache2 = os.path.join(tmp, "cache2")
outs = [None, None]


def worker(i):
    outs[i] = run("lint", "shaders", "--format", "json", "--fail-on", "never", "--cache-dir", cache2)[1]


threads = [threading.Thread(target=worker, args=(i,)) for i in range(2)]
[t.start() for t in threads]
[t.join() for t in threads]
check(outs[0] == outs[1], "two concurrent processes agree")
after = run("lint", "shaders", "--format", "json", "--fail-on", "never", "--cache-dir", cache2)[1]
check(after == outs[0], "the cache they wrote together is sound")
check(not any(f.endswith(".tmp") or ".tmp." in f for _, _, fs in os.walk(cache2) for f in fs),
      "no temporary files are left in the cache")

# A re-run of unchanged inputs is answered whole from the cache: the same
# stdout, stderr and exit status, per format; an edit is a miss.
ans_dir = os.path.join(tmp, "answer")
broken = write(os.path.join(ans_dir, "broken.frag"), "#version 310 es\nvoid main() { undefined_call(); }\n")
slow = write(os.path.join(ans_dir, "slow.frag"), """#version 310 es
precision highp float;
layout(location=0) in vec4 v;
layout(location=0) out vec4 o;
void main() { o = vec4(pow(v.x, 2.2), pow(v.y, 2.2), pow(v.z, 2.2), 1.0) / max(v.w, 1e-9); }
""")
cache_a = os.path.join(tmp, "cache-answer")
for fmt in ("text", "json", "sarif"):
    cold = run("lint", ans_dir, "--format", fmt, "--cache-dir", cache_a)
    warm = run("lint", ans_dir, "--format", fmt, "--cache-dir", cache_a)
    check(cold == warm, f"lint --format {fmt}: a cached re-run gives the same status, stdout and stderr")
    check(cold[0] == 2 and "broken.frag" in cold[2], f"the compile error stays exit 2 and on stderr: {cold[2]!r}")
never = run("lint", ans_dir, "--format", "text", "--fail-on", "never", "--cache-dir", cache_a)
check(never[0] == 2 and never[1] == run("lint", ans_dir, "--format", "text", "--cache-dir", cache_a)[1],
      "--fail-on is part of the answer's key, not of the output")
os.remove(broken)
clean_cold = run("lint", ans_dir, "--format", "json", "--cache-dir", cache_a)
check(clean_cold[0] == 1 and "broken.frag" not in clean_cold[1] + clean_cold[2],
      f"a removed input is a new answer (findings: exit 1): {clean_cold[0]}")
with open(slow) as f:
    write(slow, f.read().replace("1.0) /", "exp2(v.w)) /"))
edited = run("lint", ans_dir, "--format", "json", "--cache-dir", cache_a)
check(edited[1] != clean_cold[1], "an edited input is a new answer")
check(edited == run("lint", ans_dir, "--format", "json", "--no-cache"), "and it is what an uncached run says")


def cache_files(folder):
    return sorted(os.path.join(d, f) for d, _, fs in os.walk(folder) for f in fs)


before_edits = cache_files(cache_a)
with open(slow) as f:
    edited_text = f.read()
for k in (3, 4):
    write(slow, edited_text.replace("exp2(v.w)", f"exp2(v.w * {k}.0)"))
    run("lint", ans_dir, "--format", "json", "--cache-dir", cache_a)
after_edits = cache_files(cache_a)
check(len(after_edits) == len(before_edits) + 2,
      f"an edit adds the edited file's entry and replaces the answer, never adds one: "
      f"{len(before_edits)} -> {len(after_edits)} files")

# An include change invalidates a cached entry.
inc_dir = os.path.join(tmp, "inc")
write(os.path.join(inc_dir, "lib.glsl"), "float k() { return 1.0; }\n")
main_shader = write(os.path.join(inc_dir, "m.frag"), """#version 310 es
#extension GL_GOOGLE_include_directive : require
precision mediump float;
#include "lib.glsl"
layout(location=0) in vec4 v;
layout(location=0) out vec4 o;
void main() { o = v * k(); }
""")
cache3 = os.path.join(tmp, "cache3")
a = run_json("analyze", main_shader, "--format", "json", "--cache-dir", cache3)[1]
write(os.path.join(inc_dir, "lib.glsl"), "float k() { return pow(2.0, 1.0 / max(0.5, 0.25)); }\nfloat q(float x) { return exp2(x); }\n")
write(os.path.join(inc_dir, "lib.glsl"), "uniform float u;\nfloat k() { return exp2(u); }\n")
b = run_json("analyze", main_shader, "--format", "json", "--cache-dir", cache3)[1]
check(a["inputs"][0]["profile"]["longest"]["alu"]["by_op"]["exp"] == 0 and
      b["inputs"][0]["profile"]["longest"]["alu"]["by_op"]["exp"] == 1,
      "a changed include is seen through the cache")

# --- Determinism across --jobs, and shard + merge identity.
one = run("lint", "shaders", "--format", "json", "--fail-on", "never", "--no-cache", "-j", "1")[1]
two = run("lint", "shaders", "--format", "json", "--fail-on", "never", "--no-cache", "-j", "2")[1]
check(one == two, "--jobs 1 and --jobs 2 print the same bytes")
# Inputs in several languages (each its own compile-worker spawner and
# built-in tables at -j2 and up), with a compile error and an unreadable
# file among them: every job count prints the same bytes.
mixed = os.path.join(tmp, "mixed")
bodies = {
    "v{}.frag": "#version 450\nlayout(location = 0) in vec2 uv;\nlayout(location = 0) out vec4 o;\n"
                "layout(set = 0, binding = 0) uniform sampler2D t;\n"
                "void main() {{ o = pow(texture(t, uv * {}.0), vec4(2.2)); }}\n",
    "e{}.frag": "#version 310 es\nprecision mediump float;\nin vec2 uv;\nout vec4 o;\n"
                "uniform sampler2D t;\nvoid main() {{ o = exp2(texture(t, uv) * {}.0); }}\n",
    "g{}.frag": "#version 100\nprecision mediump float;\nvarying vec2 uv;\nuniform sampler2D t;\n"
                "void main() {{ gl_FragColor = texture2D(t, uv) * {}.0; }}\n",
    "d{}.vert": "#version 330\nin vec3 p;\nuniform mat4 m;\n"
                "void main() {{ gl_Position = m * vec4(p * {}.0, 1.0); }}\n",
}
for k in range(4):
    for name, body in bodies.items():
        write(os.path.join(mixed, name.format(k)), body.format(k + 1))
write(os.path.join(mixed, "broken.frag"), "#version 450\nvoid main() { x = 1.0; }\n")
outs = [run("analyze", mixed, "--format", "json", "--no-cache", "-j", str(j))[1] for j in (1, 2, 3)]
check(outs[0] == outs[1] == outs[2] and len(json.loads(outs[0])["inputs"]) == 17,
      "a tree of four languages prints the same bytes at -j1, -j2 and -j3")
shards = []
for k in (1, 2, 3):
    path = os.path.join(tmp, f"shard{k}.json")
    run("lint", "shaders", "--format", "json", "--fail-on", "never", "--no-cache", "--shard", f"{k}/3", "-o", path)
    shards.append(path)
merged = os.path.join(tmp, "merged.json")
rc, _, err = run("merge", *shards, "-o", merged)
check(rc == 0, f"merge exits 0: {err}")
with open(merged) as f:
    check(f.read() == one, "merged shards are byte-identical to the unsharded run")
rc, _, err = run("lint", "shaders", "--shard", "4/3")
check(rc == 2 and "--shard" in err, "a bad --shard is a usage error")
# merge refuses a set of shards that is not one whole run: a CI merge step must
# not pass with a shard given twice, missing, or from another run.
rc, out, err = run("merge", shards[0], shards[0])
check(rc == 2 and out == "" and err.count(shards[0]) >= 1 and "1/3" in err,
      f"a shard given twice is refused, naming it: {err!r}")
rc, out, err = run("merge", shards[0], shards[1])
check(rc == 2 and out == "" and "3/3" in err and "--allow-missing-shards" in err,
      f"a missing shard is refused, naming it and the way out: {err!r}")
allowed = os.path.join(tmp, "allowed.json")
rc, _, err = run("merge", shards[0], shards[1], "--allow-missing-shards", "-o", allowed)
with open(allowed) as f:
    partial = json.load(f)
check(rc == 0 and "3/3" in err, f"--allow-missing-shards merges what is there, with a warning: {err!r}")
check({e["file"] for e in partial["inputs"]} ==
      {e["file"] for p in shards[:2] for e in json.load(open(p))["inputs"]},
      "the partial merge has the given shards' inputs")
unsharded = os.path.join(tmp, "unsharded.json")
with open(unsharded, "w") as f:
    f.write(one)
rc, _, err = run("merge", shards[0], shards[1], shards[2], unsharded)
check(rc == 2 and unsharded in err and "--shard" in err,
      f"a report made without --shard is refused among shards, naming it: {err!r}")
four = os.path.join(tmp, "four.json")
run("lint", "shaders", "--format", "json", "--fail-on", "never", "--no-cache", "--shard", "2/4", "-o", four)
rc, _, err = run("merge", shards[0], shards[1], shards[2], four)
check(rc == 2 and four in err and "2/4" in err, f"shards of different counts are refused: {err!r}")
other = os.path.join(tmp, "other_options.json")
run("lint", "shaders", "--format", "json", "--fail-on", "never", "--no-cache", "--shard", "3/3",
    "-D", "EXTRA=1", "-o", other)
rc, _, err = run("merge", shards[0], shards[1], other)
check(rc == 2 and other in err and "options" in err,
      f"shards made with different options are refused: {err!r}")
other_models = os.path.join(tmp, "other_models.json")
run("lint", "shaders", "--format", "json", "--fail-on", "never", "--no-cache", "--shard", "3/3",
    "--gpu", "mali-400-mp", "-o", other_models)
rc, _, err = run("merge", shards[0], shards[1], other_models)
check(rc == 2 and other_models in err, f"shards made with different models are refused: {err!r}")
rc, _, err = run("merge", unsharded, "-o", os.path.join(tmp, "alone.json"))
check(rc == 0, f"one unsharded report (e.g. --shard 1/1) merges to itself: {err!r}")
# A run with a missing input: every shard reports it, the merge once, as the
# unsharded run does.
missing_input = os.path.join(tmp, "no_such_shader.frag")
whole = run("lint", "shaders/brdf", missing_input, "--format", "json", "--fail-on", "never",
            "--no-cache")[1]
parts = []
for k in (1, 2):
    path = os.path.join(tmp, f"missing_part{k}.json")
    run("lint", "shaders/brdf", missing_input, "--format", "json", "--fail-on", "never",
        "--no-cache", "--shard", f"{k}/2", "-o", path)
    parts.append(path)
rc, merged_text, err = run("merge", *parts)
check(rc == 0 and merged_text == whole,
      f"a run's own diagnostics merge once, byte-identical to the unsharded run: {err!r}")

# --- diff: a slower shader is reported per model, --fail-above gates it.
old_shader = write(os.path.join(tmp, "d", "s.frag"), """#version 300 es
precision mediump float;
in vec4 v;
out vec4 o;
void main() { o = v * v.yzwx; }
""")
old_json = os.path.join(tmp, "old.json")
run("analyze", old_shader, "--format", "json", "-o", old_json, "--no-cache")
write(old_shader, """#version 300 es
precision mediump float;
in vec4 v;
out vec4 o;
void main() { o = pow(v * v.yzwx, vec4(2.2)) / v.x; }
""")
new_json = os.path.join(tmp, "new.json")
run("analyze", old_shader, "--format", "json", "-o", new_json, "--no-cache")
rc, text, _ = run("diff", old_json, new_json)
check(rc == 0 and "mali-400-mp" in text and "%" in text, "diff lists the change per model")
rc, _, _ = run("diff", old_json, new_json, "--fail-above", "10")
check(rc == 1, "--fail-above fails a pull request that makes a shader slower")

# --- Finding baseline: old findings are not reported again after lines move.
lint_shader = write(os.path.join(tmp, "b", "g.frag"), """#version 100
precision mediump float;
varying vec2 vUV;
uniform sampler2D uTex;
void main() {
  gl_FragColor = vec4(pow(texture2D(uTex, vUV).rgb, vec3(2.2)), 1.0);
}
""")
base = os.path.join(tmp, "baseline.json")
run("lint", lint_shader, "--format", "json", "-o", base, "--fail-on", "never", "--no-cache")
with open(base) as f:
    base_findings = [x["rule"] for x in json.load(f)["findings"]]
check("pow-gamma-conversion" in base_findings, "the fixture has a gamma pow")
with open(lint_shader) as f:
    text = f.read()
write(lint_shader, "// a comment that moves every line down\n\n" + text.replace(
    "void main() {", "float unusedHelper(float x) { return x; }\nvoid main() {"))
rc, after_json, _ = run_json("lint", lint_shader, "--format", "json", "--baseline", base, "--fail-on", "never", "--no-cache")
check("pow-gamma-conversion" not in [x["rule"] for x in after_json["findings"]],
      "a baselined finding stays hidden after unrelated edits move it")

# --- Config: discovery upward, precedence, errors naming the key, dump.
cfg_dir = os.path.join(tmp, "cfg", "deep", "er")
cfg_shader = write(os.path.join(cfg_dir, "c.frag"), text)
write(os.path.join(tmp, "cfg", ".tierlint.json"), json.dumps(
    {"rules": {"pow-gamma-conversion": "off"}, "models": ["mali-400-mp", "g6x30"]}))
rc, r, _ = run_json("lint", cfg_shader, "--format", "json", "--fail-on", "never", "--no-cache")
check("pow-gamma-conversion" not in [x["rule"] for x in r["findings"]], "a rule turned off upward is off")
check([m["id"] for m in r["models"]] == ["mali-400-mp", "g6x30"], "the config's models are used")
rc, r, _ = run_json("lint", cfg_shader, "--gpu", "g6x30", "--format", "json", "--fail-on", "never", "--no-cache")
check([m["id"] for m in r["models"]] == ["g6x30"], "--gpu on the command line wins over the config")
write(os.path.join(tmp, "cfg", ".tierlint.json"), json.dumps({"rulez": {}}))
rc, _, err = run("lint", cfg_shader, "--no-cache")
check(rc == 2 and "rulez" in err and ".tierlint.json" in err, f"an unknown key is an error naming it: {err.strip()}")
write(os.path.join(tmp, "cfg", ".tierlint.json"), json.dumps({"rules": {"pow-gamma-conversion": {"severity": "loud"}}}))
rc, _, err = run("lint", cfg_shader, "--no-cache")
check(rc == 2 and "pow-gamma-conversion/severity" in err, f"a bad value names the key: {err.strip()}")
write(os.path.join(tmp, "cfg", ".tierlint.json"), json.dumps({"rules": {"pow-gamma-conversion": "error"}}))
rc, dump, _ = run_json("config", "--dump", cfg_dir)
check(dump["rules"]["pow-gamma-conversion"]["severity"] == "error", "config --dump shows the effective config")
rc, _, _ = run("lint", cfg_shader, "--no-cache")
check(rc == 1, "a rule raised to error fails the lint")

# --- Suppressions, and unused ones reported.
sup = write(os.path.join(tmp, "s", "s.frag"), text.replace(
    "  gl_FragColor", "  // tierlint: disable-next-line pow-gamma-conversion\n  gl_FragColor").replace(
    "void main() {", "// tierlint: disable-next-line cube-lod-unsupported\nvoid main() {"))
rc, r, _ = run_json("lint", sup, "--format", "json", "--fail-on", "never", "--no-cache")
rules = [x["rule"] for x in r["findings"]]
check("pow-gamma-conversion" not in rules, "disable-next-line suppresses the finding")
check("unused-suppression" in rules, "a suppression that suppresses nothing is reported")

# --- pre-commit: a shader with an error-level finding is refused, the fixed one commits.
if shutil.which("pre-commit") and shutil.which("git"):
    head = subprocess.run(["git", "-C", SOURCE, "rev-parse", "HEAD"], capture_output=True, text=True)
    repo = os.path.join(tmp, "repo")
    os.makedirs(repo)
    env = dict(os.environ, PATH=os.path.dirname(TIERLINT) + os.pathsep + os.environ["PATH"],
               PRE_COMMIT_HOME=os.path.join(tmp, "pre-commit-home"), GIT_AUTHOR_NAME="t",
               GIT_AUTHOR_EMAIL="t@t", GIT_COMMITTER_NAME="t", GIT_COMMITTER_EMAIL="t@t")

    def git(*args):
        return subprocess.run(["git", *args], cwd=repo, env=env, capture_output=True, text=True)

    git("init", "-q")
    write(os.path.join(repo, ".pre-commit-config.yaml"),
          f"repos:\n- repo: {SOURCE}\n  rev: {head.stdout.strip()}\n  hooks:\n  - id: tierlint\n    args: [--no-cache]\n")
    git("add", ".pre-commit-config.yaml")
    git("commit", "-q", "-m", "config", "--no-verify")
    subprocess.run(["pre-commit", "install"], cwd=repo, env=env, capture_output=True)
    write(os.path.join(repo, "env.frag"), """#version 100
#extension GL_EXT_shader_texture_lod : enable
precision mediump float;
varying vec3 vR;
uniform samplerCube uEnv;
void main() { gl_FragColor = textureCubeLodEXT(uEnv, vR, 3.0); }
""")
    git("add", "env.frag")
    refused = git("commit", "-q", "-m", "bad shader")
    check(refused.returncode != 0 and "cube-lod-unsupported" in (refused.stdout + refused.stderr),
          "pre-commit refuses a shader with an error-level finding")
    write(os.path.join(repo, "env.frag"), """#version 100
precision mediump float;
varying vec3 vR;
uniform samplerCube uEnv;
void main() { gl_FragColor = textureCube(uEnv, vR); }
""")
    git("add", "env.frag")
    accepted = git("commit", "-q", "-m", "fixed shader")
    check(accepted.returncode == 0, f"the fixed shader commits: {accepted.stdout[-800:]} {accepted.stderr[-800:]}")
else:
    print("skipped pre-commit check: pre-commit or git missing")

finish("variants and workflows")
