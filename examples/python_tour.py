#!/usr/bin/env python3
"""A tour of the Python module, cell by cell (# %% cells open as a notebook in editors that
know them). Writes its pictures, and a contact sheet of them all, into OUT_DIR.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python_tour.py out/python
"""

# %% Set-up: a photograph from scikit-image's samples, as an RGB uint8 array.
import sys
from pathlib import Path

import numpy as np
from skimage import data

import viscomp
from viscomp import imgproc as ip

out = Path(sys.argv[1] if len(sys.argv) > 1 else "out/python")
out.mkdir(parents=True, exist_ok=True)
photo = ip.resize(data.astronaut(), (320, 320), interp="area")  # H×W×3, RGB
pictures = {"photo": photo}

# %% Grey, smoothing and edges: the image is read in place, each result is a new array.
grey = ip.rgb_to_grey(photo)
soft = ip.gaussian_blur(grey, 1.5)
pictures["canny"] = ip.canny(soft, 40, 120)

# %% Thresholds and morphology: Otsu's level, then an opening with a disc.
level = ip.otsu_threshold(soft)
mask = ip.threshold(soft, level, 255)
pictures["otsu + open"] = ip.morphology(mask, "open", ip.disk(3))

# %% Connected components with statistics, as cv2.connectedComponentsWithStats.
n, labels, stats, centroids = ip.connected_components(pictures["otsu + open"])
big = stats[1:, 4].argsort()[::-1][:3] + 1
print(f"{n - 1} components; the largest {[int(stats[i, 4]) for i in big]} pixels")
pictures["components"] = ip.label_colours(labels)

# %% Hough lines on the edges, drawn with NumPy (the array is ours to write).
lines = ip.hough_lines(pictures["canny"], 1, np.pi / 180, 80)
drawn = photo.copy()
for rho, theta, votes in lines[:8]:
    c, s = np.cos(theta), np.sin(theta)
    t = np.linspace(-400, 400, 1600)
    x, y = (rho * c - t * s).astype(int), (rho * s + t * c).astype(int)
    for dx in (-1, 0, 1):  # three pixels wide, to survive the contact sheet's halving
        keep = (x + dx >= 0) & (x + dx < 320) & (y >= 0) & (y < 320)
        drawn[y[keep], x[keep] + dx] = (255, 40, 40)
pictures["hough lines"] = drawn

# %% Colour: hue from HSV as a grey picture, and a geometric warp.
hsv = ip.convert_colour(photo, "rgb", "hsv")
pictures["hue"] = ip.stretch(ip.extract_channel(hsv, 0))  # 0..180 stretched to 0..255
pictures["rotate 20°"] = ip.rotate(photo, 20)

# %% Rendering: a scene dict through the software OpenGL pipeline.
pictures["render"] = viscomp.render({"objects": [{"shape": "teapot"}]}, width=320, height=320, samples=4)

# %% Every picture to a file, and a contact sheet of 160×160 tiles.
tiles = []
for name, img in pictures.items():
    viscomp.io.write_image(str(out / (name.replace(" ", "_").replace("°", "") + ".png")), img)
    rgb = img if img.ndim == 3 else ip.grey_to_rgb(img)
    tiles.append(ip.resize(rgb, (160, 160), interp="area"))
rows = [np.hstack(tiles[i : i + 4]) for i in range(0, len(tiles), 4)]
viscomp.io.write_image(str(out / "contact_sheet.png"), np.vstack(rows))
print(f"{len(pictures)} pictures and contact_sheet.png in {out}")
