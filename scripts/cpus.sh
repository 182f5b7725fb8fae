#!/bin/sh
# Prints how many CPUs this process may use: nproc (the CPUs it may be scheduled on), lowered to
# the CPU quota of its cgroup and of every cgroup above it (cgroup v2's cpu.max "QUOTA PERIOD", or
# v1's cpu.cfs_quota_us / cpu.cfs_period_us), rounded up. A container limited to 2 CPUs on a 64-core
# host has nproc 64 and cpu.max "200000 100000": this prints 2. At least 1.
# Usage: scripts/cpus.sh. CGROUP_ROOT (default /sys/fs/cgroup) and PROC_CGROUP (default
# /proc/self/cgroup) are read from the environment, so that a test can give files of its own.
# Relies on POSIX sh, nproc (coreutils).
set -eu
root=${CGROUP_ROOT:-/sys/fs/cgroup} self=${PROC_CGROUP:-/proc/self/cgroup}
cpus=$(nproc 2>/dev/null || echo 1)

lower() {  # lower QUOTA PERIOD: cpus becomes ceil(QUOTA / PERIOD) if that is fewer
  case "$1:$2" in *[!0-9:]*|:*|*:) return 0 ;; esac  # "max", -1 or nothing: no quota
  [ "$1" -gt 0 ] && [ "$2" -gt 0 ] || return 0
  q=$(( ($1 + $2 - 1) / $2 ))
  if [ "$q" -lt "$cpus" ]; then cpus=$q; fi
}

# The folders of this process's cgroup and of each one above it, the deepest first.
folders() {  # folders MOUNT PATH
  p=$2
  while :; do
    echo "$1${p%/}"
    [ -n "$p" ] && [ "$p" != / ] || break
    p=${p%/*}
  done
}

if [ -r "$self" ]; then
  v2=$(sed -n 's/^0::\(.*\)$/\1/p' "$self" | head -n 1)
  v1=$(sed -n 's/^[0-9]*:\([^:]*,\)\{0,1\}cpu\(,[^:]*\)\{0,1\}:\(.*\)$/\3/p' "$self" | head -n 1)
  if [ -n "$v2" ] || [ -f "$root/cpu.max" ]; then
    for f in $(folders "$root" "$v2"); do
      if [ -r "$f/cpu.max" ]; then read -r quota period < "$f/cpu.max" || true; lower "$quota" "${period:-}"; fi
    done
  fi
  for mount in "$root/cpu,cpuacct" "$root/cpu"; do
    [ -d "$mount" ] || continue
    for f in $(folders "$mount" "$v1"); do
      if [ -r "$f/cpu.cfs_quota_us" ] && [ -r "$f/cpu.cfs_period_us" ]; then
        lower "$(cat "$f/cpu.cfs_quota_us")" "$(cat "$f/cpu.cfs_period_us")"
      fi
    done
    break
  done
fi
[ "$cpus" -ge 1 ] || cpus=1
echo "$cpus"
