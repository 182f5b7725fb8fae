# Sourced by the tests that grade or confine at the uid level (no namespaces: a chroot, a container).
# There the confined child is a uid of its own, and it must pass through every folder above its
# work folder; a tree below a folder closed to other users (root's home, /root, is 0700) cannot be
# graded at that level, and grade.sh refuses it, saying what to open (tests/grading/grader_test.sh
# proves the refusal). The tests that need the level skip there, saying why.
# skip_unless_reachable DIR LEVEL: exits 77 (skipped) when LEVEL is uid and an ordinary user
# (nobody) cannot pass through DIR. Relies on setpriv (util-linux).
skip_unless_reachable() {
  [ "$2" = uid ] || return 0
  command -v setpriv >/dev/null 2>&1 || return 0
  if ! setpriv --reuid=65534 --regid=65534 --clear-groups test -x "$1" 2>/dev/null; then
    echo "skipped: at the uid level the confined child must pass through every folder above $1, and one of them is closed to other users (as /root is): clone the project where others may pass, or run where namespaces work"
    exit 77
  fi
}
# sandbox_level SANDBOX [WRAPPER]: the level asst4-sandbox gets (under WRAPPER, e.g. deny_namespaces)
sandbox_level() {
  if [ -n "${2:-}" ] && [ "$2" != none ]; then "$2" "$1" --levels | cut -d' ' -f1; else "$1" --levels | cut -d' ' -f1; fi
}
