# The array rules: every dtype and channel count in and out, views without copies, copies
# where the layout needs one, results owning viscomp's buffers, lifetimes and reference counts.
import gc
import sys

import numpy as np
import pytest

import viscomp
from viscomp import imgproc as ip
from viscomp import _viscomp
from conftest import as_dtype, scene

DTYPES = [np.uint8, np.uint16, np.int16, np.float32]


def identity(a):
    """An operation that returns its input's pixels: erosion by a 1×1 element."""
    return ip.morphology(a, "erode", 1)


@pytest.mark.parametrize("dtype", DTYPES)
@pytest.mark.parametrize("channels", [0, 1, 2, 3, 4])
def test_round_trip_every_dtype_and_channel_count(dtype, channels):
    base = as_dtype(scene(13, 17, 4), dtype)
    a = np.ascontiguousarray(base[..., 0] if channels == 0 else base[..., :channels])
    out = identity(a)
    assert out.dtype == a.dtype and out.shape == a.shape
    np.testing.assert_array_equal(out, a)


def test_views_are_read_in_place():
    a = scene(40, 50)
    assert _viscomp._reads_in_place(a)
    assert _viscomp._reads_in_place(a[::-1])  # negative row stride
    assert _viscomp._reads_in_place(a[5:30, 7:41])  # rows with a gap between them
    assert _viscomp._reads_in_place(a[..., :1].copy())  # H×W×1
    ro = a.copy()
    ro.setflags(write=False)
    assert _viscomp._reads_in_place(ro)


@pytest.mark.parametrize(
    "make",
    [
        lambda a: a[:, ::2],  # a column step
        lambda a: a[..., ::-1],  # reversed channels (cv2's BGR view)
        lambda a: a[..., 1],  # one channel of three: pixel stride 3
        lambda a: np.asfortranarray(a),
        lambda a: a.astype(a.dtype.newbyteorder()),  # byte-swapped
    ],
    ids=["column-step", "reversed-channels", "channel-slice", "fortran", "byte-swapped"],
)
def test_other_layouts_are_copied_and_give_the_same_result(make):
    a = as_dtype(scene(30, 44), np.uint16)
    v = make(a)
    assert not _viscomp._reads_in_place(v)
    ours = ip.gaussian_blur(v, 1.2)
    np.testing.assert_array_equal(ours, ip.gaussian_blur(np.ascontiguousarray(v, dtype=np.uint16), 1.2))


def test_strided_views_give_the_results_of_their_copies():
    a = scene(50, 64)
    for v in (a[::-1], a[3:40, 5:60], a[::2], a[::-3, 1:]):
        np.testing.assert_array_equal(ip.median_blur(v, 3), ip.median_blur(v.copy(), 3))
        np.testing.assert_array_equal(ip.resize(v, (21, 17)), ip.resize(v.copy(), (21, 17)))


def test_results_own_viscomps_buffer():
    a = scene(20, 30)
    out = ip.gaussian_blur(a, 1.0)
    assert type(out.base).__name__ == "PyCapsule"
    assert out.flags.writeable and not np.shares_memory(out, a)
    # 64-byte rows: the row stride is vc::Image's padded one, the pixels C-ordered within.
    assert out.strides[0] % 64 == 0 and out.strides[1:] == (3, 1)
    out[0, 0] = (1, 2, 3)  # writable
    assert tuple(out[0, 0]) == (1, 2, 3)


def test_a_result_outlives_its_input_and_views_outlive_the_result():
    a = scene(20, 30)
    out = ip.gaussian_blur(a, 1.0)
    expected = out.copy()
    del a
    gc.collect()
    part = out[2:5]
    del out
    gc.collect()
    np.testing.assert_array_equal(part, expected[2:5])


def test_reference_counts_do_not_change():
    a = scene(16, 16)
    before = sys.getrefcount(a)
    for _ in range(50):
        ip.gaussian_blur(a, 1.0)
        ip.threshold(a, 100, 255)
    assert sys.getrefcount(a) == before


def rss_kb():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * 4


def test_ten_thousand_calls_do_not_grow_the_process():
    a = scene(16, 16)
    for _ in range(500):  # warm up caches and allocator pools
        ip.gaussian_blur(a, 1.0)
    start = rss_kb()
    for _ in range(10000):
        ip.gaussian_blur(a, 1.0)
    # A leak of one 16×16×3 image per call would be ~10 MB (each a 64-byte-row block).
    assert rss_kb() - start < 2048


def test_bgr_helpers_swap_red_and_blue():
    a = scene(8, 9, 4)
    b = viscomp.rgb_to_bgr(a)
    np.testing.assert_array_equal(b[..., :3], a[..., 2::-1])
    np.testing.assert_array_equal(b[..., 3], a[..., 3])
    np.testing.assert_array_equal(viscomp.bgr_to_rgb(b), a)
    g = a[..., 0]
    assert viscomp.bgr_to_rgb(g) is g


@pytest.mark.parametrize(
    "bad,exc,words",
    [
        (np.zeros((4,), np.uint8), ValueError, "dimension"),
        (np.zeros((2, 3, 4, 1), np.uint8), ValueError, "dimension"),
        (np.zeros((4, 4, 5), np.uint8), ValueError, "5 channels"),
        (np.zeros((0, 4), np.uint8), ValueError, "empty"),
        (np.zeros((4, 0, 3), np.uint8), ValueError, "empty"),
        (np.zeros((4, 4), np.int64), TypeError, "int64"),
        (np.zeros((4, 4), np.float64), TypeError, "float64"),
        (np.zeros((4, 4), bool), TypeError, "bool"),
        ([[1, 2], [3, 4]], TypeError, "NumPy array"),
        (None, TypeError, "NumPy array"),
    ],
)
def test_bad_arrays_raise_named_errors(bad, exc, words):
    with pytest.raises(exc) as e:
        ip.gaussian_blur(bad, 1.0)
    assert isinstance(e.value, viscomp.Error)
    assert "gaussian_blur" in str(e.value) and words in str(e.value)


def test_bad_arguments_carry_vc_errors_message():
    g = scene(20, 20, 1)[..., 0]
    with pytest.raises(viscomp.ArgumentError, match="median_blur") as e:
        ip.median_blur(g, 4)
    assert isinstance(e.value, ValueError)
    with pytest.raises(ValueError, match="canny: argument 'img': has 3 channels"):
        ip.canny(scene(20, 20), 50, 100)
    with pytest.raises(ValueError, match="unknown name 'bilinearr'"):
        ip.resize(g, (10, 10), interp="bilinearr")
    with pytest.raises(ValueError, match="threshold.*mode"):
        ip.threshold(g, 1, 2, mode="nope")
    with pytest.raises(TypeError, match="resize: argument 'img': dtype int16 is not supported"):
        ip.resize(g.astype(np.int16), (10, 10))
    with pytest.raises(ValueError):
        ip.resize(g, (0, 10))
    with pytest.raises(ValueError, match="set_threads"):
        viscomp.set_threads(-1)
