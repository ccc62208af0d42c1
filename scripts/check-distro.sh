#!/usr/bin/env bash
# The two commands on a truly fresh Debian: builds a minbase chroot of SUITE with debootstrap,
# clones this repository's HEAD into it (what CI would clone: nothing uncommitted), and runs
# `./run` and then `CI=true ./test` inside it, as root, with no package preinstalled beyond
# minbase. Run it whenever the dependencies change (docs/ci.md).
#
#   scripts/check-distro.sh bookworm|trixie [--keep] [--scenes] [--dir DIR]
#
#   --scenes  copy ../shared/scenes in too (the Khronos tests then run; without it they skip)
#   --keep    leave the chroot in place (default: removed after the run)
#   --dir     where to build it (default: /var/tmp/pcphong-check-SUITE)
#
# Needs root, debootstrap (installed when missing) and a Debian mirror (DEBIAN_MIRROR, default
# http://deb.debian.org/debian). Exit code: 0 when both commands passed, else the first failing
# command's code (./run's verdict code, ./test's 1, 10 for a set-up failure), 20 when the chroot
# itself could not be made.
set -euo pipefail

usage() { sed -n '2,16p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 5; }
[ $# -ge 1 ] || usage
suite=$1; shift
case "$suite" in bookworm|trixie) ;; *) usage ;; esac
keep=0 scenes=0 dir=/var/tmp/pcphong-check-$suite
while [ $# -gt 0 ]; do
  case "$1" in
    --keep) keep=1 ;;
    --scenes) scenes=1 ;;
    --dir) dir=$2; shift ;;
    *) usage ;;
  esac
  shift
done
[ "$(id -u)" -eq 0 ] || { echo "check-distro.sh: needs root (debootstrap, chroot)" >&2; exit 20; }
src=$(cd "$(dirname "$0")/.." && pwd)
mirror=${DEBIAN_MIRROR:-http://deb.debian.org/debian}

command -v debootstrap >/dev/null || DEBIAN_FRONTEND=noninteractive apt-get install -y -qq debootstrap >/dev/null

mounted=()
cleanup() {
  for ((i = ${#mounted[@]} - 1; i >= 0; i--)); do umount -l "${mounted[i]}" 2>/dev/null || true; done
  if [ "$keep" = 0 ]; then rm -rf "$dir"; fi
}
trap cleanup EXIT
bind() { mkdir -p "$dir$1"; mount --bind "$1" "$dir$1"; mounted+=("$dir$1"); }

started=$(date +%s)
if [ ! -x "$dir/bin/bash" ]; then
  echo "== debootstrap --variant=minbase $suite $dir"
  rm -rf "$dir"
  debootstrap --variant=minbase "$suite" "$dir" "$mirror" > "/var/tmp/debootstrap-$suite.log" 2>&1 ||
    { tail -20 "/var/tmp/debootstrap-$suite.log"; exit 20; }
fi
cp /etc/resolv.conf "$dir/etc/resolv.conf"
mount -t proc proc "$dir/proc"; mounted+=("$dir/proc")
bind /sys
bind /dev
bind /dev/pts
mkdir -p "$dir/dev/shm"; mount -t tmpfs tmpfs "$dir/dev/shm"; mounted+=("$dir/dev/shm")

# A clone of HEAD, laid out as CI lays it: the repository, with shared/ beside it when asked for.
rm -rf "$dir/work"
mkdir -p "$dir/work"
git clone --quiet --no-hardlinks "$src" "$dir/work/main"
if [ "$scenes" = 1 ] && [ -d "$src/../shared/scenes" ]; then
  mkdir -p "$dir/work/shared"
  cp -r "$src/../shared/scenes" "$dir/work/shared/"
fi

in_chroot() { chroot "$dir" /usr/bin/env -i HOME=/root PATH=/usr/sbin:/usr/bin:/sbin:/bin LANG=C.UTF-8 "$@"; }
. "$dir/etc/os-release"
echo "== $PRETTY_NAME: ./run"
status=0
in_chroot bash -c 'cd /work/main && ./run' || status=$?
if [ "$status" = 0 ]; then
  echo "== $PRETTY_NAME: CI=true ./test"
  in_chroot bash -c 'cd /work/main && CI=true ./test' || status=$?
fi
mesa=$(in_chroot dpkg-query -W -f='${Version}' libgl1-mesa-dri 2>/dev/null || echo unknown)
echo "== $PRETTY_NAME (Mesa $mesa): $([ "$status" = 0 ] && echo PASS || echo "FAILED, exit $status")" \
     "in $(( ($(date +%s) - started) / 60 )) min"
exit "$status"
