#!/usr/bin/env bash
# Builds Mesa 22.3.6's standalone shader compilers (lima_compiler, ir3_compiler,
# bifrost_compiler and the midgard_compiler our patches add) from Debian
# bookworm's `mesa` source package, outside the repository and outside
# tierlint's build. A contributor's tool for calibration data (see README.md),
# not part of .ci/run.
#
# Usage: bench/reference-compilers/build.sh
#   REFCC_DIR   work folder (default /var/tmp/tierlint-refcc): src/, build/, bin/
#   MESA_DSC    a local mesa_22.3.6-*.dsc (with its .orig.tar.gz and .diff.gz next
#               to it) to extract instead of downloading with apt-get source
#   JOBS        parallel compile jobs (default 2)
# Needs: apt (Debian bookworm), root or sudo for the build dependencies.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
work=${REFCC_DIR:-/var/tmp/tierlint-refcc}
jobs=${JOBS:-2}
mesa_version=22.3.6

# Only what these four executables need: not `apt-get build-dep mesa`, which
# pulls LLVM, Wayland, X11 and the Vulkan SDK. python3-mako for meson's code
# generators, bison/flex for the GLSL parser, libdrm for the freedreno and
# panfrost device tables, zlib and expat which Mesa's meson.build requires.
build_deps=(meson ninja-build python3-mako bison flex pkg-config gcc g++
            zlib1g-dev libexpat1-dev libdrm-dev dpkg-dev)

as_root() {
  if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi
}

install_build_deps() {
  local missing=()
  for pkg in "${build_deps[@]}"; do
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q 'ok installed' ||
      missing+=("$pkg")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    echo "installing build dependencies: ${missing[*]}"
    as_root apt-get install -y --no-install-recommends "${missing[@]}"
  fi
}

# apt-get source needs a deb-src entry. Rather than ask the user to edit the
# system's sources, use a private sources list and package lists under $work
# (apt's Dir::Etc::SourceList / Dir::State::Lists options): nothing outside
# $work changes, and a machine whose sources already have deb-src works too.
fetch_source() {
  local apt_dir=$work/apt
  mkdir -p "$apt_dir/lists/partial" "$work/download"
  cat >"$apt_dir/sources.list" <<'EOF'
deb-src [signed-by=/usr/share/keyrings/debian-archive-keyring.gpg] http://deb.debian.org/debian bookworm main
deb-src [signed-by=/usr/share/keyrings/debian-archive-keyring.gpg] http://deb.debian.org/debian-security bookworm-security main
deb-src [signed-by=/usr/share/keyrings/debian-archive-keyring.gpg] http://deb.debian.org/debian bookworm-updates main
EOF
  local apt_opts=(-o "Dir::Etc::SourceList=$apt_dir/sources.list"
                  -o "Dir::Etc::SourceParts=/nonexistent"
                  -o "Dir::State::Lists=$apt_dir/lists"
                  -o "Dir::Cache::pkgcache=" -o "Dir::Cache::srcpkgcache=")
  apt-get "${apt_opts[@]}" update
  (cd "$work/download" && apt-get "${apt_opts[@]}" source --download-only "mesa")
  local dsc_files=("$work"/download/mesa_"${mesa_version}"-*.dsc)
  MESA_DSC=${dsc_files[0]}
}

extract_and_patch() {
  local stamp=$work/src/.tierlint-patches
  local wanted
  wanted=$(cat "$here"/patches/*.patch | sha256sum | cut -d' ' -f1)
  if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$wanted" ]; then
    return  # same source, same patches: keep the tree (and the incremental build)
  fi
  rm -rf "$work/src"
  dpkg-source -x "$MESA_DSC" "$work/src"
  if [ "$(cat "$work/src/VERSION")" != "$mesa_version" ]; then
    echo "error: $MESA_DSC is Mesa $(cat "$work/src/VERSION"), expected $mesa_version" >&2
    exit 1
  fi
  for patch_file in "$here"/patches/*.patch; do
    echo "applying $(basename "$patch_file")"
    patch -d "$work/src" -p1 --forward --quiet <"$patch_file"
  done
  echo "$wanted" >"$stamp"
}

configure() {
  [ -f "$work/build/build.ninja" ] && return
  # meson's python must see python3-mako: Debian's /usr/bin/python3, not a
  # pyenv or venv python that may come first on PATH.
  PATH=/usr/bin:$PATH meson setup "$work/build" "$work/src" \
    --buildtype=release -Db_ndebug=true \
    -Dgallium-drivers=lima,panfrost,freedreno -Dvulkan-drivers= \
    -Dplatforms= -Dglx=disabled -Degl=disabled -Dgbm=disabled \
    -Dllvm=disabled -Dtools=freedreno,lima,panfrost
}

main() {
  mkdir -p "$work"
  install_build_deps
  if [ -z "${MESA_DSC:-}" ]; then
    fetch_source
  fi
  extract_and_patch
  configure
  local start=$SECONDS
  PATH=/usr/bin:$PATH ninja -C "$work/build" -j "$jobs" \
    src/gallium/drivers/lima/lima_compiler \
    src/gallium/drivers/freedreno/ir3_compiler \
    src/panfrost/midgard_compiler \
    src/panfrost/bifrost_compiler
  mkdir -p "$work/bin"
  for exe in gallium/drivers/lima/lima_compiler gallium/drivers/freedreno/ir3_compiler \
             panfrost/midgard_compiler panfrost/bifrost_compiler; do
    ln -sf "$work/build/src/$exe" "$work/bin/$(basename "$exe")"
  done
  echo "built in $((SECONDS - start)) s; $(du -sh "$work" | cut -f1) in $work"
  echo "compilers: $work/bin (run: bench/reference-compilers/run.py --help)"
}

main "$@"
