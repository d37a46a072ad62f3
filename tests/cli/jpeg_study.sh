#!/usr/bin/env bash
# `viscomp jpeg-study`: the table of sizes, PSNR and SSIM per quality for the study encoder and
# libjpeg-turbo; -o writes a baseline JPEG that viscomp (libjpeg-turbo) reads back; bad usage
# exits 2 and a missing input 1, one line on stderr.
#   bash jpeg_study.sh /path/to/viscomp /path/to/tests/data
source "$(dirname "$0")/testlib.bash"

{ printf 'P3\n48 40\n255\n'; for y in $(seq 0 39); do for x in $(seq 0 47); do printf '%d %d %d ' $(( x * 5 )) $(( y * 6 )) $(( (x / 8 + y / 8) % 2 * 200 )); done; echo; done; } > "$T/in.ppm"
expect_exit 0 jpeg-study "$T/in.ppm" --qualities 20,90
expect_grep '^48x40x3; study 4:2:0, libjpeg-turbo 4:2:0' "$T/out"
expect_grep '^ +20 +[0-9]+ +[0-9.]+ +0\.[0-9]+ +[0-9]+ +[0-9.]+ +0\.[0-9]+$' "$T/out"
expect_grep '^ +90 ' "$T/out"
expect_exit 0 jpeg-study "$T/in.ppm" --quality 50 -o "$T/study.jpg" --qualities 50
expect_exit 0 info "$T/study.jpg"
expect_grep '^width: 48$' "$T/out"
expect_grep '^height: 40$' "$T/out"
expect_exit 2 jpeg-study "$T/in.ppm" --qualities 0,50
expect_one_error_line
expect_exit 1 jpeg-study "$T/missing.png"
expect_one_error_line
finish
