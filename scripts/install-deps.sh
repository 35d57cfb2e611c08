#!/usr/bin/env bash
# Installs the Debian 12 packages tierlint needs that are missing (apt-get as
# root, sudo otherwise). Usage: install-deps.sh [--test]
set -euo pipefail
# glslang-tools: glslang-dev's CMake config names /usr/bin/glslangValidator, which only it ships
# (glslang-dev merely suggests it), so configuring fails without it.
packages=(cmake ninja-build g++ glslang-dev glslang-tools spirv-tools nlohmann-json3-dev libcli11-dev
          libvalijson-dev libgtest-dev libxxhash-dev)
if [[ "${1:-}" == "--test" ]]; then
  packages+=(python3 python3-jsonschema pre-commit git clang clang-tidy libclang-rt-14-dev chromium chromium-driver python3-selenium bc time)
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  exit 0
fi
echo "tierlint: installing ${missing[*]}" >&2
if [[ $(id -u) -eq 0 ]]; then
  SUDO=()
else
  SUDO=(sudo)
fi
"${SUDO[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${SUDO[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
