#!/bin/sh
# In a chroot whose / is not a mount point (a system installed with debootstrap, then chroot),
# bubblewrap cannot set up its namespaces: the sandbox must say why and fall back to the uid level,
# and still run a program there. Usage: chroot_test.sh BUILD_DIR WORK_DIR. Needs root and
# unshare(1) (util-linux), else skipped (77). Relies on sh, mount, chroot, grep.
set -eu
build=$(cd "$1" && pwd) root=$2
fail() { echo "FAIL: $*" >&2; exit 1; }
[ "$(id -u)" = 0 ] || { echo "skipped: making a chroot needs root"; exit 77; }
command -v unshare >/dev/null || { echo "skipped: no unshare"; exit 77; }
rm -rf --one-file-system "$root"; mkdir -p "$root"; root=$(cd "$root" && pwd)
for d in usr etc dev proc tmp "$build"; do mkdir -p "$root/$d"; done
for d in bin sbin lib lib32 lib64 libx32; do [ -L "/$d" ] && ln -s "$(readlink "/$d")" "$root/$d"; done
# A private mount namespace holds the chroot's mounts; / inside the chroot is a plain folder.
out=$(unshare -m sh -c '
  set -e; root=$1 build=$2
  mount --make-rprivate /
  for d in /usr /etc /dev /proc /tmp "$build"; do mount --rbind "$d" "$root$d"; done
  work=$(mktemp -d); chmod 755 "$work"
  chroot "$root" "$build/grading/asst4-sandbox" --levels
  chroot "$root" "$build/grading/asst4-sandbox" --work "$work" --result "$work/result.json" -- /usr/bin/true
  cat "$work/result.json"; rm -rf "$work"' sh "$root" "$build" 2>&1) || fail "the run in the chroot failed: $out"
echo "$out"
echo "$out" | grep -q '^uid (namespaces: ' || fail "the chroot did not fall back to the uid level"
echo "$out" | grep -q '"confinement": "uid"' || fail "the run in the chroot was not at the uid level"
echo "$out" | grep -q '"reason": "exit status 0"' || fail "the run in the chroot did not succeed"
rm -rf --one-file-system "$root"  # the mounts lived in the private namespace only
