"""The whole exact pipeline for one polygon: candidates, span vectors, hyperplanes, pieces,
balls, volumes, the Stable GFPR per candidate and the best candidate.

Candidates are the combinations of ``fingers`` edges in lexicographic order of their labels
(or the one combination given with ``edges``). A combination is a candidate (graspable) iff
{k >= 0 : E1 k = 0} contains a nonzero k (section 2.2), i.e. iff it has a span vector.
"""

from __future__ import annotations

import dataclasses
import functools
import math
import os
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Sequence

from exactgrasp.core import numbers
from exactgrasp.core.balls import inscribed_ball, paper_ball
from exactgrasp.core.cone import extreme_rays_cdd
from exactgrasp.core.epsilon import BestEpsilon, Epsilon, best_epsilon, grasp_epsilon
from exactgrasp.core.epsilon import torque_scale as rho_of
from exactgrasp.errors import InputError, LimitError
from exactgrasp.structure import check_fingers, edge_combinations
from exactgrasp.core.friction import ConeEdge, cone_columns
from exactgrasp.core.hyperplanes import Hyperplane, boundary_hyperplane
from exactgrasp.core.icr import ball_cube, best_piece, gfpr_cube, piece_cube
from exactgrasp.core.numbers import Radical
from exactgrasp.core.polygon import Edge, Polygon
from exactgrasp.core.regions import Piece, make_pieces
from exactgrasp.core.stable import PieceResult, choose_stable, contact_points, rank_key_compare
from exactgrasp.core.volume import volume_l

__all__ = ["Candidate", "Analysis", "analyze", "analyze_candidate", "check_work",
           "piece_result", "MAX_COMBINATIONS", "MAX_FINGERS", "RANK_BY"]

#: Default largest number of edge combinations analysed (raise with ``max_combinations``).
MAX_COMBINATIONS = 500
#: Default largest number of fingers (raise with ``max_fingers``).
MAX_FINGERS = 6
#: With the default combination limit, a job whose estimated CPU time (below) exceeds this
#: many seconds is refused too, so that the default limits never start a job of hours; an
#: explicit ``max_combinations`` lifts it.
MAX_ESTIMATED_SECONDS = 1800

#: Measured by ``make bench`` on a 2-core machine (December 2026): typical pieces per graspable
#: candidate and CPU seconds per piece at n fingers. Used only to estimate refused jobs.
PIECES_PER_CANDIDATE = {2: 6, 3: 25, 4: 180, 5: 750, 6: 2100}
SECONDS_PER_PIECE = {2: 0.0003, 3: 0.0009, 4: 0.0016, 5: 0.004, 6: 0.015}


def estimated_seconds(fingers: int, combinations: int) -> float:
    """A rough CPU-time estimate of analysing ``combinations`` candidates of ``fingers`` edges
    (the bench's typical pieces per candidate times its cost per piece)."""
    k = min(max(fingers, 2), 6)
    return combinations * PIECES_PER_CANDIDATE[k] * SECONDS_PER_PIECE[k] * (
        4 ** max(0, fingers - 6))


def check_work(edges: int, fingers: int, max_combinations: int | None = None, *,
               pieces: bool = True) -> None:
    """Raise LimitError when every combination of ``fingers`` of ``edges`` edges is more than
    ``max_combinations`` (default MAX_COMBINATIONS) or, at the default limit and with
    ``pieces``, estimated (:func:`estimated_seconds`) beyond MAX_ESTIMATED_SECONDS of CPU."""
    count = math.comb(edges, fingers)
    limit = MAX_COMBINATIONS if max_combinations is None else max_combinations
    est = estimated_seconds(fingers, count) if pieces else 0.0
    if count > limit or (max_combinations is None and est > MAX_ESTIMATED_SECONDS):
        raise LimitError(f"fingers: {count} combinations of {fingers} of {edges} edges would "
                         f"take about {_duration(est)} of CPU (the limit is {limit} "
                         f"combinations and {_duration(MAX_ESTIMATED_SECONDS)}; raise it "
                         f"with --max-combinations, or choose --edges)")


def _duration(seconds: float) -> str:
    if seconds < 90:
        return f"{seconds:.0f} s"
    if seconds < 5400:
        return f"{seconds / 60:.0f} min"
    return f"{seconds / 3600:.1f} h"


def default_jobs() -> int:
    """The number of cores this process may use (the default of ``--jobs``)."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not on Linux
        return max(1, os.cpu_count() or 1)


@dataclass
class Candidate:
    """One combination of edges and everything computed for it."""

    edges: tuple[Edge, ...]
    columns: list[ConeEdge]
    rays: list[tuple[Fraction, ...]]
    hyperplanes: list[Hyperplane] = field(default_factory=list)
    pieces: list[PieceResult] = field(default_factory=list)
    stable: PieceResult | None = None
    #: how many pieces there were when ``pieces`` was not kept (analyze(keep_pieces=False))
    piece_count: int | None = None
    #: the Ferrari–Canny epsilon at the stable centre (epsilon.py), None without a Stable GFPR
    epsilon: Epsilon | None = None
    #: the largest epsilon found over the GFPR (analyze(epsilon_search=True)), else None
    epsilon_best: BestEpsilon | None = None
    #: the Ferrari–Canny epsilon at the centre of the best piece's cube (icr), else None
    epsilon_icr: Epsilon | None = None
    #: the piece with the largest cube (independent contact regions, icr.best_piece)
    icr: PieceResult | None = None
    #: the largest cube of the whole GFPR (icr.gfpr_cube), with analyze(true_icr=True)
    gfpr_icr: object = None

    @property
    def labels(self) -> tuple[int, ...]:
        return tuple(e.label for e in self.edges)

    @property
    def graspable(self) -> bool:
        return bool(self.rays)

    def contact_points(self):
        if self.stable is None:
            return None
        return contact_points(self.edges, self.stable.ball.center_s)

    @property
    def ball_cube(self):
        """The largest cube inside the stable ball (w = r / sqrt(n)), or None."""
        if self.stable is None:
            return None
        return ball_cube(self.stable.ball.center_s, self.stable.radius,
                         self.stable.piece.lengths2)


#: What candidates can be ranked by (``analyze(rank_by=...)``): the stable ball's radius (the
#: paper's rule, section 4.3), the largest piece cube (the independent contact regions) or the
#: Ferrari–Canny epsilon at the stable centre (epsilon.py).
RANK_BY = ("ball", "icr", "epsilon")


@dataclass
class Analysis:
    polygon: Polygon
    mus: tuple[Fraction, ...]
    fingers: int
    candidates: list[Candidate]
    rank_by: str = "ball"

    @property
    def ranking(self) -> list[Candidate]:
        """Graspable candidates with a Stable GFPR, most stable first (stable.py); with
        rank_by "icr", by the best piece's cube half-width (then its volume, then labels); with
        "epsilon", by the larger epsilon at the stable centre, exactly (then the ball's rule)."""
        have = [c for c in self.candidates if c.stable is not None]
        if self.rank_by == "epsilon":
            def by_epsilon(a, b):
                ea, eb = a.epsilon.epsilon2, b.epsilon.epsilon2
                return ((eb > ea) - (eb < ea)) or rank_key_compare((a.stable, a.labels),
                                                                   (b.stable, b.labels))
            return sorted(have, key=functools.cmp_to_key(by_epsilon))
        if self.rank_by == "icr":
            return sorted(have, key=functools.cmp_to_key(
                lambda a, b: rank_key_compare((a.icr, a.labels), (b.icr, b.labels),
                                              metric=lambda p: p.cube.half_width)))
        return sorted(have, key=functools.cmp_to_key(
            lambda a, b: rank_key_compare((a.stable, a.labels), (b.stable, b.labels))))

    @property
    def best(self) -> Candidate | None:
        r = self.ranking
        return r[0] if r else None


def analyze_candidate(polygon: Polygon, mus: Sequence[Fraction], labels: Sequence[int], *,
                      pieces: bool = True, method: str = "lp",
                      true_icr: bool = False, torque_scale: object = "radius",
                      epsilon_search: bool = False) -> Candidate:
    """Everything for one combination of edge labels (1-based).

    With pieces: the Ferrari–Canny epsilon at the stable centre and at the best piece's cube
    centre (``torque_scale`` rho, see epsilon.torque_scale) and, with ``epsilon_search``, the
    best epsilon found over the GFPR.
    """
    edges = tuple(polygon.edge(i) for i in labels)
    cols = cone_columns(edges, mus)
    rays = extreme_rays_cdd([[c.v[0] for c in cols], [c.v[1] for c in cols]])
    cand = Candidate(edges, cols, rays)
    if not rays:
        return cand
    cand.hyperplanes = [boundary_hyperplane(j, edges, cols, r) for j, r in enumerate(rays, 1)]
    if pieces:
        cand.pieces = [piece_result(p, method) for p in make_pieces(cand.hyperplanes)]
        cand.stable = choose_stable(cand.pieces)
        cand.icr = best_piece(cand.pieces)
        if true_icr and cand.pieces:
            cand.gfpr_icr = gfpr_cube(cand.hyperplanes, cand.pieces)
        if cand.stable is not None:
            cand.epsilon = grasp_epsilon(polygon, mus, labels, cand.stable.ball.center_s,
                                         scale=torque_scale)
            if epsilon_search:
                cand.epsilon_best = best_epsilon(polygon, mus, labels, cand.pieces,
                                                 scale=torque_scale,
                                                 start=cand.stable.ball.center_s)
        if cand.icr is not None:
            cand.epsilon_icr = grasp_epsilon(polygon, mus, labels, cand.icr.cube.center_s,
                                             scale=torque_scale)
    return cand


def piece_result(piece: Piece, method: str) -> PieceResult:
    """The PieceResult of a piece: its exact volume (eq. 54), largest inscribed ball (by
    ``method``, "lp" or "paper": eqs. 39-52) and largest cube (icr.piece_cube); an empty
    piece gets volume 0 and no ball."""
    if piece.empty:
        return PieceResult(piece, Radical(0), None)
    volume = volume_l(piece)
    # the face masks and integer vertex rows served the volume; the result keeps the piece
    # itself (its value is unchanged: they take no part in ==), at a third of the memory
    lean = dataclasses.replace(piece, tight_masks=(), vertices_h=())
    cube = piece_cube(piece)
    if method == "paper":
        ball, counts = paper_ball(piece)
        return PieceResult(lean, volume, ball, counts, cube)
    return PieceResult(lean, volume, inscribed_ball(piece, "lp"), None, cube)


def analyze(polygon: Polygon, mus: Sequence[Fraction], fingers: int,
            edges: Sequence[int] | None = None, *, pieces: bool = True, method: str = "lp",
            max_combinations: int | None = None, max_fingers: int = MAX_FINGERS,
            jobs: int = 1, progress=None, render=None, sink=None,
            keep_pieces: bool = True, true_icr: bool = False,
            rank_by: str = "ball", torque_scale: object = "radius",
            epsilon_search: bool = False) -> Analysis:
    """Run the pipeline on every combination of ``fingers`` edges (or on ``edges`` only).

    ``jobs`` > 1 analyses the candidates in that many worker processes; the result (and so
    every output) is the same for every ``jobs``: candidates are independent and are collected
    in their order. ``progress``, if given, is called with each finished Candidate.
    ``render`` (a picklable function of a Candidate, e.g. its JSON text) runs beside the
    analysis, in the worker that made the candidate, and ``sink(index, result)`` receives its
    results in candidate order: so an output is made in parallel too; a result is None when
    the worker's text could depend on its history (numbers.printing_is_canonical), and the
    caller renders that candidate itself (its pieces are kept). With ``keep_pieces``
    false the returned candidates keep their stable piece but not the list of pieces (what a
    rendered output needs no more; it saves sending them back from the workers).
    ``true_icr`` adds the largest cube of each candidate's whole GFPR (icr.gfpr_cube);
    ``rank_by`` is one of RANK_BY.
    ``torque_scale`` and ``epsilon_search``: the Ferrari–Canny epsilon (analyze_candidate).
    """
    N = len(polygon.edges)
    if rank_by not in RANK_BY:
        raise InputError(f"rank-by: {rank_by!r} is not one of {', '.join(RANK_BY)}")
    check_fingers(fingers, N)
    if fingers > max_fingers:
        raise LimitError(f"fingers: {fingers} exceeds the limit of {max_fingers} "
                         f"(raise it with --max-fingers)")
    if edges is None:
        check_work(N, fingers, max_combinations, pieces=pieces)
    combos = edge_combinations(N, fingers, edges)
    rho_of(polygon, torque_scale)  # a bad torque scale is an InputError before any work
    work = [(polygon, tuple(mus), c, pieces, method, render, keep_pieces, true_icr,
             torque_scale, epsilon_search) for c in combos]
    cands: list[Candidate] = []

    def take(i, done):
        cand, out = done
        cands.append(cand)
        if sink is not None and render is not None:
            sink(i, out)
        if progress is not None:
            progress(cand)

    if jobs > 1 and len(combos) > 1:
        import sys

        pool = _pool_context().Pool(min(jobs, len(combos)), initializer=_worker_init,
                                    initargs=(sys.get_int_max_str_digits(),))
        try:
            for i, done in enumerate(pool.imap(_candidate_job, work, chunksize=1)):
                take(i, done)
        except BaseException:
            # an error or Ctrl-C: stop the workers now, not after the queued candidates
            pool.terminate()
            raise
        finally:
            pool.close()
            pool.join()
    else:
        for i, job in enumerate(work):
            take(i, _candidate_job(job))
    return Analysis(polygon, tuple(mus), fingers, cands, rank_by)


def _pool_context():
    """The multiprocessing context of the worker pool: fork when this process runs no other
    thread (the workers inherit the loaded modules at no cost), forkserver otherwise: a child
    forked from a process with threads (a dask client's event loop, say, in a library caller or
    a test run) can block for ever on a lock that another thread held at the fork. The
    forkserver's own process has one thread and the exact pipeline loaded."""
    import multiprocessing
    import threading

    if threading.active_count() == 1:
        return multiprocessing.get_context("fork")
    ctx = multiprocessing.get_context("forkserver")
    ctx.set_forkserver_preload(["exactgrasp.core.analysis", "exactgrasp.outputs.report"])
    return ctx


def _worker_init(int_max_str_digits: int) -> None:
    """Each worker: the parent's limit on int <-> str conversions (the CLI lifts it; a forked
    worker inherits it, a forkserver's does not), and Ctrl-C ignored: it reaches the whole
    process group, the parent stops the pool and the workers stay quiet."""
    import signal
    import sys

    sys.set_int_max_str_digits(int_max_str_digits)
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def _candidate_job(job) -> tuple[Candidate, object]:
    polygon, mus, labels, pieces, method, render, keep_pieces, true_icr, scale, search = job
    cand = analyze_candidate(polygon, mus, labels, pieces=pieces, method=method,
                             true_icr=true_icr, torque_scale=scale, epsilon_search=search)
    out = None if render is None else render(cand)
    if out is not None and not numbers.printing_is_canonical():
        out = None  # its text could depend on this worker's history: the caller renders it
    if out is not None and not keep_pieces:
        cand.piece_count = len(cand.pieces)
        cand.pieces = []
    return cand, out
