"""The paper's object has one source per layer, and they agree: examples/paper.json (the input,
read by tests/paper_data.py for every test), ``exactgrasp.outputs.paper`` (the package's paper
report) and ``proofs.common`` (the proofs, which may not import outputs)."""

from __future__ import annotations

import json
from fractions import Fraction

import paper_data
from exactgrasp.core.numbers import exact
from exactgrasp.outputs import paper
from exactgrasp.outputs.inputs import load_problem
from proofs import common


def test_fixture_is_examples_paper_json():
    doc = json.loads(paper_data.PATH.read_text(encoding="utf-8"))
    assert [list(v) for v in paper_data.VERTICES] == doc["vertices"]
    assert paper_data.MU == exact(doc["mu"]) == Fraction(1, 2)
    assert paper_data.FINGERS == doc["fingers"] == 3
    prob = load_problem(str(paper_data.PATH))
    assert prob.polygon.vertices == paper_data.polygon().vertices
    assert tuple(prob.mus) == tuple(paper_data.mus())


def test_package_and_proofs_copies_are_the_paper_json():
    doc = json.loads(paper_data.PATH.read_text(encoding="utf-8"))
    assert paper.PAPER_VERTICES == doc["vertices"] == common.PAPER_VERTICES
    assert paper.PAPER_MU == exact(doc["mu"]) == exact(common.PAPER_MU)


def test_section_5_vertices():
    """The values section 5 gives: r_01 = (2, 7), r_02 = (2, 2), r_03 = (13, 2), r_04 = (8, 7)."""
    assert paper_data.VERTICES == ((2, 7), (2, 2), (13, 2), (8, 7))


def test_fixture_analysis_is_the_paper_report_s():
    a, b = paper_data.analysis(), paper.paper_analysis()
    assert [c.labels for c in a.candidates] == [c.labels for c in b.candidates]
    assert a.best.labels == b.best.labels == (2, 3, 4)
    assert paper_data.candidate((1, 2, 4)).stable.piece.key == (1, 2, 2)  # V^2_12, section 5.2
