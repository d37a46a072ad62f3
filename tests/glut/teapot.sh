#!/usr/bin/env bash
# teapot.sh OURS FREEGLUT FRAMES EVENTS: tests/glut/teapot.c, a classic GLUT program, built
# unchanged against viscomp (OURS) and against freeglut + Mesa (FREEGLUT, with
# freeglut_driver.c delivering the same events), run with the events file EVENTS:
#  1. headless (no display): 14 frames, as the events file says; bad events files and capture
#     paths give one line and exit 2 and 1;
#  2. under its own Xvfb: freeglut's frames agree with ours as two GL implementations do;
#  3. viscomp in a real window on that display: the first frames are the headless ones, keys
#     and a right-click menu sent with xdotool reach the program's callbacks (the menu's Quit
#     ends it), and xwd screenshots of the window are frames it captured.
# Parts 2 and 3 need Xvfb and xdotool (deps/debian.txt); without them they are skipped.
set -euo pipefail
ours=$1 freeglut=$2 frames=$3 events=$4
source "$(dirname "$0")/common.sh"

unset DISPLAY
VC_GLUT_EVENTS=$events VC_GLUT_CAPTURE=$tmp/ours-%d.ppm "$ours"
"$frames" count "$tmp/ours-%d.ppm" 14

# Bad input: an events file with an unknown event (exit 2, the line named, nothing drawn) and
# a capture path that cannot be written (exit 1), each one line on stderr.
expect_failure() {  # STATUS PATTERN COMMAND...
  local want=$1 pattern=$2 status=0
  shift 2
  "$@" 2> "$tmp/err" || status=$?
  if [ "$status" != "$want" ] || [ "$(wc -l < "$tmp/err")" != 1 ] || ! grep -q "$pattern" "$tmp/err"; then
    echo "teapot: expected exit $want and one line matching '$pattern', got $status:" >&2
    cat "$tmp/err" >&2
    exit 1
  fi
}
printf 'key x\nfly 3 4\n' > "$tmp/bad.events"
expect_failure 2 "bad.events:2: " env VC_GLUT_EVENTS="$tmp/bad.events" VC_GLUT_CAPTURE="$tmp/bad-%d.ppm" "$ours"
[ ! -e "$tmp/bad-0.ppm" ] || { echo "teapot: a bad events file drew a frame" >&2; exit 1; }
expect_failure 1 "VC_GLUT_CAPTURE" env VC_GLUT_FRAMES=1 VC_GLUT_CAPTURE="$tmp/no/such/dir/f%d.ppm" "$ours"

if ! command -v Xvfb >/dev/null || ! command -v xdotool >/dev/null || ! command -v xwd >/dev/null; then
  echo "teapot: Xvfb, xdotool or xwd missing: the display parts are skipped"
  exit 0
fi
start_xvfb

# 2. freeglut + Mesa on the display, the same events.
# Under the sanitizers, LeakSanitizer reports Mesa's own allocations (its DRI driver, unloaded
# at exit, keeps its frame buffers): not ours to fix, so leak checks are off for this program.
VC_GLUT_EVENTS=$events VC_GLUT_CAPTURE=$tmp/mesa-%d.ppm \
  ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" "$freeglut"
"$frames" near "$tmp/ours-%d.ppm" "$tmp/mesa-%d.ppm" 14

# 3. viscomp in a window: three frames of the spin, as headless.
VC_GLUT_FRAMES=3 VC_GLUT_CAPTURE=$tmp/window-%d.ppm "$ours"
"$frames" same "$tmp/ours-%d.ppm" "$tmp/window-%d.ppm" 3

# Keys and the menu through the X server. The program spins until it is told to quit.
# An xwd screenshot that shows a captured frame of the current run (the last one with `last`):
# the window may be a frame behind for a moment on a busy machine, so a few tries.
shoot() {  # NAME [last]
  for _ in $(seq 40); do
    sleep 0.1
    xwd -silent -id "$window" > "$tmp/$1.xwd"
    "$frames" shot "$tmp/$1.xwd" "$tmp/$run-%d.ppm" ${2:-} 2>/dev/null && return 0
  done
  "$frames" shot "$tmp/$1.xwd" "$tmp/$run-%d.ppm" ${2:-}
}
# Starts the program in a window, capturing to $tmp/NAME-%d.ppm, and waits until the window
# shows its frames (input sent before the window is mapped would go to the root window).
run_windowed() {
  run=$1
  VC_GLUT_CAPTURE=$tmp/$run-%d.ppm timeout -k 5 60 "$ours" &
  program=$!
  window=$(xdotool search --sync --name '^teapot$' | head -1)
  for _ in $(seq 100); do [ -e "$tmp/$run-0.ppm" ] && break; sleep 0.05; done
  shoot "$run-mapped"
  xdotool mousemove --window "$window" 100 100
}
run_windowed keys
xdotool key space  # the spin stops
xdotool key x      # the label says "key x": one more frame, the last
shoot keys last
xdotool key q      # exit(0)
wait "$program"

# Right button down opens the menu; released on its fifth entry ("Quit", 27 pixels an entry
# below a 2-pixel border, the menu's top-left corner at the pointer) it calls the callback.
run_windowed menu
xdotool mousemove --window "$window" 20 10 mousedown 3
xdotool mousemove --window "$window" 50 133
shoot menu
xdotool mouseup 3
wait "$program"
echo "teapot: ok"
