#!/bin/bash
# Repeats the fresh-machine check: a clean Debian 12 root made with debootstrap, this repository
# cloned into it, then the README's two commands (`make test`, `make demo`) inside a chroot.
# Usage (as root, needs debootstrap and network access to the Debian mirror):
#   scripts/fresh_machine_check.sh [ROOTFS_DIR]        default /tmp/rattle-fresh-root
# The root gets only what a user has before cloning: git and make (apt-get install git make).
set -euo pipefail
ROOTFS=${1:-/tmp/rattle-fresh-root}
REPO=$(git -C "$(dirname "$0")/.." rev-parse --show-toplevel)
MIRROR=${MIRROR:-http://deb.debian.org/debian}

if [ ! -x "$ROOTFS/usr/bin/apt-get" ]; then
  echo "fresh check: debootstrap bookworm into $ROOTFS"
  debootstrap --variant=minbase bookworm "$ROOTFS" "$MIRROR"
fi

mounts=()
cleanup() {
  for ((i=${#mounts[@]}-1; i>=0; i--)); do umount -l "${mounts[$i]}" 2>/dev/null || true; done
}
trap cleanup EXIT
bind() { mkdir -p "${@: -1}"; mount "$@" && mounts+=("${@: -1}"); }
bind -t proc proc "$ROOTFS/proc"
bind -t sysfs sys "$ROOTFS/sys"
bind --rbind /dev "$ROOTFS/dev"
bind --bind -o ro "$REPO" "$ROOTFS/mnt/rattle-src"
cp /etc/resolv.conf "$ROOTFS/etc/resolv.conf"
# debootstrap leaves no /etc/hosts; every installed Debian system has one (roslaunch resolves "localhost").
[ -f "$ROOTFS/etc/hosts" ] || printf '127.0.0.1\tlocalhost\n::1\t\tlocalhost ip6-localhost ip6-loopback\n' > "$ROOTFS/etc/hosts"

chroot "$ROOTFS" /usr/bin/env -i HOME=/root TERM=dumb PATH=/usr/sbin:/usr/bin:/sbin:/bin /bin/bash -euo pipefail -c '
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends git make ca-certificates
  rm -rf /root/rattle
  git clone -q /mnt/rattle-src /root/rattle
  cd /root/rattle
  echo "fresh check: make test"
  time make test
  echo "fresh check: make demo"
  time make demo
  echo "fresh check: make test again (idempotent)"
  make test > /root/second-test.log 2>&1 && tail -1 /root/second-test.log
  ls -l results/demo
'
echo "fresh check: passed"
