#!/usr/bin/env bash
# The imgproc1 subcommands (point ops, histograms, thresholds, colour, geometry): every one
# runs on a generated picture, chains through a pipe, and fails with exit 1 (bad input) or
# 2 (bad usage) and one line on stderr, writing no output.
#   bash imgproc1.sh /path/to/viscomp /path/to/tests/data
source "$(dirname "$0")/testlib.bash"

# A synthetic RGB test picture: a 4 × 3 PPM enlarged by viscomp resize.
printf 'P3\n4 3\n255\n' > "$T/tiny.ppm"
for i in $(seq 1 12); do printf '%d %d %d\n' $((i * 20)) $((255 - i * 15)) $((i * i)); done >> "$T/tiny.ppm"
expect_exit 0 resize "$T/tiny.ppm" "$T/in.png" --size 64x48 --interp cubic
[ -s "$T/in.png" ] || fail "resize wrote no picture"
IN="$T/in.png"

# Every subcommand succeeds and writes its output.
run_ok() {
  local out=$1
  shift
  rm -f "$out"
  expect_exit 0 "$@"
  [ -s "$out" ] || fail "viscomp $* wrote no $out"
}
run_ok "$T/o.png" negate "$IN" "$T/o.png"
run_ok "$T/o.png" brightness "$IN" "$T/o.png" --add 40
run_ok "$T/o.png" contrast "$IN" "$T/o.png" --gain 1.5 --bias -10
run_ok "$T/o.png" gamma "$IN" "$T/o.png" --gamma 0.5
run_ok "$T/o.png" solarise "$IN" "$T/o.png" --threshold 100
run_ok "$T/o.png" stretch "$IN" "$T/o.png" --percentile 2
run_ok "$T/o.png" equalize "$IN" "$T/o.png"
run_ok "$T/o.png" clahe "$IN" "$T/o.png" --clip 2 --tiles 4
run_ok "$T/o.png" quantise "$IN" "$T/o.png" --levels 4
run_ok "$T/h.png" histogram "$IN" "$T/h.png" --bins 32 --cumulative
expect_exit 0 histogram "$IN" --csv --bins 4
expect_grep '^bin,lo,hi,c0,c1,c2$' "$T/out"
[ "$(grep -c . "$T/out")" -eq 5 ] || fail "histogram --csv --bins 4 printed $(grep -c . "$T/out") lines"
run_ok "$T/o.png" colour "$IN" "$T/o.png" --to hsv
run_ok "$T/b.png" colour "$T/o.png" "$T/b.png" --from hsv --to rgb
run_ok "$T/o.png" channel "$IN" "$T/o.png" --pick g
run_ok "$T/g.png" grey "$IN" "$T/g.png"
run_ok "$T/o.png" threshold "$T/g.png" "$T/o.png" --value 100 --mode inverse
expect_grep '^threshold: T = 100$' "$T/out"
run_ok "$T/o.png" threshold "$T/g.png" "$T/o.png" --triangle
run_ok "$T/o.png" threshold "$T/g.png" "$T/o.png" --percentile 30
run_ok "$T/o.png" threshold "$T/g.png" "$T/o.png" --adaptive mean --block 7 --c 2
run_ok "$T/o.png" threshold "$T/g.png" "$T/o.png" --adaptive gaussian --block 5 --c 0
run_ok "$T/o.png" resize "$IN" "$T/o.png" --scale 0.5 --interp area
run_ok "$T/o.png" rotate "$IN" "$T/o.png" --angle 30 --expand --interp lanczos --border reflect
run_ok "$T/o.png" rotate "$IN" "$T/o.png" --angle -10 --center 5,5
run_ok "$T/o.png" flip "$IN" "$T/o.png" --horizontal
run_ok "$T/o.png" shear "$IN" "$T/o.png" --kx 0.3 --ky 0.1
run_ok "$T/o.png" translate "$IN" "$T/o.png" --dx 3.5 --dy -2
run_ok "$T/o.png" warp "$IN" "$T/o.png" --affine 1,0.2,0,0,1,0
run_ok "$T/o.png" warp "$IN" "$T/o.png" --perspective 1,0,0,0,1,0,0.001,0,1 --size 80x60
seq 255 -1 0 | tr '\n' ' ' > "$T/lut.txt"
run_ok "$T/o.png" lut "$IN" "$T/o.png" --table "$T/lut.txt"
expect_exit 0 negate "$IN" "$T/n.png" --bench 3
expect_grep '^bench: negate median_ms=' "$T/err"

# lut with the inverting table equals negate.
cmp -s "$T/o.png" "$T/n.png" || fail "lut with the table 255..0 differs from negate"

# The pipe chain of the issue; the threshold is printed on stderr when stdout is the image.
"$VISCOMP" grey "$IN" - | "$VISCOMP" threshold - "$T/mask.png" --otsu >"$T/out" 2>"$T/err" ||
  fail "grey | threshold --otsu failed: $(cat "$T/err")"
expect_grep '^threshold: T = [0-9]+$' "$T/out"
[ -s "$T/mask.png" ] || fail "the pipe chain wrote no mask"
"$VISCOMP" grey "$IN" - | "$VISCOMP" threshold - - --otsu 2>"$T/err" | "$VISCOMP" negate - "$T/m2.png" ||
  fail "three-stage pipe failed"
expect_grep '^threshold: T = ' "$T/err"

# Bad input: exit 1, one line, no output written.
bad1() {
  rm -f "$T/bad.png"
  expect_exit 1 "$@"
  expect_one_error_line
  [ -e "$T/bad.png" ] && fail "viscomp $* wrote output on failure"
  return 0
}
bad1 gamma "$IN" "$T/bad.png" --gamma -1
bad1 gamma "$IN" "$T/bad.png" --gamma nan
bad1 contrast "$IN" "$T/bad.png" --gain -2
bad1 threshold "$IN" "$T/bad.png" --otsu                  # three channels
bad1 channel "$IN" "$T/bad.png" --pick a                  # no alpha
bad1 colour "$T/g.png" "$T/bad.png" --to hsv              # grey input
bad1 warp "$IN" "$T/bad.png" --affine 1,2,0,2,4,0         # singular
bad1 warp "$IN" "$T/bad.png" --perspective 0,0,0,0,0,0,0,0,0
bad1 quantise "$IN" "$T/bad.png" --levels 1
bad1 stretch "$IN" "$T/bad.png" --percentile 60
bad1 threshold "$T/g.png" "$T/bad.png" --adaptive mean --block 4
bad1 clahe "$IN" "$T/bad.png" --tiles 0
seq 1 100 > "$T/short.txt"
bad1 lut "$IN" "$T/bad.png" --table "$T/short.txt"         # wrong length
bad1 lut "$IN" "$T/bad.png" --table "$T/missing.txt"
bad1 negate "$T/missing.png" "$T/bad.png"
printf 'not an image' > "$T/junk.png"
bad1 grey "$T/junk.png" "$T/bad.png"

# Bad usage: exit 2.
bad2() {
  rm -f "$T/bad.png"
  expect_exit 2 "$@"
  [ -e "$T/bad.png" ] && fail "viscomp $* wrote output on bad usage"
  return 0
}
bad2 threshold "$T/g.png" "$T/bad.png"                     # no method
bad2 threshold "$T/g.png" "$T/bad.png" --otsu --value 3    # two methods
bad2 threshold "$T/g.png" "$T/bad.png" --value 3 --mode sideways
bad2 resize "$IN" "$T/bad.png"                             # neither --size nor --scale
bad2 resize "$IN" "$T/bad.png" --size 10by10
bad2 resize "$IN" "$T/bad.png" --scale 2 --interp sinc
bad2 flip "$IN" "$T/bad.png"
bad2 flip "$IN" "$T/bad.png" --horizontal --vertical
bad2 warp "$IN" "$T/bad.png" --affine 1,2,3
bad2 rotate "$IN" "$T/bad.png" --angle 10 --border sideways
bad2 colour "$IN" "$T/bad.png" --to cmyk
bad2 channel "$IN" "$T/bad.png" --pick q
bad2 brightness "$IN" "$T/bad.png"                         # --add missing
bad2 histogram "$IN"                                       # neither OUT nor --csv

finish
