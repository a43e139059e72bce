"""Golden files as tasks on dask.distributed: resumable, loss-free runs with a manifest.

A task is one golden file (one input at one finger count). It runs on a Dask worker as a child
process, ``python -m exactgrasp golden - --fingers n --jobs 1``, which writes the file with
:func:`exactgrasp.outputs.golden.write_golden`; the worker sends the file's bytes back and this process
writes them under ``out`` with :func:`exactgrasp.outputs.files.write_atomic` (a temporary name, then a
rename). A child process per task, because

* its printed numbers cannot depend on what the worker computed before (a Radical's text can,
  in rare cases: :func:`exactgrasp.core.numbers.printing_is_canonical`), so every scheduler, worker
  count and order gives the same bytes;
* ``--task-timeout`` can stop it (it is killed), and a crash in it fails one task, not the
  worker;
* it dies with the worker (``PR_SET_PDEATHSIG`` on Linux): a killed worker leaves no orphan.

``manifest.json`` in ``out`` records every task: its input and the input's sha256, the finger
count and the options of ``exactgrasp golden``, the output and its sha256, the status
(``pending``, ``done``, ``failed``, ``timeout``), the error, the seconds, the worker and the
retries, with the versions of this process's packages and the scheduler's allowed-failures
(schema ``schemas/manifest-1.json``).

A task whose worker dies (killed, out of memory, its machine lost) is given to another worker
by the scheduler, up to the scheduler's ``allowed-failures`` times (Dask's setting
``distributed.scheduler.allowed-failures``, 3 by default; recorded as ``allowed_failures``);
its entry's ``retries`` counts them. A task whose worker dies once more than that is recorded
as failed (``KilledWorker``) and the command exits 1. A task that fails otherwise (its child
process exits with an error, or passes ``--task-timeout``) is not run again. It is rewritten
atomically as tasks finish. Running the same command again skips every task whose manifest
entry is ``done`` with the same input sha256, finger count and options, whose file is there
with the recorded sha256, and whose manifest has the same versions; it runs the others. So a
run stopped at any point (Ctrl-C, a killed client, failed workers) loses at most the tasks that
were running.
"""

from __future__ import annotations

import contextlib
import functools
import hashlib
import json
import math
import os
import signal
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Sequence

from exactgrasp.core.limits import DEFAULT_LIMITS, Limits
from exactgrasp.errors import InputError

__all__ = ["Task", "RunSummary", "run_tasks", "check_timeout", "connect", "golden_task",
           "golden_tasks", "versions", "one_line", "allowed_failures",
           "worker_deaths", "MANIFEST",
           "MANIFEST_SCHEMA", "STATUSES"]

MANIFEST = "manifest.json"
MANIFEST_SCHEMA = "exactgrasp.manifest/1"
STATUSES = ("pending", "done", "failed", "timeout")
#: Seconds to wait for a scheduler given with --scheduler.
CONNECT_TIMEOUT = 30
#: Seconds between two writes of the manifest while tasks finish (and at the end).
MANIFEST_EVERY = 2.0


@dataclass(frozen=True)
class Task:
    """One golden file: ``output`` (a file name in the output directory) of the input
    ``text`` (named ``input`` in the manifest) at ``fingers`` fingers; ``options`` are
    extra options of ``exactgrasp golden`` (method, limits).

    Example:
        >>> t = Task("square-2f.json", "square.json", "{}", 2, ("--method", "lp"))
        >>> t.output, t.fingers, t.input_sha256[:12]
        ('square-2f.json', 2, '44136fa355b3')
    """

    output: str
    input: str
    text: str
    fingers: int
    options: tuple[str, ...] = ()

    @property
    def input_sha256(self) -> str:
        """The sha256 (hex) of the input's text as UTF-8, recorded in the manifest."""
        return _sha256(self.text.encode("utf-8"))


@dataclass
class RunSummary:
    """What a run did: the manifest's entries in task order, and how many tasks it skipped
    because an earlier run had done them.

    Example:
        >>> from pathlib import Path
        >>> s = RunSummary([{"status": "done"}, {"status": "failed"}], 1, Path("manifest.json"))
        >>> s.ok, s.skipped
        (False, 1)
    """

    entries: list[dict]
    skipped: int
    manifest: Path
    counts: dict[str, int] = field(default_factory=dict)

    @property
    def ok(self) -> bool:
        """Whether every task is done."""
        return all(e["status"] == "done" for e in self.entries)


def _sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


@functools.lru_cache(maxsize=1)
def _versions() -> tuple[tuple[str, str | None], ...]:
    import platform
    from importlib import metadata

    from exactgrasp import __version__

    out = [("exactgrasp", __version__), ("python", platform.python_version())]
    for dist in ("python-flint", "pycddlib", "sympy", "dask", "distributed"):
        try:
            out.append((dist, metadata.version(dist)))
        except metadata.PackageNotFoundError:
            out.append((dist, None))
    return tuple(out)


def versions() -> dict[str, str | None]:
    """Versions of Python and of the packages that decide a golden file's bytes (read once).

    Returns:
        Package name to version (None for a package that is not installed).

    Example:
        >>> list(versions())
        ['exactgrasp', 'python', 'python-flint', 'pycddlib', 'sympy', 'dask', 'distributed']
    """
    return dict(_versions())


# ------------------------------------------------------------------------------ one task

def _die_with_parent() -> None:  # pragma: no cover - runs in the child between fork and exec
    try:
        import ctypes

        ctypes.CDLL(None).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass  # not Linux: the child may outlive a killed worker


def golden_task(task: Task, timeout: float | None = None) -> dict:
    """Compute one golden file in a child process (on a Dask worker, or here).

    Returns ``{"status": "done", "data": bytes, ...}`` or ``{"status": "failed" | "timeout",
    "error": one line, ...}``, with ``seconds``, ``worker`` (host and process id) and the
    worker's exactgrasp ``version``.

    Args:
        task: the golden file to compute.
        timeout: seconds before the child process is killed, or None.

    Returns:
        The result dict; a failure is a result, not an exception.

    Example:
        The call runs ``python -m exactgrasp golden`` as a child process, so it is shown,
        not run here; what it sends to the child is the task's input text:

        >>> text = '{"vertices": [[0, 0], [1, 0], [1, 1], [0, 1]], "mu": "1/2"}'
        >>> t = Task("square-2f.json", "square.json", text, 2)
        >>> golden_task(t)["status"]  # doctest: +SKIP
        'done'
        >>> t.fingers, t.options
        (2, ())
    """
    import socket

    from exactgrasp import __version__

    result = {"worker": f"{socket.gethostname()}:{os.getpid()}", "version": __version__}
    argv = [sys.executable, "-m", "exactgrasp", "golden", "-", "--fingers", str(task.fingers),
            "--jobs", "1", *task.options]
    t0 = time.monotonic()
    with tempfile.TemporaryDirectory(prefix="exactgrasp-task-") as tmp:
        try:
            proc = subprocess.run(argv + ["--out", tmp], input=task.text.encode("utf-8"),
                                  capture_output=True, timeout=timeout,
                                  preexec_fn=_die_with_parent if os.name == "posix" else None)
        except subprocess.TimeoutExpired:
            return {**result, "status": "timeout", "seconds": round(time.monotonic() - t0, 2),
                    "error": f"stopped after {timeout:g} s (--task-timeout)"}
        result["seconds"] = round(time.monotonic() - t0, 2)
        if proc.returncode != 0:
            lines = proc.stderr.decode("utf-8", "replace").strip().splitlines()
            why = (lines[-1] if lines else "no message").removeprefix("exactgrasp: ")
            how = (f"killed by signal {-proc.returncode}" if proc.returncode < 0
                   else f"exit status {proc.returncode}")
            return {**result, "status": "failed", "error": f"{how}: {why}"}
        data = (Path(tmp) / f"stdin-{task.fingers}f.json").read_bytes()
    return {**result, "status": "done", "data": data}


# ------------------------------------------------------------------------------ the manifest

def _load_manifest(path: Path) -> dict[str, dict]:
    """The entries of an earlier run by output name; {} when there is none or it is not one."""
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return {}
    if not isinstance(doc, dict) or doc.get("schema") != MANIFEST_SCHEMA:
        return {}
    if doc.get("versions") != versions():
        return {}  # other versions may write other bytes: nothing of that run is kept
    return {e["output"]: e for e in doc.get("tasks", [])
            if isinstance(e, dict) and isinstance(e.get("output"), str)}


def _still_done(entry: dict | None, task: Task, out: Path) -> bool:
    if entry is None or entry.get("status") != "done":
        return False
    if (entry.get("input_sha256"), entry.get("fingers"), entry.get("options")) != (
            task.input_sha256, task.fingers, list(task.options)):
        return False
    try:
        return _sha256((out / task.output).read_bytes()) == entry.get("output_sha256")
    except OSError:
        return False


def _entry(task: Task) -> dict:
    return {"output": task.output, "input": task.input, "fingers": task.fingers,
            "options": list(task.options), "input_sha256": task.input_sha256,
            "status": "pending", "output_sha256": None, "error": None, "seconds": None,
            "worker": None, "retries": None}


class _Manifest:
    def __init__(self, path: Path, header: dict, entries: list[dict]):
        self.path, self.header, self.entries = path, header, entries
        self.last = 0.0

    def counts(self) -> dict[str, int]:
        return {s: sum(e["status"] == s for e in self.entries) for s in STATUSES}

    def write(self, force: bool = False) -> None:
        now = time.monotonic()
        if not force and now - self.last < MANIFEST_EVERY:
            return
        from exactgrasp.outputs.files import write_atomic

        doc = {"schema": MANIFEST_SCHEMA, **self.header, "versions": versions(),
               "counts": self.counts()}
        # one line per task: a manifest of thousands of tasks stays readable and diffable
        head = json.dumps(doc, indent=1)[:-2]
        tasks = ",\n  ".join(json.dumps(e) for e in self.entries)
        write_atomic(self.path, f'{head},\n "tasks": [\n  {tasks}\n ]\n}}\n' if tasks
                     else f'{head},\n "tasks": []\n}}\n')
        self.last = now


# ------------------------------------------------------------------------------ the run

def check_timeout(timeout: float | None) -> None:
    """Refuse a ``--task-timeout`` that is not a positive finite number of seconds.

    Args:
        timeout: the seconds, or None (no timeout).

    Raises:
        InputError: ``timeout`` is not a positive finite number.

    Example:
        >>> check_timeout(None), check_timeout(2.5)
        (None, None)
        >>> try:
        ...     check_timeout(0)
        ... except Exception as e:
        ...     print(type(e).__name__, e)
        InputError --task-timeout: 0 is not a positive number of seconds
    """
    if timeout is not None and not 0 < timeout < math.inf:
        raise InputError(f"--task-timeout: {timeout} is not a positive number of seconds")


def run_tasks(tasks: Sequence[Task], out_dir: str | Path, *, scheduler: str | None = None,
              jobs: int = 1, timeout: float | None = None, header: dict | None = None,
              progress: Callable[[dict], None] | None = None,
              compute: Callable = golden_task) -> RunSummary:
    """Run the tasks not already done in ``out_dir`` (see the module docstring).

    ``scheduler``: the address of a running ``dask scheduler`` (``tcp://host:8786``); without
    it, a local cluster of ``jobs`` worker processes (``jobs`` 1: one after another in this
    process, no cluster). A task that fails, passes ``timeout`` seconds or whose worker dies is
    recorded and the run goes on. ``progress`` is called with each finished entry.
    ``compute(task, timeout)`` computes one task (default :func:`golden_task`).

    Args:
        tasks: the tasks, with distinct outputs.
        out_dir: the output directory (created if missing), holding ``manifest.json``.
        scheduler: a scheduler's address, or None.
        jobs: the local cluster's worker processes (1: no cluster).
        timeout: seconds per task, or None.
        header: extra fields of the manifest (the command and its options).
        progress: called with each finished manifest entry, or None.
        compute: computes one task: ``compute(task, timeout)`` gives a result dict.

    Returns:
        The :class:`RunSummary`.

    Raises:
        InputError: a bad ``timeout`` or ``out_dir``, two tasks with one output, or a
            scheduler that cannot be reached.

    Example:
        A ``compute`` that copies the input stands in for :func:`golden_task` (which
        starts a child process); the second run finds the task done and skips it:

        >>> import tempfile
        >>> from exactgrasp import __version__
        >>> def copy(task, timeout):
        ...     return {"status": "done", "data": task.text.encode(), "version": __version__}
        >>> with tempfile.TemporaryDirectory() as tmp:
        ...     t = Task("a-2f.json", "a.json", "{}\\n", 2)
        ...     first, again = run_tasks([t], tmp, compute=copy), run_tasks([t], tmp, compute=copy)
        >>> first.ok, first.counts["done"], again.skipped, again.manifest.name
        (True, 1, 1, 'manifest.json')
    """
    from exactgrasp.outputs.files import write_atomic
    from exactgrasp.outputs.inputs import output_dir

    check_timeout(timeout)
    names = [t.output for t in tasks]
    if len(set(names)) != len(names):
        raise InputError("two tasks would write the same file")
    out = output_dir(out_dir)
    old = _load_manifest(out / MANIFEST)
    entries, todo, skipped = [], [], 0
    for t in tasks:
        if _still_done(old.get(t.output), t, out):
            entries.append(old[t.output])
            skipped += 1
        else:
            entries.append(_entry(t))
            todo.append(t)
    by_name = {e["output"]: e for e in entries}
    # the scheduler's allowed-failures, once connected (None: no cluster, no retries)
    manifest = _Manifest(out / MANIFEST, {**(header or {}), "allowed_failures": None}, entries)
    manifest.write(force=True)  # the plan first: a run stopped now says what is pending

    def record(task: Task, result: dict) -> None:
        status, error, sha = result["status"], result.get("error"), None
        mine = versions()["exactgrasp"]
        if status == "done" and result.get("version") != mine:
            status, error = "failed", (f"the worker runs exactgrasp {result.get('version')}, "
                                       f"this command {mine}")
        if status == "done":  # the file first: an entry says done only of a written file
            write_atomic(out / task.output, result["data"])
            sha = _sha256(result["data"])
        e = by_name[task.output]
        e.update(status=status, error=error, output_sha256=sha,
                 seconds=result.get("seconds"), worker=result.get("worker"),
                 retries=result.get("retries", 0))  # here, without a cluster: never retried
        manifest.write()
        if progress is not None:
            progress(e)

    try:
        if not todo:
            pass
        elif scheduler is None and jobs <= 1:
            for t in todo:
                record(t, compute(t, timeout))
        else:
            _run_dask(todo, scheduler, jobs, timeout, compute, record, manifest.header)
    finally:
        manifest.write(force=True)
    return RunSummary(entries, skipped, manifest.path, manifest.counts())


@contextlib.contextmanager
def connect(scheduler: str | None = None, jobs: int = 1):
    """A dask.distributed Client of the scheduler at ``scheduler`` (an InputError naming it
    when it cannot be reached within CONNECT_TIMEOUT seconds), or without one of a local
    cluster of ``jobs`` worker processes of one thread each; closed (the local cluster
    stopped) on leaving, also on an error or Ctrl-C.

    Args:
        scheduler: a scheduler's address (``tcp://host:8786``), or None for a local cluster.
        jobs: the local cluster's worker processes.

    Returns:
        A context manager giving the Client.

    Raises:
        InputError: the scheduler cannot be reached.

    Example:
        Connecting starts or joins a cluster, so it is shown, not run here:

        >>> with connect(None, jobs=2) as client:  # doctest: +SKIP
        ...     print(len(client.nthreads()))
        2
        >>> CONNECT_TIMEOUT
        30
    """
    import logging

    from distributed import Client, LocalCluster

    cluster = None
    try:
        if scheduler is None:
            # every server on 127.0.0.1 only; the scheduler's HTTP server (which it starts even
            # without a dashboard) on a free port, not 8787, which another run may hold
            cluster = LocalCluster(n_workers=jobs, threads_per_worker=1, processes=True,
                                   host="127.0.0.1", dashboard_address="127.0.0.1:0",
                                   silence_logs=logging.ERROR)
            client = Client(cluster)
        else:
            try:
                client = Client(scheduler, timeout=CONNECT_TIMEOUT)
            except (OSError, TimeoutError, ValueError) as e:
                raise InputError(f"--scheduler: cannot connect to {scheduler} ({e})") from None
    except BaseException:
        if cluster is not None:
            cluster.close()
        raise
    try:
        yield client
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def _run_dask(todo, scheduler, jobs, timeout, compute, record, header: dict) -> None:
    """The tasks on the cluster; ``header["allowed_failures"]`` the scheduler's, and each
    result's ``retries`` the times its task was given to another worker after one died."""
    import uuid

    from distributed import as_completed

    with connect(scheduler, jobs) as client:
        allowed = header["allowed_failures"] = allowed_failures(client)
        run = uuid.uuid4().hex[:8]  # keys unique to this run: a shared scheduler keeps others
        futures = {client.submit(compute, t, timeout, key=f"exactgrasp-{run}-{t.output}",
                                 pure=False): t for t in todo}
        for fut in as_completed(futures):
            task = futures.pop(fut)
            deaths = worker_deaths(client, fut.key)  # before release: the scheduler forgets
            try:
                result = fut.result()
            except Exception as exc:  # the task raised, its worker died, or it was cancelled
                result = {"status": "failed",
                          "error": one_line(f"{type(exc).__name__}: {exc}")}
            fut.release()
            # a task the scheduler gave up on (KilledWorker) died allowed + 1 times, retried
            # allowed times
            retries = None if deaths is None else min(deaths, allowed) if allowed is not None \
                else deaths
            record(task, {**result, "retries": retries})


def allowed_failures(client) -> int | None:
    """The scheduler's ``allowed-failures``: how many times it gives a task to another
    worker after the worker running it died, before it fails the task (KilledWorker); None
    when the scheduler does not say (it runs no function sent to it).

    Args:
        client: a dask.distributed Client.

    Returns:
        The scheduler's allowed-failures, or None.

    Example:
        >>> from types import SimpleNamespace
        >>> class StubClient:  # stands in for a dask.distributed Client: no cluster is started
        ...     def run_on_scheduler(self, fn):
        ...         return fn(dask_scheduler=SimpleNamespace(
        ...             allowed_failures=3, tasks={"t": SimpleNamespace(suspicious=1)}))
        >>> allowed_failures(StubClient()), allowed_failures(object())
        (3, None)
    """
    try:
        return client.run_on_scheduler(lambda dask_scheduler: dask_scheduler.allowed_failures)
    except Exception:  # noqa: BLE001 - any refusal of the scheduler: not known
        return None


def worker_deaths(client, key) -> int | None:
    """How many workers died while the task ``key`` was theirs (the scheduler's count), or
    None when the scheduler does not say.

    Args:
        client: a dask.distributed Client.
        key: the task's key.

    Returns:
        The number of worker deaths, or None (also for a key the scheduler does not hold).

    Example:
        >>> from types import SimpleNamespace
        >>> class StubClient:  # stands in for a dask.distributed Client: no cluster is started
        ...     def run_on_scheduler(self, fn):
        ...         return fn(dask_scheduler=SimpleNamespace(
        ...             allowed_failures=3, tasks={"t": SimpleNamespace(suspicious=1)}))
        >>> worker_deaths(StubClient(), "t"), worker_deaths(StubClient(), "other")
        (1, None)
    """
    def read(dask_scheduler, key=key):  # runs on the scheduler (sent by value)
        ts = dask_scheduler.tasks.get(key)
        return None if ts is None else ts.suspicious

    try:
        return client.run_on_scheduler(read)
    except Exception:  # noqa: BLE001 - as allowed_failures
        return None


def golden_tasks(inputs: Sequence[str], fingers: Sequence[int] | None = None, *,
                 options: Sequence[str] = (), limits: Limits = DEFAULT_LIMITS
                 ) -> tuple[list[Task], list[tuple[str, int, str]]]:
    """The tasks of ``exactgrasp golden INPUT... --scheduler``: every input read and checked
    first (:func:`exactgrasp.outputs.golden.plan_golden`, within ``limits``), one task per input and finger count, and the
    (input, n, why) of the finger counts skipped because the input has fewer edges.

    Args:
        inputs: the input files (not ``-``).
        fingers: the finger counts, or None for the default 2, 3, 4.
        options: extra options of ``exactgrasp golden`` for every task.
        limits: the work limits.

    Returns:
        ``(tasks, skipped)``.

    Raises:
        InputError: standard input among ``inputs``, or as
            :func:`exactgrasp.outputs.golden.plan_golden`.
        LimitError: a work limit is exceeded.

    Example:
        >>> import tempfile
        >>> from pathlib import Path
        >>> with tempfile.TemporaryDirectory() as tmp:
        ...     f = Path(tmp, "triangle.json")
        ...     _ = f.write_text('{"vertices": [[0, 0], [1, 0], [0, 1]], "mu": "1/2"}')
        ...     tasks, skipped = golden_tasks([str(f)])
        >>> [(t.output, t.fingers) for t in tasks], [(n, why) for _, n, why in skipped]
        ([('triangle-2f.json', 2), ('triangle-3f.json', 3)], [(4, '4 fingers > 3 edges')])
    """
    from exactgrasp.outputs import golden
    from exactgrasp.outputs.inputs import STDIN, read_source

    if STDIN in [str(p) for p in inputs]:
        raise InputError("--scheduler: standard input ('-') cannot be sent to the workers; "
                         "give a file")
    problems, plan, limits = golden.plan_golden(inputs, fingers, limits=limits)
    texts = {p: read_source(p, limits.max_file_bytes).decode("utf-8-sig") for p, _ in problems}
    tasks = [Task(golden.golden_name(p, n), str(p), texts[p], n, tuple(options))
             for p, _, n in plan]
    planned = {(p, n) for p, _, n in plan}
    counts = golden.finger_counts(fingers)
    skipped = [(str(p), n, f"{n} fingers > {len(prob.polygon.edges)} edges")
               for p, prob in problems for n in counts if (p, n) not in planned]
    return tasks, skipped


def one_line(text: str) -> str:
    """``text`` on one line: runs of white space (newlines too) as one space, at most 500
    characters (a manifest entry's or the command's error).

    Args:
        text: any text.

    Returns:
        The one line.

    Example:
        >>> one_line("ZeroDivisionError:\\n  division   by zero")
        'ZeroDivisionError: division by zero'
        >>> len(one_line("x" * 1000))
        500
    """
    return " ".join(text.split())[:500]
