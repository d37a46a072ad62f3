#!/usr/bin/env bash
# Generates the corpus of broken image files that the io tests feed to every decoder:
#   make-bad-corpus.sh [OUT_DIR]      (default: tests/data/bad/generated, git-ignored)
# OUT_DIR/valid/ holds small valid files of each format (also the fuzzers' seeds); OUT_DIR/bad/
# holds files made from them that every decoder must reject with vc::Error: truncated at many
# offsets, wrong magic, zero and absurd sizes, maxval 0, palette index out of range, empty,
# and a PNG whose header claims 100000x100000 with a valid CRC.
#
# PNG, PNM and BMP files are built byte by byte below. Python has no JPEG encoder, so the two
# JPEG seeds are embedded: a 16x16 RGB baseline and an 8x8 grey progressive file, both made
# with libjpeg-turbo 2.1.5 at quality 50 (through OpenCV 4.6's imencode).
set -euo pipefail
out="${1:-$(cd "$(dirname "$0")/.." && pwd)/tests/data/bad/generated}"
mkdir -p "$out"
tmp="$(mktemp -d "$out/.gen.XXXXXX")"
trap 'rm -rf "$tmp"' EXIT
JPEG_RGB='/9j/4AAQSkZJRgABAQAAAQABAAD/2wBDABALDA4MChAODQ4SERATGCgaGBYWGDEjJR0oOjM9PDkzODdASFxOQERXRTc4UG1RV19iZ2hnPk1xeXBkeFxlZ2P/2wBDARESEhgVGC8aGi9jQjhCY2NjY2NjY2NjY2NjY2NjY2NjY2NjY2NjY2NjY2NjY2NjY2NjY2NjY2NjY2NjY2NjY2P/wAARCAAQABADASIAAhEBAxEB/8QAHwAAAQUBAQEBAQEAAAAAAAAAAAECAwQFBgcICQoL/8QAtRAAAgEDAwIEAwUFBAQAAAF9AQIDAAQRBRIhMUEGE1FhByJxFDKBkaEII0KxwRVS0fAkM2JyggkKFhcYGRolJicoKSo0NTY3ODk6Q0RFRkdISUpTVFVWV1hZWmNkZWZnaGlqc3R1dnd4eXqDhIWGh4iJipKTlJWWl5iZmqKjpKWmp6ipqrKztLW2t7i5usLDxMXGx8jJytLT1NXW19jZ2uHi4+Tl5ufo6erx8vP09fb3+Pn6/8QAHwEAAwEBAQEBAQEBAQAAAAAAAAECAwQFBgcICQoL/8QAtREAAgECBAQDBAcFBAQAAQJ3AAECAxEEBSExBhJBUQdhcRMiMoEIFEKRobHBCSMzUvAVYnLRChYkNOEl8RcYGRomJygpKjU2Nzg5OkNERUZHSElKU1RVVldYWVpjZGVmZ2hpanN0dXZ3eHl6goOEhYaHiImKkpOUlZaXmJmaoqOkpaanqKmqsrO0tba3uLm6wsPExcbHyMnK0tPU1dbX2Nna4uPk5ebn6Onq8vP09fb3+Pn6/9oADAMBAAIRAxEAPwDm4NN/2a0YNN6fLW9BpvT5a0YNN/2aMFjdtQpVT//Z' \
JPEG_GREY='/9j/4AAQSkZJRgABAQAAAQABAAD/2wBDABALDA4MChAODQ4SERATGCgaGBYWGDEjJR0oOjM9PDkzODdASFxOQERXRTc4UG1RV19iZ2hnPk1xeXBkeFxlZ2P/wgALCAAIAAgBAREA/8QAFAABAAAAAAAAAAAAAAAAAAAAA//aAAgBAQAAAAEv/8QAFRABAQAAAAAAAAAAAAAAAAAAAAT/2gAIAQEAAQUCjf/EABUQAQEAAAAAAAAAAAAAAAAAAAAB/9oACAEBAAY/Ao//xAAVEAEBAAAAAAAAAAAAAAAAAAAAAf/aAAgBAQABPyGT/9oACAEBAAAAEH//xAAUEAEAAAAAAAAAAAAAAAAAAAAA/9oACAEBAAE/EA//2Q==' \
python3 - "$tmp" <<'PY'
import base64, os, struct, sys, zlib

out = sys.argv[1]
valid_dir = os.path.join(out, "valid")
bad_dir = os.path.join(out, "bad")
os.makedirs(valid_dir)
os.makedirs(bad_dir)

def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xffffffff)

def png(width, height, bit_depth, colour_type, rows, plte=None, trns=None):
    raw = b"".join(b"\x00" + r for r in rows)  # filter type 0 on every row
    ihdr = struct.pack(">IIBBBBB", width, height, bit_depth, colour_type, 0, 0, 0)
    body = chunk(b"IHDR", ihdr)
    if plte is not None:
        body += chunk(b"PLTE", plte)
    if trns is not None:
        body += chunk(b"tRNS", trns)
    return b"\x89PNG\r\n\x1a\n" + body + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b"")

def bmp(width, height, bpp, rows, palette=b"", header=40, compression=0, masks=b""):
    info = struct.pack("<IiiHHIIiiII", header, width, height, 1, bpp, compression, 0, 2835, 2835,
                       len(palette) // 4, 0) + masks
    info += b"\x00" * (header - len(info)) if header > len(info) else b""
    pixels = b"".join(r + b"\x00" * (-len(r) % 4) for r in rows)
    offset = 14 + len(info) + len(palette)
    return b"BM" + struct.pack("<IHHI", offset + len(pixels), 0, 0, offset) + info + palette + pixels

valid = {}
# PNG: RGB 8-bit, 4-bit palette with tRNS, 16-bit grey, grey+alpha, RGBA.
valid["rgb8.png"] = png(8, 6, 8, 2, [bytes((x * 30 + y) % 256 for x in range(24)) for y in range(6)])
valid["palette4.png"] = png(6, 4, 4, 3, [bytes([0x01, 0x23, 0x45]) for _ in range(4)],
                            plte=bytes(range(48)), trns=bytes([0, 128, 255]))
valid["grey16.png"] = png(5, 3, 16, 0, [b"".join(struct.pack(">H", 1000 * x + y) for x in range(5)) for y in range(3)])
valid["greyalpha8.png"] = png(4, 4, 8, 4, [bytes(range(8)) for _ in range(4)])
valid["rgba8.png"] = png(3, 5, 8, 6, [bytes(range(12)) for _ in range(5)])
valid["bits1.png"] = png(10, 2, 1, 0, [b"\xa5\x80", b"\x0f\x40"])
# JPEG (embedded, see above).
valid["rgb.jpg"] = base64.b64decode(os.environ["JPEG_RGB"])
valid["grey_progressive.jpg"] = base64.b64decode(os.environ["JPEG_GREY"])
# PNM: every kind, with comments and a maxval that is not 255.
valid["p1.pbm"] = b"P1\n# bitmap\n5 2\n10110\n0 1 0 0 1\n"
valid["p2.pgm"] = b"P2\n3 2 # size\n1000\n0 500 1000\n7 8 9\n"
valid["p3.ppm"] = b"P3\n2 1\n255\n255 0 0  0 255 128\n"
valid["p4.pbm"] = b"P4\n10 2\n\xa5\x80\x0f\x40"
valid["p5.pgm"] = b"P5\n4 2\n100\n" + bytes([0, 50, 100, 25, 1, 2, 3, 4])
valid["p6.ppm"] = b"P6\n2 2\n65535\n" + b"".join(struct.pack(">H", v) for v in range(0, 12000, 1000))
# BMP: 24-bit bottom-up, 8-bit grey palette, 1- and 4-bit palettes, 32-bit V4 bit fields,
# top-down.
valid["rgb24.bmp"] = bmp(5, 3, 24, [bytes((x * 7 + y) % 256 for x in range(15)) for y in range(3)])
grey_palette = b"".join(bytes([i, i, i, 0]) for i in range(256))
valid["grey8.bmp"] = bmp(6, 2, 8, [bytes([0, 40, 80, 120, 160, 255])] * 2, palette=grey_palette)
valid["pal1.bmp"] = bmp(9, 2, 1, [b"\xa5\x80", b"\x5a\x00"], palette=b"\x00\x00\x00\x00\xff\x80\x10\x00")
valid["pal4.bmp"] = bmp(5, 2, 4, [b"\x01\x23\x40", b"\x32\x10\x00"],
                        palette=b"".join(bytes([i * 50, 200 - i * 30, i * 10, 0]) for i in range(5)))
valid["rgba32_v4.bmp"] = bmp(3, 2, 32, [bytes(range(12)), bytes(range(12, 24))], header=108, compression=3,
                             masks=struct.pack("<IIII", 0xff0000, 0xff00, 0xff, 0xff000000))
valid["topdown.bmp"] = bmp(4, -3, 24, [bytes(range(y, y + 12)) for y in range(3)])

for name, data in valid.items():
    with open(os.path.join(valid_dir, name), "wb") as f:
        f.write(data)

bad = {}
def last_token_start(data):
    # The offset of the last sample of an ASCII PNM raster: a cut before it loses a sample.
    end = len(data)
    while end > 0 and data[end - 1:end].isspace():
        end -= 1
    start = end - 1
    if data[1:2] != b"1":  # P2/P3 samples are numbers; P1 digits stand alone
        while start > 0 and data[start - 1:start].isdigit():
            start -= 1
    return start

for name, data in valid.items():
    stem, ext = name.rsplit(".", 1)
    limit = len(data)
    if name.startswith(("p1", "p2", "p3")):
        limit = last_token_start(data)
    cuts = set(range(1, min(limit, 48)))
    cuts |= {limit * k // 16 for k in range(1, 16)}
    cuts |= {limit - 1}
    for cut in sorted(c for c in cuts if 0 < c < limit):
        bad[f"{stem}_cut{cut}.{ext}"] = data[:cut]
    bad[f"{stem}_magic.{ext}"] = b"X" + data[1:]

bad["empty.png"] = b""
bad["empty.bmp"] = b""
bad["one_byte.jpg"] = b"\xff"

def png_with_ihdr(width, height, depth=8, colour=2):
    return png(width, height, depth, colour, [b"\x00" * 3])

bad["png_huge_100000x100000.png"] = png_with_ihdr(100000, 100000)
bad["png_zero_width.png"] = png_with_ihdr(0, 1)
bad["png_zero_height.png"] = png_with_ihdr(1, 0)
bad["png_bad_depth.png"] = png_with_ihdr(1, 1, depth=7)
rgb8 = valid["rgb8.png"]
bad["png_bad_crc.png"] = rgb8[:30] + bytes([rgb8[30] ^ 0xff]) + rgb8[31:]
bad["png_idat_garbage.png"] = png(2, 2, 8, 0, []).replace(chunk(b"IDAT", zlib.compress(b"")), chunk(b"IDAT", b"garbage!"))
bad["png_palette_missing.png"] = png(2, 2, 8, 3, [b"\x00\x00"] * 2)
bad["png_palette_index.png"] = png(2, 2, 8, 3, [b"\x00\x05"] * 2, plte=b"\x10\x20\x30" * 2)

jpg = bytearray(valid["rgb.jpg"])
sof = jpg.find(b"\xff\xc0")
zero = bytearray(jpg); zero[sof + 5:sof + 9] = b"\x00\x00\x00\x00"
bad["jpeg_zero_size.jpg"] = bytes(zero)
huge = bytearray(jpg); huge[sof + 5:sof + 9] = b"\xff\xff\xff\xff"
bad["jpeg_huge_65535x65535.jpg"] = bytes(huge)
bad["jpeg_no_frame.jpg"] = b"\xff\xd8\xff\xd9"

bad["pnm_maxval0.pgm"] = b"P5\n2 2\n0\n\x00\x00\x00\x00"
bad["pnm_maxval_too_big.pgm"] = b"P5\n2 2\n65536\n" + b"\x00" * 8
bad["pnm_sample_over_maxval.pgm"] = b"P2\n2 1\n10\n5 11\n"
bad["pnm_zero_width.ppm"] = b"P6\n0 2\n255\n"
bad["pnm_huge.ppm"] = b"P6\n100000 100000\n255\n" + b"\x00" * 64
bad["pnm_overflow.pgm"] = b"P5\n99999999999999999999 1\n255\n\x00"
bad["pnm_not_a_number.pgm"] = b"P5\nfoo 1\n255\n\x00"
bad["pnm_bad_bit.pbm"] = b"P1\n2 1\n1 7\n"
bad["pnm_p7.pam"] = b"P7\nWIDTH 1\n"

bad["bmp_zero_width.bmp"] = bmp(0, 2, 24, [])
bad["bmp_huge.bmp"] = bmp(100000, -100000, 24, [b"\x00" * 12])
bad["bmp_palette_index.bmp"] = bmp(4, 1, 8, [bytes([0, 1, 9, 1])], palette=b"\x00\x00\x00\x00\xff\xff\xff\x00")
bad["bmp_too_many_colours.bmp"] = bmp(2, 1, 1, [b"\x00"], palette=b"\x00\x00\x00\x00" * 3)
bad["bmp_bpp7.bmp"] = bmp(2, 1, 7, [b"\x00"])
bad["bmp_header_size.bmp"] = bmp(2, 1, 24, [b"\x00" * 6], header=44)[:14] + struct.pack("<I", 77) + b"\x00" * 40
bad["bmp_rle8.bmp"] = bmp(2, 1, 8, [b"\x00\x00"], palette=b"\x00\x00\x00\x00", compression=1)
bad["bmp_zero_masks.bmp"] = bmp(2, 1, 32, [b"\x00" * 8], compression=3, masks=b"\x00" * 12)
bad["bmp_split_mask.bmp"] = bmp(2, 1, 32, [b"\x00" * 8], compression=3, masks=struct.pack("<III", 0xf0f, 0xff00, 0xff))
bad["bmp_offset_past_end.bmp"] = valid["rgb24.bmp"][:10] + struct.pack("<I", 100000) + valid["rgb24.bmp"][14:]

for name, data in bad.items():
    with open(os.path.join(bad_dir, name), "wb") as f:
        f.write(data)
print(f"make-bad-corpus: {len(valid)} valid and {len(bad)} bad files", file=sys.stderr)
PY
# Replace the previous corpus in one step.
rm -rf "$out/valid" "$out/bad"
mv "$tmp/valid" "$tmp/bad" "$out/"
