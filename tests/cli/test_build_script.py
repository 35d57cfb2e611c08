"""scripts/build.sh, the build step of the README's two commands: it recovers a
build folder whose configure failed or stopped half-way (a CMakeCache.txt but
no build files: what a first run without a package leaves), and a configure
that fails says so, with CMake's output and what to run."""
import os
import shutil
import subprocess

from cli_util import SKIP, SOURCE, check, finish, temp_dir

if not shutil.which("cmake"):
    print("skip: no cmake")
    raise SystemExit(SKIP)
script = os.path.join(SOURCE, "scripts", "build.sh")
tmp = temp_dir()


def build(build_dir, *targets, env=None):
    full_env = dict(os.environ, TIERLINT_BUILD_DIR=build_dir, **(env or {}))
    return subprocess.run([script, *targets], env=full_env, capture_output=True, text=True,
                          timeout=600)


# A configure that fails (here: no C++ compiler) exits non-zero and says why.
broken = os.path.join(tmp, "broken")
proc = build(broken, "help", env={"CXX": "/nonexistent/c++"})
check(proc.returncode != 0, "a failed configure fails the build step")
check("configuring failed" in proc.stderr and "install-deps.sh" in proc.stderr and
      "CMake Error" in proc.stderr, f"it says so with CMake's output: {proc.stderr[-600:]}")
check(os.path.exists(os.path.join(broken, "CMakeCache.txt")),
      "(the failed configure left a CMakeCache.txt, as CMake does)")

# The next run, with the compiler back, recovers that folder.
proc = build(broken, "help", env={"CXX": shutil.which("g++") or "c++"})
files = os.listdir(broken)
check(proc.returncode == 0 and ("build.ninja" in files or "Makefile" in files),
      f"the next run configures again and builds: {proc.returncode} {proc.stderr[-600:]}")

# A half-done configure (the cache, no build files) is configured again.
for name in ("build.ninja", "Makefile"):
    if os.path.exists(os.path.join(broken, name)):
        os.remove(os.path.join(broken, name))
proc = build(broken, "help")
files = os.listdir(broken)
check(proc.returncode == 0 and ("build.ninja" in files or "Makefile" in files),
      f"a build folder without build files is configured again: {proc.stderr[-600:]}")

shutil.rmtree(tmp, ignore_errors=True)
finish("build.sh recovers failed and half-done configures")
