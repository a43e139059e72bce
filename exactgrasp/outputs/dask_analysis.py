"""One analysis's candidates as tasks on a dask.distributed cluster (``analyze --scheduler``).

:func:`dask_executor` gives :func:`exactgrasp.core.analysis.analyze` an ``executor``: the
combinations go to the cluster in batches of consecutive combinations (:func:`batches`: about
BATCHES_PER_THREAD a thread, at most MAX_BATCH combinations each, so that the scheduler holds
a few hundred tasks, not one per candidate, and a lost worker costs little). Each batch runs
the analysis's own candidate job on a worker and sends the candidates (and, for JSON, their
texts) back; they are handed to the analysis in candidate order, so the output is the one of
``--jobs 1`` byte for byte (a text a worker could print otherwise is made here, as with
``--jobs``: exactgrasp.core.numbers.printing_is_canonical).

A batch whose worker dies is run again by the scheduler on another worker, up to its
``allowed-failures`` times (Dask's ``distributed.scheduler.allowed-failures``, 3 by default);
a batch that fails for good is split and each of its candidates sent alone, and a candidate
that fails for good alone is a TaskError naming it: nothing is printed. On Ctrl-C or an error
the batches are cancelled; a running batch stops after its current candidate.
"""

from __future__ import annotations

import contextlib
import math
import sys
from typing import Callable, Sequence

from exactgrasp.errors import InputError, TaskError

__all__ = ["DaskExecutor", "dask_executor", "batches", "run_batch", "MAX_BATCH",
           "BATCHES_PER_THREAD"]

#: Most combinations in one task.
MAX_BATCH = 16
#: Tasks per thread of the cluster (when there are enough combinations): the last tasks to
#: finish are small beside the whole run.
BATCHES_PER_THREAD = 4
#: Seconds to wait for a first worker on a scheduler that has none.
WORKER_TIMEOUT = 60


def batches(count: int, threads: int) -> list[range]:
    """The indices 0..count-1 in consecutive batches: about BATCHES_PER_THREAD per thread, at
    most MAX_BATCH each.

    Args:
        count: the number of combinations.
        threads: the cluster's threads in all (at least 1 is assumed).

    Returns:
        Consecutive ranges covering 0..count-1, in order.

    Example:
        >>> batches(10, 1)
        [range(0, 3), range(3, 6), range(6, 9), range(9, 10)]
        >>> len(batches(1000, 2)), max(len(b) for b in batches(1000, 2)) == MAX_BATCH
        (63, True)
    """
    size = max(1, min(MAX_BATCH, math.ceil(count / (BATCHES_PER_THREAD * max(1, threads)))))
    return [range(i, min(i + size, count)) for i in range(0, count, size)]


def _still_wanted() -> bool:
    """On a worker: whether the task running in this thread is still wanted (the client has
    not cancelled it nor gone away); elsewhere True."""
    try:
        from distributed import get_worker

        worker = get_worker()
        ts = worker.state.tasks.get(worker.get_current_task())
    except (ValueError, AttributeError, KeyError):
        return True
    return ts is not None and ts.state == "executing"


def run_batch(job: Callable, shared: tuple, combos: Sequence, int_max_str_digits: int):
    """On a worker: ``job(labels, shared)`` for each combination, with this worker's exactgrasp
    version: ``(version, results)``, or None when the task was cancelled meanwhile.

    The client's limit on int <-> str conversions (the command lifts it) is taken unless this
    worker's is already as high: a worker's tasks may share its process, and the limit only
    guards Python's own conversions, never an input of ours (they are checked when read).

    Args:
        job: the analysis's candidate job, called as ``job(labels, shared)``.
        shared: what every candidate of the analysis shares (polygon, mus, options).
        combos: the batch's combinations of edge labels.
        int_max_str_digits: the client's ``sys.get_int_max_str_digits()``.

    Returns:
        ``(version, results)`` in the order of ``combos``, or None when cancelled.

    Example:
        >>> import sys
        >>> from exactgrasp import __version__
        >>> job = lambda labels, shared: sum(labels) + shared[0]
        >>> version, results = run_batch(job, (10,), [(1, 2, 4)], sys.get_int_max_str_digits())
        >>> version == __version__, results
        (True, [17])
    """
    from exactgrasp import __version__

    current = sys.get_int_max_str_digits()
    if current and (int_max_str_digits == 0 or int_max_str_digits > current):
        sys.set_int_max_str_digits(int_max_str_digits)
    out = []
    for labels in combos:
        if out and not _still_wanted():
            return None  # nobody reads the rest: free the worker
        out.append(job(labels, shared))
    return __version__, out


def _labels(labels) -> str:
    return "-".join(str(x) for x in labels)


class DaskExecutor:
    """Runs an analysis's candidates on the cluster of ``client`` (see the module docstring);
    ``threads``: the cluster's threads in all, when it was connected.

    Calling it with ``(job, shared, combos, take)`` runs ``job`` on every combination in
    :func:`batches` and calls ``take(i, result)`` in the order of ``combos``.

    Raises:
        TaskError: a candidate failed for good alone, or a worker runs another exactgrasp.

    Example:
        >>> from types import SimpleNamespace
        >>> class StubClient:  # stands in for a dask.distributed Client: no cluster is started
        ...     def nthreads(self):
        ...         return {"tcp://10.0.0.1:4001": 2, "tcp://10.0.0.2:4001": 2}
        ...     def run_on_scheduler(self, fn):
        ...         return fn(dask_scheduler=SimpleNamespace(
        ...             allowed_failures=3, tasks={"t": SimpleNamespace(suspicious=1)}))
        >>> ex = DaskExecutor(StubClient(), "tcp://10.0.0.1:8786")
        >>> ex.threads, len(batches(100, ex.threads))
        (4, 15)
    """

    def __init__(self, client, where: str):
        self.client, self.where = client, where
        self.threads = sum(client.nthreads().values())

    def __call__(self, job: Callable, shared: tuple, combos: Sequence, take: Callable) -> None:
        import uuid

        from distributed import as_completed

        from exactgrasp import __version__

        run = uuid.uuid4().hex[:8]  # keys unique to this run: a shared scheduler keeps others
        digits = sys.get_int_max_str_digits()
        pending: dict = {}

        def submit(part: range):
            fut = self.client.submit(run_batch, job, shared, [combos[i] for i in part], digits,
                                     key=f"exactgrasp-analyze-{run}-{part.start}-{len(part)}",
                                     pure=False)
            pending[fut] = part
            return fut

        ready, nxt = {}, 0
        done = as_completed([submit(p) for p in batches(len(combos), self.threads)])
        try:
            for fut in done:
                part = pending.pop(fut)
                try:
                    version, results = fut.result()
                except Exception as exc:  # its workers died, or it raised
                    if len(part) == 1:
                        raise TaskError(self._failed(combos[part.start], exc)) from None
                    for i in part:  # each alone: the one that fails is named
                        done.add(submit(range(i, i + 1)))
                    continue
                finally:
                    fut.release()
                if version != __version__:
                    raise TaskError(f"--scheduler: a worker of {self.where} runs exactgrasp "
                                    f"{version}, this command {__version__}")
                ready.update(zip(part, results))
                while nxt in ready:
                    take(nxt, ready.pop(nxt))
                    nxt += 1
        finally:
            if pending:  # an error or Ctrl-C: the cluster stops what is left
                self.client.cancel(list(pending), force=True)

    def _failed(self, labels, exc: BaseException) -> str:
        from exactgrasp.outputs.cluster import one_line

        why = one_line(f"{type(exc).__name__}: {exc}")
        return f"--scheduler: candidate {_labels(labels)} failed on {self.where}: {why}"


@contextlib.contextmanager
def dask_executor(scheduler: str | None = None, jobs: int = 1):
    """A :class:`DaskExecutor` on the scheduler at ``scheduler`` (or a local cluster of ``jobs``
    worker processes), its client closed on leaving. A scheduler with no worker is waited for
    WORKER_TIMEOUT seconds, then an InputError.

    Args:
        scheduler: a scheduler's address (``tcp://host:8786``), or None for a local cluster.
        jobs: the local cluster's worker processes.

    Returns:
        A context manager giving the :class:`DaskExecutor`.

    Raises:
        InputError: the scheduler cannot be reached or has no worker in time.

    Example:
        The call itself starts or joins a cluster, so it is shown, not run here; the
        executor splits the candidates as :func:`batches` does:

        >>> from exactgrasp import analyze, friction_coefficients, make_polygon
        >>> with dask_executor(None, jobs=2) as ex:  # doctest: +SKIP
        ...     res = analyze(make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]]),
        ...                   friction_coefficients("1/2", 4), 3, executor=ex)
        >>> WORKER_TIMEOUT, batches(4, 2)
        (60, [range(0, 1), range(1, 2), range(2, 3), range(3, 4)])
    """
    from exactgrasp.outputs import cluster

    with cluster.connect(scheduler, jobs) as client:
        try:
            client.wait_for_workers(1, timeout=WORKER_TIMEOUT)
        except TimeoutError:
            raise InputError(f"--scheduler: {scheduler} has no worker (none joined within "
                             f"{WORKER_TIMEOUT} s)") from None
        yield DaskExecutor(client, scheduler or "the local cluster")
