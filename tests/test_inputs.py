"""Tests of exactgrasp.outputs.inputs: reading problem files exactly, and refusing bad ones clearly.

Every refusal is an InputError whose message names the file (``source``) and the field, vertex
or edge. The command-line side of the same errors (exit status 2, one line) is in
test_cli_core.py.
"""

from __future__ import annotations

import json
from fractions import Fraction
from pathlib import Path

import pytest

from exactgrasp.errors import DegenerateError, InputError
from exactgrasp.outputs.inputs import MAX_FILE_BYTES, load_problem, parse_problem

F = Fraction
ROOT = Path(__file__).resolve().parent.parent
TRI = '"vertices": [[0, 0], [4, 0], [0, 3]]'


def test_paper_example_file():
    p = load_problem(str(ROOT / "examples" / "paper.json"))
    assert p.polygon.vertices == ((2, 7), (2, 2), (13, 2), (8, 7))
    assert p.mus == (F(1, 2),) * 4
    assert p.fingers == 3 and p.edges is None and p.name is None


def test_json_decimals_are_exact():
    p = parse_problem('{"vertices": [[0.1, 0], [1, 0.25], [-1e-1, 1E+1]], "mu": 0.3}')
    assert p.polygon.vertices == ((F(1, 10), 0), (1, F(1, 4)), (F(-1, 10), 10))
    assert p.mus == (F(3, 10),) * 3
    p = parse_problem('{"vertices": [[0, 0], [2.50, 0], [0, 1]], "mu": 0.1}')
    assert p.polygon.vertices[1] == (F(5, 2), 0) and p.mus[0] == F(1, 10)


def test_strings_fractions_and_lists():
    p = parse_problem('{"vertices": [["1/3", "0"], ["7/2", "0.5"], [0, 3]], '
                      '"mu": ["0", "1/3", 1], "fingers": 2, "edges": [1, 3], "name": "tri"}')
    assert p.polygon.vertices == ((F(1, 3), 0), (F(7, 2), F(1, 2)), (0, 3))
    assert p.mus == (0, F(1, 3), 1)
    assert p.fingers == 2 and p.edges == (1, 3) and p.name == "tri"


def test_whole_numbers_for_fingers():
    assert parse_problem('{%s, "mu": 0, "fingers": "3"}' % TRI).fingers == 3
    assert parse_problem('{%s, "mu": 0, "fingers": 3.0}' % TRI).fingers == 3
    assert parse_problem('{%s, "mu": 0}' % TRI).fingers is None


@pytest.mark.parametrize("text, message", [
    ('{', r"f\.json: invalid JSON"),
    ('[1, 2]', r"f\.json: the top level must be a JSON object"),
    ('"vertices"', r"f\.json: the top level must be a JSON object"),
    ('{"mu": 1}', r"f\.json: missing field 'vertices'"),
    ('{%s}' % TRI, r"f\.json: missing field 'mu'"),
    ('{%s, "mu": 1, "colour": "red"}' % TRI, r"f\.json: unknown field 'colour'"),
    ('{%s, "mu": 1, "mu": 2}' % TRI, r"f\.json: key 'mu' appears twice"),
    ('{%s, "mu": NaN}' % TRI, r"f\.json: NaN is not an exact number"),
    ('{%s, "mu": Infinity}' % TRI, r"f\.json: Infinity is not an exact number"),
    ('{%s, "mu": -Infinity}' % TRI, r"f\.json: -Infinity is not an exact number"),
    ('{%s, "mu": 1e999999}' % TRI, r"f\.json: mu: 1e999999 has an exponent beyond"),
    ('{%s, "mu": %s}' % (TRI, "9" * 250), r"f\.json: the integer 9{30}\.\.\. has more than 200 digits"),
    ('{"vertices": [[0, 0], [4, "abc"], [0, 3]], "mu": 1}', r"f\.json: vertex 2, y: 'abc' is not a number"),
    ('{"vertices": [[0, 0], [4, 0], [false, 3]], "mu": 1}', r"f\.json: vertex 3, x: False is a boolean"),
    ('{"vertices": [[0, 0], [4, 0], [0, null]], "mu": 1}', r"f\.json: vertex 3, y: None is not a number"),
    ('{"vertices": [[0, 0], [4, 0, 1], [0, 3]], "mu": 1}', r"f\.json: vertex 2 must be a pair"),
    ('{"vertices": [[0, 0], 4, [0, 3]], "mu": 1}', r"f\.json: vertex 2 must be a pair"),
    ('{"vertices": {"a": 1}, "mu": 1}', r"f\.json: 'vertices' must be a list"),
    ('{"vertices": [[0, 0], [4, 0]], "mu": 1}', r"f\.json: a polygon needs at least 3 vertices, got 2"),
    ('{"vertices": [[0, 0], [4, 0], [4, 0], [0, 3]], "mu": 1}', r"f\.json: edge 2 has zero length"),
    ('{"vertices": [[0, 0], [2, 2], [2, 0], [0, 2]], "mu": 1}', r"f\.json: edges 1 and 3 intersect"),
    ('{"vertices": [[0, 0], [1, 1], [2, 2]], "mu": 1}', r"f\.json: the polygon has zero area"),
    ('{%s, "mu": -1}' % TRI, r"f\.json: mu: the friction coefficient -1 is negative"),
    ('{%s, "mu": [1, "-1/2", 1]}' % TRI, r"f\.json: mu, edge 2: the friction coefficient -1/2 is negative"),
    ('{%s, "mu": [1, 1]}' % TRI, r"f\.json: mu: a list of friction coefficients needs one value per edge \(3\), got 2"),
    ('{%s, "mu": {"x": 1}}' % TRI, r"f\.json: 'mu' must be a number or a list"),
    ('{%s, "mu": null}' % TRI, r"f\.json: 'mu' must be a number or a list"),
    ('{%s, "mu": true}' % TRI, r"f\.json: mu: True is a boolean"),
    ('{%s, "mu": "1/0"}' % TRI, r"f\.json: mu: '1/0' divides by zero"),
    ('{%s, "mu": 1, "fingers": 2.5}' % TRI, r"f\.json: fingers: 2\.5 is not a whole number"),
    ('{%s, "mu": 1, "fingers": true}' % TRI, r"f\.json: fingers: True is not a whole number"),
    ('{%s, "mu": 1, "fingers": [2]}' % TRI, r"f\.json: fingers: \[2\] is not a whole number"),
    ('{%s, "mu": 1, "edges": 3}' % TRI, r"f\.json: 'edges' must be a list"),
    ('{%s, "mu": 1, "edges": [1, "x"]}' % TRI, r"f\.json: edges: 'x' is not a number"),
    ('{%s, "mu": 1, "name": 5}' % TRI, r"f\.json: 'name' must be a string"),
    ('[' * 100000 + ']' * 100000, r"f\.json: the JSON is nested too deeply"),
    ('{"vertices": %s, "mu": 1}' % ('[' * 100000 + ']' * 100000), r"f\.json: the JSON is nested too deeply"),
])
def test_parse_refusals(text, message):
    with pytest.raises(InputError, match=message):
        parse_problem(text, "f.json")


def test_degenerate_polygon_is_degenerate_error():
    with pytest.raises(DegenerateError):
        parse_problem('{"vertices": [[0, 0], [1, 0], [1, 0]], "mu": 1}', "f.json")


def test_load_refusals(tmp_path):
    with pytest.raises(InputError, match=r"nope\.json: no such file"):
        load_problem(str(tmp_path / "nope.json"))
    with pytest.raises(InputError, match="is a directory"):
        load_problem(str(tmp_path))
    empty = tmp_path / "empty.json"
    empty.write_text("  \n")
    with pytest.raises(InputError, match=r"empty\.json: the file is empty"):
        load_problem(str(empty))
    bad = tmp_path / "latin1.json"
    bad.write_bytes('{"name": "caf\u00e9", "vertices": [], "mu": 0}'.encode("latin-1"))
    with pytest.raises(InputError, match=r"latin1\.json: not UTF-8 text \(byte 13\)"):
        load_problem(str(bad))
    big = tmp_path / "big.json"
    big.write_text(" " * (MAX_FILE_BYTES + 1))
    with pytest.raises(InputError, match=rf"big\.json: the file has {MAX_FILE_BYTES + 1} bytes"):
        load_problem(str(big))


def test_load_round_trip(tmp_path):
    f = tmp_path / "sq.json"
    f.write_text(json.dumps({"vertices": [[0, 0], [1, 0], [1, 1], [0, 1]], "mu": [0, 1, "1/2", 0],
                             "fingers": 2}))
    p = load_problem(str(f))
    assert p.mus == (0, 1, F(1, 2), 0) and p.fingers == 2
    assert p.polygon.area == 1
