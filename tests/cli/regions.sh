#!/usr/bin/env bash
# The blob and morphology subcommands (label): results on small images whose answers are
# known, the CSV's exact header, a pipe from threshold, and failures with exit 1 (bad input) or
# 2 (bad usage), one line on stderr and no output written.
#   bash regions.sh /path/to/viscomp /path/to/tests/data
source "$(dirname "$0")/testlib.bash"

# 8 × 4: a 2 × 2 square, a pixel at (0, 3), and a diagonal pair that is one blob with
# 8-connectivity and two with 4-connectivity.
cat > "$T/blobs.pgm" <<'PGM'
P2
8 4
255
0 255 255 0 0 0 0 0
0 255 255 0 0 9 0 0
0 0 0 0 0 0 9 0
255 0 0 0 0 0 0 0
PGM
expect_exit 0 label "$T/blobs.pgm" "$T/l8.png" --csv
[ -s "$T/l8.png" ] || fail "label wrote no picture"
expect_grep '^label,area,left,top,width,height,cx,cy,perimeter,orientation,eccentricity,hu1,hu2,hu3,hu4,hu5,hu6,hu7$' "$T/out"
[ "$(grep -c . "$T/out")" -eq 4 ] || fail "8-connected: expected 3 blobs: $(cat "$T/out")"
expect_grep '^1,4,1,0,2,2,1.5,0.5,4,' "$T/out"
expect_grep '^2,2,5,1,2,2,5.5,1.5,2.8284271247461' "$T/out"
expect_grep '^3,1,0,3,1,1,0,3,0,' "$T/out"
expect_exit 0 label "$T/blobs.pgm" "$T/l4.png" --connectivity 4 --csv
[ "$(grep -c . "$T/out")" -eq 5 ] || fail "4-connected: expected 4 blobs: $(cat "$T/out")"
expect_exit 0 label "$T/blobs.pgm" "$T/l4.png" --connectivity 4
expect_grep '^blobs: 4$' "$T/out"

# A pipe: threshold | label, the count on stderr when the picture goes to stdout.
"$VISCOMP" threshold "$T/blobs.pgm" - --value 0 2>/dev/null | "$VISCOMP" label - - > "$T/pipe.png" 2> "$T/err" ||
  fail "threshold | label failed"
expect_grep '^blobs: 3$' "$T/err"
[ -s "$T/pipe.png" ] || fail "pipe wrote nothing"

# Bad usage (exit 2) and bad input (exit 1), nothing written.
expect_exit 2 label "$T/blobs.pgm" "$T/bad.png" --connectivity 6
expect_exit 2 label "$T/blobs.pgm" - --csv
expect_exit 2 label "$T/blobs.pgm"
expect_exit 1 label "$T/missing.png" "$T/bad.png"
expect_one_error_line
[ -e "$T/bad.png" ] && fail "a failing command wrote its output"
finish
