#!/usr/bin/env python3
"""viscomp.batch on a local Dask cluster against a plain multiprocessing.Pool loop of cv2 over
the same files: images per second at 1 and 2 workers (pipeline grey | gaussian 2 | canny),
wall time from the first task to the last output, cluster start-up excluded and reported.

    PYTHONPATH=build/release/python quiet /usr/bin/python3 bench/python_batch_bench.py [N]
"""

import multiprocessing
import shutil
import sys
import tempfile
import time
from pathlib import Path

import cv2
import numpy as np

import viscomp
import viscomp.batch as batch

PIPELINE = "grey | blur --gaussian 2 | canny --low 50 --high 150"


def cv2_one(args):
    src, dst = args
    cv2.setNumThreads(1)
    g = cv2.cvtColor(cv2.imread(src), cv2.COLOR_BGR2GRAY)
    cv2.imwrite(dst, cv2.Canny(cv2.GaussianBlur(g, (0, 0), 2), 50, 150))


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 200
    tmp = Path(tempfile.mkdtemp())
    try:
        src = tmp / "in"
        src.mkdir()
        rng = np.random.default_rng(0)
        base = cv2.GaussianBlur((rng.random((480, 640, 3)) * 255).astype(np.uint8), (0, 0), 3)
        for i in range(n):
            viscomp.io.write_image(str(src / f"{i:04}.png"), np.roll(base, i, axis=1))
        files = sorted(str(p) for p in src.iterdir())
        print(f"{n} images of 640x480, pipeline: {PIPELINE}")
        from distributed import Client, LocalCluster

        for workers in (1, 2):
            t0 = time.perf_counter()
            cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None)
            client = Client(cluster)
            start = time.perf_counter() - t0
            out = tmp / f"dask{workers}"
            t0 = time.perf_counter()
            batch.run(PIPELINE, files, out, scheduler=cluster.scheduler_address, progress=False)
            dask_t = time.perf_counter() - t0
            client.close()
            cluster.close()
            out = tmp / f"mp{workers}"
            out.mkdir()
            t0 = time.perf_counter()
            with multiprocessing.Pool(workers) as pool:
                pool.map(cv2_one, [(f, str(out / Path(f).name)) for f in files], chunksize=4)
            mp_t = time.perf_counter() - t0
            print(f"workers {workers}: viscomp.batch {n / dask_t:7.1f} images/s (cluster start {start:.1f} s), "
                  f"multiprocessing cv2 {n / mp_t:7.1f} images/s, ratio of times ours/cv2 {dask_t / mp_t:.2f}")
    finally:
        shutil.rmtree(tmp)


if __name__ == "__main__":
    main()
