"""Pillow (python3-pil 9.4) as the second oracle of the io tests (pillow_test.cpp).

  pillow_oracle.py read OUT.json FILE...   Pillow decodes each file: every frame (GIF, TIFF
                                           pages) or every size (ICO) is dumped next to the
                                           file as FILE.<k>.raw, and a summary goes to OUT.json
  pillow_oracle.py write DIR               Pillow writes files of known content into DIR and
                                           dumps its own decoding of them the same way
                                           (DIR/manifest.json), plus the EXIF values it wrote

Frames are dumped as RGBA bytes, except 16-bit and float grey (raw I;16 / F samples).
Only the standard library and Pillow are used.
"""
import json
import os
import sys

from PIL import Image, ImageOps, TiffImagePlugin


def dump(im, path):
    """Writes one decoded frame; returns (mode written, width, height)."""
    if im.mode in ("I;16", "I;16L", "F"):
        data = im.tobytes()
        mode = im.mode
    elif im.mode == "I;16B":
        data = im.tobytes("raw", "I;16")
        mode = "I;16"
    else:
        data = im.convert("RGBA").tobytes()
        mode = "RGBA"
    with open(path, "wb") as f:
        f.write(data)
    return mode, im.size[0], im.size[1]


def describe(path):
    im = Image.open(path)
    entry = {"file": path, "format": im.format, "mode": im.mode, "frames": []}
    if im.format == "ICO":
        sizes = sorted(im.info["sizes"])
        entry["sizes"] = [list(s) for s in sizes]
        for k, s in enumerate(sizes):
            im.size = s
            im.load()
            mode, w, h = dump(im, f"{path}.{k}.raw")
            entry["frames"].append({"raw": f"{path}.{k}.raw", "mode": mode, "size": [w, h]})
        return entry
    n = getattr(im, "n_frames", 1)
    entry["loop"] = im.info.get("loop")
    for k in range(n):
        im.seek(k)
        im.load()
        mode, w, h = dump(im, f"{path}.{k}.raw")
        entry["frames"].append({"raw": f"{path}.{k}.raw", "mode": mode, "size": [w, h],
                                "duration": im.info.get("duration")})
    return entry


def pattern(w, h, mode, colours=None, seed=0):
    """A deterministic picture; with `colours`, a palette picture of that many colours."""
    im = Image.new(mode, (w, h))
    px = im.load()
    for y in range(h):
        for x in range(w):
            k = (x * 7 + y * 13 + seed * 5) % (colours or 256)
            if mode == "RGBA":
                px[x, y] = ((k * 37) % 256, (k * 91 + 40) % 256, (k * 53) % 256,
                            0 if (x + y + seed) % 6 == 0 else 255)
            elif mode == "RGB":
                px[x, y] = ((k * 37) % 256, (k * 91 + 40) % 256, (k * 53) % 256)
            elif mode in ("L", "P"):
                px[x, y] = k
            elif mode == "I;16":
                px[x, y] = (x * 4099 + y * 977 + seed) % 65536
            elif mode == "F":
                px[x, y] = (x - 3.25) * 0.5 + y * y / 7.0
            elif mode == "1":
                px[x, y] = 255 if (x * y + x) % 3 else 0
    return im


def write(out):
    files = []

    def save(im, name, **kw):
        path = os.path.join(out, name)
        im.save(path, **kw)
        files.append(path)

    # GIF: an animation of partly transparent frames that Pillow crops to what changes
    # (sub-rectangles and disposal), an interlaced palette picture with a transparent index.
    frames = [pattern(24, 16, "RGBA", colours=40, seed=s) for s in range(3)]
    frames[1].paste((0, 0, 0, 0), (4, 4, 12, 10))
    save(frames[0], "anim.gif", save_all=True, append_images=frames[1:],
         duration=[70, 120, 200], loop=2, disposal=2)
    frames = [pattern(24, 16, "RGB", colours=30, seed=s) for s in range(3)]
    for f in frames[1:]:
        f.paste((255, 0, 0), (2, 3, 9, 7))
    save(frames[0], "anim_opaque.gif", save_all=True, append_images=frames[1:],
         duration=100, loop=0)
    p = pattern(33, 21, "P", colours=64)
    p.putpalette([(i * 4) % 256 if c == 0 else (255 - i * 3) % 256 if c == 1 else i for i in range(64) for c in range(3)])
    save(p, "interlaced.gif", interlace=True, transparency=5)
    # ICO: PNG entries (Pillow's default) and BMP entries.
    icon = pattern(64, 64, "RGBA", seed=2)
    save(icon, "png.ico", sizes=[(16, 16), (32, 32), (64, 64)])
    save(icon, "bmp.ico", sizes=[(16, 16), (48, 48)], bitmap_format="bmp")
    # TIFF: palette, 1-bit (Group 4 fax), 16-bit, float, RGBA (unassociated alpha).
    save(p.convert("RGB").quantize(16), "pal.tif", compression="tiff_lzw")
    save(pattern(37, 9, "1"), "bits.tif", compression="group4")
    save(pattern(19, 7, "I;16"), "grey16.tif", compression="tiff_adobe_deflate")
    save(pattern(19, 7, "F"), "float.tif")
    save(pattern(19, 7, "RGBA", seed=4), "rgba.tif", compression="packbits")
    # WebP lossless with alpha.
    save(pattern(20, 14, "RGBA", seed=1), "alpha.webp", lossless=True, exact=True)
    # EXIF: a photograph's tags, rotated 90 degrees (orientation 6).
    exif = Image.Exif()
    exif[0x010F] = "Canon"
    exif[0x0110] = "EOS 5D"
    exif[0x0112] = 6
    R = TiffImagePlugin.IFDRational
    exif[0x8769] = {0x829A: R(1, 125), 0x829D: R(28, 10), 0x8827: 400, 0x920A: R(35, 1)}
    exif[0x8825] = {1: "S", 2: (R(33, 1), R(52, 1), R(3000, 100)), 3: "E",
                    4: (R(151, 1), R(12, 1), R(36, 1)), 5: b"\x00", 6: R(585, 10)}
    photo = pattern(12, 8, "RGB", seed=3)
    save(photo, "exif.jpg", exif=exif, quality=95)
    save(photo, "exif.webp", exif=exif, lossless=True)
    entries = [describe(f) for f in files]
    # Pillow's upright version of the photograph (exif_transpose), for the orientation check.
    upright = ImageOps.exif_transpose(Image.open(os.path.join(out, "exif.webp")))
    mode, w, h = dump(upright, os.path.join(out, "exif.webp.upright.raw"))
    manifest = {"files": entries,
                "upright_webp": {"raw": os.path.join(out, "exif.webp.upright.raw"), "size": [w, h],
                                 "mode": mode},
                "exif": {"make": "Canon", "model": "EOS 5D", "orientation": 6,
                         "exposure_time_s": 1 / 125, "f_number": 2.8, "iso": 400,
                         "focal_length_mm": 35, "gps_latitude_deg": -(33 + 52 / 60 + 30 / 3600),
                         "gps_longitude_deg": 151 + 12 / 60 + 36 / 3600, "gps_altitude_m": 58.5}}
    with open(os.path.join(out, "manifest.json"), "w") as f:
        json.dump(manifest, f)


def main():
    if sys.argv[1] == "read":
        with open(sys.argv[2], "w") as f:
            json.dump([describe(p) for p in sys.argv[3:]], f)
    elif sys.argv[1] == "write":
        write(sys.argv[2])
    else:
        sys.exit("usage: pillow_oracle.py read OUT.json FILE... | write DIR")


if __name__ == "__main__":
    main()
