"""Golden-value corpus: analysis files for testing other implementations, and their writer.

A golden file is exactly the output of ``exactgrasp analyze FILE --fingers n --format json``
(schema ``exactgrasp.analysis/2``, JSON Schema ``schemas/analysis-2.json``) for every
combination of ``n`` edges of the input; it is named ``<input stem>-<n>f.json``. Writing is
deterministic, so regenerating a corpus gives byte-identical files. They are read back exactly
by :func:`exactgrasp.outputs.schema.load_analysis`.
"""

from __future__ import annotations

import os
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Iterable, Sequence

from exactgrasp.errors import InputError
from exactgrasp.core.limits import DEFAULT_LIMITS, Limits
from exactgrasp.outputs.files import commit, stage, write_atomic

__all__ = ["golden_name", "golden_text", "write_golden", "plan_golden", "finger_counts",
           "write_atomic", "GoldenResult", "DEFAULT_FINGERS", "CORPUS"]

#: Finger counts written when none are given.
DEFAULT_FINGERS = (2, 3, 4)

#: The shipped corpus (examples/<stem>.json -> tests/golden/<stem>-<n>f.json). "redundant-facets"
#: has pieces whose defining constraints include redundant ones, which must not move the
#: canonical centre.
CORPUS: tuple[tuple[str, tuple[int, ...]], ...] = (
    ("triangle", (2, 3)),
    ("square", (2, 3, 4)),
    ("rectangle", (2, 3)),
    ("paper", (2, 3, 4)),
    ("hexagon", (2, 3)),
    ("l-shape", (2, 3)),
    ("sliver", (2, 3)),
    ("parallelogram", (2, 3)),
    ("frictionless", (2, 3, 4)),
    ("rectangle-mu0", (2, 3, 4)),
    ("coords-1e9", (2, 3)),
    ("coords-1e-9", (2, 3)),
    ("redundant-facets", (2, 3)),
)


# ------------------------------------------------------------------------------ writing

def golden_name(input_path: str | Path, fingers: int) -> str:
    """The golden file name of ``input_path`` at ``fingers`` fingers: ``<stem>-<n>f.json``
    (``stdin-<n>f.json`` for ``-``, standard input).

    Args:
        input_path: the input file's path, or ``-`` for standard input.
        fingers: the finger count.

    Returns:
        The file name, without a directory.

    Example:
        >>> golden_name("examples/paper.json", 3), golden_name("-", 2)
        ('paper-3f.json', 'stdin-2f.json')
    """
    from exactgrasp.outputs.inputs import source_stem

    return f"{source_stem(input_path)}-{fingers}f.json"


def golden_text(problem, fingers: int, *, method: str = "lp", limits: Limits = DEFAULT_LIMITS,
                jobs: int = 1, certificates: bool = False) -> str:
    """The analysis JSON of every combination of ``fingers`` edges of ``problem`` (within
    ``limits``).

    ``problem`` is an :class:`~exactgrasp.outputs.inputs.Problem`; its own ``fingers`` and ``edges`` are
    ignored (a golden file covers all combinations). With ``certificates`` every claim gets
    its certificate (docs/certificates.md); every other byte is the same.

    Args:
        problem: the parsed input.
        fingers: the finger count.
        method: the inscribed-ball method (as ``exactgrasp.analyze``).
        limits: the work limits.
        jobs: worker processes for the analysis.
        certificates: whether every claim carries its certificate.

    Returns:
        The ``exactgrasp.analysis/2`` JSON text, ending in a newline.

    Raises:
        InputError: ``fingers`` is not a finger count for the polygon.
        LimitError: a work limit is exceeded.

    Example:
        >>> import json
        >>> from exactgrasp.outputs.inputs import parse_problem
        >>> square = parse_problem('{"vertices": [[0, 0], [1, 0], [1, 1], [0, 1]], "mu": "1/2"}')
        >>> d = json.loads(golden_text(square, 2))
        >>> d["schema"], len(d["candidates"]), d["best"]["radius"]["exact"]
        ('exactgrasp.analysis/2', 6, 'sqrt(2)/4')
    """
    from exactgrasp.core import analysis
    from exactgrasp.outputs import report

    res = analysis.analyze(problem.polygon, problem.mus, fingers, None, method=method,
                           limits=limits, jobs=jobs)
    return report.analysis_json(res, certificates=certificates)


@dataclass(frozen=True)
class GoldenResult:
    """One (input, finger count): the file written, or why it was skipped, and the time taken.

    Example:
        >>> r = GoldenResult("triangle.json", 4, None, 0.0, "4 fingers > 3 edges")
        >>> r.path is None, r.skipped
        (True, '4 fingers > 3 edges')
    """

    input: str
    fingers: int
    path: Path | None
    seconds: float
    skipped: str | None = None


def finger_counts(fingers: Sequence[int] | None) -> tuple[int, ...]:
    """The finger counts to write: ``fingers`` in their order with repeats dropped (``2,2``
    asks for one file), DEFAULT_FINGERS when None.

    Args:
        fingers: the finger counts asked for, or None.

    Returns:
        The finger counts as a tuple.

    Example:
        >>> finger_counts([3, 2, 3]), finger_counts(None)
        ((3, 2), (2, 3, 4))
    """
    return tuple(dict.fromkeys(DEFAULT_FINGERS if fingers is None else fingers))


def _file_key(path: str):
    """What makes two inputs one file: its device and inode (``a/obj.json`` and
    ``./a/obj.json``, a link and its target), or the path when it cannot be read (reading it
    reports why)."""
    from exactgrasp.outputs.inputs import STDIN

    if path == STDIN:
        return STDIN
    try:
        st = os.stat(path)
    except (OSError, ValueError):
        return os.path.abspath(path)
    return st.st_dev, st.st_ino


def _distinct_inputs(inputs: Iterable[str | Path]) -> list[str]:
    """The inputs in order, a file given twice kept once (its golden files are the same); two
    different files whose golden files would have the same names are an InputError."""
    from exactgrasp.outputs import inputs as _inputs

    seen: dict[object, str] = {}
    stems: dict[str, str] = {}
    for p in map(str, inputs):
        key = _file_key(p)
        if key in seen:
            continue
        stem = _inputs.source_stem(p)
        if stem in stems:
            raise InputError(f"{_inputs.source_name(p)} and {_inputs.source_name(stems[stem])} "
                             f"are different files with the same name stem: both would write "
                             f"{stem}-<n>f.json (rename one, or write them to different --out "
                             f"directories)")
        seen[key], stems[stem] = p, p
    return list(seen.values())


def plan_golden(inputs: Iterable[str | Path], fingers: Sequence[int] | None = None, *,
                limits: Limits = DEFAULT_LIMITS):
    """Read and check every input, and list the (input, problem, finger count) to compute.

    Returns ``(problems, plan, limits)``: ``problems`` the ``(input, Problem)`` pairs in order,
    ``plan`` the ``(input, Problem, n)`` triples with ``n`` at most the input's number of
    edges, and ``limits`` (the limits.Limits used). A file or a finger count given twice is
    planned once (:func:`finger_counts`). Raises InputError (naming the input) for a bad
    input, two different inputs with the same stem, a finger count above every input's
    edges, or a work limit exceeded: all before anything is computed.

    Args:
        inputs: the input files (``-`` for standard input).
        fingers: the finger counts, or None for DEFAULT_FINGERS.
        limits: the work limits.

    Raises:
        InputError: see above.
        LimitError: a work limit is exceeded.

    Example:
        >>> import tempfile
        >>> from pathlib import Path
        >>> with tempfile.TemporaryDirectory() as tmp:
        ...     f = Path(tmp, "square.json")
        ...     _ = f.write_text('{"vertices": [[0, 0], [1, 0], [1, 1], [0, 1]], "mu": "1/2"}')
        ...     problems, plan, limits = plan_golden([f, f], [2, 3])
        ...     print(len(problems), [n for _, _, n in plan])
        1 [2, 3]
    """
    from exactgrasp.core import analysis
    from exactgrasp.outputs import inputs as _inputs

    inputs = _distinct_inputs(inputs)
    problems = [(p, _inputs.load_problem(p, limits=limits)) for p in inputs]
    most = max(len(prob.polygon.edges) for _, prob in problems)
    given, fingers = fingers is not None, finger_counts(fingers)
    for n in fingers:
        if given and n > most:
            raise InputError(f"--fingers: {n} is more than the edges of every input "
                             f"(at most {most})")
    plan = [(p, prob, n) for p, prob in problems for n in fingers
            if n <= len(prob.polygon.edges)]
    for p, prob, n in plan:  # fail fast: finger counts and work limits, before any analysis
        with _inputs.naming(_inputs.source_name(p)):
            analysis.analyze(prob.polygon, prob.mus, n, None, pieces=False, limits=limits)
            # the CPU-time estimate too, which analyze without pieces does not apply
            analysis.check_work(len(prob.polygon.edges), n, limits, polygon=prob.polygon,
                                mus=prob.mus)
    return problems, plan, limits


def write_golden(inputs: Iterable[str | Path], out_dir: str | Path,
                 fingers: Sequence[int] | None = None, *, method: str = "lp",
                 limits: Limits = DEFAULT_LIMITS, jobs: int = 1,
                 certificates: bool = False) -> list[GoldenResult]:
    """Write ``out_dir/<stem>-<n>f.json`` for every input and finger count (default
    DEFAULT_FINGERS).

    A finger count above the number of edges of an input is skipped for that input (reported in
    the result, no file); a count given in ``fingers`` that is above the number of edges of
    every input is an InputError (the default 2, 3, 4 is only skipped on triangles). A file or
    a finger count given twice is written once; two different inputs with the same stem are
    an InputError (their files would have the same names). Any other problem (bad input, a work limit exceeded) raises, naming the input. Every input is
    read and checked before anything is computed, and every file is computed (under a
    temporary name in ``out_dir``) before the first one takes its name: an error or an
    interruption leaves no partial output.

    Args:
        inputs: the input files (``-`` for standard input).
        out_dir: the directory to write into.
        fingers: the finger counts, or None for DEFAULT_FINGERS.
        method: the inscribed-ball method (as ``exactgrasp.analyze``).
        limits: the work limits.
        jobs: worker processes for each analysis.
        certificates: whether every claim carries its certificate.

    Returns:
        One :class:`GoldenResult` per input and finger count, in order.

    Raises:
        InputError: a bad input or ``out_dir``, inputs with the same stem, or a finger count
            above every input's edges.
        LimitError: a work limit is exceeded.

    Example:
        >>> import tempfile
        >>> from pathlib import Path
        >>> with tempfile.TemporaryDirectory() as tmp:
        ...     f = Path(tmp, "square.json")
        ...     _ = f.write_text('{"vertices": [[0, 0], [1, 0], [1, 1], [0, 1]], "mu": "1/2"}')
        ...     print([(r.fingers, r.path.name) for r in write_golden([f], tmp, [2])])
        [(2, 'square-2f.json')]
    """
    from exactgrasp.outputs import inputs as _inputs

    problems, plan, limits = plan_golden(inputs, fingers, limits=limits)
    fingers = finger_counts(fingers)
    out = _inputs.output_dir(out_dir)  # before the long part: a bad --out fails at once
    staged: dict[tuple[str, int], tuple[Path, float]] = {}
    try:
        for p, prob, n in plan:  # each file under a temporary name: memory stays bounded
            t0 = time.perf_counter()
            with _inputs.naming(_inputs.source_name(p)):
                text = golden_text(prob, n, method=method, jobs=jobs, limits=limits,
                                   certificates=certificates)
            staged[p, n] = stage(out / golden_name(p, n), text), time.perf_counter() - t0
        results = []
        for p, prob in problems:
            for n in fingers:
                if (p, n) not in staged:
                    results.append(GoldenResult(p, n, None, 0.0,
                                                f"{n} fingers > {len(prob.polygon.edges)} "
                                                f"edges"))
                    continue
                part, seconds = staged[p, n]
                results.append(GoldenResult(p, n, commit(part, out / golden_name(p, n)),
                                            seconds))
    finally:  # an error or Ctrl-C on the way leaves no partial output
        for part, _ in staged.values():
            part.unlink(missing_ok=True)
    return results

