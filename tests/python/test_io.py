# viscomp.io: files and bytes in every dtype, channel order, options, and errors as OSError.
import cv2
import numpy as np
import pytest

import viscomp
from viscomp import io
from conftest import as_dtype, scene


@pytest.mark.parametrize("ext,dtype", [(".png", np.uint8), (".png", np.uint16), (".tiff", np.float32),
                                       (".tiff", np.int16), (".bmp", np.uint8), (".webp", np.uint8), (".exr", np.float32)])
def test_lossless_round_trips(tmp_path, ext, dtype):
    a = as_dtype(scene(21, 30), dtype)
    opts = {"lossless": True} if ext == ".webp" else {"exr_half": False} if ext == ".exr" else {}
    p = str(tmp_path / ("a" + ext))
    io.write_image(p, a, **opts)
    b = io.read_image(p)
    assert b.dtype == a.dtype and b.shape == a.shape
    np.testing.assert_array_equal(b, a)


def test_rgb_order_and_cv2(tmp_path, rgb):
    p = str(tmp_path / "a.png")
    io.write_image(p, rgb)
    np.testing.assert_array_equal(cv2.imread(p)[..., ::-1], rgb)  # cv2 reads BGR
    np.testing.assert_array_equal(io.read_image(p, bgr=True), cv2.imread(p))
    q = str(tmp_path / "b.png")
    io.write_image(q, cv2.imread(p), bgr=True)
    np.testing.assert_array_equal(io.read_image(q), rgb)


def test_bytes_and_info(rgb):
    data = io.encode_image(rgb, "png")
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    np.testing.assert_array_equal(io.decode_image(data), rgb)
    info = io.image_info(data)
    assert (info["format"], info["width"], info["height"], info["channels"]) == ("png", 80, 60, 3)
    jpg = io.encode_image(rgb, "jpeg", quality=90)
    np.testing.assert_array_equal(io.decode_image(jpg), cv2.imdecode(np.frombuffer(jpg, np.uint8), cv2.IMREAD_COLOR)[..., ::-1])


def test_several_images(tmp_path):
    frames = [scene(16, 20, seed=i) for i in range(3)]
    p = str(tmp_path / "a.tiff")
    io.write_images(p, frames)
    back = io.read_images(p)
    assert len(back) == 3
    for a, b in zip(frames, back):
        np.testing.assert_array_equal(a, b)


def test_strided_input_is_written_as_seen(tmp_path):
    a = scene(30, 40)
    p = str(tmp_path / "a.png")
    io.write_image(p, a[::-1, 5:25])
    np.testing.assert_array_equal(io.read_image(p), a[::-1, 5:25])


def test_errors(tmp_path):
    with pytest.raises(OSError) as e:
        io.read_image(str(tmp_path / "missing.png"))
    assert isinstance(e.value, viscomp.IoError) and "missing.png" in str(e.value)
    with pytest.raises(viscomp.FormatError):
        io.decode_image(b"\x89PNG\r\n\x1a\n" + b"\0" * 30, "cut.png")
    with pytest.raises(ValueError, match="format"):
        io.encode_image(scene(4, 4), "nope")
    with pytest.raises(TypeError, match="unexpected keyword argument 'qualiti'"):
        io.write_image(str(tmp_path / "a.jpg"), scene(4, 4), qualiti=3)
    assert not (tmp_path / "a.jpg").exists()
