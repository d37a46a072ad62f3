# viscomp convert and info on the formats chapter: TIFF, GIF, WebP, EXR, ICO/CUR round trips,
# several images per file, EXIF on info and on read, PBM packing
# and ASCII vs binary sizes, and bad usage.
source "$(dirname "$0")/testlib.bash"

expect_exit 0 demo --only Core --out "$T/demo"
card="$T/demo/core_test_card.png"
[ -f "$card" ] || { fail "no test card"; finish; }
expect_exit 0 convert "$card" "$T/card.ppm"

# Lossless formats give the card back exactly.
for ext in tif webp exr; do
  extra=()
  [ "$ext" = webp ] && extra=(--lossless)
  [ "$ext" = exr ] && extra=(--float32)
  expect_exit 0 convert "$card" "$T/c.$ext" "${extra[@]}"
  back=(--depth 8)
  expect_exit 0 convert "$T/c.$ext" "$T/back_$ext.ppm" "${back[@]}"
  cmp -s "$T/card.ppm" "$T/back_$ext.ppm" || fail "$ext round trip changed pixels"
done
for c in none lzw deflate:9 packbits; do
  expect_exit 0 convert "$card" "$T/c_$c.tif" --compression "$c"
  expect_exit 0 convert "$T/c_$c.tif" "$T/b_$c.ppm"
  cmp -s "$T/card.ppm" "$T/b_$c.ppm" || fail "TIFF $c changed pixels"
done
[ "$(stat -c %s "$T/c_deflate:9.tif")" -lt "$(stat -c %s "$T/c_none.tif")" ] || fail "deflate not smaller"
expect_exit 0 info "$T/c.exr"
expect_grep '^format: exr$' "$T/out"
expect_grep '^bit_depth: 32$' "$T/out"

# GIF holds a palette of at most 256 colours: more is an error that writes nothing.
expect_exit 1 convert "$card" "$T/many.gif"   # over 256 colours
expect_one_error_line
expect_grep 'quantise' "$T/err"
[ -e "$T/many.gif" ] && fail "failed convert wrote a GIF"

# ICO with several sizes, PNG for 256; CUR with a hot spot.
expect_exit 0 convert "$card" "$T/i.ico" --sizes 16,32,256
expect_exit 0 info "$T/i.ico"
expect_grep '^images: 3$' "$T/out"
expect_grep '^width: 256$' "$T/out"
expect_exit 0 convert "$T/i.ico" "$T/i16.png" --page 1
expect_exit 0 info "$T/i16.png"
expect_grep '^width: 16$' "$T/out"
expect_exit 0 convert "$T/i.ico" "$T/all.tif"
expect_exit 0 info "$T/all.tif"
expect_grep '^images: 3$' "$T/out"
expect_exit 0 convert "$T/all.tif" "$T/first.png"
expect_grep 'holds 3 images; writing the first' "$T/err"
expect_exit 0 convert "$card" "$T/c.cur" --sizes 32 --hotspot 3,4
[ "$(od -An -tu1 -j2 -N1 "$T/c.cur" | tr -d ' ')" = 2 ] || fail "not a cursor"
[ "$(od -An -tu2 -j10 -N4 "$T/c.cur" | tr -s ' ')" = " 3 4" ] || fail "hot spot not 3,4"

# EXIF: a JPEG with an orientation of 6 (rotate 90 degrees) and camera tags is read upright
# unless --ignore-orientation; info prints the tags.
expect_exit 0 convert "$card" "$T/plain.jpg"
python3 - "$T/plain.jpg" "$T/exif.jpg" <<'PY'
import struct, sys
data = open(sys.argv[1], "rb").read()
entries = [(0x010F, 2, b"Nikon\0"), (0x0112, 3, struct.pack("<HH", 6, 0))]
# IFD0: Make (ASCII, stored after the IFD), Orientation (SHORT, inline); no next IFD.
ifd_size = 2 + 12 * len(entries) + 4
extra = b""
body = struct.pack("<H", len(entries))
for tag, kind, value in entries:
    if len(value) <= 4:
        body += struct.pack("<HHI", tag, kind, 1) + value.ljust(4, b"\0")
    else:
        body += struct.pack("<HHII", tag, kind, len(value), 8 + ifd_size + len(extra))
        extra += value
tiff = b"II*\0" + struct.pack("<I", 8) + body + b"\0\0\0\0" + extra
app1 = b"Exif\0\0" + tiff
open(sys.argv[2], "wb").write(data[:2] + b"\xff\xe1" + struct.pack(">H", len(app1) + 2) + app1 + data[2:])
PY
expect_exit 0 info "$T/exif.jpg"
expect_grep '^camera: Nikon$' "$T/out"
expect_grep '^orientation: 6 ' "$T/out"
w=$(grep '^width:' "$T/out" | cut -d' ' -f2)
h=$(grep '^height:' "$T/out" | cut -d' ' -f2)
expect_exit 0 info "$card"
[ "$w" = "$(grep '^height:' "$T/out" | cut -d' ' -f2)" ] || fail "orientation 6 not applied"
[ "$h" = "$(grep '^width:' "$T/out" | cut -d' ' -f2)" ] || fail "orientation 6 not applied"
expect_exit 0 convert "$T/exif.jpg" "$T/raw.png" --ignore-orientation
expect_exit 0 info "$T/raw.png"
[ "$w" = "$(grep '^height:' "$T/out" | cut -d' ' -f2)" ] || fail "--ignore-orientation turned it"
expect_exit 0 info "$T/exif.jpg" --exif
expect_grep '^exif 0.Make: Nikon$' "$T/out"

# PBM: 8 pixels a byte (P4) against one digit a pixel (P1); the sizes are exact.
printf 'P2\n19 3\n255\n' >"$T/g.pgm"
for i in $(seq 57); do printf '%d ' $(( (i * 37) % 256 )); done >>"$T/g.pgm"
expect_exit 0 convert "$T/g.pgm" "$T/b.pbm"
expect_exit 0 convert "$T/g.pgm" "$T/a.pbm" --ascii
head_bytes=$(printf 'P4\n19 3\n' | wc -c)
[ "$(stat -c %s "$T/b.pbm")" -eq $((head_bytes + 3 * 3)) ] || fail "P4 is not ceil(19/8) bytes a row"
expect_exit 0 info "$T/b.pbm"
expect_grep '^bit_depth: 1$' "$T/out"
expect_exit 0 convert "$T/a.pbm" "$T/a_back.pgm"
expect_exit 0 convert "$T/b.pbm" "$T/b_back.pgm"
cmp -s "$T/a_back.pgm" "$T/b_back.pgm" || fail "ASCII and binary PBM differ"
# P1: one digit (a byte) a pixel and a newline a row, eight times the bits of P4.
[ "$(stat -c %s "$T/a.pbm")" -eq $((head_bytes + 3 * (19 + 1))) ] || fail "P1 is not a digit a pixel"

# Bad usage: exit 2, nothing written.
expect_exit 2 convert "$card" "$T/x.png" --sizes 16
expect_exit 2 convert "$card" "$T/x.tif" --compression lz4
expect_exit 2 convert "$card" "$T/x.tif" --compression deflate:12
[ -e "$T/x.png" ] || [ -e "$T/x.tif" ] && fail "bad usage wrote a file"
expect_exit 1 convert "$T/i.ico" "$T/y.png" --page 9
expect_one_error_line
ls "$T" | grep -q '\.tmp' && fail "a temporary file was left behind"

finish
