"""Pages of exactgrasp/outputs/html.py shared by tests/test_html.py (the page's data against the exact
results) and tests/test_html_browser.py (the page in a real browser)."""

from __future__ import annotations

import html
import itertools
import json
import re
from fractions import Fraction

import paper_data
from exactgrasp import friction_coefficients, make_polygon
from exactgrasp.core.analysis import analyze_candidate
from exactgrasp.core.regions import in_gfpr

PAPER = paper_data.VERTICES  # the paper's trapezoid, from examples/paper.json
SQUARE = [[0, 0], [1, 0], [1, 1], [0, 1]]
#: a name full of markup and script: the page must show it as text and run none of it
HOSTILE = ('</script><script>alert("name")</script><img src=x onerror="alert(1)">'
           '<!-- &amp; \u2028 --> <b>bold</b> \' " ]]>')


def candidate(vertices, mu, labels):
    poly = make_polygon(vertices)
    return poly, analyze_candidate(poly, friction_coefficients(mu, len(poly.edges)), labels,
                                   gfpr_volume=True)


def embedded(text: str, what: str = "data") -> dict:
    """The JSON the page embeds (<script type="application/json" id="exactgrasp-...">)."""
    m = re.search(rf'<script type="application/json" id="exactgrasp-{what}">(.*?)</script>',
                  text, re.S)
    assert m, f"no exactgrasp-{what} in the page"
    return json.loads(m.group(1))


def exact_cells(text: str) -> list[str]:
    """The text of every exact table cell of the page."""
    return [html.unescape(x) for x in re.findall(r'<td class="exact">(.*?)</td>', text, re.S)]


def margin_point(c, held: bool, margin=Fraction(1, 10), steps: int = 8):
    """A grid point l (exact: l_i = k L_i / steps) that the exact pipeline puts inside
    (``held``) or outside the GFPR with every deciding g_j at least ``margin`` away from 0, so
    that a float test cannot decide it otherwise: outside, all g_j > margin or all < -margin;
    inside, min g_j < -margin and max g_j > margin."""
    Ls = [e.length for e in c.edges]
    for ks in itertools.product(range(steps + 1), repeat=len(Ls)):
        l = [L * Fraction(k, steps) for L, k in zip(Ls, ks)]
        gs = [h.g_l(l) for h in c.hyperplanes]
        if held and in_gfpr(c.hyperplanes, l) and min(gs) < -margin and max(gs) > margin:
            return l
        if not held and not in_gfpr(c.hyperplanes, l) and (
                min(gs) > margin or max(gs) < -margin):
            return l
    raise AssertionError("no such grid point")
