#!/bin/sh
# In a chroot whose / is not a mount point (a system installed with debootstrap, then chroot),
# bubblewrap cannot set up its namespaces: the sandbox must say why and fall back to the uid level,
# and still run a program there; an ordinary user there gets no level at all, as the kernel
# refuses a user namespace in a chroot (which unshare --user finds too, as tests/sandbox/userns.sh
# asks). Usage: chroot_test.sh BUILD_DIR WORK_DIR. Needs root, unshare(1) (util-linux) and a mount
# namespace (a container may refuse one), else
# skipped (77). Relies on sh, mount, chroot, grep, setpriv.
set -eu
build=$(cd "$1" && pwd) root=$2
fail() { echo "FAIL: $*" >&2; exit 1; }
[ "$(id -u)" = 0 ] || { echo "skipped: making a chroot needs root"; exit 77; }
command -v unshare >/dev/null || { echo "skipped: no unshare"; exit 77; }
# The chroot's mounts need a mount namespace of its own, which a container may refuse even to root.
refusal=$(unshare -m true 2>&1) || { echo "skipped: the kernel refuses a mount namespace here: $refusal"; exit 77; }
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
  cat "$work/result.json"; rm -rf "$work"
  # An ordinary user: the kernel refuses a user namespace in a chroot, so there is no level at all.
  nobody="setpriv --reuid=65534 --regid=65534 --clear-groups --inh-caps=-all"
  if command -v setpriv >/dev/null && chroot "$root" $nobody test -x "$build/grading/asst4-sandbox"; then
    if chroot "$root" $nobody unshare --user --map-root-user true 2>/dev/null; then echo "nobody: user namespace made"
    else echo "nobody: user namespace refused"; fi
    echo "nobody: $(chroot "$root" $nobody "$build/grading/asst4-sandbox" --levels)"
  fi' sh "$root" "$build" 2>&1) || fail "the run in the chroot failed: $out"
echo "$out"
echo "$out" | grep -q '^uid (namespaces: ' || fail "the chroot did not fall back to the uid level"
echo "$out" | grep -q '"confinement": "uid"' || fail "the run in the chroot was not at the uid level"
echo "$out" | grep -q '"reason": "exit status 0"' || fail "the run in the chroot did not succeed"
if echo "$out" | grep -q '^nobody: '; then
  # What levels_test.sh and hostile_test.sh ask (tests/sandbox/userns.sh) finds the refusal, and the
  # sandbox agrees: no level for nobody, rootless refused.
  echo "$out" | grep -q '^nobody: user namespace refused$' || fail "unshare --user made a user namespace in the chroot"
  echo "$out" | grep -q '^nobody: none (namespaces: needs root; rootless: ' ||
    fail "as nobody in the chroot the sandbox did not find that no level works"
else
  echo "skipped: the chroot as nobody (no setpriv, or the build tree is not readable by nobody)"
fi
rm -rf --one-file-system "$root"  # the mounts lived in the private namespace only
