# viscomp.imgproc against cv2 on the same arrays, with the C++ oracle tests' tolerances
# (exact for integer images unless a comment says why). cv2's channel order is BGR: the
# channel-blind operations take the same array, the colour ones cv2's RGB codes.
import cv2
import numpy as np
import pytest

from viscomp import imgproc as ip
from conftest import as_dtype, scene


def test_rgb_to_grey_equals_cvtcolor(rgb):
    np.testing.assert_array_equal(ip.rgb_to_grey(rgb), cv2.cvtColor(rgb, cv2.COLOR_RGB2GRAY))
    bgr = np.ascontiguousarray(rgb[..., ::-1])
    np.testing.assert_array_equal(ip.rgb_to_grey(bgr, bgr=True), cv2.cvtColor(bgr, cv2.COLOR_BGR2GRAY))


@pytest.mark.parametrize("space,code", [("hsv", cv2.COLOR_RGB2HSV), ("ycrcb", cv2.COLOR_RGB2YCrCb), ("xyz", cv2.COLOR_RGB2XYZ)])
def test_convert_colour_equals_cvtcolor(rgb, space, code):
    # tests/imgproc/colour_test.cpp: u8 HSV within 1 (hue rounding), the others exact.
    d = np.abs(ip.convert_colour(rgb, "rgb", space).astype(int) - cv2.cvtColor(rgb, code).astype(int))
    assert d.max() <= (1 if space == "hsv" else 0)


@pytest.mark.parametrize("dtype", [np.uint8, np.uint16, np.int16, np.float32])
def test_gaussian_blur_equals_opencv(rgb, dtype):
    a = as_dtype(rgb, dtype)
    ours = ip.gaussian_blur(a, 1.7)
    theirs = cv2.GaussianBlur(a, (0, 0), 1.7)
    if dtype == np.float32:  # tests/imgproc/gaussian_test.cpp: float sums in another order
        np.testing.assert_allclose(ours, theirs, rtol=1e-4, atol=1e-6)
    elif dtype == np.uint8:  # OpenCV's fixed-point path, bit for bit
        np.testing.assert_array_equal(ours, theirs)
    else:
        # 16-bit images are blurred with float weights (vc/imgproc/gaussian.hpp); OpenCV 4.6
        # blurs uint16 in fixed point (ufixedpoint32 weights), int16 in float summed in
        # another order: results within 1 (about 5 % of uint16 pixels differ by 1). The C++
        # suite holds only uint8 (bit for bit) and float32 to OpenCV.
        d = np.abs(ours.astype(np.int32) - theirs.astype(np.int32))
        assert d.max() <= 1
    np.testing.assert_array_equal(ip.gaussian_blur(rgb, 0, 5), cv2.GaussianBlur(rgb, (5, 5), 0))


@pytest.mark.parametrize("k", [3, 5])
def test_median_blur_equals_opencv(rgb, k):
    np.testing.assert_array_equal(ip.median_blur(rgb, k), cv2.medianBlur(rgb, k))
    f = as_dtype(rgb, np.float32)
    np.testing.assert_array_equal(ip.median_blur(f, k), cv2.medianBlur(f, k))


@pytest.mark.parametrize(
    "mode,code",
    [("binary", cv2.THRESH_BINARY), ("binary_inv", cv2.THRESH_BINARY_INV), ("trunc", cv2.THRESH_TRUNC),
     ("tozero", cv2.THRESH_TOZERO), ("tozero_inv", cv2.THRESH_TOZERO_INV)],
)
def test_threshold_equals_opencv(grey, mode, code):
    np.testing.assert_array_equal(ip.threshold(grey, 117, 200, mode=mode), cv2.threshold(grey, 117, 200, code)[1])
    f = as_dtype(grey, np.float32)
    np.testing.assert_array_equal(ip.threshold(f, 0.4, 1.0, mode), cv2.threshold(f, 0.4, 1.0, code)[1])


def test_otsu_equals_opencv(grey):
    assert ip.otsu_threshold(grey) == cv2.threshold(grey, 0, 255, cv2.THRESH_OTSU)[0]


@pytest.mark.parametrize(
    "interp,code",
    [("nearest", cv2.INTER_NEAREST), ("linear", cv2.INTER_LINEAR), ("cubic", cv2.INTER_CUBIC),
     ("lanczos4", cv2.INTER_LANCZOS4), ("area", cv2.INTER_AREA)],
)
def test_resize_equals_opencv(rgb, interp, code):
    for size in [(37, 23), (131, 97)]:
        np.testing.assert_array_equal(ip.resize(rgb, size, interp=interp), cv2.resize(rgb, size, interpolation=code))
    u16 = as_dtype(rgb, np.uint16)
    np.testing.assert_array_equal(ip.resize(u16, (37, 23), interp), cv2.resize(u16, (37, 23), interpolation=code))


def test_canny_equals_opencv(grey):
    src = cv2.GaussianBlur(grey, (0, 0), 1.0)
    theirs = cv2.Canny(src, 40, 120)
    assert np.count_nonzero(theirs) > 50
    np.testing.assert_array_equal(ip.canny(src, 40, 120), theirs)
    np.testing.assert_array_equal(ip.canny(src, 40, 120, l2=True), cv2.Canny(src, 40, 120, L2gradient=True))


def test_derivatives_equal_opencv(grey):
    np.testing.assert_array_equal(ip.sobel(grey, 1, 0, dtype="int16"), cv2.Sobel(grey, cv2.CV_16S, 1, 0))
    np.testing.assert_array_equal(ip.sobel(grey, 0, 1, 5), cv2.Sobel(grey, cv2.CV_32F, 0, 1, ksize=5))
    np.testing.assert_array_equal(ip.scharr(grey, 1, 0, dtype=np.int16), cv2.Scharr(grey, cv2.CV_16S, 1, 0))
    np.testing.assert_array_equal(ip.laplacian(grey, 3, dtype=np.int16), cv2.Laplacian(grey, cv2.CV_16S, ksize=3))


def test_box_and_correlate_equal_opencv(rgb):
    np.testing.assert_array_equal(ip.box_filter(rgb, 5, 3), cv2.blur(rgb, (5, 3)))
    k = np.array([[0, -1, 0], [-1, 5, -1], [0, -1, 0]], np.float32)
    np.testing.assert_array_equal(ip.correlate(rgb, k), cv2.filter2D(rgb, -1, k))


def test_bilateral_equals_opencv(rgb):
    np.testing.assert_array_equal(ip.bilateral_filter(rgb, 5, 30, 5), cv2.bilateralFilter(rgb, 5, 30, 5))


def test_point_ops_and_histograms(grey, rgb):
    np.testing.assert_array_equal(ip.negate(rgb), 255 - rgb)
    np.testing.assert_array_equal(ip.equalize_hist(grey), cv2.equalizeHist(grey))
    h = ip.histogram(rgb, 256)
    assert h.shape == (3, 256) and h.dtype == np.uint64
    for c in range(3):
        np.testing.assert_array_equal(h[c], cv2.calcHist([rgb], [c], None, [256], [0, 256])[:, 0].astype(np.uint64))
    np.testing.assert_array_equal(ip.histogram(grey, 8, cumulative=True)[0][-1], grey.size)
    lo, hi = (30, 40, 50), (200, 210, 220)
    np.testing.assert_array_equal(ip.in_range(rgb, lo, hi), cv2.inRange(rgb, lo, hi))
    r, g, b = ip.split_channels(rgb)
    np.testing.assert_array_equal(ip.merge_channels([r, g, b]), rgb)
    np.testing.assert_array_equal(ip.clahe(grey, 2.0, 4, 4), cv2.createCLAHE(2.0, (4, 4)).apply(grey))


def test_geometry_equals_opencv(rgb):
    np.testing.assert_array_equal(ip.flip(rgb, "vertical"), cv2.flip(rgb, 0))
    m = cv2.getRotationMatrix2D((30.5, 20.0), 17.0, 0.9)
    np.testing.assert_array_equal(ip.warp_affine(rgb, m, (70, 50)), cv2.warpAffine(rgb, m, (70, 50)))
    h = np.array([[1.0, 0.1, 3], [0.05, 0.9, -2], [1e-3, 2e-3, 1]])
    np.testing.assert_array_equal(ip.warp_perspective(rgb, h), cv2.warpPerspective(rgb, h, (80, 60)))
    y, x = np.mgrid[0:40, 0:50].astype(np.float32)
    mx, my = x * 1.3 + 0.25, y * 0.9 + 2.5
    np.testing.assert_array_equal(ip.remap(rgb, mx, my), cv2.remap(rgb, mx, my, cv2.INTER_LINEAR))


def test_morphology_equals_opencv(grey):
    mask = cv2.threshold(grey, 120, 255, cv2.THRESH_BINARY)[1]
    se = ip.structuring_element("ellipse", 5, 5)
    np.testing.assert_array_equal(se, cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (5, 5)))
    for op, code in [("erode", cv2.MORPH_ERODE), ("open", cv2.MORPH_OPEN), ("gradient", cv2.MORPH_GRADIENT), ("tophat", cv2.MORPH_TOPHAT)]:
        np.testing.assert_array_equal(ip.morphology(grey, op, se), cv2.morphologyEx(grey, code, se))
    np.testing.assert_array_equal(ip.dilate(mask, 3, 2), cv2.dilate(mask, np.ones((3, 3), np.uint8), iterations=2))


def test_connected_components_equal_opencv():
    rng = np.random.default_rng(3)
    mask = (rng.random((40, 57)) > 0.6).astype(np.uint8) * 255
    for conn in (4, 8):
        n, labels, stats, cents = ip.connected_components(mask, conn)
        tn, tl, ts, tc = cv2.connectedComponentsWithStats(mask, connectivity=conn)
        assert n == tn
        np.testing.assert_array_equal(labels, tl)
        np.testing.assert_array_equal(stats, ts)
        np.testing.assert_allclose(cents, tc, rtol=1e-12)
    assert ip.label_colours(labels).shape == (40, 57, 3)


def test_hough_lines_equal_opencv():
    img = np.zeros((64, 80), np.uint8)
    cv2.line(img, (5, 10), (75, 50), 255)
    cv2.line(img, (40, 0), (40, 63), 255)
    ours = ip.hough_lines(img, 1, np.pi / 180, 30)
    theirs = cv2.HoughLinesWithAccumulator(img, 1, np.pi / 180, 30)[:, 0, :]
    np.testing.assert_array_equal(ours, theirs)
    segs = ip.hough_lines_p(img, 1, np.pi / 180, 20, min_length=10, max_gap=2)
    np.testing.assert_array_equal(segs, cv2.HoughLinesP(img, 1, np.pi / 180, 20, minLineLength=10, maxLineGap=2)[:, 0, :])


def test_match_template_equals_opencv(grey):
    t = grey[20:32, 30:46].copy()
    ours = ip.match_template(grey, t, "ccoeff_normed")
    theirs = cv2.matchTemplate(grey, t, cv2.TM_CCOEFF_NORMED)
    # tests/imgproc/template_match_test.cpp: normed scores agree to 1e-4 (float sums).
    np.testing.assert_allclose(ours, theirs, atol=1e-4)
    assert np.unravel_index(np.argmax(ours), ours.shape) == (20, 30)


def test_more_thresholds_equal_opencv(grey):
    assert ip.triangle_threshold(grey) == cv2.threshold(grey, 0, 255, cv2.THRESH_TRIANGLE)[0]
    for method, code in [("mean", cv2.ADAPTIVE_THRESH_MEAN_C), ("gaussian", cv2.ADAPTIVE_THRESH_GAUSSIAN_C)]:
        np.testing.assert_array_equal(ip.adaptive_threshold(grey, 255, method, "binary", 11, 3),
                                      cv2.adaptiveThreshold(grey, 255, code, cv2.THRESH_BINARY, 11, 3))


def test_contrast_is_its_formula(rgb):
    # tests/imgproc/point_ops_test.cpp holds contrast to its formula (cv2.convertScaleAbs
    # computes in float32 and rounds some values the other way): clip(round(gain · I + bias)).
    expected = np.clip(np.rint(1.3 * rgb.astype(np.float64) + 7), 0, 255)
    np.testing.assert_array_equal(ip.contrast(rgb, 1.3, 7), expected)


def test_convolve_flips_the_kernel_and_rotate_is_opencvs_rotation(rgb):
    # Weights with no exact halves in the sums: both libraries sum in float32 in another
    # order, so a value within float rounding of .5 could round either way (convolve_test.cpp).
    k = np.array([[1, 2, 0], [0, 1, 1], [0, 0, 3]], np.float32) / 8.3
    np.testing.assert_array_equal(ip.convolve(rgb, k), cv2.filter2D(rgb, -1, k[::-1, ::-1].copy(), anchor=(1, 1)))
    m = cv2.getRotationMatrix2D(((80 - 1) / 2, (60 - 1) / 2), 25, 1.0)
    np.testing.assert_array_equal(ip.rotate(rgb, 25), cv2.warpAffine(rgb, m, (80, 60)))


def test_elements_equal_skimage():
    from skimage.morphology import diamond, disk

    np.testing.assert_array_equal(ip.disk(3), disk(3))
    np.testing.assert_array_equal(ip.diamond(2), diamond(2))


def test_channel_helpers(rgb):
    g = ip.rgb_to_grey(rgb)
    np.testing.assert_array_equal(ip.grey_to_rgb(g), cv2.cvtColor(g, cv2.COLOR_GRAY2RGB))
    np.testing.assert_array_equal(ip.extract_channel(rgb, 1), rgb[..., 1])
    fg = np.dstack([rgb, np.full(rgb.shape[:2], 255, np.uint8)])
    np.testing.assert_array_equal(ip.composite(fg, np.zeros_like(fg))[..., :3], rgb)  # opaque a wins
    half = fg.copy()
    half[..., 3] = 0
    np.testing.assert_array_equal(ip.composite(half, fg[::-1].copy()), fg[::-1])  # transparent a: b
    a = ip.add_gaussian_noise(rgb, 5, seed=3)
    np.testing.assert_array_equal(a, ip.add_gaussian_noise(rgb, 5, seed=3))
    assert 2 < np.abs(a.astype(int) - rgb).mean() < 6
