#!/usr/bin/env bash
# planet.sh OURS FREEGLUT FRAMES EVENTS: tests/glut/planet.c, a Red-Book-style GLUT program using
# gluPerspective, gluLookAt and GLU quadrics, built unchanged against viscomp (OURS) and against
# freeglut + Mesa's GL and libGLU (FREEGLUT), run with the same events: headless here, under
# its own Xvfb there; the 6 frames agree as two GL implementations do. Without Xvfb, only the
# headless run is checked.
set -euo pipefail
ours=$1 freeglut=$2 frames=$3 events=$4
source "$(dirname "$0")/common.sh"
unset DISPLAY
VC_GLUT_EVENTS=$events VC_GLUT_CAPTURE=$tmp/ours-%d.ppm "$ours"
"$frames" count "$tmp/ours-%d.ppm" 6
if ! command -v Xvfb >/dev/null; then
  echo "planet: Xvfb missing: the comparison with freeglut is skipped"
  exit 0
fi
start_xvfb
VC_GLUT_EVENTS=$events VC_GLUT_CAPTURE=$tmp/mesa-%d.ppm \
  ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" "$freeglut"
"$frames" near "$tmp/ours-%d.ppm" "$tmp/mesa-%d.ppm" 6
echo "planet: ok"
