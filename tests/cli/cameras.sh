# viscomp undistort and distort: a camera file's lens removed and applied, --alpha's output camera, and bad cameras,
# sizes and options (exit 1 or 2, one line, nothing written).
source "$(dirname "$0")/testlib.bash"

expect_exit 0 demo --only Core --out "$T/demo"
card="$T/demo/core_test_card.png"
[ -f "$card" ] || { fail "no test card"; finish; }

camera() {  # camera DISTORTION [SIZE]: a camera file for the 512x384 card
  cat >"$T/cam.json" <<JSON
{"camera_matrix": [400, 0, 255.5, 0, 400, 191.5, 0, 0, 1],
 "distortion": [$1], "image_size": [${2:-512, 384}]}
JSON
}

# No distortion: the map is the identity, every pixel comes back.
camera "0, 0, 0, 0, 0"
expect_exit 0 undistort "$card" "$T/same.png" --camera "$T/cam.json"
expect_exit 0 compare "$card" "$T/same.png"
expect_grep '^mse: 0\.000000$' "$T/out"

# Barrel distortion: the centre stays, the image changes; --alpha 1 keeps every source pixel
# (a smaller focal length than alpha 0, which keeps only valid ones and fills the frame).
camera "-0.3, 0.1, 0, 0, 0"
expect_exit 0 undistort "$card" "$T/u.png" --camera "$T/cam.json"
expect_exit 0 info "$T/u.png"
expect_grep '^width: 512$' "$T/out"
expect_exit 0 compare "$card" "$T/u.png"
expect_grep '^mse: [1-9][0-9]*\.' "$T/out"
expect_exit 0 undistort "$card" "$T/a0.png" --camera "$T/cam.json" --alpha 0
expect_grep '^camera_matrix: ' "$T/out"
expect_grep '^valid: 0,0,51[12],38[34]$' "$T/out"
f0=$(sed -n 's/^camera_matrix: \([0-9.]*\),.*/\1/p' "$T/out")
expect_exit 0 undistort "$card" "$T/a1.png" --camera "$T/cam.json" --alpha 1 --interp cubic
f1=$(sed -n 's/^camera_matrix: \([0-9.]*\),.*/\1/p' "$T/out")
awk -v a="$f0" -v b="$f1" 'BEGIN { exit !(b < a && b > 0) }' || fail "alpha 1 focal $f1 not below alpha 0's $f0"
# To stdout: the report goes to stderr, the image to stdout.
"$VISCOMP" undistort "$card" - --camera "$T/cam.json" --alpha 0.5 >"$T/pipe.png" 2>"$T/err" ||
  fail "undistort to stdout failed"
expect_grep '^camera_matrix: ' "$T/err"
expect_exit 0 info "$T/pipe.png"

# distort is undistort's inverse: the card through the lens and back is the card again, up
# to what the lens loses — it shrinks the corners by 19 % (1 - 0.3 r²), and the card's sharp
# edges do not survive that and two bilinear resamplings. Compared at a quarter of the size:
# PSNR 27 dB (the lens applied twice instead gives 8).
expect_exit 0 distort "$card" "$T/d.png" --camera "$T/cam.json"
expect_exit 0 undistort "$T/d.png" "$T/du.png" --camera "$T/cam.json"
expect_exit 0 convert "$card" "$T/card_grey.png" --grey
expect_exit 0 convert "$T/du.png" "$T/du_grey.png" --grey
expect_exit 0 resize "$T/card_grey.png" "$T/c_small.png" --size 128x96 --interp area
expect_exit 0 resize "$T/du_grey.png" "$T/du_small.png" --size 128x96 --interp area
expect_exit 0 compare "$T/c_small.png" "$T/du_small.png"
expect_grep '^psnr: (2[5-9]|[3-9][0-9])\.' "$T/out"
expect_exit 0 compare "$card" "$T/d.png"
expect_grep '^mse: [1-9][0-9]*\.' "$T/out"

# Bad input: exit 1 (runtime) or 2 (usage), one line, no output file.
check_fails() {  # check_fails CODE ARGS...
  rm -f "$T/bad.png"
  expect_exit "$@"
  expect_one_error_line
  [ -e "$T/bad.png" ] && fail "viscomp ${*:2} wrote its output"
  return 0
}
check_fails 1 undistort "$card" "$T/bad.png" --camera "$T/missing.json"
camera "-0.3, 0.1, 0, 0, 0" "640, 480"
check_fails 1 undistort "$card" "$T/bad.png" --camera "$T/cam.json"
expect_grep 'the camera is for 640x480' "$T/err"
camera "-0.3, 0.1, 0"
check_fails 1 undistort "$card" "$T/bad.png" --camera "$T/cam.json"
expect_grep 'distortion' "$T/err"
printf '{"camera_matrix": [0,0,0,0,0,0,0,0,0], "distortion": [], "image_size": [512,384]}' >"$T/cam.json"
check_fails 1 undistort "$card" "$T/bad.png" --camera "$T/cam.json"
printf '{"camera_matrix": [400,0,255.5,0,400,191.5,0,0,1], "distortion": [NaN,0,0,0], "image_size": [512,384]}' >"$T/cam.json"
check_fails 1 undistort "$card" "$T/bad.png" --camera "$T/cam.json"
camera "-0.3, 0.1, 0, 0, 0"
check_fails 2 undistort "$card" "$T/bad.png" --camera "$T/cam.json" --alpha 2
check_fails 2 undistort "$card" "$T/bad.png" --camera "$T/cam.json" --interp area
check_fails 2 undistort "$card" "$T/bad.png"
check_fails 2 distort "$card" "$T/bad.png"
camera "-0.3, 0.1, 0, 0, 0" "640, 480"
check_fails 1 distort "$card" "$T/bad.png" --camera "$T/cam.json"
expect_exit 0 distort --help
expect_grep 'viscomp distort render.png' "$T/out"
expect_exit 0 undistort --help
expect_grep 'viscomp undistort photo.png' "$T/out"

finish
