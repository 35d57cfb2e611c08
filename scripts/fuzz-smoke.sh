#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/) with clang, ASan and UBSan in build-fuzz/
# and runs each for a fixed number of inputs over its seed corpus: shaders/,
# ../shared/corpus/ (sources, and SPIR-V compiled from them), gpu_models/, and
# the regression inputs in tests/data/fuzz-regressions/. Exits non-zero when a
# target crashes; the input is kept in build-fuzz/crashes/<target>/. Inputs that
# crash or hang glslang / SPIRV-Tools inside an isolated worker are no failure
# (the product contains them); they are kept in build-fuzz/contained/<target>/.
# A sanitizer report from a worker whose fault is in tierlint's own code (the
# includer, loop unrolling: what runs beside glslang in the worker) fails the run
# like a crash in the fuzzer's process (fuzz/sanitizer_reports.py sorts them).
#
#   FUZZ_RUNS=N       inputs per target after the seeds (default 2000)
#   FUZZ_SECONDS=S    run each target for S seconds instead (a campaign)
#   FUZZ_TARGETS=...  a subset of: source_fuzzer spirv_fuzzer config_fuzzer
#   JOBS=N            build parallelism (default 2)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build="$root/build-fuzz"
runs=${FUZZ_RUNS:-2000}
seconds=${FUZZ_SECONDS:-}
targets=${FUZZ_TARGETS:-source_fuzzer spirv_fuzzer config_fuzzer}
shared="$root/../shared/corpus"

launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  cmake -S "$root" -B "$build" "${generator[@]}" "${launcher[@]}" \
    -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" \
    -DTIERLINT_FUZZ=ON -DTIERLINT_BUILD_TESTS=OFF >/dev/null
fi
# shellcheck disable=SC2086
cmake --build "$build" --parallel "${JOBS:-2}" --target $targets

# Seed corpora, rebuilt each time (cheap). The two macro bombs are left out:
# each costs the whole per-input timeout.
seeds="$build/seeds"
rm -rf "$seeds"
mkdir -p "$seeds/source" "$seeds/spirv" "$seeds/config"
sources=()
while IFS= read -r -d '' f; do sources+=("$f"); done < <(
  find "$root/shaders" "$shared" -type f \( -name '*.frag' -o -name '*.vert' -o -name '*.comp' \
    -o -name '*.glsl' -o -name '*.hlsl' \) ! -name 'macro_ex*' -size -64k -print0 2>/dev/null | sort -z)
i=0
for f in "${sources[@]}"; do
  i=$((i + 1))
  cp "$f" "$seeds/source/$i-$(basename "$f")"
  if command -v glslangValidator >/dev/null; then
    stage=${f##*.}
    case "$stage" in frag | vert | comp) ;; *) continue ;; esac
    # Vulkan GLSL first, then OpenGL GLSL (ES 3.10 and desktop); ES < 3.10 gives no SPIR-V.
    out="$seeds/spirv/$i-$(basename "$f").spv"
    # (In subshells, the shell's own "Segmentation fault" notice silenced too:
    # glslangValidator crashes on some of the malformed inputs.)
    {
      (glslangValidator -V -S "$stage" -o "$out" "$f") >/dev/null 2>&1 ||
        (glslangValidator -G -S "$stage" --auto-map-locations --auto-map-bindings -o "$out" "$f") \
          >/dev/null 2>&1 || rm -f "$out"
    } 2>/dev/null
  fi
done
find "$shared/malformed" -name '*.spv' -exec cp {} "$seeds/spirv/" \; 2>/dev/null || true
cp "$root"/gpu_models/*.json "$seeds/config/"
printf '%s\n' '{"models": ["mali-400-mp"], "tiers": ["low"], "fail_on": "warning"}' \
  '{"budgets": {"low": {"width": 800, "height": 480, "fps": 30, "overdraw": 2.5}}}' \
  '{"rules": {"tier-budget-exceeded": {"severity": "error", "options": {"margin_percent": 5}}}}' \
  '{"ranges": {"uRoughness": [0, 1]}, "variants": [["_", "FAST"]], "defines": ["A=1"]}' |
  split -l 1 - "$seeds/config/tierlint-"

declare -A corpus_of=([source_fuzzer]=source [spirv_fuzzer]=spirv [config_fuzzer]=config)
declare -A dict_of=([source_fuzzer]=glsl.dict [spirv_fuzzer]="" [config_fuzzer]=json.dict)
status=0
summary=()
for target in $targets; do
  kind=${corpus_of[$target]}
  corpus="$build/corpus/$target"
  crashes="$build/crashes/$target"
  contained="$build/contained/$target"  # crashed or hung glslang / SPIRV-Tools in a worker
  mkdir -p "$corpus" "$crashes" "$contained"
  limit=(-runs="$runs")
  [[ -n "$seconds" ]] && limit=(-max_total_time="$seconds")
  dict=()
  [[ -n "${dict_of[$target]}" ]] && dict=(-dict="$root/fuzz/${dict_of[$target]}")
  dirs=("$corpus" "$seeds/$kind")
  [[ -d "$root/tests/data/fuzz-regressions/$kind" ]] && dirs+=("$root/tests/data/fuzz-regressions/$kind")
  log="$build/$target.log"
  echo "== $target: ${limit[*]}"
  set +e
  TIERLINT_FUZZ_CONTAINED_DIR="$contained" "$build/fuzz/$target" "${limit[@]}" "${dict[@]}" -timeout=60 -rss_limit_mb=6144 \
    -max_len=65536 -print_final_stats=1 -artifact_prefix="$crashes/" \
    "${dirs[@]}" >"$log" 2>&1
  rc=$?
  set -e
  runs_done=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
  found=$(find "$crashes" -type f | wc -l)
  held=$(find "$contained" -type f | wc -l)
  rate=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
  units=$(grep -o 'corp: [0-9]*/[0-9a-zA-Z]*' "$log" | tail -1 | cut -d' ' -f2 || echo '?')
  # Reports printed by compile workers: contained (glslang / SPIRV-Tools) or ours.
  triage=$(python3 "$root/fuzz/sanitizer_reports.py" "$root" "$log") || rc_triage=$?
  summary+=("$target: exit $rc, $runs_done executions ($rate/s), corpus $units (units/bytes);"
    "  $found crash/timeout/oom inputs in $crashes;"
    "  $held inputs crashed or hung the isolated compiler (contained) in $contained;"
    "  worker $(tail -1 <<<"$triage")")
  if [[ $rc -ne 0 ]]; then
    status=1
    # (head closes the pipe early: grep's SIGPIPE is no failure of this script.)
    grep -E -A30 '==ERROR|runtime error|Sanitizer|deadly signal|Timeout|out-of-memory|exiting' "$log" | head -60 || true
  fi
  if [[ ${rc_triage:-0} -ne 0 ]]; then
    status=1
    grep -v '^contained' <<<"$triage" | head -60 || true
  fi
  unset rc_triage
done
printf '%s\n' "${summary[@]}"
exit $status
