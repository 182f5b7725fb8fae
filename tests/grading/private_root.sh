#!/bin/sh
# Runs a command in a private mount namespace whose / shows this machine's top-level folders (bound
# in) plus folders of the caller's bound over PATHs that may not exist here (/autograder, /grade,
# /opt/asst4-grader), so that a test can play a grading service's container without touching the
# machine's own /. A PATH's top-level folder is private in there (empty but for the bound folders),
# so /opt's own contents are not seen. Usage: private_root.sh PATH=DIR... -- COMMAND ARGS...
# Needs root and unshare(1) (util-linux); exits 77 where a mount namespace cannot be made.
set -eu
if [ "$(id -u)" != 0 ] || ! unshare -m true 2>/dev/null; then
  echo "private_root: needs root and a mount namespace" >&2; exit 77
fi
mountpoint=$(mktemp -d "${TMPDIR:-/tmp}/private-root.XXXXXX")
trap 'rmdir "$mountpoint" 2>/dev/null || true' EXIT
trap 'exit 143' INT TERM  # the EXIT trap runs then too
status=0
unshare -m sh -eu -c '
  new=$1; shift
  mount --make-rprivate /
  mount -t tmpfs -o mode=755 private-root "$new"
  binds="" tops=" "
  while [ "$1" != "--" ]; do
    binds="$binds $1"; top=${1#/}; top=${top%%/*}; tops="$tops$top "; shift
  done
  shift
  for entry in /* /.[!.]*; do
    name=${entry#/}
    case "$tops" in *" $name "*) mkdir -p "$new/$name"; continue ;; esac
    if [ -L "$entry" ]; then cp -P "$entry" "$new/$name"
    elif [ "$entry" = /tmp ]; then mkdir "$new/tmp"; mount --bind /tmp "$new/tmp"   # not our own mount in it
    elif [ -d "$entry" ]; then mkdir "$new/$name"; mount --rbind "$entry" "$new/$name"
    fi
  done
  for bind in $binds; do
    path=${bind%%=*} dir=${bind#*=}
    mkdir -p "$new$path"; mount --bind "$dir" "$new$path"
  done
  cd "$new"; mkdir .old-root
  pivot_root . .old-root
  cd /
  umount -l /.old-root; rmdir /.old-root
  exec "$@"
' sh "$mountpoint" "$@" || status=$?
exit $status
