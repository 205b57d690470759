# Sourced by the GUI tests: start_xvfb BASE starts an Xvfb of 1280x720 on a display number
# from BASE and the shell's pid (tests running in parallel get different ones), logs into
# $tmp/xvfb.log, sets xvfb (its pid) and exports DISPLAY, and waits until its socket exists.
start_xvfb() {
  local display=":$(( $1 + $$ % 300 ))"
  Xvfb "$display" -screen 0 1280x720x24 -nolisten tcp >"$tmp/xvfb.log" 2>&1 &
  xvfb=$!
  export DISPLAY=$display
  for _ in $(seq 1 100); do [ -e "/tmp/.X11-unix/X${display#:}" ] && break; sleep 0.1; done
}
