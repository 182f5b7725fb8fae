#!/usr/bin/env bash
# The window program on a display whose GL lacks what the shaders need: Mesa's
# MESA_GL_VERSION_OVERRIDE=3.1 makes an OpenGL 3.2 core context impossible under Xvfb. Expected:
# exit 1 and a message naming OpenGL 3.2 and the way out (--shaders gl2), not just Xlib's report of
# a failed GLX request; and with --shaders gl2 the same display works. Usage: SCRIPT BUILD_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
for tool in Xvfb xdotool; do
  command -v "$tool" >/dev/null || { echo "this test needs $tool (scripts/install-deps.sh installs it)"; exit 1; }
done
# shellcheck source=xvfb.sh
source "$(dirname "$0")/xvfb.sh"
work=$(mktemp -d)
xvfb_pid=""
cleanup() {
  stop_xvfb
  rm -rf "$work"
}
trap cleanup EXIT
start_xvfb 640x480x24 "$work/xvfb.log"
cd "$work"

status=0
MESA_GL_VERSION_OVERRIDE=3.1 timeout 30 "$build/asst4" --state-out s.json >out.txt 2>err.txt </dev/null || status=$?
fail() { echo "FAIL: $*"; echo "--- stderr"; cat err.txt; xvfb_report; exit 1; }
[ "$status" -eq 1 ] || fail "expected exit status 1, got $status"
grep -q "OpenGL 3.2 core profile" err.txt || fail "the message does not name OpenGL 3.2 core"
grep -q -- "--shaders gl2" err.txt || fail "the message does not point to --shaders gl2"
[ ! -e s.json ] || fail "a state file was written"

# The advice works: the gl2 shaders need OpenGL 2.1 only. The window is up, shaders and all, once
# its title names the eye (set after initGL); then it is stopped.
MESA_GL_VERSION_OVERRIDE=3.1 timeout 60 "$build/asst4" --shaders gl2 >out2.txt 2>err2.txt </dev/null &
app=$!
up=no
for _ in $(seq 300); do
  if xdotool search --name "Robots and Part Picking [|] eye: sky" >/dev/null 2>&1; then up=yes; break; fi
  kill -0 "$app" 2>/dev/null || break
  sleep 0.1
done
kill "$app" 2>/dev/null || true
wait "$app" 2>/dev/null || true
[ "$up" = yes ] || { cp err2.txt err.txt; fail "--shaders gl2 did not start on the same display"; }
echo "window bad GL: 2 passed"
