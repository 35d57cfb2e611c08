#!/usr/bin/env bash
# Proves the README's set-up on a bare Debian 12: debootstraps a minbase
# bookworm into a temporary folder, clones the commit under test into it, runs
# the README's two set-up commands exactly as the README writes them, and fails
# when either fails. This machine's packages cannot hide a missing install step
# there. Needs root (debootstrap, chroot, mounts) and the network to a Debian
# mirror, which is taken from this machine's apt sources.
#
# Usage: fresh-machine-check.sh [COMMIT]   (default: HEAD; uncommitted changes
# are not part of the check). Logs: $FRESH_LOG_DIR (default: a temporary folder,
# printed). Set FRESH_KEEP=1 to keep the chroot for a look.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
commit=$(git -C "$root" rev-parse "${1:-HEAD}")

if [[ $(id -u) -ne 0 ]]; then
  echo "fresh-machine-check: needs root (debootstrap, chroot, mount)" >&2
  exit 1
fi
if ! command -v debootstrap >/dev/null; then
  apt-get install -y -qq --no-install-recommends debootstrap >/dev/null
fi

# The host's Debian mirror: deb822 .sources files first, then sources.list.
mirror=$(awk '/^URIs:/ && $2 !~ /security/ { print $2; exit }' /etc/apt/sources.list.d/*.sources 2>/dev/null || true)
if [[ -z "$mirror" ]]; then
  mirror=$(awk '$1 == "deb" && $0 !~ /security/ { for (i = 2; i <= NF; i++) if ($i ~ /^[a-z]+:\/\//) { print $i; exit } }' \
    /etc/apt/sources.list /etc/apt/sources.list.d/*.list 2>/dev/null || true)
fi
if [[ -z "$mirror" ]]; then
  echo "fresh-machine-check: no Debian mirror in /etc/apt/sources.list{,.d}" >&2
  exit 1
fi

# The README's set-up commands: the lines of the first ```sh block after the
# "## Set up" heading.
mapfile -t commands < <(awk '/^## Set up/ { section = 1 } section && /^```sh/ { block = 1; next }
                             block && /^```/ { exit } block && NF { print }' "$root/README.md")
if ((${#commands[@]} != 2)); then
  echo "fresh-machine-check: expected two set-up commands in README.md, found ${#commands[@]}" >&2
  exit 1
fi

work=$(mktemp -d /var/tmp/tierlint-fresh.XXXXXX)
chroot_dir="$work/debian"
log_dir=${FRESH_LOG_DIR:-$work/logs}
mkdir -p "$log_dir"
mounts=()
cleanup() {
  local i
  for ((i = ${#mounts[@]} - 1; i >= 0; i--)); do umount "${mounts[i]}" 2>/dev/null || umount -l "${mounts[i]}" || true; done
  if [[ "${FRESH_KEEP:-0}" == 1 ]]; then
    echo "fresh-machine-check: kept $chroot_dir" >&2
  elif findmnt -rn -o TARGET | grep -q "^$work"; then
    # Never rm -rf through a mount (the shared folder is bound in).
    echo "fresh-machine-check: $work still has mounts; not removed" >&2
  else
    rm -rf "$chroot_dir"
  fi
}
trap cleanup EXIT
mount_into() {  # mount_into TARGET mount-args...
  local target="$chroot_dir/$1"
  shift
  mkdir -p "$target"
  mount "$@" "$target"
  mounts+=("$target")
}

step_start=$SECONDS
echo "fresh-machine-check: debootstrap bookworm (minbase) from $mirror"
debootstrap --variant=minbase bookworm "$chroot_dir" "$mirror" >"$log_dir/debootstrap.log" 2>&1 ||
  { tail -20 "$log_dir/debootstrap.log" >&2; exit 1; }
echo "fresh-machine-check: debootstrap took $((SECONDS - step_start)) s"
cp /etc/resolv.conf "$chroot_dir/etc/resolv.conf"
# What the Debian installer (and a container runtime) writes and debootstrap
# does not: without localhost, selenium cannot reach chromedriver.
printf '127.0.0.1\tlocalhost\n::1\t\tlocalhost ip6-localhost ip6-loopback\n' >"$chroot_dir/etc/hosts"
mount_into proc -t proc proc
# Terminals (apt, the tests' pty checks): a devpts of the chroot's own, whose
# ptmx /dev/ptmx must lead to; and Chromium's shared memory.
mount_into dev/pts -t devpts -o newinstance,ptmxmode=0666,mode=0620 devpts
ln -sf pts/ptmx "$chroot_dir/dev/ptmx"
mount_into dev/shm -t tmpfs tmpfs

# The commit under test, as a clone (a fresh checkout: no build/, no .deps/),
# and ../shared beside it read-only, as CI has it.
git clone -q --no-hardlinks "$root" "$chroot_dir/root/src/tierlint"
git -C "$chroot_dir/root/src/tierlint" checkout -q --detach "$commit"
if [[ -d "$root/../shared" ]]; then
  mount_into root/src/shared --bind "$(cd "$root/../shared" && pwd)"
  mount -o remount,bind,ro "$chroot_dir/root/src/shared"
fi

status=0
for i in "${!commands[@]}"; do
  command=${commands[i]}
  log="$log_dir/command-$((i + 1)).log"
  step_start=$SECONDS
  echo "fresh-machine-check: \$ $command"
  if chroot "$chroot_dir" /usr/bin/env -i HOME=/root LANG=C.UTF-8 \
    PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
    bash -c "cd /root/src/tierlint && $command" >"$log" 2>&1; then
    echo "fresh-machine-check: ok in $((SECONDS - step_start)) s (log: $log)"
  else
    rc=$?
    echo "fresh-machine-check: FAILED with exit status $rc after $((SECONDS - step_start)) s; the log's end:" >&2
    tail -40 "$log" >&2
    status=1
    break
  fi
done
verdict=passed
((status == 0)) || verdict=failed
echo "fresh-machine-check: $verdict for $commit in $SECONDS s"
exit $status
