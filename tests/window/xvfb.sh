# Sourced by the window tests. start_xvfb FIRST LAST GEOMETRY LOG starts Xvfb on the first free
# display number in FIRST..LAST (no lock file, no socket), exports DISPLAY, sets xvfb_pid (the
# caller's cleanup kills it) and waits until the server accepts clients.
start_xvfb() {
  local first=$1 last=$2 geometry=$3 log=$4 n display=""
  for n in $(seq "$first" "$last"); do
    if [ ! -e "/tmp/.X$n-lock" ] && [ ! -e "/tmp/.X11-unix/X$n" ]; then display=":$n"; break; fi
  done
  [ -n "$display" ] || { echo "no free X display number in $first..$last"; return 1; }
  Xvfb "$display" -screen 0 "$geometry" -nolisten tcp >"$log" 2>&1 &
  xvfb_pid=$!
  export DISPLAY=$display
  for _ in $(seq 50); do xdotool getmouselocation >/dev/null 2>&1 && return 0; sleep 0.1; done
  echo "Xvfb on $display did not start (log: $log)"
  return 1
}
