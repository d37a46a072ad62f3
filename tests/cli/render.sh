#!/usr/bin/env bash
# `viscomp render`: built-in shapes, a mesh file and a scene file render to images of the asked size, the
# depth picture is written, --bench prints its line; bad usage exits 2, a broken or missing
# model exits 1 with one line on stderr and writes nothing.
#   bash render.sh /path/to/viscomp /path/to/tests/data
set -uo pipefail
viscomp="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# PNG width and height from the IHDR chunk.
png_size() { od -An -tu1 -j16 -N8 "$1" | awk '{printf "%dx%d", $1*16777216+$2*65536+$3*256+$4, $5*16777216+$6*65536+$7*256+$8}'; }

for shape in teapot sphere torus cube cone cylinder tetrahedron octahedron dodecahedron icosahedron; do
  "$viscomp" render "$shape" -o "$work/$shape.png" --size 96x64 2> "$work/err" || fail "$shape: $(cat "$work/err")"
  [ "$(png_size "$work/$shape.png" 2>/dev/null)" = "96x64" ] || fail "$shape: output size $(png_size "$work/$shape.png")"
done

"$viscomp" render teapot -o "$work/t.png" --size 80x60 --shading phong --specular 1,1,1 --shininess 30 \
  --light 1,1,1,0 --light-colour 1,0.5,0.5 --light 0,3,0,1 --samples 4 --depth-out "$work/d.png" \
  --eye 0,1,5 --center 0,0,0 --fov 40 2> "$work/err" || fail "options: $(cat "$work/err")"
[ -s "$work/d.png" ] || fail "no depth picture"
for s in flat gouraud blinn; do
  "$viscomp" render torus -o "$work/$s.png" --size 64x48 --shading $s 2> /dev/null || fail "--shading $s"
done
"$viscomp" render cube -o "$work/w.png" --size 64x48 --wireframe --no-cull --no-lighting --diffuse 1,0,0 \
  --ortho 2 --background 0.1,0.2,0.3 2> /dev/null || fail "wireframe/ortho"

"$viscomp" render sphere -o "$work/b.png" --size 64x48 --bench 3 2> "$work/err" || fail "bench run"
grep -qE '^bench: render median_ms=[0-9.]+ min_ms=[0-9.]+ max_ms=[0-9.]+ first_ms=[0-9.]+ runs=3 triangles=[0-9]+$' "$work/err" \
  || fail "bench line: $(cat "$work/err")"

# A mesh file.
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n' > "$work/tet.obj"
"$viscomp" render "$work/tet.obj" -o "$work/tet.png" --size 50x40 2> "$work/err" || fail "obj: $(cat "$work/err")"

# A textured OBJ: map_Kd relative to the MTL, in another case; without the texture it renders
# untextured with one warning naming it.
mkdir -p "$work/tex/maps"
printf 'P3\n2 1\n255\n255 0 0 0 255 0\n' > "$work/tex/maps/RG.ppm"
printf 'newmtl t\nKd 1 1 1\nmap_Kd maps\\rg.PPM\n' > "$work/tex/m.mtl"
printf 'mtllib m.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl t\nf 1/1 2/2 3/3 4/4\n' > "$work/tex/q.obj"
view=(--size 24x24 --eye 0,0,5 --center 0,0,0 --ortho 1.2 --no-lighting --quiet)
"$viscomp" render "$work/tex/q.obj" -o "$work/tex1.png" "${view[@]}" 2> "$work/err" || fail "textured: $(cat "$work/err")"
[ -s "$work/err" ] && fail "textured: unexpected stderr: $(cat "$work/err")"
mv "$work/tex/maps/RG.ppm" "$work/tex/maps/gone.ppm"
"$viscomp" render "$work/tex/q.obj" -o "$work/tex2.png" "${view[@]}" 2> "$work/err" || fail "untextured: $(cat "$work/err")"
[ "$(wc -l < "$work/err")" = 1 ] && grep -q "^warning: read_mtl: .*m.mtl: texture 'maps.rg.PPM' not found" "$work/err" \
  || fail "missing texture warning: $(cat "$work/err")"
cmp -s "$work/tex1.png" "$work/tex2.png" && fail "the texture changed nothing"

# A scene file's object texture on a built-in shape (its own texture coordinates).
mv "$work/tex/maps/gone.ppm" "$work/tex/maps/RG.ppm"
printf '{"objects": [{"shape": "cube", "texture": "maps/RG.ppm"}]}' > "$work/tex/cube_t.json"
printf '{"objects": [{"shape": "cube"}]}' > "$work/tex/cube.json"
"$viscomp" render "$work/tex/cube_t.json" -o "$work/cube_t.png" --size 24x24 2> "$work/err" || fail "textured shape: $(cat "$work/err")"
[ -s "$work/err" ] && fail "textured shape: unexpected stderr: $(cat "$work/err")"
"$viscomp" render "$work/tex/cube.json" -o "$work/cube.png" --size 24x24 2> /dev/null || fail "untextured shape"
cmp -s "$work/cube_t.png" "$work/cube.png" && fail "the shape's texture changed nothing"

# A scene file: its size and objects; a mesh path relative to the file's folder; --size wins.
mkdir -p "$work/scenes/models"
cp "$work/tet.obj" "$work/scenes/models/tet.obj"
cat > "$work/scenes/two.json" <<'JSON'
{ "render": {"size": [72, 40], "samples": 4},
  "lights": [{"position": [1, 2, 3, 0], "colour": [1, 0.9, 0.8]}],
  "objects": [
    {"shape": "sphere", "material": {"diffuse": [0.9, 0.2, 0.1]}, "transform": [{"translate": [-1.2, 0, 0]}]},
    {"mesh": "models/tet.obj", "transform": [{"translate": [1, 0, 0]}, {"rotate": [30, 0, 1, 0]}, {"scale": 1.5}]}
  ] }
JSON
(cd / && "$viscomp" render "$work/scenes/two.json" -o "$work/two.png" 2> "$work/err") || fail "scene: $(cat "$work/err")"
[ "$(png_size "$work/two.png" 2>/dev/null)" = "72x40" ] || fail "scene size $(png_size "$work/two.png")"
"$viscomp" render "$work/scenes/two.json" -o "$work/two.png" --size 30x20 --shading flat 2> "$work/err" || fail "scene --size: $(cat "$work/err")"
[ "$(png_size "$work/two.png" 2>/dev/null)" = "30x20" ] || fail "scene --size gives $(png_size "$work/two.png")"
printf '{"objects": [{"shape": "cube", "materail": {}}]}' > "$work/typo.json"
printf '{"objects": [{"mesh": "nowhere.obj"}]}' > "$work/nomesh.json"
printf '{"objects": [' > "$work/cut.json"

# Bad usage: exit 2, nothing written.
expect_exit() {
  local code="$1"; shift
  rm -f "$work/bad.png"
  "$viscomp" "$@" > /dev/null 2> "$work/err"
  local rc=$?
  [ "$rc" = "$code" ] || fail "$* -> exit $rc, want $code ($(cat "$work/err"))"
  [ ! -e "$work/bad.png" ] || fail "$* wrote an output"
  if [ "$code" = 1 ]; then
    [ "$(wc -l < "$work/err")" = 1 ] || fail "$*: not one line on stderr: $(cat "$work/err")"
  fi
}
expect_exit 2 render teapot
expect_exit 2 render teapot -o "$work/bad.png" --size 0x10
expect_exit 2 render teapot -o "$work/bad.png" --eye 1,2
expect_exit 2 render teapot -o "$work/bad.png" --shading toon
expect_exit 2 render teapot -o "$work/bad.png" --samples 3
expect_exit 2 render teapot -o "$work/bad.png" --light-colour 1,0,0
expect_exit 2 render nosuchshape -o "$work/bad.png"
printf 'v 0 0 0\nv 1 0 0\nf 1 2 9\n' > "$work/broken.obj"
expect_exit 1 render "$work/broken.obj" -o "$work/bad.png"
expect_exit 1 render "$work/missing.obj" -o "$work/bad.png"
printf 'ply\nformat ascii 1.0\nelement vertex 1000000000000\nproperty float x\nend_header\n' > "$work/huge.ply"
expect_exit 1 render "$work/huge.ply" -o "$work/bad.png"
expect_exit 1 render "$work/scene.json" -o "$work/bad.png"
expect_exit 1 render "$work/typo.json" -o "$work/bad.png"
expect_exit 1 render "$work/nomesh.json" -o "$work/bad.png"
expect_exit 1 render "$work/cut.json" -o "$work/bad.png"
grep -q 'objects\[0\].materail' <("$viscomp" render "$work/typo.json" -o "$work/bad.png" 2>&1) \
  || fail "the typo's JSON path is not named"

[ "$failures" = 0 ] && echo "render: all passed"
exit $((failures > 0))
