#!/bin/sh
# The suite's X servers are private (xvfb.sh): four start_xvfb at the same moment, as tests under
# ctest -j4 do, get four different displays, each served by the server whose pid it was given;
# stopping one ends that server only (its display stops answering, the other three still answer).
# And a server keeps a program that connects while its last client leaves, as a test's second
# program does when it starts as the first exits: the server is held (SIGSTOP) while its only
# client exits and another connects, then let go; an X server that resets when its last client
# leaves (the default, without -noreset) drops the new one about one time in five.
# Usage: xvfb_test.sh. Relies on sh, Xvfb, xdotool.
set -eu
for tool in Xvfb xdotool; do
  command -v "$tool" >/dev/null || { echo "this test needs $tool (scripts/install-deps.sh installs it)"; exit 1; }
done
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
pids=""
cleanup() {  # the shells, then every server one of them reported (a shell killed cannot stop its own)
  for pid in $pids; do kill "$pid" 2>/dev/null || true; kill -CONT "$pid" 2>/dev/null || true; done
  for out in "$work"/[1-4].out; do
    [ -s "$out" ] && read -r _ pid <"$out" && kill "$pid" 2>/dev/null || true
  done
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; for f in "$work"/*.out "$work"/*.log; do [ -f "$f" ] && { echo "--- $f"; cat "$f"; }; done; exit 1; }

# Each server in a shell of its own, as each test is: at the go file it starts one, says which
# display and pid it got, and keeps it until told to stop (its stop file), then stops it with
# stop_xvfb.
for n in 1 2 3 4; do
  sh -c '. "$1/xvfb.sh"
    while [ ! -e "$2/go" ]; do sleep 0.01; done
    start_xvfb 320x240x24 "$2/$3.log" || exit 1
    echo "$DISPLAY $xvfb_pid" >"$2/$3.out"
    while [ ! -e "$2/$3.stop" ]; do sleep 0.1; done
    stop_xvfb
    echo stopped >>"$2/$3.out"' sh "$here" "$work" "$n" &
  pids="$pids $!"
done
touch "$work/go"
for n in 1 2 3 4; do
  for _ in $(seq 300); do [ -s "$work/$n.out" ] && break; sleep 0.1; done
  [ -s "$work/$n.out" ] || fail "server $n did not start"
done
answers() { DISPLAY=$1 xdotool getmouselocation >/dev/null 2>&1; }

displays=$(cut -d' ' -f1 "$work"/[1-4].out | sort -u | wc -l)
[ "$displays" -eq 4 ] || fail "four servers started at once share displays: $(cat "$work"/[1-4].out | tr '\n' ' ')"
for n in 1 2 3 4; do
  read -r display pid <"$work/$n.out"
  kill -0 "$pid" 2>/dev/null || fail "server $n ($display): its pid $pid is not running"
  [ "$(cat "/proc/$pid/comm")" = Xvfb ] || fail "server $n: pid $pid is $(cat "/proc/$pid/comm"), not Xvfb"
  answers "$display" || fail "server $n: nothing answers on $display"
done

# Stop server 1: its display goes, the others' stay.
read -r display1 pid1 <"$work/1.out"
touch "$work/1.stop"
for _ in $(seq 100); do grep -q stopped "$work/1.out" && break; sleep 0.1; done
grep -q stopped "$work/1.out" || fail "server 1 was not stopped"
! kill -0 "$pid1" 2>/dev/null || fail "stop_xvfb returned while its server (pid $pid1) runs"
! answers "$display1" || fail "$display1 still answers after its server was stopped"
for n in 2 3 4; do
  read -r display pid <"$work/$n.out"
  answers "$display" || fail "stopping server 1 ended server $n's display $display"
done
for n in 2 3 4; do touch "$work/$n.stop"; done
wait

# ---- a client that connects as the last one leaves
. "$here/xvfb.sh"
start_xvfb 320x240x24 "$work/reset.log"
pids="$pids $xvfb_pid"
for trial in $(seq 10); do
  timeout 30 xdotool search --sync --name "no window $trial" >/dev/null 2>&1 &  # a client that stays connected
  first=$!
  sleep 0.3
  kill -STOP "$xvfb_pid"
  kill "$first"; wait "$first" 2>/dev/null || true
  xdotool getmouselocation >"$work/second.out" 2>&1 &
  second=$!
  sleep 0.3
  kill -CONT "$xvfb_pid"
  wait "$second" || { xvfb_report; fail "trial $trial: a program that connected as the last client left was dropped: $(cat "$work/second.out")"; }
done
stop_xvfb
list=""
for n in 1 2 3 4; do read -r display pid <"$work/$n.out"; list="$list $display"; done
echo "four servers started at once got four displays ($list ), each stopped by its own pid; a program connecting as the last client left was kept 10 times in 10"
