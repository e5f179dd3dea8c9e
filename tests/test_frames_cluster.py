"""Sequences on a real `dask scheduler` with two workers on 127.0.0.1: identical frames, a worker killed mid-run."""
import os
import signal
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

from softgl.cli import main
from softgl.frames import render_frames
from softgl.io import read_image

distributed = pytest.importorskip("distributed")

pytestmark = pytest.mark.slow
TIMES = [0.0, 3.0, 6.0, 9.0, 12.0, 15.0, 18.0, 21.0]    # --set time_of_day=0:21 over 8 frames
EARTH = ["--size", "32x32", "--effects", "day,specular,clouds,atmosphere", "--set", "mesh_rings=24",
         "--set", "mesh_segments=48"]


@pytest.fixture()
def cluster(tmp_path):
    """A scheduler and two single-threaded workers (processes of their own, no nanny), stopped afterwards."""
    info = tmp_path / "scheduler.json"
    dask = [sys.executable, "-m", "dask"]
    procs = [subprocess.Popen([*dask, "scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
                               "--scheduler-file", str(info)], stderr=subprocess.DEVNULL)]
    try:
        deadline = time.monotonic() + 30
        while not info.exists() and time.monotonic() < deadline:
            time.sleep(0.1)
        workers = {}
        for name in ("w0", "w1"):
            workers[name] = subprocess.Popen([*dask, "worker", "--scheduler-file", str(info), "--name", name,
                                              "--nthreads", "1", "--no-nanny", "--no-dashboard",
                                              "--host", "127.0.0.1"], stderr=subprocess.DEVNULL)
            procs.append(workers[name])
        client = distributed.Client(scheduler_file=str(info), timeout="30s")
        client.wait_for_workers(2, timeout=60)
        yield client, workers
        client.close()
    finally:
        for p in reversed(procs):
            p.kill()
            p.wait(timeout=30)


def _sequential(tmp_path):
    images = []
    for i, hour in enumerate(TIMES):
        out = tmp_path / f"seq_{i}.png"
        assert main(["render", "earth", *EARTH, "--set", f"time_of_day={hour}", "-o", str(out), "-q"]) == 0
        images.append(read_image(out))
    return images


def test_frames_on_a_dask_scheduler_are_bit_identical_to_a_sequential_run(cluster, tmp_path, capsys):
    client, _ = cluster
    pattern = str(tmp_path / "frame_%04d.png")
    code = main(["render", "earth", "--frames", "8", "--set", "time_of_day=0:21", *EARTH, "-o", pattern,
                 "--scheduler", client.scheduler.address])
    err = capsys.readouterr().err
    assert code == 0, err
    assert "8 frames on 2 workers" in err
    expected = _sequential(tmp_path)
    for i in range(8):
        assert np.array_equal(read_image(pattern % i), expected[i]), f"frame {i}"
    assert len({read_image(pattern % i).tobytes() for i in range(8)}) == 8     # the sun moved


def test_a_worker_killed_mid_run_has_its_frames_run_elsewhere(cluster, tmp_path):
    client, workers = cluster
    pattern = str(tmp_path / "frame_%04d.png")
    names = {addr: w["name"] for addr, w in client.scheduler_info()["workers"].items()}
    result = {}
    run = threading.Thread(target=lambda: result.update(paths=render_frames(
        "earth", 8, sweep={"time_of_day": "0:21"}, output=pattern, scheduler=client,
        options={"width": 32, "height": 32, "effects": "day,specular,clouds,atmosphere", "mesh_rings": 24,
                 "mesh_segments": 48})))
    run.start()
    killed, deadline = None, time.monotonic() + 60
    while killed is None and time.monotonic() < deadline:
        busy = [addr for addr, keys in client.processing().items() if keys and names.get(addr) == "w0"]
        if busy:
            killed = client.processing()[busy[0]]
            workers["w0"].send_signal(signal.SIGKILL)
        time.sleep(0.02)
    run.join(timeout=120)
    assert killed, "worker w0 never got a frame"
    assert workers["w0"].wait(timeout=10) == -signal.SIGKILL
    assert result["paths"] == [pattern % i for i in range(8)]
    assert all(os.path.exists(p) for p in result["paths"])
