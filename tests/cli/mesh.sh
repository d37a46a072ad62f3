#!/usr/bin/env bash
# viscomp mesh: info on built-in shapes and written files, convert round trips through every
# writer, exporters' quirks (a warning), strip counts, and the broken mesh corpus (exit 1,
# exactly one line on stderr naming the file, nothing written).
#   bash mesh.sh /path/to/viscomp /path/to/tests/data
set -uo pipefail
viscomp="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
field() { grep "^$1: " "$2" | head -1 | cut -d' ' -f2-; }

# A closed cube in OBJ without normals.
cat > "$work/cube.obj" <<'OBJ'
# unit cube
v 0 0 0
v 1 0 0
v 0 1 0
v 1 1 0
v 0 0 1
v 1 0 1
v 0 1 1
v 1 1 1
f 1 3 4 2
f 5 6 8 7
f 1 2 6 5
f 3 7 8 4
f 1 5 7 3
f 2 4 8 6
OBJ
"$viscomp" mesh info "$work/cube.obj" > "$work/info" 2> "$work/err" || fail "info cube: $(cat "$work/err")"
[ "$(field faces "$work/info")" = 6 ] || fail "cube faces: $(field faces "$work/info")"
[ "$(field edges "$work/info")" = 12 ] || fail "cube edges: $(field edges "$work/info")"
[ "$(field euler_characteristic "$work/info")" = 2 ] || fail "cube euler"
[ "$(field closed "$work/info")" = yes ] || fail "cube closed"
[ "$(field boundary_edges "$work/info")" = 0 ] || fail "cube boundary"
[ "$(field volume "$work/info")" = 1 ] || fail "cube volume: $(field volume "$work/info")"
[ "$(field normals "$work/info")" = computed ] || fail "cube normals"

# Every built-in solid: closed, Euler 2 (torus 0); the teapot is open.
for s in sphere cube cone cylinder tetrahedron octahedron dodecahedron icosahedron torus; do
  "$viscomp" mesh info "shape:$s" > "$work/info" 2> "$work/err" || { fail "info $s: $(cat "$work/err")"; continue; }
  want=2; [ "$s" = torus ] && want=0
  [ "$(field euler_characteristic "$work/info")" = "$want" ] || fail "$s euler $(field euler_characteristic "$work/info")"
  [ "$(field closed "$work/info")" = yes ] || fail "$s closed"
done
"$viscomp" mesh info shape:teapot > "$work/info" || fail "info teapot"
[ "$(field closed "$work/info")" = no ] || fail "teapot should be open"

# convert: OBJ out, and it reads back with the same counts.
"$viscomp" mesh convert shape:icosahedron "$work/ico.obj" 2> "$work/err" || fail "convert: $(cat "$work/err")"
"$viscomp" mesh info "$work/ico.obj" > "$work/info" || fail "info of converted"
[ "$(field faces "$work/info")" = 20 ] || fail "converted faces"
[ "$(field positions "$work/info")" = 12 ] || fail "converted positions $(field positions "$work/info")"
# Through every writer and back: OFF, PLY, STL keep the cube's 6 faces (STL as 12 triangles).
for e in off ply stl obj; do
  "$viscomp" mesh convert "$work/cube.obj" "$work/cube2.$e" 2> "$work/err" || fail "convert to .$e: $(cat "$work/err")"
  "$viscomp" mesh info "$work/cube2.$e" > "$work/info" 2> "$work/err" || fail "info .$e: $(cat "$work/err")"
  want=6; [ $e = stl ] && want=12
  [ "$(field faces "$work/info")" = $want ] || fail ".$e faces $(field faces "$work/info")"
  [ "$(field euler_characteristic "$work/info")" = 2 ] || fail ".$e euler"
  [ "$(field volume "$work/info")" = 1 ] || fail ".$e volume: $(field volume "$work/info")"
done
head -1 "$work/cube2.off" | grep -qx 'NOFF' || fail "cube2.off header: $(head -1 "$work/cube2.off")"
"$viscomp" mesh convert "$work/cube.obj" "$work/out.3ds" > /dev/null 2>&1
[ $? -eq 2 ] || fail "convert to .3ds should be a usage error (2)"
[ -e "$work/out.3ds" ] && fail "convert to .3ds wrote a file"

# Exporters' quirks: accepted, one warning line naming the file and line, the mesh read.
printf 'ply\nformat ascii 1.0\nCreated by Blender3D 249 - www.blender.org\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar uint vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' > "$work/blender.ply"
printf 'newmtl\nKd 1 0 0\n' > "$work/noname.mtl"
printf 'mtllib noname.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl\nf 1 2 3\n' > "$work/noname.obj"
for f in blender.ply:3 noname.obj:1; do
  file="${f%%:*}"; ln="${f##*:}"
  "$viscomp" mesh info "$work/$file" > "$work/info" 2> "$work/err" || fail "$file: $(cat "$work/err")"
  [ "$(field faces "$work/info")" = 1 ] || fail "$file faces"
  [ "$(wc -l < "$work/err")" -eq 1 ] || fail "$file: want one warning: $(cat "$work/err")"
  grep -q "^warning: .*${file%.obj}.*:$ln: " "$work/err" || fail "$file warning: $(cat "$work/err")"
done

# strip: a triangle list of T triangles costs 3T vertices, strips fewer.
"$viscomp" mesh strip shape:sphere > "$work/strip" || fail "strip"
before=$(field vertices_before "$work/strip"); after=$(field vertices_after "$work/strip")
[ "$before" = $((3 * $(field triangles "$work/strip"))) ] || fail "strip before"
[ "$after" -lt "$before" ] || fail "strip after $after !< $before"

# The broken corpus.
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n' > "$work/range.obj"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n' > "$work/zero.obj"
printf 'v 0 nan 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' > "$work/nan.obj"
printf 'v 0 0 0\nv 1 0 0\nf 1 2\n' > "$work/two.obj"
printf 'mtllib missing.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' > "$work/nomtl.obj"
# Cut inside the last face line: "f 1 2" keeps two corners.
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' | head -c 30 > "$work/truncated.obj"
printf 'ply\nformat binary_little_endian 1.0\nelement vertex 1000000000000\nproperty float x\nproperty float y\nproperty float z\nend_header\n' > "$work/huge.ply"
printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n' > "$work/short.ply"
printf 'solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n' > "$work/cut.stl"
# A binary STL claiming 1000 triangles in 100 bytes.
{ head -c 80 /dev/zero; printf '\350\003\000\000'; head -c 16 /dev/zero; } > "$work/zeros.stl"
printf 'not a mesh' > "$work/plain.off"
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n' > "$work/range.off"
printf 'OFF\n100000000000 1 0\n0 0 0\n' > "$work/bomb.off"
printf 'COFF\n3 1 0\n0 0 0 1 1\n1 0 0 1 1 1\n0 1 0 1 1 1\n3 0 1 2\n' > "$work/colour.off"
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n' > "$work/nofaces.off"
for f in range zero nan two nomtl truncated huge.ply short.ply cut.stl zeros.stl plain.off \
    range.off bomb.off colour.off nofaces.off; do
  case $f in *.*) path="$work/$f" ;; *) path="$work/$f.obj" ;; esac
  rm -f "$work/out.obj"
  timeout 10 "$viscomp" mesh convert "$path" "$work/out.obj" > /dev/null 2> "$work/err"
  code=$?
  [ $code -eq 1 ] || fail "$f: exit $code, want 1 ($(cat "$work/err"))"
  [ "$(wc -l < "$work/err")" -eq 1 ] || fail "$f: stderr is not one line: $(cat "$work/err")"
  grep -q "$(basename "$path")" "$work/err" || fail "$f: message does not name the file: $(cat "$work/err")"
  [ -e "$work/out.obj" ] && fail "$f: wrote output"
done

[ $failures -eq 0 ] && echo "mesh.sh: all passed" || echo "mesh.sh: $failures failures"
exit $((failures > 0))
