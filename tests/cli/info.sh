# viscomp info: the block per file, exact statistics on small images, and failures.
source "$(dirname "$0")/testlib.bash"

printf 'P3\n2 1\n255\n255 0 0  0 255 0\n' >"$T/rg.ppm"
printf 'P2\n3 1\n65535\n0 1000 65535\n' >"$T/deep.pgm"

expect_exit 0 info "$T/rg.ppm"
cat >"$T/want" <<EOT
file: $T/rg.ppm
format: pnm
width: 2
height: 1
channels: 3
bit_depth: 8
file_bytes: 28
bits_per_pixel: 112.000
channel 0 (R): min=0 max=255 mean=127.500
channel 1 (G): min=0 max=255 mean=127.500
channel 2 (B): min=0 max=0 mean=0.000
EOT
diff "$T/want" "$T/out" >&2 || fail "info block of rg.ppm"

# Two files: two blocks separated by one blank line; 16-bit data keeps its depth.
expect_exit 0 info "$T/rg.ppm" "$T/deep.pgm"
[ "$(grep -c '^file: ' "$T/out")" -eq 2 ] || fail "expected two blocks"
[ "$(grep -c '^$' "$T/out")" -eq 1 ] || fail "expected one blank line between blocks"
expect_grep '^bit_depth: 16$' "$T/out"
expect_grep '^channel 0 \(grey\): min=0 max=65535 mean=22178\.333$' "$T/out"

# Standard input.
"$VISCOMP" info - <"$T/rg.ppm" >"$T/out" 2>"$T/err" || fail "info - failed"
expect_grep '^file: <stdin>$' "$T/out"

# Failures: exit 1, one line naming the file, nothing on stdout (not even the good file's block).
expect_exit 1 info "$T/rg.ppm" "$T/missing.png"
expect_one_error_line
expect_grep 'missing\.png' "$T/err"
head -c 100 /dev/urandom >"$T/noise.png"
expect_exit 1 info "$T/noise.png"
expect_one_error_line
printf 'P6\n100000 100000\n255\n' >"$T/huge.ppm"   # claims 30 GB, holds nothing
expect_exit 1 info "$T/huge.ppm"
expect_one_error_line

finish
