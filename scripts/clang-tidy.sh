#!/usr/bin/env bash
# Runs clang-tidy (the checks in .clang-tidy) over the project's .cpp files —
# analyzer/, rules/, tests/unit/, and fuzz/ or bench/ when the build has them —
# with the flags of build/compile_commands.json, JOBS files at a time (default
# 2). Fails on any warning (.clang-tidy's WarningsAsErrors). Configures build/
# when it has no compile_commands.json yet; the generated embedded_models.cpp
# is left out (it is data).
#
#   BUILD_DIR=DIR   the build with compile_commands.json (default build/)
#   JOBS=N          parallel clang-tidy processes (default 2)
#   CLANG_TIDY=...  the clang-tidy binary (default clang-tidy-14, else clang-tidy)
#   scripts/clang-tidy.sh [FILE...]   only these files
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$root/build}
jobs=${JOBS:-2}
tidy=${CLANG_TIDY:-$(command -v clang-tidy-14 || command -v clang-tidy || true)}
if [[ -z "$tidy" ]]; then
  echo "clang-tidy.sh: clang-tidy not found (apt-get install clang-tidy)" >&2
  exit 2
fi
if [[ ! -f "$build/compile_commands.json" ]]; then
  generator=()
  command -v ninja >/dev/null && generator=(-G Ninja)
  cmake -S "$root" -B "$build" "${generator[@]}" -DCMAKE_EXPORT_COMPILE_COMMANDS=ON >/dev/null
fi

files=("$@")
if [[ ${#files[@]} -eq 0 ]]; then
  mapfile -t files < <(python3 - "$build/compile_commands.json" "$root" <<'PY'
import json, os, sys
root = os.path.realpath(sys.argv[2])
for entry in json.load(open(sys.argv[1])):
    path = os.path.realpath(os.path.join(entry["directory"], entry["file"]))
    rel = os.path.relpath(path, root)
    if rel.split(os.sep)[0] in ("analyzer", "rules", "tests", "fuzz", "bench"):
        print(path)
PY
  )
  mapfile -t files < <(printf '%s\n' "${files[@]}" | sort -u)
fi

start=$SECONDS
log=$(mktemp)
trap 'rm -f "$log"' EXIT
status=0
printf '%s\0' "${files[@]}" |
  xargs -0 -P "$jobs" -n 1 "$tidy" -p "$build" --quiet >"$log" 2>&1 || status=$?
# clang-tidy prints "N warnings generated." per file even with --quiet (stderr).
grep -v -E '^[0-9]+ warnings? (and [0-9]+ errors? )?generated\.$' "$log" || true
echo "clang-tidy.sh: ${#files[@]} files in $((SECONDS - start)) s, $([[ $status -eq 0 ]] && echo clean || echo 'warnings (see above)')"
[[ $status -eq 0 ]] || exit 1
