#!/usr/bin/env bash
# viscomp contours: the borders of a ring with a hole and a pixel, in OpenCV's order, as JSON
# (points, hierarchy, chain codes), the picture drawn, each mode's count, and failures with
# exit 1 (bad input) or 2 (bad usage) writing nothing.
#   bash contours.sh /path/to/viscomp /path/to/tests/data
source "$(dirname "$0")/testlib.bash"

# 6 × 5: a 4 × 3 ring around a 2 × 1 hole, and a pixel at (5, 2).
cat > "$T/ring.pgm" <<'PGM'
P2
6 5
255
255 255 255 255 0 0
255 0 0 255 0 0
255 255 255 255 0 9
0 0 0 0 0 0
0 0 0 0 0 0
PGM
expect_exit 0 contours "$T/ring.pgm" "$T/c.png" --json "$T/c.json" --chain
expect_grep '^contours: 3 \(holes: 1\)$' "$T/out"
[ -s "$T/c.png" ] || fail "contours wrote no picture"
# OpenCV lists the last border found first: the pixel, then the ring and its hole.
python3 - "$T/c.json" <<'PY' || fail "JSON: $(cat "$T/c.json")"
import json, sys
c = json.load(open(sys.argv[1]))["contours"]
assert [e["points"][0] for e in c] == [[5, 2], [0, 0], [0, 1]], c
assert [(e["next"], e["previous"], e["first_child"], e["parent"]) for e in c] == \
    [(1, -1, -1, -1), (-1, 0, 2, -1), (-1, -1, -1, 1)], c
assert [e["hole"] for e in c] == [False, False, True]
assert len(c[1]["points"]) == 10 and c[1]["chain"] == "4422200666", c[1]
PY
expect_exit 0 contours "$T/ring.pgm" "$T/c.png" --mode external --method simple --json "$T/e.json"
expect_grep '^contours: 2 \(holes: 0\)$' "$T/out"
python3 -c "import json,sys; c=json.load(open(sys.argv[1]))['contours']; assert c[1]['points']==[[0,0],[0,2],[3,2],[3,0]], c" "$T/e.json" ||
  fail "simple corners: $(cat "$T/e.json")"
expect_exit 0 contours "$T/ring.pgm" "$T/c.png" --mode list
expect_grep '^contours: 3 \(holes: 1\)$' "$T/out"
# A pipe: threshold | contours, the count on stderr when the picture goes to stdout.
"$VISCOMP" threshold "$T/ring.pgm" - --value 0 2>/dev/null | "$VISCOMP" contours - - --mode ccomp > "$T/pipe.png" 2> "$T/err" ||
  fail "threshold | contours failed"
expect_grep '^contours: 3' "$T/err"

expect_exit 2 contours "$T/ring.pgm" "$T/bad.png" --mode nested
expect_exit 2 contours "$T/ring.pgm" "$T/bad.png" --chain
expect_exit 2 contours "$T/ring.pgm" "$T/bad.png" --json "$T/bad.json" --chain --method simple
expect_exit 2 contours "$T/ring.pgm"
expect_exit 1 contours "$T/missing.png" "$T/bad.png" --json "$T/bad.json"
expect_one_error_line
[ -e "$T/bad.png" ] || [ -e "$T/bad.json" ] && fail "a failing command wrote its output"
finish
