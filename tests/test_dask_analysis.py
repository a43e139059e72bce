"""``analyze --scheduler`` (exactgrasp.outputs.dask_analysis): one input's candidates as tasks
on a real ``dask scheduler`` with two ``dask worker`` processes (tests/dask_processes.py).

* the bytes are those of ``--jobs 1``: JSON and table, compare too; the octagon at 4 fingers
  (slow);
* a worker killed (SIGKILL) mid-run: its candidates run again, the bytes are the same;
* Ctrl-C: exit 130, nothing printed, the cluster's tasks stop and the command leaves no
  process behind;
* a batch that fails is split and a candidate that fails for good is named;
* the CPU-time refusal counts the cluster's threads and says so; without a cluster it names
  --scheduler.
"""

from __future__ import annotations

import functools
import signal
import subprocess
import sys
import time
from pathlib import Path

import dask_processes
import pytest

from exactgrasp.core import analysis
from exactgrasp.core.limits import Limits
from exactgrasp.errors import LimitError, TaskError
from exactgrasp.outputs import dask_analysis
from exactgrasp.outputs.inputs import parse_problem

ROOT = Path(__file__).resolve().parent.parent
HEXAGON = ROOT / "examples" / "hexagon.json"
OCTAGON = ROOT / "examples" / "octagon-rational.json"  # the benchmark's octagon (bench/)
#: Seconds any one command may take on a loaded 2-core machine.
TIMEOUT = 900


def cli(*argv, timeout=TIMEOUT) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "exactgrasp", *map(str, argv)],
                          capture_output=True, timeout=timeout, cwd=ROOT)


@functools.cache
def reference(path: Path, fingers: int, fmt: str = "json") -> bytes:
    """``analyze --jobs 1``'s output (computed once per module run)."""
    r = cli("analyze", path, "--fingers", fingers, "--format", fmt, "--jobs", "1")
    assert r.returncode == 0 and r.stderr == b"", r.stderr
    return r.stdout


@pytest.fixture(scope="module")
def two_workers(tmp_path_factory):
    """(address, nannies) of a scheduler with 2 workers (Dask's default allowed-failures)."""
    with dask_processes.dask_cluster(tmp_path_factory.mktemp("dask"), 2) as cluster:
        yield cluster


def _client(address):
    from distributed import Client

    return Client(address, timeout=60)


def _wait(what, deadline_seconds=240, step=0.05):
    """Poll ``what()`` until true (the deadline only bounds a hung test; nothing is timed)."""
    deadline = time.monotonic() + deadline_seconds
    while time.monotonic() < deadline:
        if what():
            return True
        time.sleep(step)
    return False


def _busy(client) -> bool:
    return any(client.processing().values())


def _idle_workers(client) -> bool:
    """No task on the scheduler's workers, and no thread of a worker still running one (a
    cancelled task runs until it returns)."""
    counts = client.run(lambda dask_worker: dask_worker.state.executing_count)
    return not _busy(client) and not any(counts.values())


def test_same_bytes_as_one_process(two_workers):
    address, _ = two_workers
    for args, fmt in (((HEXAGON, 4), "json"), ((HEXAGON, 3), "table")):
        r = cli("analyze", args[0], "--fingers", args[1], "--format", fmt,
                "--scheduler", address)
        assert (r.returncode, r.stderr) == (0, b"")
        assert r.stdout == reference(*args, fmt)
    r1 = cli("compare", HEXAGON, "--fingers", 3, "--format", "json", "--jobs", "1")
    r2 = cli("compare", HEXAGON, "--fingers", 3, "--format", "json", "--scheduler", address)
    assert r1.returncode == r2.returncode and r2.stderr == b"" and r1.stdout == r2.stdout


@pytest.mark.slow
def test_octagon_at_4_fingers_same_bytes_as_one_process(two_workers):
    address, _ = two_workers
    r = cli("analyze", OCTAGON, "--fingers", 4, "--format", "json", "--scheduler", address)
    assert (r.returncode, r.stderr) == (0, b"")
    assert r.stdout == reference(OCTAGON, 4)


def test_a_worker_killed_mid_run_changes_nothing(two_workers):
    """SIGKILL to a worker while it runs a candidate: the scheduler gives its tasks to the
    other worker (the nanny starts it again), and the output is the one of --jobs 1."""
    import psutil

    address, nannies = two_workers
    want = reference(HEXAGON, 5)
    with _client(address) as client:
        _wait(lambda: len(client.nthreads()) == 2)
        run = subprocess.Popen([sys.executable, "-m", "exactgrasp", "analyze", str(HEXAGON),
                                "--fingers", "5", "--format", "json", "--scheduler", address],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, cwd=ROOT)
        try:
            assert _wait(lambda: _busy(client) or run.poll() is not None)
            victim = None
            for pid in dask_processes.worker_pids(nannies):
                p = psutil.Process(pid)
                start = p.cpu_times().user
                # a candidate under way: its worker has spent CPU on it since it was seen
                if _wait(lambda: run.poll() is not None or p.cpu_times().user > start + 1, 60):
                    victim = p
                    break
            assert victim is not None and run.poll() is None, "no candidate seen running"
            victim.send_signal(signal.SIGKILL)
            out, err = run.communicate(timeout=TIMEOUT)
        finally:
            if run.poll() is None:
                run.kill()
                run.wait()
        assert not victim.is_running() or victim.status() == psutil.STATUS_ZOMBIE
        assert (run.returncode, err) == (0, b"")
        assert out == want


def test_ctrl_c_stops_the_tasks_and_leaves_nothing(two_workers):
    import psutil

    address, _ = two_workers
    with _client(address) as client:
        assert _wait(lambda: _idle_workers(client))
        run = subprocess.Popen([sys.executable, "-m", "exactgrasp", "analyze", str(HEXAGON),
                                "--fingers", "5", "--format", "json", "--scheduler", address],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, cwd=ROOT)
        try:
            assert _wait(lambda: _busy(client)), "no task reached the cluster"
            children = dask_processes.descendants(run.pid)
            run.send_signal(signal.SIGINT)
            out, err = run.communicate(timeout=240)
        finally:
            if run.poll() is None:
                run.kill()
                run.wait()
        assert (run.returncode, out, err) == (130, b"", b"exactgrasp: interrupted\n")
        assert not [c for c in children if c.is_running()
                    and c.status() != psutil.STATUS_ZOMBIE]
        # the cluster stops the run's tasks: none is left, no worker thread runs one
        assert _wait(lambda: _idle_workers(client)), client.processing()
        left = client.run_on_scheduler(lambda dask_scheduler: [
            str(k) for k in dask_scheduler.tasks if "exactgrasp-analyze" in str(k)])
        assert left == []


def _planted(labels, shared):
    """A candidate job that raises for the combination 2-3 always, and for any other the
    first time any runs (``shared``: a flag file): so the first batch to run (of two
    combinations) fails, is split, and its candidates then run alone."""
    flag = shared
    if tuple(labels) == (2, 3):
        raise RuntimeError("planted failure")
    if not flag.exists():
        flag.write_text("x")
        raise RuntimeError("first attempt")
    return labels


def _run_planted(address, combos, flag):
    got = []
    with dask_analysis.dask_executor(address) as ex:  # the workers import this module
        assert ex.threads == 2
        ex(_planted, flag, combos, lambda i, r: got.append((i, r)))
    return got


def test_a_failed_batch_is_split_and_a_candidate_failing_for_good_is_named(two_workers,
                                                                          tmp_path):
    address, _ = two_workers
    import itertools

    combos = [c for c in itertools.combinations(range(1, 7), 2) if c != (2, 3)][:10]
    assert [len(b) for b in dask_analysis.batches(len(combos), 2)] == [2] * 5
    got = _run_planted(address, combos, tmp_path / "flag")
    assert got == list(enumerate(combos))  # all of them, in order, the failed batch again
    with pytest.raises(TaskError) as e:
        _run_planted(address, combos + [(2, 3)], tmp_path / "flag")
    assert str(e.value) == (f"--scheduler: candidate 2-3 failed on {address}: RuntimeError: "
                            f"planted failure")


def test_cpu_time_limit_counts_the_cluster_threads(two_workers):
    address, _ = two_workers
    nine = ROOT / "examples" / "octagon-9-decimals.json"  # 28 combinations, about 1.7 h of CPU
    r = cli("analyze", nine, "--fingers", 6, "--max-memory", 100000)
    assert r.returncode == 2 and r.stdout == b""
    assert r.stderr.decode().endswith(
        "of CPU (the limit is 500 combinations and 30 min; raise it with --max-combinations, "
        "choose --edges, or run it on a Dask cluster with --scheduler, where the time limit "
        "is 30 min on each thread)\n")
    r = cli("analyze", nine, "--fingers", 6, "--max-memory", 100000, "--scheduler", address)
    err = r.stderr.decode()
    assert r.returncode == 2 and r.stdout == b"" and err.count("\n") == 1
    assert " of CPU, 51 min on the 2 threads of the cluster (the limit is 500 combinations " \
           "and 30 min on the cluster; raise it" in err, err
    # the limit itself: the same estimate passes on 4 threads and not on 3
    prob = parse_problem(nine.read_text(), "nine")
    big = Limits(max_memory=100000)
    args = (len(prob.polygon.edges), 6, big)
    analysis.check_work(*args, polygon=prob.polygon, mus=prob.mus, threads=4)
    with pytest.raises(LimitError, match="on the 3 threads of the cluster"):
        analysis.check_work(*args, polygon=prob.polygon, mus=prob.mus, threads=3)


def test_scheduler_option_errors():
    for argv, needle in [
        (["analyze", HEXAGON, "--jobs", "2", "--scheduler", "tcp://127.0.0.1:1"],
         "--jobs: not with --scheduler"),
        (["analyze", HEXAGON, "--engine", "float", "--format", "json", "--scheduler",
          "tcp://127.0.0.1:1"], "--engine float: --scheduler is for the exact engine only"),
    ]:
        r = cli(*argv, timeout=120)
        assert r.returncode == 2 and r.stdout == b"" and needle in r.stderr.decode()
        assert r.stderr.count(b"\n") == 1


def test_batches_keep_the_scheduler_light():
    assert [len(b) for b in dask_analysis.batches(70, 2)] == [9] * 7 + [7]
    assert [len(b) for b in dask_analysis.batches(5, 16)] == [1] * 5
    big = dask_analysis.batches(8008, 16)
    assert max(map(len, big)) == dask_analysis.MAX_BATCH and len(big) == 501
    assert [i for b in big for i in b] == list(range(8008))


def test_a_local_cluster_gives_the_analysis_of_one_process():
    """dask_executor without a scheduler: a LocalCluster of ``jobs`` worker processes (the
    library's; the command line's local workers are --jobs)."""
    from exactgrasp.outputs import report

    prob = parse_problem((ROOT / "examples" / "paper.json").read_text(), "paper")
    want = report.analysis_json(analysis.analyze(prob.polygon, prob.mus, 3))
    with dask_analysis.dask_executor(jobs=2) as ex:
        assert ex.threads == 2 and ex.where == "the local cluster"
        got = analysis.analyze(prob.polygon, prob.mus, 3, executor=ex)
    assert report.analysis_json(got) == want


def test_progress_on_a_terminal_as_without_a_cluster(two_workers, tmp_path):
    """Under a pseudo-terminal, stderr shows the candidates counter (tqdm) with --scheduler
    as with --jobs; stdout is the output of --jobs 1."""
    import os
    import pty

    address, _ = two_workers
    master, slave = pty.openpty()
    result = tmp_path / "out.json"  # a file: a full pipe would block the child, not the pty
    with result.open("wb") as stdout:
        run = subprocess.Popen([sys.executable, "-m", "exactgrasp", "analyze", str(HEXAGON),
                                "--fingers", "4", "--format", "json", "--scheduler", address],
                               stdout=stdout, stderr=slave, cwd=ROOT)
    os.close(slave)
    chunks = []
    while True:
        try:
            b = os.read(master, 4096)
        except OSError:  # EIO: the child closed the terminal
            break
        if not b:
            break
        chunks.append(b)
    os.close(master)
    assert run.wait(timeout=TIMEOUT) == 0
    out = result.read_bytes()
    text = b"".join(chunks).decode(errors="replace")
    assert "candidates" in text and "/15" in text and "pieces=" in text  # C(6, 4) = 15
    assert out == reference(HEXAGON, 4)
