#!/usr/bin/env bash
# The real GLUT window under Xvfb, driven by real X events (xdotool): p + click picks a part, a
# click on the sky picks nothing, the ID view's title follows the mouse, v switches the eye, s
# writes a screenshot, Esc quits and --state-out is written; in a second session Ctrl-Z, Ctrl-Y,
# Ctrl-S, r and Ctrl-O undo, redo, save, reset and load, and SIGTERM writes --state-out and exits
# with 143. Usage: window_test.sh BUILD_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
for tool in Xvfb xdotool; do
  command -v "$tool" >/dev/null || { echo "window test needs $tool (scripts/install-deps.sh installs it)"; exit 1; }
done
# shellcheck source=xvfb.sh
source "$(dirname "$0")/xvfb.sh"
work=$(mktemp -d)
xvfb_pid=""
app_pid=""
cleanup() {
  [ -n "$app_pid" ] && kill "$app_pid" 2>/dev/null || true
  stop_xvfb
  rm -rf "$work"
}
trap cleanup EXIT
start_xvfb 1024x768x24 "$work/xvfb.log"

cd "$work"
"$build/asst4" --state-out "$work/state.json" >"$work/out.txt" 2>"$work/err.txt" &
app_pid=$!
window=$(timeout 10 xdotool search --sync --name "Robots and Part Picking" | head -1)
sleep 0.5

# xdotool warns on every --window key without a window manager; keep its noise out of the log.
xdo() { xdotool "$@" 2>/dev/null; }
fail() { echo "FAIL: $*"; echo "--- stdout"; cat "$work/out.txt"; echo "--- stderr"; cat "$work/err.txt"; xvfb_report; exit 1; }
expect_line() {  # waits up to 10 s for an exact line on the app's stdout
  for _ in $(seq 100); do grep -qxF "$1" "$work/out.txt" && return 0; sleep 0.1; done
  fail "expected the line '$1'"
}

expect_line "Press h for help."  # the GL set-up is done: the window takes events

# The default scene, 512x512, sky camera at (0, 0.25, 4), 60 degrees: robot1's torso centre
# (-2, 1, 0) appears at window pixel (34, 173); the sky at the top middle.
xdo key --window "$window" p
expect_line "picking: left-click a part"
xdotool mousemove --window "$window" 34 173 click 1
expect_line "picked: robot1"
timeout 5 xdotool search --sync --name "manipulating: robot1" >/dev/null || fail "title does not show the picked node"
# A right drag moves the picked robot; the state file at exit shows where it went.
xdotool mousemove --window "$window" 34 173 mousedown 3 mousemove --window "$window" 90 173 \
  mousemove --window "$window" 134 173 mouseup 3
# The ID view (c): with no button down, the title follows the mouse and names the ID and the part
# under it. robot2's torso centre (2, 1, 0) is at (477, 173). The title changes only once the
# motion event is handled, so the search waits for it (--sync).
xdo key --window "$window" c
expect_line "ID view: raw, the colours the picker reads (small IDs are dark reds, nearly black); c again brightens them"
xdotool mousemove --window "$window" 477 173
timeout 5 xdotool search --sync --name "ID view: ID [0-9]+ = RGB \([0-9]+, 0, 0\)/255 -> robot2$" >/dev/null ||
  fail "the ID view's title does not name robot2 under the mouse: $(xdotool getwindowname "$window")"
xdo key --window "$window" c
xdo key --window "$window" c
expect_line "ID view: off"
xdo key --window "$window" p
xdotool mousemove --window "$window" 256 8 click 1
expect_line "picked: none (eye: sky)"
xdo key --window "$window" v
expect_line "eye: robot1"
xdo key --window "$window" s
expect_line "screenshot: screenshot-0000.png"
[ -s "$work/screenshot-0000.png" ] || fail "no screenshot file"
xdo key --window "$window" Escape 2>/dev/null || true  # the window may be gone before the key release
for _ in $(seq 50); do kill -0 "$app_pid" 2>/dev/null || break; sleep 0.1; done
if kill -0 "$app_pid" 2>/dev/null; then fail "Esc did not quit"; fi
wait "$app_pid" || fail "asst4 exited with status $?"
app_pid=""
grep -q '"eye": "robot1"' "$work/state.json" || fail "state: eye is not robot1"
[ ! -s "$work/err.txt" ] || fail "asst4 wrote errors"

# A second session: undo (Ctrl-Z), redo (Ctrl-Y), save the pose (Ctrl-S), reset (r), load it back
# (Ctrl-O), then SIGTERM: the program writes --state-out, the pose it had, and exits with 143.
"$build/asst4" --state-out "$work/state2.json" >"$work/out.txt" 2>"$work/err.txt" &
app_pid=$!
window=$(timeout 10 xdotool search --sync --name "Robots and Part Picking" | head -1)
expect_line "Press h for help."  # the GL set-up is done: the window takes events
xdo key --window "$window" p
xdotool mousemove --window "$window" 34 173 click 1
expect_line "picked: robot1"
xdotool mousemove --window "$window" 34 173 mousedown 3 mousemove --window "$window" 90 173 \
  mousemove --window "$window" 134 173 mouseup 3
xdo key --window "$window" ctrl+z
expect_line "undo: robot1"
xdo key --window "$window" ctrl+y
expect_line "redo: robot1"
xdo key --window "$window" ctrl+s
expect_line "pose saved: pose-0000.json"
xdo key --window "$window" r
expect_line "reset: every robot as in the starting scene"
xdo key --window "$window" ctrl+o
expect_line "pose loaded: pose-0000.json"
kill -TERM "$app_pid"
status=0
wait "$app_pid" || status=$?
app_pid=""
[ "$status" = 143 ] || fail "SIGTERM: exit status $status, expected 143 (128 + 15)"
grep -qxF "asst4: stopped by SIGTERM" "$work/err.txt" || fail "SIGTERM was not reported"
cmp -s "$work/pose-0000.json" "$work/state2.json" || fail "the state written on SIGTERM is not the loaded pose"
grep -q '"name": "robot1"' "$work/state2.json" || fail "no state written on SIGTERM"
echo "window test: 2 passed, 0 failed"
