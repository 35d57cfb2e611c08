#!/usr/bin/env bash
# Configures and builds tierlint into build/ (Release with debug info).
# Usage: build.sh [TARGET...]   (no target: everything, the test suite too)
# TIERLINT_BUILD_DIR: the build folder (default build/).
#
# It configures on every run: that is a no-op when nothing changed, and it is
# what recovers a build folder whose first configure failed (a missing package,
# an interrupted run), which has a CMakeCache.txt but no build files.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${TIERLINT_BUILD_DIR:-$root/build}
generator=()
if [[ -f "$build/CMakeCache.txt" ]]; then
  # CMake refuses another generator than the cache's; keep the one it has.
  cached=$(sed -n 's/^CMAKE_GENERATOR:INTERNAL=//p' "$build/CMakeCache.txt")
  [[ -n "$cached" ]] && generator=(-G "$cached")
elif command -v ninja >/dev/null; then
  generator=(-G Ninja)
fi
mkdir -p "$build"
if ! cmake -S "$root" -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo >"$build/configure.log" 2>&1; then
  cat "$build/configure.log" >&2
  echo "tierlint: configuring failed (log: $build/configure.log); scripts/install-deps.sh installs what it needs" >&2
  exit 1
fi
targets=()
for target in "$@"; do targets+=(--target "$target"); done
cmake --build "$build" --parallel "$(nproc)" "${targets[@]}"
