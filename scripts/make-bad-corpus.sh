#!/usr/bin/env bash
# Generates the corpus of broken image files that the io tests feed to every decoder:
#   make-bad-corpus.sh [OUT_DIR]      (default: tests/data/bad/generated, git-ignored)
# OUT_DIR/valid/ holds small valid files of each format (also the fuzzers' seeds); OUT_DIR/bad/
# holds files made from them that every decoder must reject with vc::Error: truncated at many
# offsets, wrong magic, zero and absurd sizes, maxval 0, palette index out of range, empty,
# and a PNG whose header claims 100000x100000 with a valid CRC.
#
# PNG, PNM, BMP, TIFF, GIF (with a small LZW encoder) and ICO files are built byte by byte
# below. Python has no JPEG, WebP or EXR encoder, so those seeds are embedded: a 16x16 RGB
# baseline and an 8x8 grey progressive JPEG (libjpeg-turbo 2.1.5 at quality 50, through
# OpenCV 4.6's imencode); a lossless RGBA and a lossy RGB WebP (libwebp 1.2.4) and three EXR
# files (half ZIP, float uncompressed, PIZ RGBA; OpenEXR 3.1), written by vc::io.
set -euo pipefail
out="${1:-$(cd "$(dirname "$0")/.." && pwd)/tests/data/bad/generated}"
mkdir -p "$out"
tmp="$(mktemp -d "$out/.gen.XXXXXX")"
trap 'rm -rf "$tmp"' EXIT
JPEG_RGB='/9j/4AAQSkZJRgABAQAAAQABAAD/2wBDABALDA4MChAODQ4SERATGCgaGBYWGDEjJR0oOjM9PDkzODdASFxOQERXRTc4UG1RV19iZ2hnPk1xeXBkeFxlZ2P/2wBDARESEhgVGC8aGi9jQjhCY2NjY2NjY2NjY2NjY2NjY2NjY2NjY2NjY2NjY2NjY2NjY2NjY2NjY2NjY2NjY2NjY2P/wAARCAAQABADASIAAhEBAxEB/8QAHwAAAQUBAQEBAQEAAAAAAAAAAAECAwQFBgcICQoL/8QAtRAAAgEDAwIEAwUFBAQAAAF9AQIDAAQRBRIhMUEGE1FhByJxFDKBkaEII0KxwRVS0fAkM2JyggkKFhcYGRolJicoKSo0NTY3ODk6Q0RFRkdISUpTVFVWV1hZWmNkZWZnaGlqc3R1dnd4eXqDhIWGh4iJipKTlJWWl5iZmqKjpKWmp6ipqrKztLW2t7i5usLDxMXGx8jJytLT1NXW19jZ2uHi4+Tl5ufo6erx8vP09fb3+Pn6/8QAHwEAAwEBAQEBAQEBAQAAAAAAAAECAwQFBgcICQoL/8QAtREAAgECBAQDBAcFBAQAAQJ3AAECAxEEBSExBhJBUQdhcRMiMoEIFEKRobHBCSMzUvAVYnLRChYkNOEl8RcYGRomJygpKjU2Nzg5OkNERUZHSElKU1RVVldYWVpjZGVmZ2hpanN0dXZ3eHl6goOEhYaHiImKkpOUlZaXmJmaoqOkpaanqKmqsrO0tba3uLm6wsPExcbHyMnK0tPU1dbX2Nna4uPk5ebn6Onq8vP09fb3+Pn6/9oADAMBAAIRAxEAPwDm4NN/2a0YNN6fLW9BpvT5a0YNN/2aMFjdtQpVT//Z' \
JPEG_GREY='/9j/4AAQSkZJRgABAQAAAQABAAD/2wBDABALDA4MChAODQ4SERATGCgaGBYWGDEjJR0oOjM9PDkzODdASFxOQERXRTc4UG1RV19iZ2hnPk1xeXBkeFxlZ2P/wgALCAAIAAgBAREA/8QAFAABAAAAAAAAAAAAAAAAAAAAA//aAAgBAQAAAAEv/8QAFRABAQAAAAAAAAAAAAAAAAAAAAT/2gAIAQEAAQUCjf/EABUQAQEAAAAAAAAAAAAAAAAAAAAB/9oACAEBAAY/Ao//xAAVEAEBAAAAAAAAAAAAAAAAAAAAAf/aAAgBAQABPyGT/9oACAEBAAAAEH//xAAUEAEAAAAAAAAAAAAAAAAAAAAA/9oACAEBAAE/EA//2Q==' \
WEBP_LOSSLESS='UklGRmYAAABXRUJQVlA4TFoAAAAvA4AAEF+gpI0kOHofGnx40Kk6pW0bwcneg4IPB53KSJKg+2j4eOjypwtQadtIbPAbquhx0Mfnd3bi/l4FSBUg9/aAVAFSBQohWaFA3tcphZxSCDmi/9GdPwA=' \
WEBP_LOSSY='UklGRmQAAABXRUJQVlA4IFgAAAAwAgCdASoIAAgAAsBMJagCdH8D2LwWe4SOAADwBEPz6rmHgIi3YeaWN+rsD84Jif6agrtgRSV9isYMt+AgEq22rinG83fj4Tb5Vcb92rObl+5Mht9YAAAA' \
EXR_HALF='di8xAQIAAABjaGFubmVscwBjaGxpc3QANwAAAEIAAQAAAAAAAAABAAAAAQAAAEcAAQAAAAAAAAABAAAAAQAAAFIAAQAAAAAAAAABAAAAAQAAAABjb21wcmVzc2lvbgBjb21wcmVzc2lvbgABAAAAA2RhdGFXaW5kb3cAYm94MmkAEAAAAAAAAAAAAAAAAwAAAAIAAABkaXNwbGF5V2luZG93AGJveDJpABAAAAAAAAAAAAAAAAMAAAACAAAAbGluZU9yZGVyAGxpbmVPcmRlcgABAAAAAHBpeGVsQXNwZWN0UmF0aW8AZmxvYXQABAAAAAAAgD9zY3JlZW5XaW5kb3dDZW50ZXIAdjJmAAgAAAAAAAAAAAAAAHNjcmVlbldpbmRvd1dpZHRoAGZsb2F0AAQAAAAAAIA/AEEBAAAAAAAAAAAAAEgAAACgQeBCACyAOaA9EEBQQZBCAAAAOQA9gD/QQ0A4oDwgPwBBQEKAQwA2YDzgPrBA8EEAPIA+gEDAQTBDADPAOuA9YECgQeBCACw=' \
EXR_FLOAT='di8xAQIAAABjaGFubmVscwBjaGxpc3QAEwAAAFkAAgAAAAAAAAABAAAAAQAAAABjb21wcmVzc2lvbgBjb21wcmVzc2lvbgABAAAAAGRhdGFXaW5kb3cAYm94MmkAEAAAAAAAAAAAAAAAAgAAAAEAAABkaXNwbGF5V2luZG93AGJveDJpABAAAAAAAAAAAAAAAAIAAAABAAAAbGluZU9yZGVyAGxpbmVPcmRlcgABAAAAAHBpeGVsQXNwZWN0UmF0aW8AZmxvYXQABAAAAAAAgD9zY3JlZW5XaW5kb3dDZW50ZXIAdjJmAAgAAAAAAAAAAAAAAHNjcmVlbldpbmRvd1dpZHRoAGZsb2F0AAQAAAAAAIA/ACUBAAAAAAAAOQEAAAAAAAAAAAAADAAAAAAAAAAAACA/AACgPwEAAAAMAAAAAACMPwAA3D8AABZA' \
EXR_PIZ='di8xAQIAAABjaGFubmVscwBjaGxpc3QASQAAAEEAAQAAAAAAAAABAAAAAQAAAEIAAQAAAAAAAAABAAAAAQAAAEcAAQAAAAAAAAABAAAAAQAAAFIAAQAAAAAAAAABAAAAAQAAAABjb21wcmVzc2lvbgBjb21wcmVzc2lvbgABAAAABGRhdGFXaW5kb3cAYm94MmkAEAAAAAAAAAAAAAAABAAAAAMAAABkaXNwbGF5V2luZG93AGJveDJpABAAAAAAAAAAAAAAAAQAAAADAAAAbGluZU9yZGVyAGxpbmVPcmRlcgABAAAAAHBpeGVsQXNwZWN0UmF0aW8AZmxvYXQABAAAAAAAgD9zY3JlZW5XaW5kb3dDZW50ZXIAdjJmAAgAAAAAAAAAAAAAAHNjcmVlbldpbmRvd1dpZHRoAGZsb2F0AAQAAAAAAIA/AFMBAAAAAAAAAAAAAKAAAAAAM8A64D0wQHBBoEHgQgAsgDlAPaA9EEBQQZBC0EMAAAA5AD2APwBBQD3APyBBYEKgQ9BDQDigPCA/0EAAQUBCgEMANgA8YDzgPrBA8EEwQ9BAEEJQQ4A0QDsAPIA+gEDAQQBDMEMAM8A64D0wQGBAoEHgQgAsgDkAQwAwADqAPQBAMEBwQbBC8EPAOIA5QD3APyBBYEKQQtBDQDigPCA/' \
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

def tiff(width, height, spp, bps, photometric, strips, compression=1, rows_per_strip=None,
         extra=None, colormap=None, tile=None, be=False, sample_format=1, predictor=None,
         pages=1, loop=False):
    """A TIFF file: `strips` are the stored strips (or tiles, with `tile` = (w, h)); the IFD
    is written after the data; `pages` copies of the IFD chained (the last pointing back to
    the first with `loop`)."""
    e = ">" if be else "<"
    out = bytearray(b"MM\x00*" if be else b"II*\x00") + b"\x00" * 4
    offsets = []
    for blob in strips:
        offsets.append(len(out))
        out += blob
        if len(out) % 2:
            out += b"\x00"
    tags = {256: (4, [width]), 257: (4, [height]), 258: (3, [bps] * spp), 259: (3, [compression]),
            262: (3, [photometric]), 277: (3, [spp]), 284: (3, [1]), 339: (3, [sample_format] * spp)}
    if tile:
        tags[322] = (4, [tile[0]])
        tags[323] = (4, [tile[1]])
        tags[324] = (4, offsets)
        tags[325] = (4, [len(b) for b in strips])
    else:
        tags[273] = (4, offsets)
        tags[278] = (4, [rows_per_strip or height])
        tags[279] = (4, [len(b) for b in strips])
    if extra is not None:
        tags[338] = (3, [extra])
    if colormap is not None:
        tags[320] = (3, colormap)
    if predictor:
        tags[317] = (3, [predictor])
    sizes = {3: 2, 4: 4}
    def ifd(next_offset):
        nonlocal out
        entries = []
        for tag in sorted(tags):
            kind, values = tags[tag]
            raw = b"".join(struct.pack(e + ("H" if kind == 3 else "I"), v) for v in values)
            if len(raw) <= 4:
                field = raw + b"\x00" * (4 - len(raw))
            else:
                field = struct.pack(e + "I", len(out))
                out += raw
                if len(out) % 2:
                    out += b"\x00"
            entries.append(struct.pack(e + "HHI", tag, kind, len(values)) + field)
        return entries
    starts = []
    for k in range(pages):
        entries = ifd(0)
        starts.append(len(out))
        out += struct.pack(e + "H", len(entries)) + b"".join(entries) + b"\x00" * 4
    for k in range(pages):
        nxt = starts[k + 1] if k + 1 < pages else (starts[0] if loop else 0)
        struct.pack_into(e + "I", out, starts[k] + 2 + 12 * len(tags), nxt)
    struct.pack_into(e + "I", out, 4, starts[0])
    return bytes(out)

def packbits(data):
    out = b""
    for i in range(0, len(data), 128):
        chunk = data[i:i + 128]
        out += bytes([len(chunk) - 1]) + chunk
    return out

valid["rgb8.tif"] = tiff(5, 3, 3, 8, 2, [bytes(range(30)), bytes(range(30, 45))], rows_per_strip=2)
valid["grey16_packbits.tif"] = tiff(4, 2, 1, 16, 1, [packbits(struct.pack("<8H", *range(0, 8000, 1000)))],
                                    compression=32773)
valid["float_deflate.tif"] = tiff(3, 2, 1, 32, 1, [zlib.compress(struct.pack("<6f", 0.5, -1, 2.25, 1e3, 0, 3))],
                                  compression=8, sample_format=3)
valid["palette4.tif"] = tiff(6, 2, 1, 4, 3, [bytes([0x01, 0x23, 0x45, 0x54, 0x32, 0x10])],
                             colormap=[i * 4369 for i in range(16)] * 2 + [65535 - i * 4369 for i in range(16)])
valid["tiled_rgba.tif"] = tiff(20, 18, 4, 8, 2, [bytes((i * 7 + t) % 256 for i in range(16 * 16 * 4)) for t in range(4)],
                               tile=(16, 16), extra=2)
valid["bits_white.tif"] = tiff(10, 2, 1, 1, 0, [b"\xa5\x80\x0f\x40"])
valid["rgb16_be.tif"] = tiff(2, 2, 3, 16, 2, [struct.pack(">12H", *range(0, 12000, 1000))], be=True)
valid["two_pages.tif"] = tiff(2, 2, 1, 8, 1, [bytes([0, 64, 128, 255])], pages=2)

def lzw(indices, min_size):
    """GIF's variable-length LZW: a clear code first, codes grow to 12 bits, then a clear."""
    clear, end = 1 << min_size, (1 << min_size) + 1
    bits, nbits = 0, 0
    out = bytearray()
    def emit(code, size):
        nonlocal bits, nbits
        bits |= code << nbits
        nbits += size
        while nbits >= 8:
            out.append(bits & 255)
            bits >>= 8
            nbits -= 8
    size = min_size + 1
    table = {bytes([i]): i for i in range(clear)}
    nxt = end + 1
    emit(clear, size)
    w = b""
    for i in indices:
        c = bytes([i])
        if w + c in table:
            w += c
            continue
        emit(table[w], size)
        if nxt < 4096:
            table[w + c] = nxt
            nxt += 1
            if nxt > (1 << size) and size < 12:
                size += 1
        else:
            emit(clear, size)
            table = {bytes([k]): k for k in range(clear)}
            nxt, size = end + 1, min_size + 1
        w = c
    if w:
        emit(table[w], size)
    emit(end, size)
    if nbits:
        out.append(bits & 255)
    data = bytes(out)
    return bytes([min_size]) + b"".join(bytes([len(data[i:i + 255])]) + data[i:i + 255]
                                        for i in range(0, len(data), 255)) + b"\x00"

def gif_frame(left, top, w, h, indices, min_size=2, local=None, interlace=False, gce=None):
    out = b""
    if gce is not None:  # (disposal, delay, transparent index or None)
        disposal, delay, tr = gce
        out += b"!\xf9\x04" + bytes([disposal << 2 | (tr is not None)]) + struct.pack("<H", delay) + bytes([tr or 0, 0])
    flags = (0x80 | (len(local) // 3).bit_length() - 2) if local else 0
    out += b"," + struct.pack("<HHHH", left, top, w, h) + bytes([flags | (0x40 if interlace else 0)])
    if local:
        out += local
    return out + lzw(indices, min_size)

def gif(w, h, frames, palette=None, loop=None, background=0):
    flags = (0x80 | 0x70 | (len(palette) // 3).bit_length() - 2) if palette else 0
    out = b"GIF89a" + struct.pack("<HH", w, h) + bytes([flags, background, 0]) + (palette or b"")
    if loop is not None:
        out += b"!\xff\x0bNETSCAPE2.0\x03\x01" + struct.pack("<H", loop) + b"\x00"
    return out + b"".join(frames) + b";"

four = bytes([0, 0, 0, 255, 0, 0, 0, 255, 0, 255, 255, 255])
valid["static.gif"] = gif(6, 4, [gif_frame(0, 0, 6, 4, [(x + y) % 4 for y in range(4) for x in range(6)])], four)
valid["anim.gif"] = gif(6, 4, [
    gif_frame(0, 0, 6, 4, [(x * y) % 4 for y in range(4) for x in range(6)], gce=(2, 10, 3)),
    gif_frame(1, 1, 4, 3, [x % 2 for x in range(12)], local=bytes([9, 9, 9, 200, 100, 50]),
              min_size=2, interlace=True, gce=(1, 20, None))], four, loop=0)

def ico(entries):
    out = struct.pack("<HHH", 0, 1, len(entries))
    offset = 6 + 16 * len(entries)
    data = b""
    for w, h, bpp, blob in entries:
        out += bytes([w % 256, h % 256, 0, 0]) + struct.pack("<HHII", 1, bpp, len(blob), offset + len(data))
        data += blob
    return out + data

def dib(w, h, rows_bgra, mask_rows):
    info = struct.pack("<IiiHHIIiiII", 40, w, 2 * h, 1, 32, 0, 0, 0, 0, 0, 0)
    return info + b"".join(rows_bgra) + b"".join(m + b"\x00" * (-len(m) % 4) for m in mask_rows)

valid["png_entry.ico"] = ico([(3, 5, 32, valid["rgba8.png"])])
valid["dib_entry.ico"] = ico([(2, 2, 32, dib(2, 2, [bytes(range(8)), bytes(range(8, 16))], [b"\x40", b"\x00"])),
                              (3, 5, 32, valid["rgba8.png"])])
valid["lossless.webp"] = base64.b64decode(os.environ["WEBP_LOSSLESS"])
valid["lossy.webp"] = base64.b64decode(os.environ["WEBP_LOSSY"])
valid["half.exr"] = base64.b64decode(os.environ["EXR_HALF"])
valid["float.exr"] = base64.b64decode(os.environ["EXR_FLOAT"])
valid["piz.exr"] = base64.b64decode(os.environ["EXR_PIZ"])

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
    if ext == "gif":
        limit = len(data) - 1  # a GIF whose trailer byte alone is missing is accepted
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

rgb8t = valid["rgb8.tif"]
bad["tiff_huge_100000x100000.tif"] = tiff(100000, 100000, 3, 8, 2, [b"\x00" * 16])
bad["tiff_300mb_in_16_bytes.tif"] = tiff(10000, 10000, 3, 8, 2, [b"\x00" * 16])
bad["tiff_zero_width.tif"] = tiff(0, 3, 1, 8, 1, [b"\x00" * 3])
bad["tiff_bps7.tif"] = tiff(2, 2, 1, 7, 1, [b"\x00" * 4])
bad["tiff_rgb_4bit.tif"] = tiff(2, 2, 3, 4, 2, [b"\x00" * 6])
one_strip = tiff(2, 2, 1, 8, 1, [bytes([0, 64, 128, 255])])
entry = one_strip.index(struct.pack("<HHI", 273, 4, 1))
bad["tiff_strip_past_end.tif"] = one_strip[:entry + 8] + struct.pack("<I", 10 ** 6) + one_strip[entry + 12:]
bad["tiff_ifd_past_end.tif"] = rgb8t[:4] + struct.pack("<I", 10 ** 6) + rgb8t[8:]
bad["tiff_ifd_loop.tif"] = tiff(2, 2, 1, 8, 1, [bytes([0, 64, 128, 255])], pages=2, loop=True)
bad["tiff_compression_12345.tif"] = tiff(2, 2, 1, 8, 1, [b"\x00" * 4], compression=12345)
bad["tiff_tile_zero.tif"] = tiff(20, 18, 1, 8, 1, [b"\x00" * 4], tile=(0, 16))
bad["tiff_cmyk.tif"] = tiff(2, 2, 4, 8, 5, [b"\x00" * 16])
bad["tiff_lzw_garbage.tif"] = tiff(8, 8, 1, 8, 1, [b"\xff" * 20], compression=5)
bad["tiff_deflate_garbage.tif"] = tiff(8, 8, 1, 8, 1, [b"garbage!" * 3], compression=8)
bad["tiff_strips_of_nothing.tif"] = tiff(4, 100000, 1, 8, 1, [b"\x00"], rows_per_strip=1)
bad["tiff_three_extra_samples.tif"] = tiff(2, 2, 6, 8, 2, [b"\x00" * 24])

bad["gif_huge_screen.gif"] = gif(65535, 65535, [gif_frame(0, 0, 1, 1, [0])], four)
bad["gif_no_colour_table.gif"] = gif(2, 2, [gif_frame(0, 0, 2, 2, [0, 1, 2, 3])])
bad["gif_zero_frame.gif"] = gif(2, 2, [gif_frame(0, 0, 0, 0, [])], four)
bad["gif_no_frames.gif"] = gif(2, 2, [], four)
bad["gif_zero_screen.gif"] = gif(0, 0, [gif_frame(0, 0, 1, 1, [0])], four)
bad["gif_lzw_garbage.gif"] = gif(4, 4, [gif_frame(0, 0, 4, 4, [0] * 16)[:-8] + b"\x05\xff\xff\xff\xff\xff\x00"], four)
bad["gif_code_size_12.gif"] = gif(2, 2, [gif_frame(0, 0, 2, 2, [0, 1, 2, 3])[:10] + b"\x0c\x02\xff\xff\x00"], four)
bad["gif_short_frame.gif"] = gif(4, 4, [gif_frame(0, 0, 4, 4, [1] * 5)], four)

bad["ico_entry_past_end.ico"] = valid["png_entry.ico"][:14] + struct.pack("<II", 100, 10 ** 6) + valid["png_entry.ico"][22:]
bad["ico_entry_garbage.ico"] = ico([(2, 2, 32, b"\x13\x00\x00\x00" + b"\x00" * 60)])
bad["ico_dib_odd_height.ico"] = ico([(2, 2, 32, struct.pack("<IiiHHIIiiII", 40, 2, 3, 1, 32, 0, 0, 0, 0, 0, 0) + b"\x00" * 40)])
bad["ico_dib_huge.ico"] = ico([(0, 0, 32, struct.pack("<IiiHHIIiiII", 40, 100000, 200000, 1, 32, 0, 0, 0, 0, 0, 0) + b"\x00" * 40)])
bad["ico_png_entry_cut.ico"] = ico([(3, 5, 32, valid["rgba8.png"][:-20])])
bad["ico_dib_truncated_mask.ico"] = ico([(4, 4, 24, struct.pack("<IiiHHIIiiII", 40, 4, 8, 1, 24, 0, 0, 0, 0, 0, 0) + b"\x00" * 48)])

lossy = bytearray(valid["lossy.webp"])
lossy[30:40] = b"\xff" * 10
bad["webp_vp8_garbage.webp"] = bytes(lossy)
lossless = bytearray(valid["lossless.webp"])
lossless[21:] = b"\x00" * (len(lossless) - 21)
bad["webp_vp8l_zeros.webp"] = bytes(lossless)
bad["webp_riff_only.webp"] = b"RIFF\x04\x00\x00\x00WEBP"

def exr_patch_window(data, box):
    key = b"dataWindow\x00box2i\x00" + struct.pack("<I", 16)
    i = data.index(key) + len(key)
    return data[:i] + struct.pack("<4i", *box) + data[i + 16:]

half_exr = valid["half.exr"]
bad["exr_huge_window.exr"] = exr_patch_window(half_exr, (0, 0, 99999, 99999))
bad["exr_inverted_window.exr"] = exr_patch_window(half_exr, (5, 5, 0, 0))
bad["exr_version_9.exr"] = half_exr[:4] + b"\x09" + half_exr[5:]
# (Chunk offsets that point nowhere are not in this list: OpenEXRCore rebuilds the offset
# table by walking the chunks, and such a file decodes to its pixels.)

for name, data in bad.items():
    with open(os.path.join(bad_dir, name), "wb") as f:
        f.write(data)
print(f"make-bad-corpus: {len(valid)} valid and {len(bad)} bad files", file=sys.stderr)
PY
# Replace the previous corpus in one step.
rm -rf "$out/valid" "$out/bad"
mv "$tmp/valid" "$tmp/bad" "$out/"
