# Sourced by the GLUT test scripts: a temporary folder ($tmp) removed on exit with the Xvfb
# that start_xvfb starts (on a free display, exported as DISPLAY), and LeakSanitizer told that
# the system libraries' leaks a window brings are not ours (lsan.supp).
export LSAN_OPTIONS="${LSAN_OPTIONS:+$LSAN_OPTIONS:}suppressions=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/lsan.supp"
tmp=$(mktemp -d)
xvfb_pid=
cleanup() {
  [ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null || true
  rm -rf "$tmp"
}
trap cleanup EXIT
start_xvfb() {
  # Xvfb picks a free display and writes its number to the fd given.
  exec 3<> "$tmp/display"
  Xvfb -displayfd 3 -screen 0 640x480x24 -nolisten tcp >/dev/null 2>&1 &
  xvfb_pid=$!
  for _ in $(seq 100); do [ -s "$tmp/display" ] && break; sleep 0.05; done
  export DISPLAY=:$(head -1 "$tmp/display")
}
