#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs tierlint on the
# bundled shaders against every GPU model: the seed's comparison table (cost as
# % of the seed's baseline BRDF per GPU), then the lint findings.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh" tierlint  # only what the job runs: the test suite is test.sh's
cd "$root"
tierlint=./build/analyzer/tierlint
echo "== The seed's comparison: cost as % of the baseline BRDF, every GPU model =="
"$tierlint" compare shaders/brdf --baseline shaders/brdf/baseline_normalized_blinn_phong.frag
echo
echo "== Cycles per fragment and the bound unit, every bundled shader and variant =="
"$tierlint" analyze shaders
echo
echo "== Lint findings =="
"$tierlint" lint shaders --fail-on never
