# viscomp.batch on a local Dask cluster: every output equal to a serial run's, a worker killed
# in the middle (the job still finishes), a resumed run skipping finished outputs.
import os
import signal
import threading
import time

import numpy as np
import pytest

import viscomp.batch as batch
from viscomp import io
from conftest import scene

PIPELINE = "grey | blur --gaussian 1.5 | canny --low 40 --high 120"


def test_pipeline_strings():
    steps = batch.parse_pipeline("grey|blur --median 3|resize --size 20,10 --interp area")
    assert [s.name for s in steps] == ["grey", "median_blur", "resize"]
    assert steps[2].kwargs == {"size": (20, 10), "interp": "area"}
    assert batch.apply(steps, scene(30, 40)).shape == (10, 20)
    for bad in ["", "grey||canny", "nosuch --x 1", "blur --box 3", "canny --low"]:
        with pytest.raises(ValueError):
            batch.parse_pipeline(bad)


def test_local_cluster_with_a_worker_killed(tmp_path):
    src, out = tmp_path / "in", tmp_path / "out"
    src.mkdir()
    for i in range(24):
        io.write_image(str(src / f"{i:03}.png"), scene(48, 64, seed=i))
    from distributed import Client, LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with Client(cluster) as client:
            victim = sorted(client.scheduler_info()["workers"])[0]
            pid = client.run(os.getpid, workers=[victim])[victim]

            def kill_in_the_middle():  # once a few outputs exist; the nanny restarts the worker
                while not out.exists() or len(os.listdir(out)) < 4:
                    time.sleep(0.005)
                os.kill(pid, signal.SIGKILL)

            killer = threading.Thread(target=kill_in_the_middle)
            killer.start()
            outs = batch.run(PIPELINE, src, out, scheduler=cluster.scheduler_address, progress=False)
            killer.join()
            assert len(outs) == 24
            for i, o in enumerate(outs):
                expected = batch.apply(PIPELINE, io.read_image(str(src / f"{i:03}.png")))
                np.testing.assert_array_equal(io.read_image(o), expected)
            # Resume: finished outputs are skipped, the missing one is made.
            os.remove(outs[5])
            stamp = os.stat(outs[0]).st_mtime_ns
            batch.run(PIPELINE, src, out, scheduler=cluster.scheduler_address, progress=False)
            assert os.path.exists(outs[5]) and os.stat(outs[0]).st_mtime_ns == stamp
