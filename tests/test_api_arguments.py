"""The library's public functions refuse bad arguments as the command line does: with the
project's errors (exactgrasp.errors), each message naming the argument, never an
AttributeError, TypeError, IndexError or OverflowError from deep inside; and Radical's repr
reads back (eval(repr(x)) == x).

The public functions fed junk here: exactgrasp.__all__'s analyze, analyze_candidate,
make_polygon, friction_coefficients, cone_edges, exact, sqrt, Radical (and Radical.sqrt),
parse_problem, load_problem, load_analysis, in_gfpr, Limits, and numbers.parse_radical,
inputs.resolve.
"""

from __future__ import annotations

import re
from fractions import Fraction as F

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from exactgrasp import (Analysis, GraspError, InputError, Limits, Radical, analyze,
                        analyze_candidate, cone_edges, exact, friction_coefficients, in_gfpr,
                        load_analysis, load_problem, make_polygon, parse_problem, sqrt)
from exactgrasp.core.numbers import parse_radical
from exactgrasp.errors import InputTypeError
from exactgrasp.outputs import inputs

PAPER = [[2, 7], [2, 2], [13, 2], [8, 7]]
POLY = make_polygon(PAPER)
MUS = friction_coefficients("1/2", 4)
CAND = analyze_candidate(POLY, MUS, (1, 2, 4), pieces=False)
PROBLEM = inputs.parse_problem('{"vertices": %s, "mu": "1/2"}' % PAPER)
HUGE = 10 ** 5000  # beyond Python's int-str limit: str() of it raises ValueError

junk = st.one_of(
    st.none(), st.booleans(), st.floats(allow_nan=True, allow_infinity=True),
    st.text(max_size=12), st.integers(-10 ** 6, 10 ** 6),
    st.sampled_from([HUGE, -HUGE, 2 ** 64, -1, 0, F(-1, 3), F(1, HUGE)]),
    st.fractions(max_denominator=10 ** 6),
    st.lists(st.integers(-3, 6), max_size=6),   # edge labels of every length, repeated
    st.recursive(st.none() | st.integers(-3, 3) | st.text(max_size=3) | st.floats(),
                 lambda c: st.lists(c, max_size=3), max_leaves=8),
    st.dictionaries(st.text(max_size=3), st.integers(), max_size=2),
    st.builds(object),
)

#: (call with the junk in one argument, words one of which the message must contain, the type
#: of a result when the junk happens to be a valid value)
CASES = {
    "analyze polygon": (lambda j: analyze(j, MUS, 3, pieces=False), ["polygon"], Analysis),
    "analyze mus": (lambda j: analyze(POLY, j, 3, (1, 2, 4), pieces=False), ["mus"], Analysis),
    "analyze fingers": (lambda j: analyze(POLY, MUS, j, pieces=False), ["fingers"], Analysis),
    "analyze edges": (lambda j: analyze(POLY, MUS, 3, j, pieces=False), ["edges"], Analysis),
    "analyze method": (lambda j: analyze(POLY, MUS, 3, (1, 2, 4), method=j), ["method"],
                       Analysis),
    "analyze jobs": (lambda j: analyze(POLY, MUS, 3, (1, 2, 4), pieces=False, jobs=j),
                     ["jobs"], Analysis),
    "analyze rank_by": (lambda j: analyze(POLY, MUS, 3, (1, 2, 4), pieces=False, rank_by=j),
                        ["rank-by"], Analysis),
    "analyze torque_scale": (lambda j: analyze(POLY, MUS, 3, (1, 2, 4), pieces=False,
                                               torque_scale=j), ["torque scale"], Analysis),
    "analyze limits": (lambda j: analyze(POLY, MUS, 3, pieces=False, limits=j), ["limits"],
                       Analysis),
    "analyze pieces": (lambda j: analyze(POLY, MUS, 3, (1, 2, 4), pieces=j), ["pieces"],
                       Analysis),
    "analyze progress": (lambda j: analyze(POLY, MUS, 3, (1, 2, 4), pieces=False, progress=j),
                         ["progress"], Analysis),
    "analyze_candidate labels": (lambda j: analyze_candidate(POLY, MUS, j, pieces=False),
                                 ["edges", "labels"], type(CAND)),
    "analyze_candidate mus": (lambda j: analyze_candidate(POLY, j, (1, 2), pieces=False),
                              ["mus"], type(CAND)),
    "analyze_candidate method": (lambda j: analyze_candidate(POLY, MUS, (1, 2), method=j),
                                 ["method"], type(CAND)),
    "make_polygon vertices": (lambda j: make_polygon(j), ["polygon"], type(POLY)),
    "make_polygon vertex": (lambda j: make_polygon([[0, 0], [j, 0], [0, 3]]),
                            ["polygon"], type(POLY)),
    "make_polygon limits": (lambda j: make_polygon(PAPER, limits=j), ["limits"], type(POLY)),
    "make_polygon source": (lambda j: make_polygon(PAPER, source=j), ["source"], type(POLY)),
    "friction_coefficients mu": (lambda j: friction_coefficients(j, 4), ["mu"], tuple),
    "friction_coefficients n_edges": (lambda j: friction_coefficients("1/2", j), ["n_edges"],
                                      tuple),
    "cone_edges edge": (lambda j: cone_edges(j, 1), ["edge"], tuple),
    "cone_edges mu": (lambda j: cone_edges(POLY.edge(1), j), ["mu"], tuple),
    "exact value": (lambda j: exact(j), ["value"], F),
    "exact limits": (lambda j: exact(1, limits=j), ["limits"], F),
    "sqrt": (lambda j: sqrt(j), ["sqrt"], Radical),
    "Radical": (lambda j: Radical(j), ["Radical"], Radical),
    "Radical.sqrt": (lambda j: Radical.sqrt(j), ["sqrt"], Radical),
    "parse_radical": (lambda j: parse_radical(j), ["parse_radical"], (F, Radical)),
    "parse_problem text": (lambda j: parse_problem(j), ["input"], inputs.Problem),
    "parse_problem source": (lambda j: parse_problem('{"vertices": %s, "mu": 1}' % PAPER, j),
                             ["source"], inputs.Problem),
    "load_problem path": (lambda j: load_problem(j), ["path"], inputs.Problem),
    "load_analysis path": (lambda j: load_analysis(j), ["path"], dict),
    "in_gfpr hyperplanes": (lambda j: in_gfpr(j, [1, 1, 1]), ["hyperplanes"], bool),
    "in_gfpr l": (lambda j: in_gfpr(CAND.hyperplanes, j), ["l"], bool),
    "Limits": (lambda j: Limits(max_digits=j), ["--max-digits"], Limits),
    "resolve edges": (lambda j: inputs.resolve(PROBLEM, "f", edges=j), ["edges"],
                      inputs.Request),
    "resolve fingers": (lambda j: inputs.resolve(PROBLEM, "f", fingers=j), ["fingers"],
                        inputs.Request),
}


def _no_file_name(j) -> bool:
    # a string is a file name to the loaders ("-" reads standard input): tested apart
    return not isinstance(j, str)


@pytest.mark.parametrize("case", list(CASES))
@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(j=junk)
def test_junk_gives_a_project_error_naming_the_argument_or_a_result(case, j):
    call, words, result = CASES[case]
    if case.startswith("load_") and not _no_file_name(j):
        return
    try:
        got = call(j)
    except GraspError as e:
        msg = str(e)
        assert any(w in msg for w in words), (case, msg)
        assert len(msg) < 400, msg
        return
    assert isinstance(got, result), (case, got)


@pytest.mark.parametrize("path, needle", [("", "no such file"), ("/nonexistent/x.json",
                                                                 "no such file"),
                                          (".", "is a directory")])
def test_loaders_name_a_bad_file(path, needle):
    with pytest.raises(InputError, match=needle):
        load_problem(path)


# ------------------------------------------------------------------ the cases that were met

@pytest.mark.parametrize("mus, message", [
    ([0.5] * 4, "mus, edge 1: 0.5 is a float"),
    ("1/2", "mus: '1/2' is not a list of one friction coefficient per edge"),
    (0.5, "mus: 0.5 is not a list"),
    ([F(1, 2)] * 3, "mus: 3 friction coefficients given for 4 edges"),
    ([F(1, 2), F(1, 2), F(-1, 2), F(1, 2)], "mus, edge 3: the friction coefficient -1/2 is "
                                            "negative"),
])
def test_analyze_checks_mus(mus, message):
    with pytest.raises(InputError) as e:
        analyze(POLY, mus, 3)
    assert message in str(e.value)


def test_analyze_takes_exact_mus_of_any_spelling():
    want = analyze(POLY, MUS, 3, (1, 2, 4))
    for mus in (["1/2"] * 4, ("0.5",) * 4, [F(1, 2), "1/2", "0.5", "5e-1"]):
        assert analyze(POLY, mus, 3, (1, 2, 4)).candidates == want.candidates


@pytest.mark.parametrize("kw, message", [
    (dict(method="bogus"), "method: 'bogus' is not one of lp, paper"),
    (dict(jobs=0), "jobs: 0 is not a positive number of worker processes"),
    (dict(jobs=True), "jobs: True is not a positive"),
    (dict(pieces="no"), "pieces: 'no' is not True or False"),
])
def test_analyze_checks_its_options(kw, message):
    with pytest.raises(InputError) as e:
        analyze(POLY, MUS, 3, (1, 2, 4), **kw)
    assert message in str(e.value)


@pytest.mark.parametrize("labels, message", [
    ([1, 1, 2], "edges: 1,1,2 names edge 1 twice (one finger per edge)"),
    ([1], "labels: [1] names 1 edge; force closure needs at least 2 fingers"),
    ([], "labels: [] names 0 edge"),
    ([1, 5], "edges: 5 is not an edge label (1..4)"),
    ("12", "edges: '12' is not a list of edge labels"),
])
def test_analyze_candidate_checks_labels(labels, message):
    with pytest.raises(InputError) as e:
        analyze_candidate(POLY, MUS, labels)
    assert message in str(e.value)


def test_exact_of_an_integer_beyond_the_int_str_limit():
    for v in (HUGE, -HUGE, F(1, HUGE), F(HUGE, 3)):
        with pytest.raises(InputError, match=r"value: .* has more than 200 digits"):
            exact(v)
    with pytest.raises(InputError, match="fingers: an integer of about 5001 digits"):
        analyze(POLY, MUS, HUGE)


def test_wrong_types_are_input_errors_that_are_type_errors():
    for bad in (lambda: Radical(1.5), lambda: Radical(None), lambda: analyze(None, MUS, 3),
                lambda: make_polygon(PAPER, limits={})):
        with pytest.raises(InputTypeError) as e:
            bad()
        assert isinstance(e.value, TypeError) and isinstance(e.value, InputError)


# ------------------------------------------------------------------ repr(Radical) reads back

_terms = st.lists(st.tuples(st.sampled_from([1, 2, 3, 5, 6, 7, 10, 30, 2 * 3 * 5 * 7 * 11 * 13,
                                             2 ** 61 - 1, (2 ** 61 - 1) * 3]),
                            st.fractions(max_denominator=10 ** 30)), max_size=5)


@settings(max_examples=300, deadline=None)
@given(_terms, st.integers(-10 ** 300, 10 ** 300))
def test_repr_round_trips(terms, big):
    x = sum((c * sqrt(m) for m, c in terms), Radical(0))
    for v in (x, x + big, x / (big or 1), Radical(big)):
        back = eval(repr(v), {"Radical": Radical})
        assert back == v and isinstance(back, Radical) and repr(back) == repr(v)


def test_radical_reads_both_spellings():
    assert Radical("5*sqrt(2)/4") == 5 * sqrt(2) / 4
    assert Radical("1/2 - sqrt(3)/2") == F(1, 2) - sqrt(3) / 2
    assert Radical("0.25") == F(1, 4) and Radical("1e-3") == F(1, 1000)
    with pytest.raises(InputError, match=re.escape("Radical: 'sqrt(-2)' is not a number")):
        Radical("sqrt(-2)")
