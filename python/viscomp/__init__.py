"""viscomp: image processing, image files and software OpenGL rendering on NumPy arrays.

Images are NumPy arrays of shape H×W or H×W×C (C = 1..4) and dtype uint8, uint16, int16 or
float32, channels in RGB(A) order (cv2 uses BGR: see bgr_to_rgb / rgb_to_bgr and the
bgr=True keywords). Arrays go in without a copy whenever their pixels are interleaved with
no gaps; results are new arrays that own viscomp's image buffers.

    import viscomp
    img = viscomp.io.read_image("photo.jpg")
    grey = viscomp.imgproc.rgb_to_grey(img)
    edges = viscomp.imgproc.canny(viscomp.imgproc.gaussian_blur(grey, 1.5), 50, 150)
    viscomp.io.write_image("edges.png", edges)

Submodules mirror the C++ namespaces: viscomp.io (and viscomp.io.compression), viscomp.imgproc,
viscomp.scene.
"""

import sys as _sys

from . import _viscomp
from ._viscomp import (  # noqa: F401
    ArgumentError,
    DTypeError,
    Error,
    FormatError,
    IoError,
    LimitError,
    UnsupportedError,
    __version__,
    bgr_to_rgb,
    rgb_to_bgr,
    set_threads,
    threads,
)

# The extension's submodules, importable as `import viscomp.imgproc` and `from viscomp.io
# import read_image`.
io = _viscomp.io
imgproc = _viscomp.imgproc
scene = _viscomp.scene
for _name in ("io", "imgproc", "scene"):
    _sys.modules[__name__ + "." + _name] = getattr(_viscomp, _name)
_sys.modules[__name__ + ".io.compression"] = _viscomp.io.compression
del _name


def render(scene_description, **options):
    """viscomp.scene.render: renders a scene dict, JSON text or .json file to an RGB array."""
    return scene.render(scene_description, **options)


__all__ = [
    "Error", "ArgumentError", "IoError", "FormatError", "UnsupportedError", "LimitError",
    "DTypeError", "set_threads", "threads", "bgr_to_rgb", "rgb_to_bgr", "render", "io",
    "imgproc", "scene", "__version__",
]
