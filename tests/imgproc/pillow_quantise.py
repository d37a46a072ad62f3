"""Pillow (python3-pil 9.4) as the oracle of the colour-reduction tests (colour_reduction_test.cpp).

  pillow_quantise.py CASES.json

CASES.json is a list of cases, each one of
  {"kind": "median_cut", "image": PNG, "colours": N, "out": PREFIX}
      Image.quantize(N, method=MEDIANCUT) without dithering: PREFIX.pal gets the palette
      (RGB bytes; entries past the colours used may follow) and PREFIX.idx the indices (a byte a pixel)
  {"kind": "floyd_steinberg", "image": PNG, "palette": [[r, g, b], ...], "out": PREFIX}
      Image.quantize(palette=P, dither=FLOYDSTEINBERG): PREFIX.idx gets the indices
Only the standard library and Pillow are used.
"""
import json
import sys

from PIL import Image


def main():
    with open(sys.argv[1]) as f:
        cases = json.load(f)
    for case in cases:
        im = Image.open(case["image"]).convert("RGB")
        if case["kind"] == "median_cut":
            q = im.quantize(case["colours"], method=Image.Quantize.MEDIANCUT,
                            dither=Image.Dither.NONE)
            with open(case["out"] + ".pal", "wb") as f:
                f.write(bytes(q.getpalette("RGB")))
        else:
            flat = [v for c in case["palette"] for v in c]
            p = Image.new("P", (1, 1))
            p.putpalette(flat)
            q = im.quantize(palette=p, dither=Image.Dither.FLOYDSTEINBERG)
        with open(case["out"] + ".idx", "wb") as f:
            f.write(q.tobytes())


if __name__ == "__main__":
    main()
