#!/usr/bin/env bash
# Installs what is missing (test tools too), builds, and runs the whole test suite.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh" --test
"$root/scripts/build.sh"
cd "$root/build"
ctest --no-tests=error --output-on-failure --parallel "$(nproc)" "$@"
