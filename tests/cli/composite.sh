#!/usr/bin/env bash
# `viscomp composite`: A OP B with A placed at --at, on tiny images whose results are known; the
# output's layout (alpha only when the result can be transparent); bad usage exits 2, bad input 1,
# with one line on stderr and nothing written.
#   bash composite.sh /path/to/viscomp /path/to/tests/data
source "$(dirname "$0")/testlib.bash"

printf 'P3\n2 1\n255\n255 0 0  0 255 0\n' > "$T/a.ppm"
printf 'P2\n3 2\n255\n10 20 30\n40 50 60\n' > "$T/b.pgm"
printf 'P2\n3 2\n255\n255 255 255\n255 255 255\n' > "$T/white.pgm"

# Opaque over opaque: RGB, A's two pixels at (1, 0) and (2, 0), B's grey elsewhere.
expect_exit 0 composite "$T/a.ppm" "$T/b.pgm" "$T/over.png" --op over --at 1,0
expect_exit 0 convert "$T/over.png" "$T/over.ppm" --ascii
[ "$(tr -s ' \n' ' ' < "$T/over.ppm")" = "P3 3 2 255 10 10 10 255 0 0 0 255 0 40 40 40 50 50 50 60 60 60 " ] \
  || fail "over: $(cat "$T/over.ppm")"

# src clears where A is absent: an alpha channel, 255 under A only (A hangs off the right edge).
expect_exit 0 composite "$T/a.ppm" "$T/b.pgm" "$T/src.png" --op src --at 2,1
expect_exit 0 channel "$T/src.png" "$T/alpha.pgm" --pick a
expect_exit 0 convert "$T/alpha.pgm" "$T/alpha_ascii.pgm" --ascii
[ "$(tr -s ' \n' ' ' < "$T/alpha_ascii.pgm")" = "P2 3 2 255 0 0 0 0 0 255 " ] \
  || fail "src alpha: $(cat "$T/alpha_ascii.pgm")"
# That result over white: white where it is transparent, red where A was.
expect_exit 0 composite "$T/src.png" "$T/white.pgm" "$T/flat.png"
expect_exit 0 convert "$T/flat.png" "$T/flat.ppm" --ascii
[ "$(tr -s ' \n' ' ' < "$T/flat.ppm")" = "P3 3 2 255 255 255 255 255 255 255 255 255 255 255 255 255 255 255 255 255 0 0 " ] \
  || fail "over white: $(cat "$T/flat.ppm")"

# Bad usage: exit 2.
expect_exit 2 composite "$T/a.ppm" "$T/b.pgm" "$T/x.png" --op multiply
expect_one_error_line
expect_exit 2 composite "$T/a.ppm" "$T/b.pgm" "$T/x.png" --at 1.5,0
expect_one_error_line
# Bad input: exit 1, nothing written.
printf 'P2\n1 1\n65535\n7\n' > "$T/deep.pgm"
expect_exit 1 composite "$T/a.ppm" "$T/deep.pgm" "$T/x.png"
expect_one_error_line
expect_grep 'composite.*bit depth' "$T/err"
expect_exit 1 composite "$T/missing.png" "$T/b.pgm" "$T/x.png"
expect_one_error_line
[ -e "$T/x.png" ] && fail "a failing composite wrote its output"
finish
