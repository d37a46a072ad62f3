# The package: version, submodules, threads (results independent of the count, calls from
# several Python threads at once), and scene rendering.
import concurrent.futures
import subprocess

import numpy as np

import viscomp
import viscomp.imgproc
from viscomp import imgproc as ip
from conftest import scene


def test_version_and_submodules():
    assert viscomp.__version__.count(".") == 2
    from viscomp.io import read_image  # noqa: F401

    assert viscomp.imgproc.rgb_to_grey.__doc__ and ">>>" in viscomp.imgproc.rgb_to_grey.__doc__


def test_results_do_not_depend_on_the_thread_count():
    a = scene(120, 160)
    try:
        viscomp.set_threads(1)
        one = [ip.gaussian_blur(a, 2.0), ip.resize(a, (97, 61), "cubic"), ip.median_blur(a, 5)]
        viscomp.set_threads(2)
        assert viscomp.threads() == 2
        two = [ip.gaussian_blur(a, 2.0), ip.resize(a, (97, 61), "cubic"), ip.median_blur(a, 5)]
    finally:
        viscomp.set_threads(0)
    for x, y in zip(one, two):
        np.testing.assert_array_equal(x, y)


def test_calls_from_several_python_threads_equal_serial_calls():
    imgs = [scene(48, 64, seed=i) for i in range(8)]

    def work(a):
        g = ip.rgb_to_grey(a)
        return ip.canny(ip.gaussian_blur(g, 1.2), 30, 90)

    serial = [work(a) for a in imgs]
    with concurrent.futures.ThreadPoolExecutor(4) as pool:
        parallel = list(pool.map(work, imgs * 3))
    for i, p in enumerate(parallel):
        np.testing.assert_array_equal(p, serial[i % len(imgs)])


def test_render_a_scene_dict():
    s = {"objects": [{"shape": "cube"}], "camera": {"eye": [2, 2, 3]}}
    colour, depth = viscomp.render(s, width=64, height=48, depth=True)
    assert colour.shape == (48, 64, 3) and colour.dtype == np.uint8
    assert depth.shape == (48, 64) and depth.dtype == np.float32
    drawn = depth < 1
    assert 0.05 < drawn.mean() < 0.95  # the cube covers part of the frame
    assert (depth[drawn] >= 0).all()
    # The background where nothing was drawn differs from the lit cube.
    assert colour[drawn].mean() != colour[~drawn].mean()


def test_render_errors_are_viscomp_errors():
    import pytest

    with pytest.raises(viscomp.Error):
        viscomp.render({"objects": [{"shape": "no-such-shape"}]}, width=8, height=8)


def test_installed_interpreter_imports_without_numpy_warnings():
    # A separate interpreter start: the package imports cleanly (no stray output).
    import sys

    out = subprocess.run([sys.executable, "-c", "import viscomp"], capture_output=True, text=True)
    assert out.returncode == 0 and out.stderr == ""
