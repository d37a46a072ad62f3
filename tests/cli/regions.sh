#!/usr/bin/env bash
# The blob and morphology subcommands (label, blobs, floodfill, morph): results on small images whose answers are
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

# morph: a 3 × 3 square eroded by a 3 × 3 rectangle leaves its centre (mean 255/25 = 10.2);
# opened it is whole again; dilated by a cross from a text file, it loses only the corners of
# the 5 × 5 (21 pixels: mean 214.2); hit-or-miss, iterations.
cat > "$T/sq.pgm" <<'PGM'
P2
5 5
255
0 0 0 0 0
0 255 255 255 0
0 255 255 255 0
0 255 255 255 0
0 0 0 0 0
PGM
expect_exit 0 morph "$T/sq.pgm" "$T/e.png" --op erode
expect_exit 0 info "$T/e.png"
expect_grep 'max=255 mean=10\.2' "$T/out"
expect_exit 0 morph "$T/sq.pgm" "$T/o.png" --op open --shape rect --size 3x3
expect_exit 0 info "$T/o.png"
expect_grep 'mean=91\.8' "$T/out"
expect_exit 0 morph "$T/sq.pgm" "$T/d.png" --op dilate --border replicate --iterations 2
expect_exit 0 info "$T/d.png"
expect_grep 'min=255' "$T/out"
printf '.#.\n###\n.#.\n' > "$T/cross.txt"
expect_exit 0 morph "$T/sq.pgm" "$T/c.png" --op dilate --shape "$T/cross.txt"
expect_exit 0 info "$T/c.png"
expect_grep 'mean=214\.2' "$T/out"
printf 'ooo\no1o\nooo\n' > "$T/lone.txt"
expect_exit 0 morph "$T/blobs.pgm" "$T/h.png" --op hitmiss --shape "$T/lone.txt"
for op in close gradient tophat blackhat boundary; do
  expect_exit 0 morph "$T/sq.pgm" "$T/x.png" --op "$op" --shape ellipse --size 5x3 --anchor 1,1
done
expect_exit 0 morph "$T/sq.pgm" "$T/x.png" --op erode --shape disk --size 5x5 --border-value 0

# blobs: a ring of 8 pixels around a one-pixel hole and a lone pixel (7 × 5 = 35 pixels).
cat > "$T/ring.pgm" <<'PGM'
P2
7 5
255
0 0 0 0 0 0 0
0 255 255 255 0 0 0
0 255 0 255 0 255 0
0 255 255 255 0 0 0
0 0 0 0 0 0 0
PGM
expect_exit 0 blobs "$T/ring.pgm" -o "$T/b.png" --min-area 2
expect_exit 0 info "$T/b.png"
expect_grep 'mean=58\.286' "$T/out"
expect_exit 0 blobs "$T/ring.pgm" -o "$T/b.png" --min-area 2 --fill-holes
expect_exit 0 info "$T/b.png"
expect_grep 'mean=65\.571' "$T/out"
expect_exit 0 blobs "$T/ring.pgm" -o "$T/b.png" --max-area 1
expect_exit 0 info "$T/b.png"
expect_grep 'mean=7\.286' "$T/out"

# floodfill: from the ring's hole, only the hole (4-connected, range 0); from the outside with
# 8-connectivity the background around the ring (25 pixels); fixed range 255 takes everything.
expect_exit 0 floodfill "$T/ring.pgm" "$T/f.png" --seed 2,2 --value 100
expect_grep '^area: 1 rect: 2,2,1,1$' "$T/out"
expect_exit 0 floodfill "$T/ring.pgm" "$T/f.png" --seed 0,0 --connectivity 8
expect_grep '^area: 25 rect: 0,0,7,5$' "$T/out"
expect_exit 0 floodfill "$T/ring.pgm" "$T/f.png" --seed 0,0 --high 255 --fixed
expect_grep '^area: 35 rect: 0,0,7,5$' "$T/out"

# Bad usage (exit 2) and bad input (exit 1), nothing written.
expect_exit 1 floodfill "$T/ring.pgm" "$T/bad.png" --seed 7,0
expect_one_error_line
expect_exit 2 floodfill "$T/ring.pgm" "$T/bad.png" --seed 1.5,0
expect_exit 2 floodfill "$T/ring.pgm" "$T/bad.png" --seed 1,1 --value 1,2,3,4,5
expect_exit 2 floodfill "$T/ring.pgm" "$T/bad.png" --seed 1,1 --low -1
expect_exit 1 floodfill "$T/ring.pgm" "$T/bad.png" --seed 1,1 --value 1,2
expect_exit 2 blobs "$T/ring.pgm" -o "$T/bad.png" --min-area 2 --max-area 1
expect_exit 2 blobs "$T/ring.pgm"
expect_exit 1 blobs "$T/missing.pgm" -o "$T/bad.png"
expect_one_error_line
expect_exit 2 morph "$T/sq.pgm" "$T/bad.png"
expect_exit 2 morph "$T/sq.pgm" "$T/bad.png" --op melt
expect_exit 2 morph "$T/sq.pgm" "$T/bad.png" --op erode --border sideways
expect_exit 2 morph "$T/sq.pgm" "$T/bad.png" --op erode --border wrap --border-value 3
expect_exit 2 morph "$T/sq.pgm" "$T/bad.png" --op erode --shape disk --size 4x4
expect_exit 2 morph "$T/sq.pgm" "$T/bad.png" --op erode --size 0x3
expect_one_error_line
expect_exit 1 morph "$T/sq.pgm" "$T/bad.png" --op erode --size 5000x3
expect_one_error_line
expect_exit 1 morph "$T/sq.pgm" "$T/bad.png" --op erode --anchor 5,0
expect_exit 1 morph "$T/sq.pgm" "$T/bad.png" --op erode --shape "$T/missing.txt"
printf '1 2\n' > "$T/bad.txt"
expect_exit 1 morph "$T/sq.pgm" "$T/bad.png" --op erode --shape "$T/bad.txt"
expect_grep 'bad.txt' "$T/err"
expect_exit 1 morph "$T/sq.pgm" "$T/bad.png" --op erode --iterations 1000000
expect_exit 2 label "$T/blobs.pgm" "$T/bad.png" --connectivity 6
expect_exit 2 label "$T/blobs.pgm" - --csv
expect_exit 2 label "$T/blobs.pgm"
expect_exit 1 label "$T/missing.png" "$T/bad.png"
expect_one_error_line
[ -e "$T/bad.png" ] && fail "a failing command wrote its output"
finish
