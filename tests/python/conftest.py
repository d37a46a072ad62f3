# Shared pictures of the Python tests: small (CI time), structured (edges, flat areas and
# gradients, so that edge detectors and thresholds have something to find), deterministic.
import numpy as np
import pytest


def scene(h=60, w=80, c=3, seed=0):
    """An RGB uint8 picture: a colour gradient, a bright rectangle, a dark disc, mild noise."""
    rng = np.random.default_rng(seed)
    y, x = np.mgrid[0:h, 0:w]
    img = np.empty((h, w, 3), np.float64)
    img[..., 0] = 40 + 150 * x / w
    img[..., 1] = 60 + 120 * y / h
    img[..., 2] = 100 + 50 * np.sin(x / 7.0)
    img[h // 6 : h // 2, w // 8 : w // 2] = (230, 220, 200)
    img[(x - 0.65 * w) ** 2 + (y - 0.6 * h) ** 2 < (0.2 * h) ** 2] = (20, 30, 25)
    img += rng.normal(0, 3, img.shape)
    out = np.clip(np.rint(img), 0, 255).astype(np.uint8)
    return out[..., :c] if c <= 3 else np.dstack([out, np.full((h, w), 200, np.uint8)])


def as_dtype(img, dtype):
    """The picture in another dtype, over that dtype's range (float32: 0..1)."""
    dtype = np.dtype(dtype)
    if dtype == np.uint8:
        return img
    if dtype == np.uint16:
        return img.astype(np.uint16) * 257
    if dtype == np.int16:
        return (img.astype(np.int16) - 128) * 100
    return img.astype(np.float32) / 255


@pytest.fixture
def rgb():
    return scene()


@pytest.fixture
def grey():
    import cv2

    return cv2.cvtColor(scene(), cv2.COLOR_RGB2GRAY)
