"""Real ``dask scheduler`` and ``dask worker`` processes on 127.0.0.1 for the cluster tests
(tests/test_corpus.py, tests/test_dask_analysis.py), each in a process group of its own so
that a test's end stops the whole tree (nanny, worker, the worker's children) whatever state
it is in."""

from __future__ import annotations

import contextlib
import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

#: Seconds a scheduler or worker may take to start on a loaded machine.
START_TIMEOUT = 120


def dask_cli() -> str | None:
    exe = Path(sys.executable).with_name("dask")
    return str(exe) if exe.exists() else shutil.which("dask")


def _stop(procs) -> None:
    for p in reversed(procs):
        with contextlib.suppress(ProcessLookupError, PermissionError):
            os.killpg(p.pid, signal.SIGTERM)
    for p in reversed(procs):
        try:
            p.wait(timeout=10)
        except subprocess.TimeoutExpired:
            pass
        with contextlib.suppress(ProcessLookupError, PermissionError):
            os.killpg(p.pid, signal.SIGKILL)  # the group: a worker the nanny left behind too
        p.wait()


@contextlib.contextmanager
def dask_cluster(folder: Path, workers: int = 1, allowed_failures: int | None = None):
    """Yields (address, [worker nanny processes]): a scheduler and ``workers`` worker
    processes of one thread each, every worker with its nanny (which starts a killed worker
    again); ``allowed_failures`` the scheduler's (None: Dask's default). Skips the test when
    the dask command is not installed or does not start."""
    dask = dask_cli()
    if dask is None:
        pytest.skip("the dask command (dask.distributed) is not installed")
    # tests/ importable there too: a test's own task functions are sent by reference
    here = str(Path(__file__).resolve().parent)
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(
        [p for p in (os.environ.get("PYTHONPATH"), here) if p])}
    if allowed_failures is not None:
        env["DASK_DISTRIBUTED__SCHEDULER__ALLOWED_FAILURES"] = str(allowed_failures)
    sfile = folder / "scheduler.json"
    quiet = dict(env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                 start_new_session=True)
    procs = [subprocess.Popen([dask, "scheduler", "--host", "127.0.0.1", "--port", "0",
                               "--no-dashboard", "--scheduler-file", str(sfile)], **quiet)]
    try:
        deadline = time.monotonic() + START_TIMEOUT
        while not sfile.exists() and time.monotonic() < deadline:
            time.sleep(0.2)
        if not sfile.exists():
            pytest.skip(f"dask scheduler did not start within {START_TIMEOUT} s")
        time.sleep(0.2)  # the file is written whole before its address is read
        address = json.loads(sfile.read_text())["address"]
        nannies = [subprocess.Popen([dask, "worker", address, "--nworkers", "1", "--nthreads",
                                     "1", "--host", "127.0.0.1", "--no-dashboard"], **quiet)
                   for _ in range(workers)]
        procs += nannies
        from distributed import Client

        with Client(address, timeout=60) as c:
            c.wait_for_workers(workers, timeout=START_TIMEOUT)
        yield address, nannies
    finally:
        _stop(procs)


def worker_pids(nannies) -> list[int]:
    """The worker processes now running: the nannies' children started by multiprocessing's
    spawn (not its resource tracker)."""
    import psutil

    out = []
    for n in nannies:
        with contextlib.suppress(psutil.NoSuchProcess):
            out += [c.pid for c in psutil.Process(n.pid).children()
                    if any("spawn_main" in a for a in c.cmdline())]
    return out


def descendants(pid: int) -> list:
    import psutil

    try:
        return psutil.Process(pid).children(recursive=True)
    except psutil.NoSuchProcess:
        return []
