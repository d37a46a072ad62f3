#!/usr/bin/env bash
# viscomp hough: lines and segments of a small edge map (one vertical, one horizontal line),
# printed as CSV in OpenCV's order and drawn over the input; the accumulator picture; circles of
# two discs (both methods) as CSV and JSON; bad usage exits 2 and bad input 1, with one line on
# stderr and no output written.
#   bash hough.sh /path/to/viscomp /path/to/tests/data
source "$(dirname "$0")/testlib.bash"

# A black 64 x 48 grey picture with the lines x = 10 and y = 30 in white.
{ printf 'P5\n64 48\n255\n'; head -c $((64 * 48)) /dev/zero; } > "$T/black.pgm"
expect_exit 0 draw "$T/black.pgm" "$T/edges.pgm" --colour 255 --line 10,0,10,47 --line 0,30,63,30

# The byte of channel C of pixel (X, Y) of a 64 x 48 binary PPM ("P6\n64 48\n255\n", 13 bytes).
pixel() {
  od -An -tu1 -j $((13 + ($3 * 64 + $2) * 3 + $4)) -N1 "$1" | tr -d ' '
}

# Standard lines: y = 30 (64 votes, theta pi/2 as OpenCV's float) first, then x = 10 (48).
expect_exit 0 hough "$T/edges.pgm" "$T/lines.ppm" --lines --threshold 40 --csv \
  --accumulator "$T/acc.png"
[ "$(cat "$T/out")" = "$(printf 'rho,theta,votes\n30,1.5707964,64\n10,0,48')" ] ||
  fail "lines: $(cat "$T/out")"
# Drawn anti-aliased in red: the ends are far outside the picture, a fraction of a pixel off x = 10.
[ "$(pixel "$T/lines.ppm" 10 5 0)" -ge 200 ] && [ "$(pixel "$T/lines.ppm" 10 5 1)" -le 60 ] ||
  fail "the line x = 10 is not drawn in red at (10, 5)"
[ "$(pixel "$T/lines.ppm" 40 10 0)" = 0 ] || fail "(40, 10) is off every line but not black"
expect_exit 0 info "$T/acc.png"
expect_grep '^channels: 3$' "$T/out"
expect_exit 0 hough "$T/edges.pgm" "$T/lines.ppm" --lines --threshold 40 --rho 2 --theta 0.5
expect_grep '^lines: [0-9]+$' "$T/out"

# Segments: the two lines end to end (either end first).
expect_exit 0 hough "$T/edges.pgm" "$T/segs.png" --segments --threshold 10 --min-length 20 \
  --max-gap 2 --csv
expect_grep '^x0,y0,x1,y1$' "$T/out"
expect_grep '^(10,0,10,47|10,47,10,0)$' "$T/out"
expect_grep '^(0,30,63,30|63,30,0,30)$' "$T/out"
[ "$(grep -c . "$T/out")" = 3 ] || fail "segments: $(cat "$T/out")"

# Canny edges of a grey picture first: the edges of a filled square are four lines.
expect_exit 0 draw "$T/black.pgm" "$T/square.pgm" --colour 200 --rect 12,8,50,40 --fill
expect_exit 0 hough "$T/square.pgm" "$T/sq.png" --lines --canny 50,150 --threshold 25 --csv
[ "$(grep -c . "$T/out")" -ge 5 ] || fail "square: $(cat "$T/out")"
expect_exit 0 hough --help
expect_grep 'viscomp hough photo.jpg' "$T/out"
expect_grep 'viscomp hough coins.png found.png --circles' "$T/out"

# Circles: two discs (centres (30, 35) and (75, 30), radii 20 and 14) on a 97 x 71 picture.
{ printf 'P5\n97 71\n255\n'; head -c $((97 * 71)) /dev/zero; } > "$T/black97.pgm"
expect_exit 0 draw "$T/black97.pgm" "$T/discs.pgm" --colour 200 --fill --circle 30,35,20 \
  --circle 75,30,14
expect_exit 0 hough "$T/discs.pgm" "$T/circles.png" --circles --min-dist 10 --param1 100 \
  --param2 10 --min-radius 8 --max-radius 30 --csv --json "$T/circles.json"
# OpenCV's answer: centres at accumulator cell centres, the larger disc first.
[ "$(cat "$T/out")" = "$(printf 'x,y,r,votes\n30.5,35.5,20.8,57\n75.5,30.5,14.7,39')" ] ||
  fail "circles: $(cat "$T/out")"
expect_grep '"x": 30.5,' "$T/circles.json"
expect_grep '"r": 14.7,' "$T/circles.json"
[ "$(grep -c '"votes"' "$T/circles.json")" = 2 ] || fail "circles.json: $(cat "$T/circles.json")"
expect_exit 0 hough "$T/discs.pgm" "$T/circles.png" --circles --alt --min-dist 10 --param1 100 \
  --param2 0.8 --csv
expect_grep '^30,35,20\.[0-9]+,[0-9]+$' "$T/out"
expect_grep '^75,30,14\.[0-9]+,[0-9]+$' "$T/out"
expect_exit 0 hough "$T/discs.pgm" "$T/circles.png" --circles --param2 10
expect_grep '^circles: [0-9]+$' "$T/out"

# Bad usage (exit 2) and bad input (exit 1) write nothing.
for args in "" "--lines --segments" "--segments --accumulator $T/bad_acc.png" "--lines --canny 5" \
  "--lines --colour 1,2" "--segments --srn 2 --stn 2" "--lines --threshold -3" \
  "--circles --lines" "--circles --canny 5,10" "--lines --alt" "--segments --json $T/bad.json"; do
  rm -f "$T/bad.png" "$T/bad_acc.png" "$T/bad.json"
  # shellcheck disable=SC2086
  expect_exit 2 hough "$T/edges.pgm" "$T/bad.png" $args
  expect_one_error_line
  [ -e "$T/bad.png" ] || [ -e "$T/bad_acc.png" ] || [ -e "$T/bad.json" ] &&
    fail "hough $args wrote an output"
done
acc="--accumulator $T/bad_acc.png"
for args in "--lines --rho 0 $acc" "--lines --theta -1 $acc" "--lines --threshold 3072 $acc" \
  "--segments --max-gap -1" "--segments --threshold 3073" "--lines --srn 2 $acc" \
  "--lines --min-theta 90 --max-theta 10 $acc" "--circles --dp 0 --json $T/bad.json" \
  "--circles --param2 0" "--circles --alt --param2 1.5 --json $T/bad.json"; do
  rm -f "$T/bad.png" "$T/bad_acc.png" "$T/bad.json"
  # shellcheck disable=SC2086
  expect_exit 1 hough "$T/edges.pgm" "$T/bad.png" $args
  expect_one_error_line
  [ -e "$T/bad.png" ] || [ -e "$T/bad_acc.png" ] || [ -e "$T/bad.json" ] &&
    fail "hough $args wrote an output"
done
expect_exit 1 hough "$T/missing.png" "$T/bad.png" --lines
expect_one_error_line
finish
