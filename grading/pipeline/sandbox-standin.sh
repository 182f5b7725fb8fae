#!/bin/sh
# STAND-IN, NOT A SANDBOX: the command line of asst4-sandbox (grading/instructor/grading.md) with no
# confinement at all: PROGRAM runs as this user and sees every file this user can. It applies the
# wall clock (timeout), CPU, memory and file size limits as rlimits, and writes the --result JSON
# with "confinement": "none". grade.sh uses it only with --unconfined where asst4-sandbox is not built.
#   sandbox-standin.sh --work DIR [--ro PATH]... [--limit NAME=VALUE]... [--confinement MODE]
#     [--result FILE] [--stdout FILE] [--stderr FILE] -- PROGRAM ARGS...
set -eu
work="" result="" out="" err="" wall=10 cpu="" memory="" file=""
bytes() {  # bytes 64M: the number of KiB, for ulimit
  case "$1" in
    *K) echo "${1%K}";; *M) echo $(( ${1%M} * 1024 ));; *G) echo $(( ${1%G} * 1024 * 1024 ));;
    *) echo $(( $1 / 1024 ));;
  esac
}
while [ $# -gt 0 ]; do
  case "$1" in
    --work) work=$2; shift 2;;
    --ro|--confinement) shift 2;;
    --limit)
      case "$2" in
        wall=*) wall=${2#wall=};; cpu=*) cpu=${2#cpu=};; memory=*) memory=$(bytes "${2#memory=}");;
        file=*) file=$(bytes "${2#file=}");; processes=*|files=*) ;;
        *) echo "sandbox-standin: unknown limit $2" >&2; exit 2;;
      esac; shift 2;;
    --result) result=$2; shift 2;;
    --stdout) out=$2; shift 2;;
    --stderr) err=$2; shift 2;;
    --) shift; break;;
    *) echo "sandbox-standin: unknown option $1" >&2; exit 2;;
  esac
done
[ -n "$work" ] && [ $# -gt 0 ] || { echo "usage: $0 --work DIR [options] -- PROGRAM ARGS..." >&2; exit 2; }
start=$(date +%s.%N)
status=0
(
  cd "$work"
  [ -z "$cpu" ] || ulimit -t "$cpu"
  [ -z "$memory" ] || ulimit -v "$memory"
  [ -z "$file" ] || ulimit -f "$((file * 2))"  # ulimit -f counts 512-byte blocks
  exec timeout -s KILL "$wall" "$@" >"${out:-/dev/null}" 2>"${err:-/dev/null}"
) || status=$?
seconds=$(echo "$(date +%s.%N) $start" | awk '{printf "%.3f", $1 - $2}')
end=exited signal=0 reason="exit status $status"
if [ $status -eq 137 ]; then end=timed-out signal=9 reason="timed out after $wall s"
elif [ $status -eq 153 ]; then end=file-size-limit signal=25 reason="file size limit"
elif [ $status -gt 128 ]; then end=crashed signal=$((status - 128)) reason="crashed: signal $((status - 128))"
fi
if [ -n "$result" ]; then
  printf '{"end": "%s", "status": %d, "signal": %d, "reason": "%s", "confinement": "none", "seconds": %s}\n' \
    "$end" "$status" "$signal" "$reason" "$seconds" > "$result"
fi
[ "$end" = exited ] && exit $status
exit 125
