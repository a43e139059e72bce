"""The interactive page (exactgrasp/outputs/html.py) in a real browser: Debian's headless chromium driven
by Playwright for Python (Playwright's own browser download is never used; `make deps` installs
the chromium package).

The page loads with no console error and no network request, its 3-D view renders (pixels of a
screenshot), and its exact verdict -- data-verdict, data-pieces and data-reasons, set through
the inputs' change events as a user types -- equals the exact pipeline's
(outputs.html_exact.verdict) at every exact anchor and at random rational points, half of them
exactly on a hyperplane P_j or on a face of the box; a hostile name runs nothing; at 1400x900
the controls, the verdict and both views are on screen at once, and at 800 px nothing overlaps.

The screenshot of the interactive page guide and of the tutorial, docs/img/html_paper_1-2-4.png,
is taken here: to retake it (then look at it, and commit), run `make screenshot`
(EXACTGRASP_UPDATE_SCREENSHOT=1 .venv/bin/python -m pytest tests/test_html_browser.py -k
screenshot).
"""

from __future__ import annotations

import io
import os
import random
import shutil
from fractions import Fraction
from pathlib import Path

import pytest

pytest.importorskip("plotly")
sync_api = pytest.importorskip("playwright.sync_api",
                               reason="Playwright for Python is not installed (make setup)")

from exactgrasp.outputs import html, html_exact  # noqa: E402

from html_pages import (HOSTILE, PAPER, SQUARE, candidate, on_hyperplane,  # noqa: E402
                        random_points)

CHROMIUM = "/usr/bin/chromium"
ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
        "--disable-background-networking", "--disable-component-update", "--disable-sync"]
VIEWPORT = {"width": 1400, "height": 900}
ROOT = Path(__file__).resolve().parent.parent
SHOT = ROOT / "docs" / "img" / "html_paper_1-2-4.png"
CORNER = ROOT / "docs" / "img" / "html_paper_1-2-4_corner.png"
#: the pages checked: key -> (vertices, mu, edges, name)
PAGES = {"paper": (PAPER, "1/2", (1, 2, 4), "the paper's trapezoid"),
         "p123": (PAPER, "1/2", (1, 2, 3), None),
         "square": (SQUARE, "1/3", (1, 3), None),
         "four": (PAPER, "1/2", (1, 2, 3, 4), None),
         "hostile": (PAPER, "1/2", (1, 2, 4), HOSTILE)}
#: random points per page (half of them on a P_j or a face of the box): 300 in all
RANDOM = {"paper": 100, "p123": 100, "square": 50, "four": 50}

pytestmark = pytest.mark.skipif(
    not os.access(CHROMIUM, os.X_OK),
    reason=f"Debian's chromium is not installed ({CHROMIUM}); as root, make deps installs it "
           f"(apt-get install -y chromium)")


@pytest.fixture(scope="module")
def context(tmp_path_factory):
    profile = tmp_path_factory.mktemp("chromium-profile")  # a fresh user-data dir
    with sync_api.sync_playwright() as p:
        ctx = p.chromium.launch_persistent_context(
            str(profile), executable_path=CHROMIUM, headless=True, args=ARGS,
            viewport=VIEWPORT)
        ctx.set_default_timeout(120000)
        yield ctx
        ctx.close()


@pytest.fixture(scope="module")
def pages(tmp_path_factory):
    """Pages written by html.write_page: key -> (path, polygon, candidate)."""
    out = tmp_path_factory.mktemp("pages")
    made = {}
    for key, (vertices, mu, labels, name) in PAGES.items():
        poly, c = candidate(vertices, mu, labels)
        made[key] = (html.write_page(poly, c, out, key, name), poly, c)
    return made


def text(x) -> str:
    """An exact rational as a user types it: a decimal when it has a finite one, else p/q."""
    x = Fraction(x)
    d = x.denominator
    for p in (2, 5):
        while d % p == 0:
            d //= p
    if d != 1 or x.denominator == 1:
        return str(x)
    k = 0
    while (x * 10 ** k).denominator != 1:
        k += 1
    v = abs(x.numerator * 10 ** k // x.denominator)
    return ("-" if x < 0 else "") + f"{v // 10 ** k}.{v % 10 ** k:0{k}d}"


def expected(poly, c, l) -> list:
    v = html_exact.verdict(poly, c, l)
    return [v.kind, ",".join(v.pieces), ",".join(v.reasons)]


_READ = """() => [document.getElementById("verdict").dataset.verdict,
                  document.getElementById("pieces").dataset.pieces,
                  document.getElementById("reasons").dataset.reasons]"""


class Opened:
    """A page opened in the browser with everything it did recorded."""

    def __init__(self, context, path: Path):
        self.errors, self.requests, self.dialogs = [], [], []
        self.url = path.resolve().as_uri()
        self.page = page = context.new_page()
        page.on("console", lambda m: m.type == "error" and self.errors.append(m.text))
        page.on("pageerror", lambda e: self.errors.append(str(e)))
        page.on("request", lambda r: self.requests.append(r.url))
        page.on("dialog", lambda d: (self.dialogs.append(d.message), d.dismiss()))
        # anything but the page itself is refused, so a request can never reach a network
        page.route("**/*", lambda route: route.continue_() if route.request.url == self.url
                   else route.abort())
        page.goto(self.url, wait_until="commit")
        page.wait_for_selector("body[data-ready=yes]", timeout=120000)

    def type_points(self, points) -> list:
        """Type each point into the fingers' boxes (value set, 'change' event, as a user's
        Tab does), then read verdict, pieces and reasons: one evaluate for all the points."""
        return self.page.evaluate("""pts => pts.map(p => {
            p.forEach((t, i) => {
                const e = document.querySelectorAll("input[data-finger]")[i];
                e.value = t;
                e.dispatchEvent(new Event("change", {bubbles: true}));
            });
            const said = document.getElementById("controls").innerText;
            if (/[-\u2212]0[.]0+(?![0-9])/.test(said)) throw new Error("a negative zero: " + said);
            return (%s)();
        })""" % _READ, [[text(x) for x in l] for l in points])

    def snap_all(self) -> list:
        """Snap to every anchor through the select box: [key, verdict, pieces, reasons, the
        Python verdict the page embeds] each."""
        return self.page.evaluate("""() => {
            const sel = document.getElementById("anchor-select");
            return [...sel.querySelectorAll("option")].filter(o => o.value).map(o => {
                sel.value = o.value;
                sel.dispatchEvent(new Event("change", {bubbles: true}));
                const a = document.getElementById("anchor-check").dataset;
                return [o.value].concat((%s)(), [a.python]);
            });
        }""" % _READ)

    def read(self) -> list:
        return self.page.evaluate(_READ)

    def text(self, selector: str) -> str:
        return self.page.inner_text(selector)


@pytest.fixture(scope="module")
def opened(context, pages):
    """Every page but the hostile one, opened once."""
    made = {k: Opened(context, pages[k][0]) for k in RANDOM}
    yield made
    for o in made.values():
        o.page.close()


@pytest.fixture(scope="module")
def paper(opened, pages):
    return opened["paper"], pages["paper"][2]


def test_page_loads_without_errors_or_network(opened):
    for key, o in opened.items():
        o.page.wait_for_timeout(300)
        assert o.errors == [], key
        assert o.requests == [o.url], key
        assert o.dialogs == [], key
    o = opened["paper"]  # it opens at the recommended contacts: the stable centre
    assert o.read() == ["held", "V^2_12,V^2_14,V^1_23,V^2_34", ""]
    assert [o.page.input_value(f'input[data-finger="{k}"]') for k in (1, 2, 4)] == [
        "5/2", "3", "3"]


def test_anchors_equal_the_exact_pipeline(opened, pages):
    """At every exact anchor of four pages the browser's verdict, pieces and reasons are the
    exact pipeline's, recomputed here; the Python verdict the page embeds is the same."""
    checked = 0
    for key, o in opened.items():
        path, poly, c = pages[key]
        got = o.snap_all()
        anchors = html_exact.anchors(c)
        assert [g[0] for g in got] == [a[0] for a in anchors[1:]]
        for g, (k, _, l) in zip(got, anchors[1:]):
            want = expected(poly, c, l)
            assert g[1:4] == want, (key, k)
            assert g[4] == want[0], (key, k)
            checked += 1
        o.page.click("button[data-anchor]")  # back to the first anchor, the stable centre
        assert o.read() == expected(poly, c, anchors[0][2])
        checked += 1
        assert o.errors == [], key
    assert checked == 31 + 31 + 17 + 57  # anchors of 1-2-4, 1-2-3, the square, 4 fingers
    p124 = {g[0]: g[1:] for g in opened["paper"].snap_all()}
    # the ICR corner (15/4, 17/4, 17/4) lies on P1, which bounds the GFPR there: zero margin
    assert p124["icrppp"][:3] == ["boundary", "V^2_12,V^2_13,V^2_14", "plane:1,epsilon:0"]
    assert sum(v[0] == "not-held" for k, v in p124.items() if k.startswith("cr")) == 4
    opened["paper"].page.click("button[data-anchor]")


def test_points_on_hyperplanes_are_never_not_held(opened, pages):
    """A rational point exactly on some P_j is in the GFPR: boundary where P_j bounds it
    (or held where P_j runs inside it), never not-held; as the exact pipeline says."""
    rng = random.Random(21)
    for key in ("paper", "p123"):
        path, poly, c = pages[key]
        pts = [p for j in range(len(c.hyperplanes)) for p in
               [on_hyperplane(c, j, rng) for _ in range(4)] if p is not None]
        assert len(pts) >= 16
        got = opened[key].type_points(pts)
        assert [g[0] for g in got if g[0] == "not-held"] == []
        assert got == [expected(poly, c, l) for l in pts]
        assert sum(g[0] == "boundary" for g in got) >= 4


def test_random_points_agree_with_the_exact_pipeline(opened, pages):
    """300 random rational points (half on a P_j or a face of the box): the browser's verdict,
    pieces and reasons equal the exact pipeline's at every one."""
    rng = random.Random(13)
    total = special = 0
    kinds = set()
    for key, count in RANDOM.items():
        path, poly, c = pages[key]
        pts, sp = random_points(c, rng, count)
        got = opened[key].type_points(pts)
        want = [expected(poly, c, l) for l in pts]
        assert got == want, key
        total, special = total + len(pts), special + sp
        kinds |= {w[0] for w in want}
        assert opened[key].errors == [], key
    assert (total, special) == (300, 150)
    assert kinds == {"held", "boundary", "not-held"}


def test_typed_values_exact_or_refused(paper):
    """A decimal or a fraction is taken exactly; anything else, or a value off the edge, is
    refused with a message naming the finger, and the point stays where it was."""
    o, c = paper
    o.page.click("button[data-anchor]")
    before = o.read()
    for bad, words in (("2,5", "is not a number"), ("abc", "is not a number"),
                       ("7", "off its edge"), ("-1/2", "off its edge"), ("1/0", "divides")):
        o.page.fill('input[data-finger="4"]', bad)
        o.page.press('input[data-finger="4"]', "Tab")
        msg = o.text("#input-error")
        assert words in msg and msg.startswith("l\u2084"), (bad, msg)
        assert o.read() == before
    # 15/4 typed on edge 1, then 17/4 and 4.25 (the same number) on edges 2 and 4: the ICR
    # corner exactly, on P1
    for k, t in ((1, "15/4"), (2, "17/4"), (4, "4.25")):
        o.page.fill(f'input[data-finger="{k}"]', t)
        o.page.press(f'input[data-finger="{k}"]', "Tab")
    assert o.text("#input-error") == ""
    assert o.read() == ["boundary", "V^2_12,V^2_13,V^2_14", "plane:1,epsilon:0"]
    assert "P\u2081" in o.text("#reasons")
    marked = o.page.evaluate("""() => [...document.querySelectorAll("tr.here")]
        .map(tr => tr.dataset.piece).sort()""")
    assert marked == ["V^2_12", "V^2_13", "V^2_14"]  # the exact table's rows, marked
    # the slider: its Home key puts l2 at 0, an end of edge 2
    o.page.focus('input[data-slider="2"]')
    o.page.keyboard.press("Home")
    assert o.page.input_value('input[data-finger="2"]') == "0"
    l = [Fraction(15, 4), Fraction(0), Fraction(17, 4)]
    poly = make_poly()
    assert o.read() == expected(poly, c, l)
    assert o.errors == []
    o.page.click("button[data-anchor]")


def make_poly():
    from exactgrasp import make_polygon

    return make_polygon(PAPER)


def test_layout_at_1400_by_900(paper):
    """The finger controls, the verdict, the object view and the 3-D view inside the viewport
    at once, at the page's top."""
    o, c = paper
    boxes = o.page.evaluate("""() => ["#controls", "#verdict", "#object-view", "#region-view",
        'input[data-finger="4"]'].map(s => {
        const r = document.querySelector(s).getBoundingClientRect();
        return [s, r.left, r.top, r.right, r.bottom];
    })""")
    for s, left, top, right, bottom in boxes:
        assert left >= 0 and top >= 0 and right <= VIEWPORT["width"], s
        assert bottom <= VIEWPORT["height"], s


def test_nothing_overlaps_at_800(context, pages):
    page = context.new_page()
    page.set_viewport_size({"width": 800, "height": 900})
    page.goto(pages["paper"][0].resolve().as_uri(), wait_until="commit")
    page.wait_for_selector("body[data-ready=yes]", timeout=120000)
    page.wait_for_timeout(300)
    boxes = page.evaluate("""() => ["#controls", "#object-view", "#region-view", "#slice",
                                     "#tables"]
        .map(s => { const r = document.querySelector(s).getBoundingClientRect();
                    return [s, r.left, r.top, r.right, r.bottom]; })""")
    for a, b in ((a, b) for i, a in enumerate(boxes) for b in boxes[i + 1:]):
        apart = a[3] <= b[1] or b[3] <= a[1] or a[4] <= b[2] or b[4] <= a[2]
        assert apart, (a, b)
    width = page.evaluate("document.documentElement.scrollWidth")
    assert width <= 800
    page.close()


def test_3d_view_renders(paper):
    opened, c = paper
    page = opened.page
    assert page.evaluate("document.querySelectorAll('#region-view canvas').length") >= 1
    import numpy as np
    from PIL import Image

    canvas = page.locator("#region-view canvas")  # the scene's WebGL canvas, legend aside

    def pixels():
        img = np.asarray(Image.open(io.BytesIO(canvas.screenshot())).convert("RGB"))
        return img.astype(int)

    img = pixels()
    r, g, b = img[..., 0], img[..., 1], img[..., 2]
    drawn = (r < 235) | (g < 235) | (b < 235)
    assert drawn.mean() > 0.1, "the 3-D view is blank"  # 0.23 drawn; 0 with no trace shown
    assert len({tuple(p) for p in img.reshape(-1, 3)[::7]}) > 200  # shading, not flat fills
    # the stable ball alone (as the legend's clicks would leave it): red, #d62728, shaded
    shown = page.evaluate("""() => {
        const gd = document.getElementById("region-view");
        window.before = gd.data.map(t => t.visible === undefined ? true : t.visible);
        const only = gd.data.map(t => t.name.startsWith("stable ball"));
        return Plotly.restyle(gd, {visible: only}).then(() => only.filter(x => x).length);
    }""")
    assert shown == 1
    page.wait_for_timeout(200)
    img = pixels()
    r, g, b = img[..., 0], img[..., 1], img[..., 2]
    ball = (r - g > 30) & (r - b > 30)  # the translucent red of the ball on white
    assert ball.sum() > 3000, f"the stable ball is not drawn ({ball.sum()} red pixels)"
    page.evaluate("Plotly.restyle('region-view', {visible: window.before})")


def test_mechanics_at_the_point(opened, pages):
    """At every anchor of 1-2-4 the bars of g_j have the exact signs of the pipeline, and where
    the object is held the balancing force's moment is zero exactly and its finger forces are
    drawn; where it is not, no force is drawn."""
    o = opened["paper"]
    path, poly, c = pages["paper"]
    got = o.page.evaluate("""() => {
        const sel = document.getElementById("anchor-select");
        return [...sel.querySelectorAll("option")].filter(x => x.value).map(x => {
            sel.value = x.value;
            sel.dispatchEvent(new Event("change", {bubbles: true}));
            const b = balance(state.verdict);
            return [x.value, document.getElementById("g-bars").dataset.signs,
                    b === null ? null : b.zero, document.getElementById("balance").textContent];
        });
    }""")
    for (key, signs, zero, words), (k, _, l) in zip(got, html_exact.anchors(c)[1:]):
        v = html_exact.verdict(poly, c, l)
        assert signs == ",".join(map(str, v.signs)), key
        assert (zero is None) == (v.kind == "not-held"), key
        assert zero in (None, True), key
        assert ("= 0 exactly" in words) == (v.kind != "not-held"), key
    o.page.bring_to_front()
    o.page.click("button[data-anchor]")
    o.page.wait_for_function("document.body.dataset.drawn === document.body.dataset.updates")
    arrows = o.page.evaluate("""() => { const gd = document.getElementById("object-view");
        return gd.data[D.traces.object.forces].x.filter(x => x !== null).length; }""")
    assert arrows == 4  # at the stable centre two fingers push (V^2_12: finger 1 is free)


_PIXEL = """([id, x, y]) => {  // data (x, y) of a plot as a pixel of the page
    const gd = document.getElementById(id), bb = gd.getBoundingClientRect();
    const xa = gd._fullLayout.xaxis, ya = gd._fullLayout.yaxis;
    return [bb.left + xa._offset + xa.l2p(x), bb.top + ya._offset + ya.l2p(y)];
}"""


def _values(o) -> list[str]:
    return o.page.evaluate("""() => [...document.querySelectorAll("input[data-finger]")]
        .map(e => e.value)""")


def test_drag_a_contact_along_its_edge(opened, pages):
    """Dragging finger 2's contact on the object moves l2 along edge 2 (from (2, 2) towards
    (13, 2)) to a multiple of 1/1000, and the verdict follows, exactly as the pipeline's."""
    o = opened["paper"]
    path, poly, c = pages["paper"]
    o.page.bring_to_front()
    o.page.click("button[data-anchor]")
    o.page.wait_for_function("document.body.dataset.drawn === document.body.dataset.updates")
    x, y = o.page.evaluate(_PIXEL, ["object-view", 5, 2])  # l2 = 3 at (5, 2)
    o.page.mouse.move(x, y)
    o.page.mouse.down()
    x2, _ = o.page.evaluate(_PIXEL, ["object-view", 9.5, 2])
    o.page.mouse.move((x + x2) / 2, y + 5)
    o.page.mouse.move(x2, y + 5)  # a little off the edge: projected onto it
    o.page.mouse.up()
    vals = _values(o)
    assert vals[0] == "5/2" and vals[2] == "3"
    l2 = Fraction(vals[1])
    assert abs(l2 - Fraction(15, 2)) < Fraction(1, 5) and (l2 * 1000).denominator == 1
    assert o.read() == expected(poly, c, [Fraction(5, 2), l2, Fraction(3)])
    assert o.errors == []
    o.page.click("button[data-anchor]")


def test_click_in_the_rectangle_and_a_section(opened, pages):
    """Two fingers: a click in the (l1, l3) rectangle moves both there; four fingers: a click
    in a section moves its two fingers; the verdict is the pipeline's at the new point."""
    o = opened["square"]
    path, poly, c = pages["square"]
    o.page.bring_to_front()
    x, y = o.page.evaluate(_PIXEL, ["region-view", 0.3, 0.6])
    o.page.mouse.click(x, y)
    l = [Fraction(v) for v in _values(o)]
    assert all(abs(a - b) < Fraction(1, 50) for a, b in zip(l, (Fraction(3, 10), Fraction(3, 5))))
    assert o.read() == expected(poly, c, l)
    o = opened["four"]
    path, poly, c = pages["four"]
    o.page.bring_to_front()
    o.page.click("button[data-anchor]")
    before = _values(o)
    x, y = o.page.evaluate(_PIXEL, ["section-0", 1, 2])  # (l1, l2) = (1, 2)
    o.page.mouse.click(x, y)
    after = _values(o)
    assert after[2:] == before[2:] and after[:2] != before[:2]
    l = [Fraction(v) for v in after[:2]]
    assert abs(l[0] - 1) < Fraction(1, 10) and abs(l[1] - 2) < Fraction(1, 10)
    from exactgrasp.core.numbers import parse_radical

    assert o.read() == expected(poly, c, l + [parse_radical(v) for v in after[2:]])
    assert o.errors == []


def test_story_steps_show_what_they_introduce(opened, pages):
    """Each step of the guided story shows only the trace groups it lists, at least one trace of
    every group it adds to the step before, the panel elements it lists, and a predict-then-check
    question; "everything" restores the page as it opened."""
    from exactgrasp.outputs.html_story import steps

    o = opened["paper"]
    c = pages["paper"][2]
    before = o.page.evaluate("""() => document.getElementById("region-view").data
        .map(t => t.visible === undefined ? true : t.visible)""")
    prev: set = set()
    for s in steps(c)[1:] + steps(c)[:1]:
        o.page.click(f'button[data-step="{s["key"]}"]')
        shown = o.page.evaluate("""() => ["object-view", "region-view"].flatMap(id =>
            document.getElementById(id).data.filter(t => t.visible !== false &&
                                                         t.visible !== "legendonly")
            .map(t => t.meta))""")
        assert set(shown) <= set(s["groups"]), s["key"]
        new = set(s["groups"]) - prev - {"pieces"}  # pieces: shown, or one click in the legend
        assert new <= set(shown), (s["key"], new - set(shown))
        hidden = o.page.evaluate("""() => ["balance", "epsilon", "g-bars", "ball"]
            .filter(id => document.getElementById(id).hidden)""")
        assert set(hidden) == {"balance", "epsilon", "g-bars", "ball"} - set(s["panel"])
        text = o.page.inner_text(f'[data-step-text="{s["key"]}"]')
        assert s["key"] == "all" or "Predict, then check" in text
        prev = set(s["groups"])
    after = o.page.evaluate("""() => document.getElementById("region-view").data
        .map(t => t.visible === undefined ? true : t.visible)""")
    assert after == before
    assert o.errors == []


def _slice(o) -> dict:
    return o.page.evaluate("""() => { const gd = document.getElementById("slice-view");
        return {fixed: gd.dataset.fixed, z: gd.data[0].z, x: gd.data[0].x,
                title: gd.layout.xaxis.title.text + "," + gd.layout.yaxis.title.text,
                point: [gd.data[1].x[0], gd.data[1].y[0]]}; }""")


def test_three_fingers_slice(opened, pages):
    """Three fingers: beside the 3-D view a slice through l with one finger fixed (the first at
    first); its grid follows the fixed finger's value; another fixed finger chosen, its axes are
    the other two; a click in it moves those two fingers, the fixed one stays, and the verdict is
    the pipeline's at the new point."""
    o = opened["paper"]
    path, poly, c = pages["paper"]
    o.page.bring_to_front()
    o.page.click("button[data-anchor]")
    o.page.wait_for_function("document.body.dataset.drawn === document.body.dataset.updates")
    first = _slice(o)
    assert first["fixed"] == "0" and first["title"] == "l₂,l₄"
    assert len(first["z"]) == html.GRID and 0 < sum(map(sum, first["z"])) < html.GRID ** 2
    assert first["point"] == [3, 3]  # (l2, l4) at the stable centre (5/2, 3, 3)
    for value in ("1/2", "9/2"):  # the fixed finger moved: its slice changes
        o.type_points([[Fraction(value), Fraction(3), Fraction(3)]])
        o.page.wait_for_function("document.body.dataset.drawn === document.body.dataset.updates")
        moved = _slice(o)
        assert moved["z"] != first["z"] and moved["point"] == [3, 3], value
        first = moved
    o.page.select_option("#slice-fixed", "1")  # l2 fixed: the slice in (l1, l4)
    o.page.wait_for_function("document.getElementById('slice-view').dataset.fixed === '1'")
    o.page.wait_for_function("document.body.dataset.drawn === document.body.dataset.updates")
    second = _slice(o)
    assert second["title"] == "l₁,l₄" and second["point"] == [4.5, 3]
    assert len(second["x"]) == html.GRID and second["x"][-1] == float(c.edges[0].length)
    before = _values(o)
    o.page.locator("#slice-view").scroll_into_view_if_needed()  # below the views at 1400x900
    x, y = o.page.evaluate(_PIXEL, ["slice-view", 1, 2])  # (l1, l4) = (1, 2)
    o.page.mouse.click(x, y)
    after = _values(o)
    assert after[1] == before[1] == "3"
    l1, l4 = Fraction(after[0]), Fraction(after[2])
    assert abs(l1 - 1) < Fraction(1, 10) and abs(l4 - 2) < Fraction(1, 10)
    assert o.read() == expected(poly, c, [l1, Fraction(3), l4])
    o.page.select_option("#slice-fixed", "0")
    o.page.click("button[data-anchor]")
    o.page.evaluate("window.scrollTo(0, 0)")
    assert o.errors == []


#: how the page writes each glossary term (forms of this test's own, not the page's patterns)
TERM_FORMS = {"Stable GFPR": ["Stable GFPR"], "GFPR": ["GFPR"],
              "friction cone": ["friction cone"], "span vector": ["span vector"],
              "internal force": ["internal force"], "force closure": ["force closure"],
              "inscribed ball": ["stable ball"], "ICR": ["ICR"], "epsilon": ["\u03b5"],
              "P_j^+/-": ["P\u2c7c\u207a", "P\u2081\u207a"], "P_j": ["P\u2081", "P\u2c7c"],
              "h_j": ["h\u2081", "h\u2c7c"], "g_j": ["g\u2081", "g\u2c7c"],
              "piece": ["V\u00b2\u2081\u2082", "piece"], "alpha weights": ["\u03b1\u2081"],
              "arc length": ["arc length", "l\u2081"]}

_TEXTS = """() => {  // every visible text node by section, with its glossary ancestor if any
    const skip = e => ["SCRIPT", "STYLE", "svg", "SELECT", "OPTION"].includes(e.nodeName) ||
                      e.classList.contains("js-plotly-plot");
    const sections = [["nav", document.getElementById("story")]].concat(
        [...document.querySelectorAll("[data-step-text]")].map(e => ["step " + e.dataset.stepText, e]),
        [["controls", document.getElementById("controls")], ["views", document.getElementById("views")],
         ["tables", document.getElementById("tables")]]);
    return sections.map(([name, root]) => {
        const out = [], w = document.createTreeWalker(root, NodeFilter.SHOW_ELEMENT | NodeFilter.SHOW_TEXT,
            {acceptNode: n => n.nodeType === 3 ? NodeFilter.FILTER_ACCEPT
                : skip(n) ? NodeFilter.FILTER_REJECT : NodeFilter.FILTER_SKIP});
        while (w.nextNode()) {
            const a = w.currentNode.parentElement.closest("abbr");
            out.push([w.currentNode.nodeValue, a ? [a.dataset.term, a.title, a.textContent] : null]);
        }
        return [name, out];
    });
}"""


@pytest.mark.parametrize("key", ["paper", "p123", "four"])
def test_glossary_tooltips(opened, pages, key):
    """Every term of html_story.GLOSSARY appears on the page with its tooltip (an <abbr> whose
    title is the glossary's text); in every section of the visible text (the story's buttons,
    each step, the controls with the verdict and the mechanics, the views' keys, the tables)
    every occurrence of a term -- so its first one -- is inside such an <abbr>."""
    from exactgrasp.outputs.html_story import GLOSSARY

    assert set(TERM_FORMS) == set(GLOSSARY)
    o = opened[key]
    o.page.bring_to_front()
    o.page.click("button[data-anchor]")
    found, checked = set(), 0
    for name, texts in o.page.evaluate(_TEXTS):
        for text, gloss in texts:
            if gloss is not None:
                term, title, shown = gloss
                assert title == GLOSSARY[term]["text"], (name, shown)
                found.add(term)
                continue
            for term, forms in TERM_FORMS.items():
                assert not any(f in text for f in forms), (key, name, term, text)
            checked += 1
    assert set(GLOSSARY) == found
    assert checked > 100  # the words around the terms were looked at too


def test_hostile_name_runs_nothing(context, pages):
    opened = Opened(context, pages["hostile"][0])
    opened.page.wait_for_timeout(300)
    assert opened.dialogs == [] and opened.errors == []
    assert opened.requests == [opened.url]  # <img src=x> would have asked for file:///.../x
    assert opened.page.evaluate("document.querySelector('h1 .name').textContent") == HOSTILE
    assert opened.page.evaluate("document.querySelectorAll('h1 *').length") == 1  # the span
    assert opened.page.evaluate("document.scripts.length") == 4
    assert opened.page.title().startswith("exactgrasp: candidate 1-2-4 (</script>")
    opened.page.close()


def test_four_fingers_sections(opened, pages):
    o, c = opened["four"], pages["four"][2]
    o.page.click("button[data-anchor]")
    assert o.read()[0] == "held"
    assert o.read()[1].split(",")[:1] == [c.stable.piece.name] or c.stable.piece.name in o.read()[1]
    o.page.wait_for_timeout(200)
    held = o.page.evaluate("""() => {
        const z = document.getElementById("section-0").data[0].z;
        return [z.length, z[0].length, z.flat().reduce((a, b) => a + b, 0)];
    }""")
    assert held[:2] == [html.GRID, html.GRID] and 0 < held[2] < html.GRID ** 2


def test_screenshot(context, pages, tmp_path):
    """The page at the recommended contacts, whole; docs/img/ keeps the one the docs show."""
    from PIL import Image

    opened = Opened(context, pages["paper"][0])
    opened.page.wait_for_timeout(500)
    shot = tmp_path / "page.png"
    opened.page.screenshot(path=str(shot), full_page=True)
    opened.page.close()
    with Image.open(shot) as im:
        assert im.width == VIEWPORT["width"] and im.height >= VIEWPORT["height"]
    corner = tmp_path / "corner.png"
    opened = Opened(context, pages["paper"][0])
    opened.page.click('button[data-step="joint"]')
    opened.page.select_option("#anchor-select", "icrppp")
    assert opened.read()[0] == "boundary"
    opened.page.wait_for_timeout(500)
    opened.page.screenshot(path=str(corner))
    opened.page.close()
    if os.environ.get("EXACTGRASP_UPDATE_SCREENSHOT"):
        shutil.copyfile(shot, SHOT)
        shutil.copyfile(corner, CORNER)
    with Image.open(SHOT) as im:
        assert im.format == "PNG" and im.width == VIEWPORT["width"]
