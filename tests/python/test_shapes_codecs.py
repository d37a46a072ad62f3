# Contours, circles, alpha conversions and the study codecs from Python, held to cv2 as the
# C++ tests hold them (the same results exactly), and to their own round trips.
import cv2
import numpy as np
import pytest

import viscomp
from viscomp import imgproc
from viscomp.io import compression


def blobs(h=61, w=83, seed=3):
    """A binary mask with nested blobs and holes, touching the border."""
    rng = np.random.default_rng(seed)
    m = (rng.random((h, w)) > 0.55).astype(np.uint8) * 255
    m[10:40, 10:50] = 255
    m[15:35, 15:45] = 0
    m[20:30, 20:40] = 255
    return m


@pytest.mark.parametrize("mode,cv_mode", [("external", cv2.RETR_EXTERNAL), ("list", cv2.RETR_LIST),
                                          ("ccomp", cv2.RETR_CCOMP), ("tree", cv2.RETR_TREE)])
@pytest.mark.parametrize("method,cv_method", [("none", cv2.CHAIN_APPROX_NONE),
                                              ("simple", cv2.CHAIN_APPROX_SIMPLE)])
def test_find_contours_equals_cv2(mode, cv_mode, method, cv_method):
    m = blobs()
    ours, hier = imgproc.find_contours(m, mode, method)
    theirs, cv_hier = cv2.findContours(m, cv_mode, cv_method)
    assert len(ours) == len(theirs)
    for a, b in zip(ours, theirs):
        np.testing.assert_array_equal(a, b.reshape(-1, 2))
    np.testing.assert_array_equal(hier, cv_hier.reshape(-1, 4))


def test_contour_measures_equal_cv2():
    contours, _ = imgproc.find_contours(blobs(), "list", "simple")
    c = max(contours, key=len)
    cv_c = c.reshape(-1, 1, 2)
    assert imgproc.contour_area(c) == cv2.contourArea(cv_c)
    assert imgproc.contour_area(c, oriented=True) == cv2.contourArea(cv_c, oriented=True)
    assert imgproc.arc_length(c, True) == cv2.arcLength(cv_c, True)
    assert imgproc.bounding_rect(c) == cv2.boundingRect(cv_c)
    for pt in [(25.0, 25.0), (0.0, 0.0), (12.5, 30.0)]:
        assert imgproc.point_polygon_test(c, pt, True) == pytest.approx(
            cv2.pointPolygonTest(cv_c, pt, True), abs=1e-9)
    with pytest.raises(viscomp.ArgumentError):
        imgproc.contour_area(np.zeros((3, 3)))


def test_hough_circles_equal_cv2():
    img = np.full((97, 131), 30, np.uint8)
    cv2.circle(img, (40, 45), 20, 220, -1)
    cv2.circle(img, (95, 50), 28, 180, 3)
    ours = imgproc.hough_circles(img, "gradient", 1.0, 20, param1=100, param2=15)
    theirs = cv2.HoughCircles(img, cv2.HOUGH_GRADIENT, 1.0, 20, param1=100, param2=15)
    assert theirs is not None and len(ours) == theirs.shape[1]
    np.testing.assert_array_equal(ours[:, :3], theirs[0])


def test_premultiply_and_back():
    c, a = np.meshgrid(np.arange(256, dtype=np.uint8), np.arange(256, dtype=np.uint8))
    rgba = np.dstack([c, c, c, a])
    p = imgproc.premultiply(rgba)
    exact = (c.astype(np.int64) * a + 127) // 255
    np.testing.assert_array_equal(p[..., 0], exact)
    np.testing.assert_array_equal(p[..., 3], a)
    np.testing.assert_array_equal(imgproc.unpremultiply(rgba),
                                  cv2.cvtColor(rgba, cv2.COLOR_mRGBA2RGBA))


@pytest.mark.parametrize("method", ["rle", "huffman", "lzw"])
def test_study_codecs_round_trip(method, rgb):
    data = rgb.tobytes() + bytes(range(256)) + b"a" * 1000
    coded = compression.encode(method, data)
    assert compression.decode(method, coded) == data
    # RLE has no length: cut between pairs it is shorter data; cut inside a pair it is an error.
    cut = b"\x01\xc5" if method == "rle" else coded[: len(coded) // 2]
    with pytest.raises(viscomp.FormatError):
        compression.decode(method, cut)
    with pytest.raises(viscomp.ArgumentError):
        compression.encode("zip", data)


def test_jpeg_study_decodes_in_cv2(rgb):
    jpg = compression.jpeg_study_encode(rgb, 60)
    back = cv2.imdecode(np.frombuffer(jpg, np.uint8), cv2.IMREAD_COLOR)[..., ::-1]
    assert back.shape == rgb.shape
    assert cv2.PSNR(back, rgb) > 25
    assert compression.quant_table(False, 50)[0, 0] == 16
    block = np.arange(64, dtype=np.float32).reshape(8, 8) - 32
    np.testing.assert_allclose(compression.dct8x8(block), cv2.dct(block), atol=1e-3)
    np.testing.assert_allclose(compression.idct8x8(compression.dct8x8(block)), block, atol=1e-3)
