#!/usr/bin/env bash
# `viscomp compress`: sizes and ratios of the study codecs on an image's pixels and on a file's
# bytes, streams written with -o and decoded back exactly with --decode; bad usage exits 2, bad
# streams exit 1 with one line on stderr and nothing written.
#   bash compress.sh /path/to/viscomp /path/to/tests/data
source "$(dirname "$0")/testlib.bash"

# 64 × 32 grey: flat bands, where run-length coding does well.
{ printf 'P2\n64 32\n255\n'; for y in $(seq 0 31); do for x in $(seq 0 63); do printf '%d ' $(( (x / 16) * 60 )); done; echo; done; } > "$T/bands.pgm"
expect_exit 0 compress "$T/bands.pgm"
expect_grep '^input: 64x32x1 image, 2048 bytes of pixels$' "$T/out"
for m in rle huffman lzw; do expect_grep "^$m: [0-9]+ bytes, ratio [0-9.]+, [0-9.]+ bits per byte$" "$T/out"; done
# RLE: 4 runs of 16 per row, each a pair (256 bytes), the mode byte and the 16-byte image header.
expect_grep '^rle: 273 bytes, ratio 7\.502' "$T/out"

for m in rle huffman lzw; do
  expect_exit 0 compress "$T/bands.pgm" --method "$m" -o "$T/bands.$m"
  expect_exit 0 compress "$T/bands.$m" --decode -o "$T/back_$m.pgm"
  expect_grep "^$m: 2048 bytes decoded$" "$T/out"
  expect_exit 0 compare "$T/bands.pgm" "$T/back_$m.pgm"
  expect_grep '^mse: 0\.000000$' "$T/out"
done

# A file's bytes, exactly back.
printf 'TOBEORNOTTOBEORTOBEORNOT#%.0s' $(seq 40) > "$T/text.txt"
expect_exit 0 compress "$T/text.txt" --bytes --method lzw -o "$T/text.lzw"
expect_grep '^input: 1000 bytes$' "$T/out"
expect_exit 0 compress "$T/text.lzw" --decode -o "$T/text.back"
cmp -s "$T/text.txt" "$T/text.back" || fail "lzw did not give the bytes back"

# Bad usage: exit 2.
expect_exit 2 compress "$T/bands.pgm" -o "$T/x.bin"
expect_one_error_line
expect_exit 2 compress "$T/bands.pgm" --method zip
expect_one_error_line
expect_exit 2 compress "$T/bands.rle" --decode
expect_one_error_line
# Bad streams: exit 1, nothing written.
printf 'not a stream' > "$T/junk.bin"
expect_exit 1 compress "$T/junk.bin" --decode -o "$T/x.pgm"
expect_one_error_line
expect_grep 'read_study_stream' "$T/err"
head -c 40 "$T/bands.huffman" > "$T/cut.huffman"
expect_exit 1 compress "$T/cut.huffman" --decode -o "$T/x.pgm"
expect_one_error_line
expect_grep 'huffman_decode' "$T/err"
[ -e "$T/x.pgm" ] && fail "a failing decode wrote its output"
finish
