#!/bin/sh
# Runs a sandbox test program at another confinement level than the one it is started with:
#   levels_test.sh rootless PROGRAM [ARGS...]  as an ordinary user (nobody, 65534): bubblewrap in a user namespace
#   levels_test.sh rootless-refused DENY PROGRAM [ARGS...]  the same under DENY, where the user namespace is
#                                              refused as a chroot or Ubuntu's AppArmor restriction refuses it
#   levels_test.sh uid DENY PROGRAM [ARGS...]  as root under DENY (tests/sandbox/deny_namespaces), where no
#                                              namespace can be made, as in Docker: the uid level
# and tells it, through ASST4_EXPECT_CONFINEMENT, which level it must get. The rootless level needs
# unprivileged user namespaces, which the kernel may refuse; this asks the kernel first
# (tests/sandbox/userns.sh), and where they are refused the program must instead find no level at
# all and refuse every run with its reason (ASST4_EXPECT_CONFINEMENT=none), and this says which
# tests that skips. rootless-refused makes the refusal happen, so that branch runs on every machine.
# Needs root to switch (else skipped, exit 77). Relies on sh, setpriv and unshare (util-linux).
set -eu
level=$1; shift
here=$(cd "$(dirname "$0")" && pwd)
if [ "$(id -u)" != 0 ]; then echo "skipped: switching to the $level level needs root"; exit 77; fi
case $level in
  rootless | rootless-refused)
    deny=""
    if [ "$level" = rootless-refused ]; then deny=$1; shift; fi
    for tool in setpriv unshare; do
      command -v $tool >/dev/null || { echo "skipped: $tool (util-linux) not found"; exit 77; }
    done
    as_nobody="setpriv --reuid=65534 --regid=65534 --clear-groups --inh-caps=-all"
    if ! $as_nobody test -x "$1"; then echo "skipped: the build tree is not readable by nobody (65534)"; exit 77; fi
    # shellcheck source=userns.sh
    . "$here/userns.sh"
    # shellcheck disable=SC2086
    if userns_refused $deny $as_nobody; then
      echo "skipped: the rootless level's tests: $userns_refusal"
      echo "testing instead that the sandbox finds no level as nobody and refuses every run, saying why"
      expect=none
    elif [ -n "$deny" ]; then
      echo "FAIL: user namespaces are not refused under $deny: the refusal cannot be tested"; exit 1
    else
      echo "unprivileged user namespaces work here: the rootless level's tests"
      expect=rootless
    fi
    # shellcheck disable=SC2086
    exec $deny $as_nobody env HOME=/tmp TMPDIR=/tmp ASST4_EXPECT_CONFINEMENT=$expect "$@" ;;
  uid)
    deny=$1; shift
    exec env ASST4_EXPECT_CONFINEMENT=uid "$deny" "$@" ;;
  *) echo "levels_test.sh: unknown level '$level' (rootless, rootless-refused, uid)" >&2; exit 2 ;;
esac
