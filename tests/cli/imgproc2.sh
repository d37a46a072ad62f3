# viscomp convolve / blur / sharpen / noise / compare / edges / canny / match: results, exit
# codes (1 runtime failure, 2 bad usage), nothing written on failure, and a pipe chain.
source "$(dirname "$0")/testlib.bash"

expect_exit 0 demo --only Core --out "$T/demo"
card="$T/demo/core_test_card.png"
[ -f "$card" ] || { fail "no test card"; finish; }
expect_exit 0 convert "$card" "$T/g.png" --grey

# Convolution with the normalised 1-2-1 kernel is the 3×3 Gaussian blur up to rounding: the
# Gaussian's u8 path (OpenCV's fixed point) rounds S/16 half up, convolve rounds half to even,
# so only pixels with S/16 exactly k + 1/2 differ, by 1 (tiny MSE, PSNR far above 50 dB).
expect_exit 0 convolve "$T/g.png" "$T/k.png" --kernel "1,2,1;2,4,2;1,2,1" --normalise
expect_exit 0 blur "$T/g.png" "$T/gb.png" --gaussian 0 --ksize 3
expect_exit 0 compare "$T/k.png" "$T/gb.png"
expect_grep '^mse: 0\.0[0-4]' "$T/out"
expect_grep '^psnr: [6-9][0-9]\.' "$T/out"
# Correlation and convolution differ for an asymmetric kernel, agree for a symmetric one.
expect_exit 0 convolve "$T/g.png" "$T/c1.png" --kernel "0,0,1" --correlate
expect_exit 0 convolve "$T/g.png" "$T/c2.png" --kernel "1,0,0"
expect_exit 0 compare "$T/c1.png" "$T/c2.png"
expect_grep '^mse: 0\.000000$' "$T/out"

for b in "--box 5" "--median 3" "--median 9" "--bilateral 5,30,3" "--gaussian 1.5"; do
  expect_exit 0 blur "$T/g.png" "$T/x.png" $b
done
expect_exit 0 sharpen "$card" "$T/s.png" --amount 1.5 --sigma 2
expect_exit 0 noise "$T/g.png" "$T/n1.png" --gaussian 10 --seed 7
expect_exit 0 noise "$T/g.png" "$T/n2.png" --gaussian 10 --seed 7 --threads 1
cmp -s "$T/n1.png" "$T/n2.png" || fail "noise with the same seed differs between thread counts"
expect_exit 0 compare "$T/g.png" "$T/n1.png"
expect_grep '^psnr: 2[0-9]\.' "$T/out"
expect_grep '^ssim: 0\.' "$T/out"
for op in roberts prewitt sobel scharr laplacian log dog; do
  expect_exit 0 edges "$T/g.png" "$T/e.png" --op "$op"
done
expect_exit 0 edges "$T/g.png" "$T/e.png" --op sobel --magnitude --threshold 100
expect_exit 0 edges "$T/g.png" "$T/e.png" --op prewitt --threshold 50
expect_exit 0 canny "$T/g.png" "$T/c.png" --low 50 --high 150 --ksize 5 --l2

# Matching finds a template cut from the image where it was cut (the card itself: 0 0).
expect_exit 0 match "$T/g.png" "$T/g.png" --method sqdiff --top 1 --out "$T/scores.png" --draw "$T/boxes.png"
expect_grep '^0 0 0$' "$T/out"
[ -f "$T/scores.png" ] && [ -f "$T/boxes.png" ] || fail "match did not write --out/--draw"

# A pipe chain: noise | blur | canny, through stdin/stdout.
"$VISCOMP" noise "$T/g.png" - --salt-pepper 0.02 --seed 1 | "$VISCOMP" blur - - --median 3 |
  "$VISCOMP" canny - "$T/pipe.png" --low 40 --high 120 || fail "pipe chain failed"
[ -s "$T/pipe.png" ] || fail "pipe chain wrote nothing"

# Bad usage: exit 2.
expect_exit 2 blur "$T/g.png" "$T/bad.png"
expect_exit 2 blur "$T/g.png" "$T/bad.png" --box 3 --median 3
expect_exit 2 blur "$T/g.png" "$T/bad.png" --bilateral 5,10
expect_exit 2 convolve "$T/g.png" "$T/bad.png"
expect_exit 2 noise "$T/g.png" "$T/bad.png" --seed 1
expect_exit 2 edges "$T/g.png" "$T/bad.png" --op nope
expect_exit 2 match "$T/g.png" "$T/g.png" --method nope
expect_exit 2 canny "$T/g.png" "$T/bad.png" --low 1
# Runtime failures: exit 1, one line, no output file.
expect_exit 1 convolve "$T/g.png" "$T/bad.png" --kernel "1,2;3"
expect_one_error_line
expect_grep 'parse_kernel' "$T/err"
expect_exit 1 convolve "$T/g.png" "$T/bad.png" --kernel "1,-1" --normalise
expect_exit 1 blur "$T/g.png" "$T/bad.png" --median 4
expect_grep 'median_blur.*ksize' "$T/err"
expect_exit 1 blur "$T/g.png" "$T/bad.png" --gaussian -1
expect_grep 'sigma' "$T/err"
expect_exit 1 blur "$T/g.png" "$T/bad.png" --gaussian 1 --ksize 4
expect_exit 1 canny "$T/g.png" "$T/bad.png" --low 1 --high 2 --ksize 4
expect_grep 'aperture' "$T/err"
expect_exit 1 match "$T/c.png" "$card"
expect_grep 'match' "$T/err"
expect_exit 1 compare "$T/g.png" "$card"
expect_one_error_line
expect_exit 1 sharpen "$T/g.png" "$T/bad.png" --sigma 0
expect_exit 1 noise "$T/g.png" "$T/bad.png" --salt-pepper 2 --seed 1
[ -e "$T/bad.png" ] && fail "a failing command wrote its output"
finish
