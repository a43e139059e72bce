"""Tests of the work estimate (exactgrasp.core.workload) and of the refusals built on it
(analysis.check_work, Limits.max_memory, the --max-memory option): the estimate grows with every
quantity it depends on, jobs beyond the time or the memory limit are refused before any work,
with one line naming the option that lifts the limit. No timing: the estimates are computed,
never compared with a clock."""

from __future__ import annotations

import json
import math
import sys
from fractions import Fraction as F
from pathlib import Path

import pytest

from exactgrasp import analyze, cli
from exactgrasp.core import analysis, polygon as P, workload
from exactgrasp.core.limits import MAX_MEMORY, Limits
from exactgrasp.errors import InputError, LimitError
from exactgrasp.outputs.inputs import parse_problem

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "bench"))
from estimate import long_hexagon_text, ngon_text  # noqa: E402


def problem(text):
    return parse_problem(text, limits=Limits(max_vertices=1000))


def test_estimate_grows_with_every_input():
    kw = dict(fingers=3, combinations=10, graspable=8, pieces=100, centroid=30, radicand=40)
    base = workload.estimate(**kw)
    for name in ("fingers", "combinations", "graspable", "pieces", "centroid", "radicand"):
        bigger = workload.estimate(**{**kw, name: kw[name] + 1})
        assert bigger.seconds > base.seconds, name
        assert bigger.megabytes >= base.megabytes, name
    assert workload.estimate(**{**kw, "pieces": 101}).megabytes > base.megabytes
    assert workload.estimate(**{**kw, "radicand": 41}).megabytes > base.megabytes
    # below the floor the size of the numbers does not matter; at 2 fingers never
    assert workload.size_factor(workload.SIZE_FLOOR, 4) == 1.0
    assert workload.size_factor(1000, 2) == 1.0 < workload.size_factor(1000, 3)
    assert workload.size_factor(1000, 3) < workload.size_factor(1000, 4)
    for n in range(2, 10):
        assert analysis.estimated_seconds(n + 1, 7) > analysis.estimated_seconds(n, 7) > 0
        assert analysis.estimated_seconds(n, 7) == pytest.approx(
            7 * analysis.estimated_seconds(n, 1))


def test_estimate_counts_the_pieces_of_the_polygon():
    # the hexagon at 4 fingers: every combination is sampled, so the counts are exact
    prob = problem((ROOT / "examples/hexagon.json").read_text())
    est = workload.estimate_work(prob.polygon, prob.mus, 4)
    res = analyze(prob.polygon, prob.mus, 4, keep_pieces=True)
    assert est.combinations == 15 == len(res.candidates)
    assert est.graspable == sum(bool(c.rays) for c in res.candidates)
    assert est.pieces == sum(c.piece_count for c in res.candidates)
    assert est.bits == 3  # 3/2
    # more combinations than the sample: scaled from an evenly spaced sample
    big = problem(ngon_text(200))
    est = workload.estimate_work(big.polygon, big.mus, 2)
    assert est.combinations == math.comb(200, 2)
    assert 0.2 * est.combinations < est.graspable < 0.4 * est.combinations


def test_unrank_is_the_lexicographic_order():
    import itertools
    for N, k in [(7, 3), (10, 2), (6, 6), (9, 4)]:
        assert [workload._unrank(i, N, k) for i in range(math.comb(N, k))] == list(
            itertools.combinations(range(1, N + 1), k))


def test_long_numbers_raise_the_estimate_to_a_refusal():
    short = problem((ROOT / "examples/hexagon.json").read_text())
    long = problem(long_hexagon_text(151))
    assert workload.number_bits(long.polygon, long.mus) > 490
    assert workload.radicand_bits(long.polygon) > 980
    assert workload.radicand_bits(short.polygon) == 4  # 13/4
    a = workload.estimate_work(short.polygon, short.mus, 5)
    b = workload.estimate_work(long.polygon, long.mus, 5)
    assert b.seconds > 50 * a.seconds and b.megabytes > a.megabytes
    assert a.seconds < analysis.MAX_ESTIMATED_SECONDS < b.seconds
    with pytest.raises(LimitError, match=r"6 combinations .* CPU .*--max-combinations"):
        analyze(long.polygon, long.mus, 5)
    analysis.check_work(6, 5, Limits(max_combinations=6, max_memory=10**6),
                        polygon=long.polygon, mus=long.mus)  # lifted by the options


def seven_gon():
    return problem(ngon_text(7))


def test_memory_estimate_refuses_seven_fingers():
    prob = seven_gon()
    est = workload.estimate_work(prob.polygon, prob.mus, 7)
    assert est.combinations == 1 and est.pieces == 112 * 111
    assert est.megabytes > MAX_MEMORY
    limits = Limits(max_fingers=7)
    with pytest.raises(LimitError, match=r"about [\d,]+ MB of memory .*the limit is 2,000 MB; "
                                         r"raise it with --max-memory"):
        analyze(prob.polygon, prob.mus, 7, limits=limits)
    # given edges too (the combination limit does not apply to them; memory does)
    with pytest.raises(LimitError, match="edges 1-2-3-4-5-6-7 would need about"):
        analyze(prob.polygon, prob.mus, 7, edges=list(range(1, 8)), limits=limits)
    # without pieces nothing is kept: no memory refusal
    analyze(prob.polygon, prob.mus, 7, pieces=False, limits=limits)


def test_max_memory_lifts_and_lowers():
    prob = problem((ROOT / "examples/hexagon.json").read_text())
    est = workload.estimate_work(prob.polygon, prob.mus, 4)
    with pytest.raises(LimitError, match="--max-memory"):
        analysis.check_work(6, 4, Limits(max_memory=int(est.megabytes) - 1),
                            polygon=prob.polygon, mus=prob.mus)
    analysis.check_work(6, 4, Limits(max_memory=int(est.megabytes) + 1),
                        polygon=prob.polygon, mus=prob.mus)


@pytest.mark.parametrize("bad", [0, -5, True, 2.5, "100", None])
def test_limits_max_memory_validated(bad):
    with pytest.raises(InputError, match=r"--max-memory: .* is not a positive limit"):
        Limits(max_memory=bad)
    assert Limits(max_memory=1).max_memory == 1 and Limits().max_memory == MAX_MEMORY == 2000


def run_cli(capsys, *argv):
    rc = cli.main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return rc, out, err


def one_line(capsys, *argv):
    rc, out, err = run_cli(capsys, *argv)
    assert rc == 2 and out == "" and err.count("\n") == 1 and "Traceback" not in err, err
    return err


def test_cli_refuses_beyond_the_memory_and_time_estimates(capsys, tmp_path):
    seven = tmp_path / "seven.json"
    seven.write_text(ngon_text(7))
    err = one_line(capsys, "analyze", seven, "--fingers", "7", "--max-fingers", "7")
    assert "MB of memory" in err and "--max-memory" in err and str(seven) in err
    err = one_line(capsys, "analyze", ROOT / "examples/hexagon.json", "--fingers", "4",
                   "--max-memory", "50")
    assert "the limit is 50 MB; raise it with --max-memory" in err
    err = one_line(capsys, "analyze", seven, "--fingers", "2", "--max-memory", "0")
    assert "--max-memory: 0 is not a positive limit" in err
    long = tmp_path / "long.json"
    long.write_text(long_hexagon_text(151))
    err = one_line(capsys, "analyze", long, "--fingers", "5")
    assert "6 combinations of 5 of 6 edges would take about" in err
    assert "--max-combinations" in err


def test_polygon_wide_quantities_are_computed_once(monkeypatch):
    calls = []
    real = P.area_centroid
    monkeypatch.setattr(P, "area_centroid", lambda vs: calls.append(1) or real(vs))
    prob = problem(ngon_text(12))
    res = analyze(prob.polygon, prob.mus, 2)
    assert sum(c.epsilon is not None for c in res.candidates) > 10  # many epsilons...
    assert len(calls) == 1  # ...one centroid
