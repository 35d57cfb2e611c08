#!/usr/bin/env bash
# The whole test suite (unit tests and CLI tests, compile workers included) built
# with AddressSanitizer and UBSan (-DTIERLINT_SANITIZE=ON) in build-asan/, then
# ctest there. The Debian glslang / SPIRV-Tools static libraries are not
# instrumented; ASan still sees every heap access our code makes into them.
# Extra arguments go to ctest (e.g. -R isolation). JOBS=N: build parallelism,
# CTEST_JOBS=N: tests run at once (both default to 2).
#
# Every sanitizer report of every process (tests, tierlint, its compile workers)
# goes to build-asan/sanitizer-reports/, and the run fails on any of them but
# one kind: a deadly signal inside glslang / SPIRV-Tools in an isolated compile
# worker, which the product contains (the input is reported `crashed`, the run
# goes on). fuzz/sanitizer_reports.py tells them apart and says why.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build="$root/build-asan"
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
# clang builds this about twice as fast as g++ and is the fuzzers' compiler too.
compiler=()
command -v clang++-14 >/dev/null && compiler=(-DCMAKE_CXX_COMPILER=clang++-14)
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  # Line tables (-g1) are all a sanitizer's stack traces need, and far cheaper than -g.
  cmake -S "$root" -B "$build" "${generator[@]}" "${launcher[@]}" "${compiler[@]}" \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" \
    -DTIERLINT_SANITIZE=ON >/dev/null
fi
cmake --build "$build" --parallel "${JOBS:-2}"

reports="$build/sanitizer-reports"
rm -rf "$reports"
mkdir -p "$reports"
# Leaks are errors too; every report ends its process with a non-zero status.
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=0:detect_stack_use_after_return=0:log_path=$reports/report:${ASAN_OPTIONS:-}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:log_path=$reports/report:${UBSAN_OPTIONS:-}"
cd "$build"
status=0
ctest --output-on-failure --parallel "${CTEST_JOBS:-2}" "$@" || status=$?
shopt -s nullglob
files=("$reports"/*)
if ((${#files[@]})); then
  python3 "$root/fuzz/sanitizer_reports.py" "$root" "${files[@]}" || status=1
else
  echo "sanitizer reports: none"
fi
exit $status
