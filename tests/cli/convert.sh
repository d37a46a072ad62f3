# viscomp convert: formats, depth, grey (OpenCV's fixed-point BT.601), atomic failure,
# stdout, threads and --bench.
source "$(dirname "$0")/testlib.bash"

# Grey: Y = 0.299 R + 0.587 G + 0.114 B as cv::cvtColor(RGB2GRAY) computes it for u8, in
# 15-bit fixed point: (9798 R + 19235 G + 3735 B + 16384) >> 15. The last four colours are
# where the 14-bit weights (4899, 9617, 1868) would give a different value; the expected
# numbers were checked against OpenCV 4.6.
#   (255,0,0) -> 76, (0,255,0) -> 150, (0,0,255) -> 29, (255,255,255) -> 255,
#   (0,77,143) -> 61, (3,203,39) -> 125, (4,0,143) -> 17, (0,84,221) -> 74
printf 'P3\n8 1\n255\n255 0 0  0 255 0  0 0 255  255 255 255  0 77 143  3 203 39  4 0 143  0 84 221\n' >"$T/c.ppm"
expect_exit 0 convert "$T/c.ppm" "$T/g.pgm" --grey
tail -c 8 "$T/g.pgm" | od -An -tu1 | tr -s ' ' >"$T/got"
echo " 76 150 29 255 61 125 17 74" >"$T/want"
diff "$T/want" "$T/got" >&2 || fail "grey values differ from OpenCV's cvtColor"

# A real picture: the demo's test card.
expect_exit 0 demo --only Core --out "$T/demo"
card="$T/demo/core_test_card.png"
[ -f "$card" ] || { fail "no test card"; finish; }

# PNG -> PPM -> PNG is lossless; 8 -> 16 -> 8 bits is lossless.
expect_exit 0 convert "$card" "$T/a.ppm"
expect_exit 0 convert "$T/a.ppm" "$T/b.png"
expect_exit 0 convert "$T/b.png" "$T/b.ppm"
cmp -s "$T/a.ppm" "$T/b.ppm" || fail "PNG/PPM round trip changed pixels"
expect_exit 0 convert "$card" "$T/d16.png" --depth 16
expect_exit 0 info "$T/d16.png"
expect_grep '^bit_depth: 16$' "$T/out"
expect_grep '^channel 0 \(R\): min=0 max=65535 ' "$T/out"
expect_exit 0 convert "$T/d16.png" "$T/d8.ppm" --depth 8
cmp -s "$T/a.ppm" "$T/d8.ppm" || fail "8 -> 16 -> 8 bits changed pixels"

# JPEG quality changes the size; BMP and forced formats work.
expect_exit 0 convert "$card" "$T/q10.jpg" --quality 10
expect_exit 0 convert "$card" "$T/q95.jpg" --quality 95
[ "$(stat -c %s "$T/q10.jpg")" -lt "$(stat -c %s "$T/q95.jpg")" ] || fail "quality 10 not smaller than 95"
expect_exit 0 convert "$card" "$T/x.bmp"
expect_exit 0 info "$T/x.bmp"
expect_grep '^format: bmp$' "$T/out"
expect_exit 0 convert "$card" "$T/noext" --format jpg
expect_exit 0 info "$T/noext"
expect_grep '^format: jpeg$' "$T/out"

# stdout: PNG unless --format says otherwise.
"$VISCOMP" convert "$card" - >"$T/stdout.bin" 2>"$T/err" || fail "convert to stdout failed"
[ "$(head -c 4 "$T/stdout.bin" | od -An -tx1 | tr -d ' ')" = "89504e47" ] || fail "stdout is not PNG"

# Thread count does not change the result.
expect_exit 0 convert "$card" "$T/t1.ppm" --grey --threads 1
expect_exit 0 convert "$card" "$T/t2.ppm" --grey --threads 2
cmp -s "$T/t1.ppm" "$T/t2.ppm" || fail "--threads 1 and 2 differ"

# --bench: one line on stderr, output still written.
expect_exit 0 convert "$card" "$T/bench.png" --grey --bench 3
expect_grep '^bench: convert median_ms=[0-9.]+ min_ms=[0-9.]+ max_ms=[0-9.]+ first_ms=[0-9.]+ runs=3$' "$T/err"
[ -f "$T/bench.png" ] || fail "--bench did not write the output"

# Failures write nothing and leave an existing output alone.
echo old >"$T/keep.jpg"
expect_exit 1 convert "$T/d16.png" "$T/keep.jpg"   # JPEG holds 8 bits only
expect_one_error_line
[ "$(cat "$T/keep.jpg")" = old ] || fail "failed convert touched the existing output"
expect_exit 1 convert "$T/missing.png" "$T/new.png"
expect_one_error_line
[ -e "$T/new.png" ] && fail "failed convert created its output"
expect_exit 2 convert "$card" "$T/new.xyz"
[ -e "$T/new.xyz" ] && fail "bad usage created the output"
expect_exit 2 convert "$card" "$T/new.png" --format jp2
[ -e "$T/new.png" ] && fail "bad --format created the output"
ls "$T" | grep -q '\.tmp' && fail "a temporary file was left behind"

finish
