#!/usr/bin/env bash
# Builds the libFuzzer targets (preset `fuzz`, clang) and runs each parser's fuzzer for
# SECONDS (default 60), as many at once as there are cores: the image decoders (PNG, JPEG,
# PNM, BMP, TIFF, GIF, WebP, EXR, ICO), EXIF blocks, the mesh readers (OBJ, PLY, STL, OFF,
# MTL), the scene-file and camera-file readers (JSON), put_text, the structuring-element
# text of viscomp morph, GLUT events files and the study codecs' streams (viscomp compress). Seeds: the valid files of
# scripts/make-bad-corpus.sh and small mesh, scene, camera and events files written below.
# The corpus grows in build/fuzz/corpus/<format>; crashes land in build/fuzz/artifacts/.
# Fails (exit 1) when any fuzzer finds a crash, leak, timeout or out-of-memory.
#   scripts/run-fuzzers.sh [SECONDS]
set -euo pipefail
seconds="${1:-60}"
cd "$(dirname "$0")/.."
build=build/fuzz
formats="png jpeg pnm bmp tiff gif webp exr ico exif obj ply stl off mtl scene camera text element events study"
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
    tiff) exts="tif" ;;
    gif) exts="gif" ;;
    webp) exts="webp" ;;
    exr) exts="exr" ;;
    ico) exts="ico" ;;
    *) exts="" ;;
  esac
  for e in $exts; do cp "$build"/seeds/valid/*."$e" "$build/seeds/$format"/ 2> /dev/null || true; done
done
# EXIF blocks: an orientation, and camera, exposure and GPS tags in EXIF and GPS sub-IFDs.
seed exif orientation.bin 'Exif\x00\x00II*\x00\x08\x00\x00\x00\x01\x00\x12\x01\x03\x00\x01\x00\x00\x00\x06\x00\x00\x00\x00\x00\x00\x00'
seed exif camera.bin 'MM\x00*\x00\x00\x00\x08\x00\x03\x01\x0f\x00\x02\x00\x00\x00\x04Nik\x00\x87\x69\x00\x04\x00\x00\x00\x01\x00\x00\x00\x32\x88\x25\x00\x04\x00\x00\x00\x01\x00\x00\x00\x50\x00\x00\x00\x00\x00\x02\x82\x9a\x00\x05\x00\x00\x00\x01\x00\x00\x00\x60\x88\x27\x00\x03\x00\x00\x00\x01\x01\x90\x00\x00\x00\x00\x00\x00\x00\x01\x00\x01\x00\x02\x00\x00\x00\x02S\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x01\x00\x00\x00\x7d'
seed obj quad.obj 'o q\nv 0 0 0\nv 1 0 0\nv 1 1 0 0.5 0.5 0.5\nv 0 1 0\nvt 0 0\nvn 0 0 1\ng side\nusemtl m\nf 1/1/1 2/1/1 3/1/1 4/1/1\nf -1//1 -2//1 -3//1\n'
seed ply ascii.ply 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n'
seed stl ascii.stl 'solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n'
seed ply blender24.ply 'ply\nformat ascii 1.0\nCreated by Blender3D 249\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nproperty float s\nproperty float t\nelement face 1\nproperty list uchar uint vertex_indices\nend_header\n0 0 0 0 0\n1 0 0 1 0\n0 1 0 0 1\n3 0 1 2\n'
seed off cube.off 'OFF\n# cube\n8 6 12\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n4 0 2 3 1\n4 4 5 7 6 255 0 0\n4 0 1 5 4 0.5 0.5 0.5 1.0\n4 2 6 7 3 3\n4 0 4 6 2\n2 1 3\n'
seed off all.off 'STCN4OFF 3 1 0\n0 0 0 1 0 0 1 255 0 0 255 0 0\n1 0 0 1 0 0 1 0 1.0 0 1 1 0\n0 1 0 2 0 0 1 0 0 1 0.5 0 1\n3 0 1 2\n'
seed off ndim.off 'nOFF\n3\n3 1\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 7\n'
seed mtl m.mtl 'newmtl\nKa 0.1\nKd 1 0 0\nKs 1 1 1\nNs 50\nd -halo 0.5\nTr 0.2\nillum 2\nmap_Kd -o 0.5 0.5 -s 2 2 1 -clamp on wood grain.png\nmap_d -imfchan m a.png\nbump -bm 0.5 b.png\nnorm n.png\nNi 1.5\nPBR 1\nnewmtl b\nmap_Ka -mm 0 1 -texres 64 -blendu off x.png\n'
seed events teapot.events "$(cat tests/glut/teapot.events)\nmouse left down 3 4\nmotion 5 6\npassive 7 8\nwheel UP 1 2\nreshape 64 48\nwindow 1\nspecial F12\nkey ESC\n"
# Study streams: RLE bytes, a 4-byte Huffman stream (A and B one bit each), LZW "A" (9-bit
# codes clear, 65, end) and an RLE-coded 2 × 1 grey image.
seed study rle.vcz 'VCZ1\x00\x00\x01\xc3AB\xc1\xc7'
seed study huffman.vcz "VCZ1\x01\x00\x04\x00\x00\x00\x00\x00\x00\x00$(printf '\\x00%.0s' $(seq 32))\x01\x10$(printf '\\x00%.0s' $(seq 94))\x60"
seed study lzw.vcz 'VCZ1\x02\x00\x00\x83\x04\x04'
seed study image.vcz 'VCZ1\x00\x01\x02\x00\x00\x00\x01\x00\x00\x00\x01\x00\x01\xc2\x09'
seed text ascii.txt '\x03\x40\x01\x02\x04\x10Hello, world! 0123 \xc3\xa9\xe2\x82\xac'
seed element cross.txt 'anchor 1 1\n// a cross\n.#.\n###\n.#.\n'
seed element hitmiss.txt '0, 1, 0\n1 -1 1\n0 1 0\n'
seed camera camera.json '{"camera_matrix": [612.4, 0, 322.7, 0, 608.9, 236.1, 0, 0, 1],\n "distortion": [-0.28, 0.11, 0.0012, -0.0007, -0.021], "image_size": [640, 480], "rms": 0.2,\n "views": [{"file": "a.png", "found": true, "rms": 0.19}, {"file": "b.png", "found": false}]}\n'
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
