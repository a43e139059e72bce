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
from dataclasses import dataclass
from fractions import Fraction
from numbers import Rational
from typing import Sequence

from exactgrasp.core import numbers, trueball, workload
from exactgrasp.core.balls import inscribed_ball, paper_ball
from exactgrasp.core.cone import extreme_rays_cdd
from exactgrasp.core.epsilon import TORQUE_SCALES, BestEpsilon, Epsilon, best_epsilon, \
    grasp_epsilon
from exactgrasp.core.epsilon import torque_scale as rho_of
from exactgrasp.errors import InputError, InputTypeError, LimitError, shown
from exactgrasp.structure import CandidateStructure, check_edges, check_fingers, \
    edge_combinations, plural
from exactgrasp.core.friction import ConeEdge, cone_columns
from exactgrasp.core.hyperplanes import Hyperplane, boundary_hyperplane
from exactgrasp.core.icr import GFPRCube, ball_cube, best_piece, gfpr_cube, piece_cube
from exactgrasp.core.limits import DEFAULT_LIMITS, MAX_COMBINATIONS, MAX_FINGERS, Limits
from exactgrasp.core.numbers import Radical, exact
from exactgrasp.core.polygon import Edge, Polygon
from exactgrasp.core.regions import Piece, make_pieces
from exactgrasp.core.stable import PieceResult, choose_stable, contact_points, rank_key_compare
from exactgrasp.core.volume import gfpr_volume as union_volume, volume_l

__all__ = ["Candidate", "Analysis", "analyze", "analyze_candidate", "check_work", "check_memory",
           "piece_result", "MAX_COMBINATIONS", "MAX_FINGERS", "RANK_BY", "METHODS"]

# MAX_COMBINATIONS and MAX_FINGERS (limits.py) are the defaults of Limits.
#: With the default combination limit, a job whose estimated CPU time (below) exceeds this
#: many seconds is refused too, so that the default limits never start a job of hours; an
#: explicit ``max_combinations`` lifts it.
MAX_ESTIMATED_SECONDS = 1800

def estimated_seconds(fingers: int, combinations: int) -> float:
    """A rough CPU-time estimate of analysing ``combinations`` typical candidates of
    ``fingers`` edges with small numbers (workload.estimate without a polygon); check_work
    estimates from the polygon itself when it has one (workload.estimate_work)."""
    return workload.estimate(fingers, combinations).seconds


def check_work(edges: int, fingers: int, limits: Limits = DEFAULT_LIMITS, *,
               pieces: bool = True, polygon: Polygon | None = None,
               mus: Sequence[Fraction] | None = None, threads: int | None = None) -> None:
    """Raise LimitError when every combination of ``fingers`` of ``edges`` edges is more than
    ``limits.max_combinations`` (None: MAX_COMBINATIONS) or, at that default and with
    ``pieces``, estimated beyond MAX_ESTIMATED_SECONDS of CPU, or (with ``pieces``, whatever
    the combination limit) beyond ``limits.max_memory`` megabytes. With ``polygon`` and
    ``mus`` the estimate is the polygon's (workload.estimate_work: its span vectors, the size
    of its numbers), else that of typical candidates (workload.estimate). ``threads``: the
    work runs on a cluster of that many threads in all, so the CPU-time limit is
    MAX_ESTIMATED_SECONDS on each of them (the combination and memory limits stay).

    Args:
        edges: the number of edges of the polygon.
        fingers: the number of fingers (edges per combination).
        limits: the size limits (:class:`~exactgrasp.core.limits.Limits`).
        pieces: whether the pieces, balls and volumes are to be computed (else only the
            combination limit applies).
        polygon: the polygon, for an estimate from its own span vectors and numbers.
        mus: its friction coefficients (with ``polygon``).
        threads: the threads of the cluster the work runs on, or None.

    Returns:
        None: the work is within the limits.

    Raises:
        LimitError: too many combinations, or an estimated CPU time or memory beyond the
            limits (the message gives the estimate and how to raise the limit).

    Example:
        Four combinations of three of four edges pass; every ten of forty edges do not:

        >>> from exactgrasp.core.analysis import check_work
        >>> from exactgrasp.errors import LimitError
        >>> check_work(4, 3) is None
        True
        >>> try:
        ...     check_work(40, 10)
        ... except LimitError as e:
        ...     print(str(e)[:46])
        fingers: 847660528 combinations of 10 of 40 ed
    """
    count = math.comb(edges, fingers)
    max_combinations = limits.max_combinations
    limit = MAX_COMBINATIONS if max_combinations is None else max_combinations
    if count > limit or not pieces:
        work = workload.estimate(fingers, count)
    elif polygon is not None:
        work = workload.estimate_work(polygon, mus, fingers)
    else:
        work = workload.estimate(fingers, count)
    est = work.seconds if pieces else 0.0
    wall = est if threads is None else est / threads
    if count > limit or (max_combinations is None and wall > MAX_ESTIMATED_SECONDS):
        raise LimitError(_work_message(count, fingers, edges, est, limit, threads))
    if pieces:
        check_memory(work, limits, f"{plural(count, 'combination')} of {fingers} of {edges} "
                                   f"edges")


def _work_message(count: int, fingers: int, edges: int, est: float, limit: int,
                  threads: int | None) -> str:
    """check_work's refusal: the estimate, on the cluster's threads when there is one; without
    one, where the CPU-time limit is per thread (--scheduler)."""
    what = (f"fingers: {plural(count, 'combination')} of {fingers} of {edges} edges would take "
            f"about {_duration(est)} of CPU")
    limits = f"the limit is {plural(limit, 'combination')} and {_duration(MAX_ESTIMATED_SECONDS)}"
    if threads is not None:
        return (f"{what}, {_duration(est / threads)} on the {plural(threads, 'thread')} of the "
                f"cluster ({limits} on the cluster; raise it with --max-combinations, or "
                f"choose --edges)")
    return (f"{what} ({limits}; raise it with --max-combinations, choose --edges, or run it on "
            f"a Dask cluster with --scheduler, where the time limit is "
            f"{_duration(MAX_ESTIMATED_SECONDS)} on each thread)")


def check_memory(work: "workload.WorkEstimate", limits: Limits, what: str) -> None:
    """Raise LimitError when the estimated peak memory ``work.megabytes`` exceeds
    ``limits.max_memory``; ``what`` names the work in the message.

    Args:
        work: the estimate (workload.estimate or workload.estimate_work).
        limits: the size limits; ``limits.max_memory`` is in megabytes.
        what: the work, as the message names it (e.g. "4 combinations of 3 of 4 edges").

    Returns:
        None: the estimated memory is within the limit.

    Raises:
        LimitError: the estimate exceeds ``limits.max_memory``.

    Example:
        The four candidates of three fingers on four edges need about 51 MB, more than a
        limit of 10 MB:

        >>> from exactgrasp.core import workload
        >>> from exactgrasp.core.analysis import check_memory
        >>> from exactgrasp.core.limits import Limits
        >>> try:
        ...     check_memory(workload.estimate(3, 4), Limits(max_memory=10), "4 combinations")
        ... except Exception as e:
        ...     print(type(e).__name__, str(e)[:46])
        LimitError fingers: 4 combinations would need about 51 MB
    """
    if work.megabytes > limits.max_memory:
        raise LimitError(f"fingers: {what} would need about {work.megabytes:,.0f} MB of memory "
                         f"for their {work.pieces:,.0f} pieces (the limit is "
                         f"{limits.max_memory:,} MB; raise it with --max-memory, or choose "
                         f"fewer fingers)")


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


def worker_count(jobs: int | None, tasks: int | None = None, *,
                 oversubscribe: bool = False) -> int:
    """How many worker processes to start when ``jobs`` are asked for (None: one a core): at
    most the cores (:func:`default_jobs`; more would only share them, each process holding its
    own copy of the pipeline), unless ``oversubscribe``, and at most ``tasks``; at least 1."""
    cores = default_jobs()
    n = cores if jobs is None else jobs
    if not oversubscribe:
        n = min(n, cores)
    if tasks is not None:
        n = min(n, tasks)
    return max(1, n)


@dataclass(frozen=True)
class Candidate(CandidateStructure):
    """One combination of edges and everything computed for it, built once by
    :func:`analyze_candidate` and frozen: outputs only format it.

    A candidate that is not graspable has no rays and nothing after them; one analysed without
    pieces (``analyze(pieces=False)``) stops at its hyperplanes.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> print(c.stable.piece.name, c.stable.radius, c.stable.volume)
        V^2_12 5*sqrt(2)/4 1075/8
    """

    edges: tuple[Edge, ...]
    #: the friction coefficient of every edge of the polygon (``mus[label - 1]``), as analysed
    mus: tuple[Fraction, ...]
    #: the columns of E1 (eq. 5): the cone edges of the fingers, in finger order
    columns: tuple[ConeEdge, ...]
    #: the span vectors h_1j in the columns' basis (cone.py's canonical order)
    rays: tuple[tuple[Fraction, ...], ...]
    hyperplanes: tuple[Hyperplane, ...] = ()
    #: each P_j as (unit normal, offset) in l-coordinates, eqs. (58)-(61) (Hyperplane.unit_form)
    unit_hyperplanes: tuple[tuple[tuple[Radical, ...], Radical], ...] = ()
    pieces: tuple[PieceResult, ...] = ()
    #: how many pieces there are, also when ``pieces`` was not kept (analyze(keep_pieces=False))
    piece_count: int = 0
    stable: PieceResult | None = None
    #: the Ferrari–Canny epsilon at the stable centre (epsilon.py), None without a Stable GFPR
    epsilon: Epsilon | None = None
    #: the largest epsilon found over the GFPR (analyze(epsilon_search=True)), else None
    epsilon_best: BestEpsilon | None = None
    #: the Ferrari–Canny epsilon at the centre of the best piece's cube (icr), else None
    epsilon_icr: Epsilon | None = None
    #: the piece with the largest cube (independent contact regions, icr.best_piece)
    icr: PieceResult | None = None
    #: the largest cube of the whole GFPR (icr.gfpr_cube), with analyze(true_icr=True)
    gfpr_icr: GFPRCube | None = None
    #: the exact volume of the GFPR (eq. 31, volume.gfpr_volume), with analyze(gfpr_volume=True)
    #: and pieces, else None
    gfpr_volume: Radical | None = None
    #: whether the largest ball of the whole GFPR was searched (analyze(true_ball=True), pieces)
    gfpr_ball_searched: bool = False
    #: that ball (trueball.TrueBall), None when not searched or when the GFPR is empty
    gfpr_ball: "trueball.TrueBall | None" = None

    def contact_points(self):
        """The contact points (eq. 9) of the stable centre, or None without a Stable GFPR."""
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


@dataclass(frozen=True)
class Analysis:
    """Every candidate of one polygon, in lexicographic order of their labels (frozen).

    Built by :func:`analyze`; ``best`` is the first of ``ranking``.

    Example:
        >>> from exactgrasp import analyze, friction_coefficients, make_polygon
        >>> poly = make_polygon([[0, 0], [1, 0], [1, 1], [0, 1]])
        >>> a = analyze(poly, friction_coefficients("1/3", 4), 2)
        >>> [c.labels for c in a.ranking]
        [(1, 3), (2, 4)]
    """

    polygon: Polygon
    mus: tuple[Fraction, ...]
    fingers: int
    candidates: tuple[Candidate, ...]
    rank_by: str = "ball"

    @functools.cached_property
    def ranking(self) -> tuple[Candidate, ...]:
        """Graspable candidates with a Stable GFPR, most stable first (stable.py); with
        rank_by "icr", by the best piece's cube half-width (then its volume, then labels); with
        "epsilon", by the larger epsilon at the stable centre, exactly (then the ball's rule).
        Sorted once, on first use (a cache: the analysis itself does not change)."""
        have = [c for c in self.candidates if c.stable is not None]
        return tuple(sorted(have, key=functools.cmp_to_key(_RANK_COMPARE[self.rank_by])))

    @property
    def best(self) -> Candidate | None:
        r = self.ranking
        return r[0] if r else None


def _by_ball(a: Candidate, b: Candidate) -> int:
    return rank_key_compare((a.stable, a.labels), (b.stable, b.labels))


def _by_icr(a: Candidate, b: Candidate) -> int:
    return rank_key_compare((a.icr, a.labels), (b.icr, b.labels),
                            metric=lambda p: p.cube.half_width)


def _by_epsilon(a: Candidate, b: Candidate) -> int:
    ea, eb = a.epsilon.epsilon2, b.epsilon.epsilon2
    return ((eb > ea) - (eb < ea)) or _by_ball(a, b)


_RANK_COMPARE = {"ball": _by_ball, "icr": _by_icr, "epsilon": _by_epsilon}

#: How the inscribed balls are found (``method=``): the certified LP or the paper's enumeration.
METHODS = ("lp", "paper")


def _check_arguments(polygon: object, mus: object, limits: object, flags: dict,
                     method: object = "lp") -> tuple[Fraction, ...]:
    """Refuse what analyze and analyze_candidate cannot take, each argument named: a polygon
    not made by make_polygon, ``limits`` not a Limits, a flag that is not True or False, a
    ``method`` not in METHODS; return ``mus`` checked (:func:`_check_mus`)."""
    if not isinstance(polygon, Polygon):
        raise InputTypeError(f"polygon: {shown(polygon)} is not a Polygon (make one with "
                             f"make_polygon)")
    if not isinstance(limits, Limits):
        raise InputTypeError(f"limits: {shown(limits)} is not a Limits")
    for name, v in flags.items():
        if not isinstance(v, bool):
            raise InputTypeError(f"{name}: {shown(v)} is not True or False")
    if not (isinstance(method, str) and method in METHODS):
        raise InputError(f"method: {shown(method)} is not one of {', '.join(METHODS)}")
    return _check_mus(mus, len(polygon.edges), limits)


def _check_mus(mus: object, n_edges: int, limits: Limits) -> tuple[Fraction, ...]:
    """One nonnegative exact friction coefficient per edge. Rationals are the caller's values,
    taken as they are (the input limits bound what is read from text: a string here)."""
    if not isinstance(mus, (list, tuple)):
        raise InputTypeError(f"mus: {shown(mus)} is not a list of one friction coefficient per "
                             f"edge (friction_coefficients(mu, n) makes one)")
    if len(mus) != n_edges:
        raise InputError(f"mus: {len(mus)} friction coefficients given for {n_edges} edges")
    out = []
    for i, m in enumerate(mus, 1):
        if isinstance(m, Rational) and not isinstance(m, bool):
            q = Fraction(m.numerator, m.denominator)
        else:
            q = exact(m, f"mus, edge {i}", limits=limits)
        if q < 0:
            raise InputError(f"mus, edge {i}: the friction coefficient {shown(q, as_str=True)} "
                             f"is negative")
        out.append(q)
    return tuple(out)


@dataclass(frozen=True)
class _Options:
    """What analyze_candidate computes beyond the pieces (see :func:`analyze`)."""

    pieces: bool = True
    method: str = "lp"
    true_icr: bool = False
    true_ball: bool = False
    gfpr_volume: bool = False
    torque_scale: object = "radius"
    epsilon_search: bool = False


def analyze_candidate(polygon: Polygon, mus: Sequence[Fraction], labels: Sequence[int], *,
                      pieces: bool = True, method: str = "lp",
                      true_icr: bool = False, true_ball: bool = False,
                      gfpr_volume: bool = False, torque_scale: object = "radius",
                      epsilon_search: bool = False,
                      limits: Limits = DEFAULT_LIMITS) -> Candidate:
    """Everything for one combination of edge labels (1-based), built once.

    The cone columns and span vectors (eqs. 4-8), the boundary hyperplanes P_j (eqs. 13-21)
    and, with ``pieces``, the pieces V^s_qr (eqs. 22-31) with their balls, volumes and cubes,
    the Stable GFPR, the Ferrari–Canny epsilon at the stable centre and at the best piece's
    cube centre (``torque_scale`` rho, see epsilon.torque_scale) and, on request, the best
    epsilon found over the GFPR (``epsilon_search``), the largest cube (``true_icr``) and the
    largest ball (``true_ball``) of the whole GFPR and its volume (``gfpr_volume``).

    Args:
        polygon: the object (:func:`~exactgrasp.core.polygon.make_polygon`).
        mus: one exact friction coefficient per edge of the polygon.
        labels: the edges that carry a finger, 1-based, taken in increasing order.
        pieces, method, true_icr, true_ball, gfpr_volume, torque_scale, epsilon_search:
            as in :func:`analyze`.
        limits: the number limits the friction coefficients and the torque scale are read
            within.

    Returns:
        The frozen :class:`Candidate`.

    Raises:
        InputError: a bad argument, e.g. a label that is no edge or given twice.

    Example:
        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (4, 2, 1))
        >>> c.labels, c.graspable, len(c.rays), len(c.hyperplanes)
        ((1, 2, 4), True, 4, 4)
        >>> [str(x) for x in c.stable.ball.center_l]
        ['5/2', '3', '3']
    """
    mus = _check_arguments(polygon, mus, limits, dict(
        pieces=pieces, true_icr=true_icr, true_ball=true_ball, gfpr_volume=gfpr_volume,
        epsilon_search=epsilon_search), method)
    labels = _check_labels(labels, len(polygon.edges))
    if not (isinstance(torque_scale, str) and torque_scale in TORQUE_SCALES):
        torque_scale = Radical(exact(torque_scale, "torque scale", limits=limits))
    rho_of(polygon, torque_scale)
    return _build_candidate(polygon, mus, labels, _Options(
        pieces, method, true_icr, true_ball, gfpr_volume, torque_scale, epsilon_search))


def _check_labels(labels: object, n_edges: int) -> tuple[int, ...]:
    """analyze_candidate's ``labels``: two or more distinct edge labels, in label order."""
    if isinstance(labels, (list, tuple)) and len(labels) < 2:
        raise InputError(f"labels: {shown(labels)} names {len(labels)} edge; force closure "
                         f"needs at least 2 fingers")
    n = len(labels) if isinstance(labels, (list, tuple)) else 0
    return check_edges(labels, n, n_edges)


def _build_candidate(polygon: Polygon, mus: Sequence[Fraction], labels: Sequence[int],
                     opts: _Options) -> Candidate:
    edges = tuple(polygon.edge(i) for i in labels)
    mus = tuple(mus)
    cols = tuple(cone_columns(edges, mus))
    rays = tuple(extreme_rays_cdd([[c.v[0] for c in cols], [c.v[1] for c in cols]]))
    if not rays:
        return Candidate(edges, mus, cols, rays)
    hyps = tuple(boundary_hyperplane(j, edges, cols, r) for j, r in enumerate(rays, 1))
    cand = Candidate(edges, mus, cols, rays, hyps, tuple(h.unit_form() for h in hyps))
    if not opts.pieces:
        return cand
    results = tuple(piece_result(p, opts.method) for p in make_pieces(hyps))
    return dataclasses.replace(cand, pieces=results, piece_count=len(results),
                               **_gfpr_fields(polygon, mus, labels, hyps, results, opts))


def _gfpr_fields(polygon: Polygon, mus: tuple[Fraction, ...], labels: Sequence[int],
                 hyps: tuple[Hyperplane, ...], results: tuple[PieceResult, ...],
                 opts: _Options) -> dict:
    """The candidate's fields that follow from its pieces: the Stable GFPR (eq. 53), the best
    cube (icr), the epsilons and whatever ``opts`` asks for over the whole GFPR."""
    stable, icr = choose_stable(results), best_piece(results)
    out = dict(stable=stable, icr=icr)
    if results:
        out.update(gfpr_icr=gfpr_cube(hyps, results) if opts.true_icr else None,
                   gfpr_volume=union_volume(hyps) if opts.gfpr_volume else None,
                   gfpr_ball_searched=opts.true_ball,
                   gfpr_ball=trueball.true_ball(hyps, results) if opts.true_ball else None)
    scale = opts.torque_scale
    if stable is not None:
        out["epsilon"] = grasp_epsilon(polygon, mus, labels, stable.ball.center_s, scale=scale)
        if opts.epsilon_search:
            out["epsilon_best"] = best_epsilon(polygon, mus, labels, results, scale=scale,
                                               start=stable.ball.center_s)
    if icr is not None:
        out["epsilon_icr"] = grasp_epsilon(polygon, mus, labels, icr.cube.center_s, scale=scale)
    return out


def piece_result(piece: Piece, method: str) -> PieceResult:
    """The PieceResult of a piece: its exact volume (eq. 54), largest inscribed ball (by
    ``method``, "lp" or "paper": eqs. 39-52) and largest cube (icr.piece_cube); an empty
    piece gets volume 0 and no ball.

    Args:
        piece: a piece V^s_qr (regions.make_pieces).
        method: ``"lp"`` (certified LP stages, balls.lp_ball) or ``"paper"`` (the paper's
            enumeration, balls.paper_ball, which also gives its EnumerationCounts).

    Returns:
        The :class:`~exactgrasp.core.stable.PieceResult`: piece, volume, ball, counts, cube.

    Example:
        The piece V^2_12 of candidate (1, 2, 4) of the paper's object:

        >>> from exactgrasp import analyze_candidate, friction_coefficients, make_polygon
        >>> from exactgrasp.core.analysis import piece_result
        >>> from exactgrasp.core.regions import make_pieces
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> c = analyze_candidate(poly, friction_coefficients("1/2", 4), (1, 2, 4))
        >>> r = piece_result(make_pieces(c.hyperplanes)[1], "lp")
        >>> print(r.piece.name, r.volume, r.ball.radius, r.cube.half_width)
        V^2_12 1075/8 5*sqrt(2)/4 5/4
    """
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


def _check_request(polygon: Polygon, mus: Sequence[Fraction], fingers: int,
                   edges: Sequence[int] | None, limits: Limits, pieces: bool, rank_by: str,
                   torque_scale: object, threads: int | None = None):
    """The combinations to analyse and the torque scale to use, after every check that can
    refuse the request before any work: rank_by, fingers (structure.check_fingers and
    ``limits.max_fingers``), the amount of work (check_work), edges, the torque scale."""
    N = len(polygon.edges)
    if rank_by not in RANK_BY:
        raise InputError(f"rank-by: {shown(rank_by)} is not one of {', '.join(RANK_BY)}")
    check_fingers(fingers, N)
    if fingers > limits.max_fingers:
        raise LimitError(f"fingers: {fingers} exceeds the limit of {limits.max_fingers} "
                         f"(raise it with --max-fingers)")
    if edges is None:
        check_work(N, fingers, limits, pieces=pieces, polygon=polygon, mus=mus,
                   threads=threads)
    combos = edge_combinations(N, fingers, edges)
    if edges is not None and pieces:
        check_memory(workload.estimate_work(polygon, mus, fingers, combos[0]), limits,
                     f"edges {'-'.join(map(str, combos[0]))}")
    if not (isinstance(torque_scale, str) and torque_scale in TORQUE_SCALES):
        # parsed here, within the number limits; the workers get the exact value
        torque_scale = Radical(exact(torque_scale, "torque scale", limits=limits))
    rho_of(polygon, torque_scale)  # a bad torque scale is an InputError before any work
    polygon.centroid  # computed once here, and sent to the workers with the polygon
    return combos, torque_scale


def analyze(polygon: Polygon, mus: Sequence[Fraction], fingers: int,
            edges: Sequence[int] | None = None, *, pieces: bool = True, method: str = "lp",
            limits: Limits = DEFAULT_LIMITS, jobs: int = 1, progress=None, render=None,
            sink=None, keep_pieces: bool = True, true_icr: bool = False,
            true_ball: bool = False, gfpr_volume: bool = False,
            rank_by: str = "ball", torque_scale: object = "radius",
            epsilon_search: bool = False, executor=None) -> Analysis:
    """Run the pipeline on every combination of ``fingers`` edges (or on ``edges`` only).

    For each combination: the graspable test and span vectors (eqs. 4-8), the boundary
    hyperplanes P_j (eqs. 13-21), the pieces V^s_qr of the GFPR (eqs. 22-31) with their
    inscribed balls (eqs. 39-52) and volumes (eqs. 54-55), the Stable GFPR (eq. 53), the
    independent contact regions and the Ferrari–Canny epsilon; then the ranking of the
    candidates. Everything is exact (:func:`analyze_candidate` does one combination).

    Args:
        polygon: the object, from :func:`~exactgrasp.core.polygon.make_polygon`.
        mus: one exact friction coefficient per edge of the polygon
            (:func:`~exactgrasp.core.friction.friction_coefficients`).
        fingers: the number of fingers n >= 2, one per edge.
        edges: one combination of ``fingers`` edge labels (1-based) to analyse alone; None
            analyses every combination.
        pieces: False stops each candidate at its hyperplanes (no pieces, balls or ranking).
        method: ``"lp"`` (certified LP stages) or ``"paper"`` (the paper's enumeration of
            (n+1)-subsets of hyperplanes) for the inscribed balls.
        limits: the size limits (:class:`~exactgrasp.core.limits.Limits`): fingers,
            combinations, the CPU-time and memory estimates.
        jobs: > 1 analyses the candidates in that many worker processes; the result is the
            same for every ``jobs`` (candidates are independent and collected in order).
        progress: if given, called with each finished :class:`Candidate`.
        render: a picklable function of a Candidate (e.g. its JSON text), run in the worker
            that made the candidate; ``sink(index, result)`` receives its results in
            candidate order. A result is None when the worker's text could depend on its
            history (numbers.printing_is_canonical): the caller renders that candidate itself.
        sink: see ``render``.
        keep_pieces: False keeps each candidate's stable piece but not its list of pieces.
        true_icr: add the largest cube of each candidate's whole GFPR (icr.gfpr_cube).
        true_ball: add the certified largest ball of each candidate's whole GFPR
            (trueball.true_ball).
        gfpr_volume: add the volume of each candidate's whole GFPR (volume.gfpr_volume).
        rank_by: ``"ball"`` (the paper's rule), ``"icr"`` or ``"epsilon"`` (RANK_BY).
        torque_scale: rho of the epsilon's torques: ``"radius"`` (the largest distance from
            the centroid to a vertex) or a positive exact number.
        epsilon_search: search each candidate's GFPR for the largest epsilon.
        executor: runs the candidates elsewhere instead of ``jobs`` (a Dask cluster:
            exactgrasp.outputs.dask_analysis): ``executor(job, shared, combos, take)`` calls
            ``take(i, job(combos[i], shared))`` for every i in order, ``job`` and ``shared``
            being picklable; its ``threads`` (the threads it runs on in all) set the CPU-time
            limit (check_work).

    Returns:
        The :class:`Analysis`: every candidate in lexicographic order of its labels, and
        ``best`` and ``ranking``.

    Raises:
        InputError: a bad argument (the message names it), e.g. more fingers than edges.
        LimitError: more fingers or combinations than ``limits`` allow, or an estimated CPU
            time or memory beyond them.

    Example:
        The paper's object (section 5) with three fingers:

        >>> from exactgrasp import analyze, friction_coefficients, make_polygon
        >>> poly = make_polygon([[2, 7], [2, 2], [13, 2], [8, 7]])
        >>> a = analyze(poly, friction_coefficients("1/2", 4), 3)
        >>> [c.labels for c in a.candidates]
        [(1, 2, 3), (1, 2, 4), (1, 3, 4), (2, 3, 4)]
        >>> a.best.labels, a.best.stable.piece.name
        ((2, 3, 4), 'V^1_23')
        >>> print(a.candidates[1].stable.piece.name, a.candidates[1].stable.radius)
        V^2_12 5*sqrt(2)/4
    """
    mus = _check_arguments(polygon, mus, limits, dict(
        pieces=pieces, keep_pieces=keep_pieces, true_icr=true_icr, true_ball=true_ball,
        gfpr_volume=gfpr_volume, epsilon_search=epsilon_search), method)
    _check_workers(jobs, progress=progress, render=render, sink=sink, executor=executor)
    combos, scale = _check_request(polygon, mus, fingers, edges, limits, pieces, rank_by,
                                   torque_scale, getattr(executor, "threads", None))
    opts = _Options(pieces, method, true_icr, true_ball, gfpr_volume, scale, epsilon_search)
    shared = (polygon, tuple(mus), opts, render, keep_pieces)
    cands: list[Candidate] = []

    def take(i, done):
        cand, out = done
        cands.append(cand)
        if sink is not None and render is not None:
            sink(i, out)
        if progress is not None:
            progress(cand)

    if executor is not None:
        executor(_candidate_job, shared, combos, take)
    elif jobs > 1 and len(combos) > 1:
        _run_pool(shared, combos, min(jobs, len(combos)), take)
    else:
        for i, labels in enumerate(combos):
            take(i, _candidate_job(labels, shared))
    return Analysis(polygon, tuple(mus), fingers, tuple(cands), rank_by)


def _check_workers(jobs: object, **callbacks: object) -> None:
    """``jobs`` a positive count of worker processes; each callback None or callable."""
    if isinstance(jobs, bool) or not isinstance(jobs, int) or jobs < 1:
        raise InputError(f"jobs: {shown(jobs)} is not a positive number of worker processes")
    for name, f in callbacks.items():
        if f is not None and not callable(f):
            raise InputTypeError(f"{name}: {shown(f)} is not a function")


def _run_pool(shared: tuple, combos: list, processes: int, take) -> None:
    """_candidate_job on every combination in worker processes, ``take(i, result)`` in
    order. What the candidates share (the polygon above all) goes to each worker once, with
    its initializer: sent with every combination, its cost per candidate grew with the
    polygon."""
    import sys

    pool = _pool_context().Pool(processes, initializer=_worker_init,
                                initargs=(sys.get_int_max_str_digits(), shared))
    try:
        for i, done in enumerate(pool.imap(_worker_job, combos, chunksize=1)):
            take(i, done)
    except BaseException:
        # an error or Ctrl-C: stop the workers now, not after the queued candidates
        pool.terminate()
        raise
    finally:
        pool.close()
        pool.join()


def _pool_context():
    """The multiprocessing context of the worker pool: fork when this process runs no other
    thread (the workers inherit the loaded modules at no cost), forkserver otherwise: a child
    forked from a process with threads (a dask client's event loop, say, in a library caller or
    a test run) can block for ever on a lock that another thread held at the fork. The
    forkserver's own process has one thread and the exact pipeline loaded (a ``render``
    function's module is imported by each worker when it first unpickles one)."""
    import multiprocessing
    import threading

    if threading.active_count() == 1:
        return multiprocessing.get_context("fork")
    ctx = multiprocessing.get_context("forkserver")
    ctx.set_forkserver_preload(["exactgrasp.core.analysis"])
    return ctx


#: In a worker process: what every candidate of the analysis shares (_run_pool).
_SHARED: tuple | None = None


def _worker_init(int_max_str_digits: int, shared: tuple) -> None:
    """Each worker: the parent's limit on int <-> str conversions (the CLI lifts it; a forked
    worker inherits it, a forkserver's does not), the shared part of the jobs, and Ctrl-C
    ignored: it reaches the whole process group, the parent stops the pool and the workers
    stay quiet."""
    import signal
    import sys

    global _SHARED
    sys.set_int_max_str_digits(int_max_str_digits)
    _SHARED = shared
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def _worker_job(labels) -> tuple[Candidate, object]:
    return _candidate_job(labels, _SHARED)


def _candidate_job(labels, shared: tuple) -> tuple[Candidate, object]:
    polygon, mus, opts, render, keep_pieces = shared
    cand = _build_candidate(polygon, mus, labels, opts)
    # its text could depend on this worker's history: the caller renders it (not made here
    # when that is known before: it would be thrown away)
    out = None if render is None or not numbers.printing_is_canonical() else render(cand)
    if out is not None and not numbers.printing_is_canonical():
        out = None
    if out is not None and not keep_pieces:
        cand = dataclasses.replace(cand, pieces=())  # piece_count keeps their number
    return cand, out
