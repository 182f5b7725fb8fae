#!/bin/sh
# Runs a sandbox test program at another confinement level than the one it is started with:
#   levels_test.sh rootless PROGRAM [ARGS...]  as an ordinary user (nobody, 65534): bubblewrap in a user namespace
#   levels_test.sh uid DENY PROGRAM [ARGS...]  as root under DENY (tests/sandbox/deny_namespaces), where no
#                                              namespace can be made, as in Docker: the uid level
# and tells it, through ASST4_EXPECT_CONFINEMENT, which level it must get. Needs root to switch
# (else skipped, exit 77). Relies on sh and setpriv (util-linux).
set -eu
level=$1; shift
if [ "$(id -u)" != 0 ]; then echo "skipped: switching to the $level level needs root"; exit 77; fi
case $level in
  rootless)
    command -v setpriv >/dev/null || { echo "skipped: setpriv (util-linux) not found"; exit 77; }
    as_nobody="setpriv --reuid=65534 --regid=65534 --clear-groups --inh-caps=-all"
    if ! $as_nobody test -x "$1"; then echo "skipped: the build tree is not readable by nobody (65534)"; exit 77; fi
    exec $as_nobody env HOME=/tmp TMPDIR=/tmp ASST4_EXPECT_CONFINEMENT=rootless "$@" ;;
  uid)
    deny=$1; shift
    exec env ASST4_EXPECT_CONFINEMENT=uid "$deny" "$@" ;;
  *) echo "levels_test.sh: unknown level '$level' (rootless, uid)" >&2; exit 2 ;;
esac
