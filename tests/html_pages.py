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


def on_edge(rng, L) -> Fraction:
    """A random rational in [0, L] (L exact, possibly irrational): a multiple of 1/40 of L when
    L is rational, else a multiple of 1/1000 below L."""
    from exactgrasp.core.numbers import Radical

    L = Radical(L) if not isinstance(L, Radical) else L
    if L.is_rational():
        return L.as_fraction() * Fraction(rng.randint(0, 40), 40)
    top = int(float(L) * 1000)
    while Radical(Fraction(top, 1000)) > L:
        top -= 1
    return Fraction(rng.randint(0, top), 1000)


def on_hyperplane(c, j: int, rng, tries: int = 200):
    """A random rational point of the box exactly on P_j (g_j(l) = 0), or None.

    g_j(l) = c0 + sum_i c_i l_i / L_i, and 1/L_i = k_i sqrt(m_i): for rational l the terms
    of each radicand m must vanish on their own, so each class of fingers (same m) gets one
    equation, solved for one of its coordinates, the others drawn at random."""
    h = c.hyperplanes[j]
    inv = [(1 / e.length).terms() for e in c.edges]  # one term each: [(m_i, k_i)]
    classes: dict[int, list[int]] = {}
    for i, t in enumerate(inv):
        classes.setdefault(t[0][0], []).append(i)
    for _ in range(tries):
        l = [on_edge(rng, e.length) for e in c.edges]
        ok = True
        for m, idx in classes.items():
            live = [i for i in idx if h.c[i] != 0]
            if not live:
                ok = ok and (m != 1 or h.c0 == 0)
                continue
            piv = rng.choice(live)
            rest = sum((h.c[i] * inv[i][0][1] * l[i] for i in idx if i != piv), Fraction(0))
            if m == 1:
                rest += h.c0
            l[piv] = -rest / (h.c[piv] * inv[piv][0][1])
        if ok and all(x >= 0 and x * x <= e.length2 for x, e in zip(l, c.edges)):
            assert h.g_l(l) == 0
            return l
        if not ok:
            return None
    return None


def on_face(c, rng):
    """A random rational point of the box with one finger at an end of its edge (l_i = 0, or
    l_i = L_i where L_i is rational)."""
    l = [on_edge(rng, e.length) for e in c.edges]
    i = rng.randrange(len(l))
    L = c.edges[i].length
    l[i] = L.as_fraction() if L.is_rational() and rng.random() < 0.5 else Fraction(0)
    return l


def random_points(c, rng, count: int):
    """``count`` random rational points, half of them special: on some P_j (when a rational
    point of the box lies on it) or on a face of the box. Returns (points, special count)."""
    pts, special = [], 0
    while len(pts) < count:
        if len(pts) % 2:
            pts.append([on_edge(rng, e.length) for e in c.edges])
            continue
        l = on_hyperplane(c, rng.randrange(len(c.hyperplanes)), rng) if rng.random() < 0.6 else None
        pts.append(l if l is not None else on_face(c, rng))
        special += 1
    return pts, special
