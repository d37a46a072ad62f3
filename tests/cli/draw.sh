#!/usr/bin/env bash
# viscomp draw: shapes and text in order over a picture; exact pixels on a small PPM; bad
# usage exits 2 and bad input 1, with one line on stderr and no output written.
#   bash draw.sh /path/to/viscomp /path/to/tests/data
source "$(dirname "$0")/testlib.bash"

# A black 24 x 16 RGB picture.
{ printf 'P6\n24 16\n255\n'; head -c $((24 * 16 * 3)) /dev/zero; } > "$T/black.ppm"

# The byte of channel C of pixel (X, Y) of a 24 x 16 binary PPM with a 13-byte header
# ("P6\n24 16\n255\n", as viscomp writes it).
pixel() {
  local file=$1 x=$2 y=$3 c=$4
  od -An -tu1 -j $((13 + (y * 24 + x) * 3 + c)) -N1 "$file" | tr -d ' '
}

expect_exit 0 draw "$T/black.ppm" "$T/o.ppm" --rect 2,2,5,5 --fill --colour 10,20,30 \
  --line 0,12,23,12 --colour 200 --circle 18,5,3 --colour 0,255,0 --outline
[ "$(pixel "$T/o.ppm" 3 3 0)" = 10 ] || fail "filled rect: red of (3,3) is $(pixel "$T/o.ppm" 3 3 0)"
[ "$(pixel "$T/o.ppm" 3 3 2)" = 30 ] || fail "filled rect: blue of (3,3)"
[ "$(pixel "$T/o.ppm" 6 3 0)" = 0 ] || fail "the rect reaches x = 6"
[ "$(pixel "$T/o.ppm" 11 12 1)" = 200 ] || fail "the line is not on row 12 in grey 200"
[ "$(pixel "$T/o.ppm" 21 5 1)" = 255 ] || fail "the circle's rightmost pixel (21,5) is not green"
[ "$(pixel "$T/o.ppm" 18 5 1)" = 0 ] || fail "an outlined circle has no centre"

# Every shape, text in a stroke and a bitmap font with characters the fonts lack (boxes).
expect_exit 0 draw "$T/black.ppm" "$T/all.png" --aa --line 1,1,20,14 --thickness 2 \
  --arrow 2,14,20,2 --ellipse 12,8,9,5,30,0,270 --polygon 1,1,10,3,4,9 --fill \
  --polyline 0,15,5,10,10,15 --marker 12,8,6 --text "Ab ∑" --at 1,14 --font complex \
  --scale 0.5 --text "x☃" --at 2,8 --font 8x13
[ -s "$T/all.png" ] || fail "draw wrote no picture"
expect_exit 0 info "$T/all.png"
expect_grep '^width: 24$' "$T/out"
expect_grep '^height: 16$' "$T/out"
expect_exit 0 draw --help
expect_grep 'viscomp draw in.png out.png' "$T/out"

# Bad usage (exit 2) and bad input (exit 1) write nothing.
for args in "--line 1,2,3" "--circle 1,2,-3" "--font comic" "--thickness 0" \
  "--polygon 1,2,3" "--line 1,2,3,1e12" "--colour 1,2" "--scale 0" "--ellipse 1,2,3"; do
  rm -f "$T/bad.png"
  # shellcheck disable=SC2086
  expect_exit 2 draw "$T/black.ppm" "$T/bad.png" $args
  expect_one_error_line
  [ -e "$T/bad.png" ] && fail "draw $args wrote an output"
done
expect_exit 1 draw "$T/missing.png" "$T/bad.png" --line 1,1,2,2
expect_one_error_line
[ -e "$T/bad.png" ] && fail "draw of a missing file wrote an output"
finish
