#!/usr/bin/env python3
"""viscomp from Python against cv2 from Python, in the same run: ratios ours/cv2 of the
median time per call (lower is better), at 1 and 2 threads, on a 1920×1080 RGB picture and
on 64×64 (where the call overhead shows).

    PYTHONPATH=build/release/python quiet /usr/bin/python3 bench/python_bench.py [--repeat N]
"""

import argparse
import statistics
import time

import cv2
import numpy as np

import viscomp
from viscomp import imgproc as ip


def picture(w, h):
    """A structured picture (gradients, a rectangle, a disc, noise), as the C++ benches use."""
    rng = np.random.default_rng(1)
    y, x = np.mgrid[0:h, 0:w]
    img = np.empty((h, w, 3), np.float32)
    img[..., 0] = 40 + 150 * x / w
    img[..., 1] = 60 + 120 * y / h
    img[..., 2] = 100 + 50 * np.sin(x / 23.0)
    img[h // 6 : h // 2, w // 8 : w // 2] = (230, 220, 200)
    img[(x - 0.65 * w) ** 2 + (y - 0.6 * h) ** 2 < (0.2 * h) ** 2] = (20, 30, 25)
    img += rng.normal(0, 6, img.shape).astype(np.float32)
    return np.clip(img, 0, 255).astype(np.uint8)


def rows(rgb, grey):
    h, w = grey.shape
    rw, rh = int(w * 0.617), int(h * 0.617)  # a non-integer ratio
    return [
        ("rgb_to_grey", lambda: ip.rgb_to_grey(rgb), lambda: cv2.cvtColor(rgb, cv2.COLOR_RGB2GRAY)),
        ("gaussian_blur s=2", lambda: ip.gaussian_blur(rgb, 2.0), lambda: cv2.GaussianBlur(rgb, (0, 0), 2.0)),
        ("median_blur 5", lambda: ip.median_blur(rgb, 5), lambda: cv2.medianBlur(rgb, 5)),
        ("threshold", lambda: ip.threshold(grey, 128, 255), lambda: cv2.threshold(grey, 128, 255, cv2.THRESH_BINARY)[1]),
        ("resize linear 0.617", lambda: ip.resize(rgb, (rw, rh)), lambda: cv2.resize(rgb, (rw, rh))),
        ("resize area 0.617", lambda: ip.resize(rgb, (rw, rh), "area"), lambda: cv2.resize(rgb, (rw, rh), interpolation=cv2.INTER_AREA)),
        ("sobel dx s16", lambda: ip.sobel(grey, 1, 0, dtype="int16"), lambda: cv2.Sobel(grey, cv2.CV_16S, 1, 0)),
        ("canny 50 150", lambda: ip.canny(grey, 50, 150), lambda: cv2.Canny(grey, 50, 150)),
        ("dilate 5x5", lambda: ip.dilate(grey, 5), lambda: cv2.dilate(grey, np.ones((5, 5), np.uint8))),
    ]


def median_time(f, repeat, budget=0.05):
    f()  # first call out of the measurement (steady state)
    t0 = time.perf_counter()
    f()
    once = max(time.perf_counter() - t0, 1e-7)
    loops = max(1, int(budget / once))
    samples = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        for _ in range(loops):
            f()
        samples.append((time.perf_counter() - t0) / loops)
    return statistics.median(samples)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=7)
    args = ap.parse_args()
    print(f"viscomp {viscomp.__version__}, cv2 {cv2.__version__}; median of {args.repeat} runs; ours/cv2 < 1: viscomp faster")
    print(f"{'operation':24} {'size':>9} {'thr':>3} {'viscomp ms':>11} {'cv2 ms':>9} {'ours/cv2':>9}")
    for w, h in [(1920, 1080), (64, 64)]:
        rgb = picture(w, h)
        grey = cv2.cvtColor(rgb, cv2.COLOR_RGB2GRAY)
        for threads in (1, 2):
            viscomp.set_threads(threads)
            cv2.setNumThreads(threads)
            for name, ours, theirs in rows(rgb, grey):
                a = median_time(ours, args.repeat)
                b = median_time(theirs, args.repeat)
                print(f"{name:24} {w:>4}x{h:<4} {threads:>3} {a * 1e3:11.4f} {b * 1e3:9.4f} {a / b:9.2f}")


if __name__ == "__main__":
    main()
