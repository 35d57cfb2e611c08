"""Untrusted shaders in CI: an #include (or a config's include_dirs and preamble)
may read only inside the include root (the shader's repository by default), the
shader's folder and the -I folders; anything else is refused at its line and
never read, so a report (JSON, HTML) of a pull request cannot carry a file of
the runner."""
import json
import os

from cli_util import SOURCE, check, finish, run, run_json, temp_dir

tmp = temp_dir()
repo = os.path.join(tmp, "repo")
outside = os.path.join(tmp, "outside")
os.makedirs(os.path.join(repo, ".git"))  # what makes it a repository root
os.makedirs(os.path.join(repo, "shaders", "common"))
os.makedirs(outside)
SECRET = "tierlint_secret_token_4711"
with open(os.path.join(outside, "secret.glsl"), "w") as f:
    f.write(f"// {SECRET}\nvec3 helper() {{ return vec3(0.5); }}\n")
with open(os.path.join(repo, "shaders", "common", "helper.glsl"), "w") as f:
    f.write("vec3 helper() { return vec3(0.25); }\n")
os.symlink(os.path.join(outside, "secret.glsl"), os.path.join(repo, "shaders", "link.glsl"))
os.symlink(outside, os.path.join(repo, "shaders", "linked_folder"))


def shader_including(name, header):
    path = os.path.join(repo, "shaders", name)
    with open(path, "w") as f:
        f.write("#version 310 es\n#extension GL_GOOGLE_include_directive : require\n"
                "precision mediump float;\n"
                f'#include "{header}"\n'
                "out vec4 color;\nvoid main() { color = vec4(helper(), 1.0); }\n")
    return os.path.join("shaders", name)


refused = {
    "by ..": shader_including("dotdot.frag", "../../outside/secret.glsl"),
    "by absolute path": shader_including("absolute.frag", os.path.join(outside, "secret.glsl")),
    "through a symlinked file": shader_including("symlink.frag", "link.glsl"),
    "through a symlinked folder": shader_including("folder.frag", "linked_folder/secret.glsl"),
}
allowed = shader_including("inside.frag", "common/helper.glsl")
up_and_in = shader_including("up.frag", "../shaders/common/helper.glsl")

for how, shader in refused.items():
    rc, out, err = run("lint", shader, "--no-cache", "--gpu", "mali-t760", cwd=repo)
    check(rc == 2, f"an include outside the root {how} exits 2 (got {rc})")
    check(f"{shader}:4:" in err and "refusing to include" in err and "--include-root" in err,
          f"the refusal {how} names the #include line and the way out: {err.strip()[:300]}")
    rc, report, _ = run_json("lint", shader, "--no-cache", "--gpu", "mali-t760", "--format", "json",
                             cwd=repo)
    saved = os.path.join(tmp, "report.json")
    with open(saved, "w") as f:
        json.dump(report, f)
    _, page, _ = run("html", saved, cwd=repo)
    check(SECRET not in json.dumps(report) and SECRET not in page,
          f"nothing of the file outside the root {how} is in the JSON or HTML report")

# From another working folder (no repository there): the shader's own
# repository is its root.
for shader in (allowed, up_and_in):
    rc, _, err = run("lint", os.path.join(repo, shader), "--no-cache", "--gpu", "mali-t760",
                     "--fail-on", "never", cwd=tmp)
    check(rc == 0, f"an include inside the repository is read ({shader}): {err.strip()[:300]}")

# --include-root widens it; -I folders are the command line's choice.
rc, _, err = run("lint", refused["by .."], "--no-cache", "--gpu", "mali-t760", "--fail-on", "never",
                 "--include-root", tmp, cwd=repo)
check(rc == 0, f"--include-root covering the file allows it: {err.strip()[:300]}")
os.symlink(os.path.join(outside, "secret.glsl"), os.path.join(outside, "via_dash_i.glsl"))
rc, _, err = run("lint", shader_including("dash_i.frag", "via_dash_i.glsl"), "--no-cache", "--gpu",
                 "mali-t760", "--fail-on", "never", "-I", outside, cwd=repo)
check(rc == 0, f"an -I folder outside the root is searched: {err.strip()[:300]}")

# A config is part of the reviewed tree: what it names must be inside too.
for key, value in (("include_dirs", [outside]), ("preamble", ["../../../outside/secret.glsl"])):
    config_dir = os.path.join(repo, "configured", key)
    os.makedirs(config_dir)
    with open(os.path.join(config_dir, ".tierlint.json"), "w") as f:
        f.write('{"%s": %s}\n' % (key, json.dumps(value)))
    with open(os.path.join(config_dir, "a.frag"), "w") as f:
        f.write("#version 310 es\nprecision mediump float;\nout vec4 c;\n"
                "void main() { c = vec4(1.0); }\n")
    rc, _, err = run("lint", os.path.join("configured", key, "a.frag"), "--no-cache", "--gpu",
                     "mali-t760", cwd=repo)
    check(rc == 2 and ".tierlint.json" in err and f'"{key}"' in err and "outside" in err,
          f"a config's {key} outside the root is refused, naming the config: {err.strip()[:300]}")

# The bundled shaders include across folders inside this checkout: still fine.
rc, _, err = run("lint", "shaders", "--no-cache", "--gpu", "mali-t760", "--fail-on", "never",
                 cwd=SOURCE)
check(rc == 0, f"the bundled shaders still compile: {err.strip()[:300]}")

finish("includes stay inside the include root")
