#!/bin/sh
# scripts/cpus.sh (the CPUs setup.sh builds with and the grades use): the cgroup's CPU quota lowers
# nproc, in cgroup v2 (cpu.max, of the process's cgroup or one above it) and v1 (cpu.cfs_quota_us);
# "max" and -1 mean no quota. Played on cgroup files made here (CGROUP_ROOT, PROC_CGROUP).
# Usage: cpus_test.sh SOURCE_DIR WORK_DIR. Relies on sh, nproc.
set -eu
src=$1 work=$2
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$work"; mkdir -p "$work"
n=$(nproc)
cpus() { CGROUP_ROOT=$work/cg PROC_CGROUP=$work/self sh "$src/scripts/cpus.sh"; }
want() {  # want N WHAT
  got=$(cpus); [ "$got" = "$1" ] || fail "$2: $got CPUs, not $1"; echo "$2: $got"
}
mkdir -p "$work/cg/docker/abc"; echo "0::/docker/abc" > "$work/self"
echo "max 100000" > "$work/cg/docker/abc/cpu.max"
want "$n" "v2, no quota"
echo "50000 100000" > "$work/cg/docker/abc/cpu.max"
want 1 "v2, half a CPU"
echo "max 100000" > "$work/cg/docker/abc/cpu.max"; echo "100000 100000" > "$work/cg/docker/cpu.max"
want 1 "v2, one CPU in the parent cgroup"
rm -rf "$work/cg"; mkdir -p "$work/cg/cpu,cpuacct/docker/abc"; echo "5:cpu,cpuacct:/docker/abc" > "$work/self"
echo -1 > "$work/cg/cpu,cpuacct/docker/abc/cpu.cfs_quota_us"; echo 100000 > "$work/cg/cpu,cpuacct/docker/abc/cpu.cfs_period_us"
want "$n" "v1, no quota"
echo 80000 > "$work/cg/cpu,cpuacct/docker/abc/cpu.cfs_quota_us"
want 1 "v1, 0.8 CPU"
rm -rf "$work/cg"; mkdir -p "$work/cg"; : > "$work/self"
want "$n" "no cgroup files"
