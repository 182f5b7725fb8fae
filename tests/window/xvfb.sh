# shellcheck shell=sh
# The one way the suite and scripts/ start an X server (sourced by sh or bash: tests/window/*.sh,
# tests/grading/starter_test.sh, scripts/windows-check.sh).
#
# start_xvfb GEOMETRY LOG starts Xvfb with -displayfd: the server takes the first display number
# whose sockets it can bind itself (a bind is atomic, so two servers started at once, by tests
# under ctest -j or by another user, never get the same one), writes the number to LOG.display
# once it accepts clients, and this waits for that (up to 30 s). Then DISPLAY is exported and
# xvfb_pid is the server's own process id. No display number is chosen here, no lock file read.
#
# The server runs with -noreset: by default an X server resets when its last client disconnects and
# drops a program that is connecting at that moment, which then cannot open the display
# (bad_gl_version.sh and window_test.sh start a program as the one before exits; xvfb_test.sh
# checks that such a program is kept).
#
# xvfb_report says whether the server still runs and shows the end of its log (for a test's
# failure message). stop_xvfb stops the server, by xvfb_pid only, and waits until it is gone; a
# no-op when none was started or it is already stopped, so a cleanup trap may always call it.
start_xvfb() {
  xvfb_geometry=$1 xvfb_log=$2
  xvfb_numberfile=$xvfb_log.display
  : >"$xvfb_numberfile"
  Xvfb -displayfd 3 -noreset -screen 0 "$xvfb_geometry" -nolisten tcp 3>"$xvfb_numberfile" >"$xvfb_log" 2>&1 &
  xvfb_pid=$!
  xvfb_tries=0
  while [ "$xvfb_tries" -lt 300 ]; do
    # The number and its newline are written once the server is ready (two writes: wait for both).
    if [ "$(wc -l <"$xvfb_numberfile")" -ge 1 ]; then
      xvfb_number=$(head -n 1 "$xvfb_numberfile")
      case $xvfb_number in
        '' | *[!0-9]*) echo "Xvfb wrote '$xvfb_number' for its display number (log: $xvfb_log)"; stop_xvfb; return 1 ;;
      esac
      DISPLAY=:$xvfb_number
      export DISPLAY
      return 0
    fi
    if ! kill -0 "$xvfb_pid" 2>/dev/null; then
      wait "$xvfb_pid" 2>/dev/null || true
      xvfb_pid=""
      echo "Xvfb exited before it took a display: $(tail -n 3 "$xvfb_log" | tr '\n' ' ')(log: $xvfb_log)"
      return 1
    fi
    sleep 0.1
    xvfb_tries=$((xvfb_tries + 1))
  done
  echo "Xvfb took no display in 30 s (log: $xvfb_log)"
  stop_xvfb
  return 1
}

xvfb_report() {
  if [ -n "${xvfb_pid:-}" ] && kill -0 "$xvfb_pid" 2>/dev/null; then
    echo "Xvfb (pid $xvfb_pid) on ${DISPLAY:-?}: still running; the end of its log ($xvfb_log):"
  else
    echo "Xvfb (pid ${xvfb_pid:-none}) on ${DISPLAY:-?}: not running; the end of its log (${xvfb_log:-none}):"
  fi
  [ -z "${xvfb_log:-}" ] || tail -n 10 "$xvfb_log" 2>/dev/null || true
}

stop_xvfb() {
  if [ -n "${xvfb_pid:-}" ]; then
    kill "$xvfb_pid" 2>/dev/null || true
    wait "$xvfb_pid" 2>/dev/null || true
    xvfb_pid=""
  fi
}
