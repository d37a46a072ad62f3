#!/usr/bin/env bash
# Builds the libFuzzer targets (preset `fuzz`, clang) and runs each parser's fuzzer for
# SECONDS (default 60), as many at once as there are cores: the image decoders (PNG, JPEG,
# PNM, BMP), the mesh readers (OBJ, PLY, STL), the scene-file reader (JSON), put_text and
# GLUT events files. Seeds: the
# valid files of scripts/make-bad-corpus.sh and small mesh and scene files written below.
# The corpus grows in build/fuzz/corpus/<format>; crashes land in build/fuzz/artifacts/.
# Fails (exit 1) when any fuzzer finds a crash, leak, timeout or out-of-memory.
#   scripts/run-fuzzers.sh [SECONDS]
set -euo pipefail
seconds="${1:-60}"
cd "$(dirname "$0")/.."
build=build/fuzz
formats="png jpeg pnm bmp obj ply stl scene text events"
cmake --preset fuzz > /dev/null
cmake --build "$build" -j "$(nproc)" --target $(for f in $formats; do printf 'fuzz_%s ' "$f"; done)
bash scripts/make-bad-corpus.sh "$build/seeds" 2> /dev/null
mkdir -p "$build/artifacts"

seed() {  # seed FORMAT NAME TEXT
  mkdir -p "$build/seeds/$1"
  printf '%b' "$3" > "$build/seeds/$1/$2"
}
for format in $formats; do
  mkdir -p "$build/seeds/$format" "$build/corpus/$format"
  case "$format" in
    png) exts="png" ;;
    jpeg) exts="jpg" ;;
    pnm) exts="pbm pgm ppm" ;;
    bmp) exts="bmp" ;;
    *) exts="" ;;
  esac
  for e in $exts; do cp "$build"/seeds/valid/*."$e" "$build/seeds/$format"/ 2> /dev/null || true; done
done
seed obj quad.obj 'o q\nv 0 0 0\nv 1 0 0\nv 1 1 0 0.5 0.5 0.5\nv 0 1 0\nvt 0 0\nvn 0 0 1\ng side\nusemtl m\nf 1/1/1 2/1/1 3/1/1 4/1/1\nf -1//1 -2//1 -3//1\n'
seed ply ascii.ply 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n'
seed stl ascii.stl 'solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n'
seed events teapot.events "$(cat tests/glut/teapot.events)\nmouse left down 3 4\nmotion 5 6\npassive 7 8\nwheel UP 1 2\nreshape 64 48\nwindow 1\nspecial F12\nkey ESC\n"
seed text ascii.txt '\x03\x40\x01\x02\x04\x10Hello, world! 0123 \xc3\xa9\xe2\x82\xac'
seed scene scene.json '{"camera": {"eye": [1, 2, 3], "fov": 40}, "render": {"size": [8, 8], "shading": "phong"},\n "lights": [{"position": [1, 1, 1, 0], "colour": [1, 0.5, 0.5], "spot_cutoff": 30}],\n "objects": [{"shape": "cube", "material": {"diffuse": [1, 0, 0], "shininess": 20},\n   "transform": [{"translate": [1, 0, 0]}, {"rotate": [30, 0, 1, 0]}, {"scale": 2}]}]}\n'

run_one() {
  local format="$1"
  if "$build/tests/fuzz/fuzz_$format" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -print_final_stats=1 -artifact_prefix="$build/artifacts/${format}-" \
      "$build/corpus/$format" "$build/seeds/$format" > "$build/fuzz_$format.log" 2>&1; then
    echo "fuzz_$format: ${seconds} s, $(grep -E 'stat::number_of_executed_units' "$build/fuzz_$format.log" | awk '{print $2}') runs, no problem"
  else
    echo "fuzz_$format: FOUND A PROBLEM (see $build/fuzz_$format.log and $build/artifacts/)"
    tail -40 "$build/fuzz_$format.log"
    return 1
  fi
}
export -f run_one
export build seconds
status=0
printf '%s\n' $formats | xargs -P "$(nproc)" -I{} bash -c 'run_one {}' || status=1
exit "$status"
