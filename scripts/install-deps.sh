#!/usr/bin/env bash
# Installs the Debian 12 packages tierlint needs that are missing (apt-get as
# root, sudo otherwise). Usage: install-deps.sh [--test]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
# glslang-tools: glslang-dev's CMake config names /usr/bin/glslangValidator, which only it ships
# (glslang-dev merely suggests it), so configuring fails without it.
packages=(cmake ninja-build g++ glslang-dev glslang-tools spirv-tools nlohmann-json3-dev libcli11-dev
          libxxhash-dev libmimalloc-dev)
if [[ "${1:-}" == "--test" ]]; then
  packages+=(libgtest-dev python3 python3-jsonschema python3-markdown pre-commit git clang clang-tidy libclang-rt-14-dev chromium chromium-driver python3-selenium bc time neovim)
fi
installed() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"; }
missing=()
for p in "${packages[@]}"; do
  installed "$p" || missing+=("$p")
done
# valijson (model files against their schema) is header-only and tierlint uses
# only its nlohmann adapter, but Debian's libvalijson-dev depends on every JSON
# library it has an adapter for: Qt 5, Poco, MariaDB and ODBC clients, jsoncpp,
# yaml-cpp... (180 more packages and 420 MB on a bare Debian 12). Unless it is
# installed, its headers are unpacked from the Debian archive into .deps/
# (fetched and checked by apt like any package), where CMake looks first.
valijson_dir="$root/.deps/valijson"
need_valijson=0
installed libvalijson-dev || [[ -f "$valijson_dir/usr/include/valijson/validator.hpp" ]] || need_valijson=1
if ((${#missing[@]} == 0 && need_valijson == 0)); then
  exit 0
fi
if [[ $(id -u) -eq 0 ]]; then
  SUDO=()
else
  SUDO=(sudo)
fi
"${SUDO[@]}" apt-get update -qq
if ((${#missing[@]} > 0)); then
  echo "tierlint: installing ${missing[*]}" >&2
  DEBIAN_FRONTEND=noninteractive "${SUDO[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
if ((need_valijson)); then
  echo "tierlint: unpacking libvalijson-dev's headers into .deps/valijson" >&2
  download=$(mktemp -d)
  trap 'rm -rf "$download"' EXIT
  # apt downloads as its unprivileged _apt user, into a folder it can write.
  if [[ $(id -u) -eq 0 ]] && id _apt >/dev/null 2>&1; then chown _apt "$download"; fi
  (cd "$download" && apt-get download -qq libvalijson-dev)
  rm -rf "$valijson_dir"
  mkdir -p "$valijson_dir"
  dpkg-deb -x "$download"/libvalijson-dev_*.deb "$valijson_dir"
fi
