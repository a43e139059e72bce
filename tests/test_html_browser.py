"""The interactive page (exactgrasp/outputs/html.py) in a real browser: Debian's headless chromium driven
by Playwright for Python (Playwright's own browser download is never used; `make deps` installs
the chromium package).

The page loads with no console error and no network request, its 3-D view renders (pixels of a
screenshot), moving the sliders to a point the exact pipeline puts outside the GFPR shows "not
held" and to the stable centre "held" with the stable piece's name, the browser's float verdict
agrees with the exact membership test on random points, and a hostile name runs nothing.

The README's and the tutorial's screenshot, docs/img/html_paper_1-2-4.png, is taken here: to
retake it (then look at it, and commit), run `make screenshot`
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

from exactgrasp.outputs import html  # noqa: E402
from exactgrasp.core.regions import in_gfpr  # noqa: E402

from html_pages import HOSTILE, PAPER, SQUARE, candidate, margin_point  # noqa: E402

CHROMIUM = "/usr/bin/chromium"
ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
        "--disable-background-networking", "--disable-component-update", "--disable-sync"]
VIEWPORT = {"width": 1400, "height": 1000}
ROOT = Path(__file__).resolve().parent.parent
SHOT = ROOT / "docs" / "img" / "html_paper_1-2-4.png"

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
        yield ctx
        ctx.close()


@pytest.fixture(scope="module")
def pages(tmp_path_factory):
    """Pages written by html.write_page: name -> (path, candidate)."""
    out = tmp_path_factory.mktemp("pages")
    made = {}
    for key, vertices, mu, labels, name in [
            ("paper", PAPER, "1/2", (1, 2, 4), "the paper's trapezoid"),
            ("hostile", PAPER, "1/2", (1, 2, 4), HOSTILE),
            ("square", SQUARE, "1/3", (1, 3), None),
            ("four", PAPER, "1/2", (1, 2, 3, 4), None)]:
        poly, c = candidate(vertices, mu, labels)
        made[key] = (html.write_page(poly, c, out, key, name), c)
    return made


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
        page.goto(self.url)
        page.wait_for_selector("body[data-ready=yes]", timeout=30000)

    def move(self, l):
        """Move every slider as a user does (value set, 'input' event), then read the verdict."""
        self.page.evaluate("""l => l.forEach((x, i) => {
            const e = document.getElementById("l" + i);
            e.value = x;
            e.dispatchEvent(new Event("input", {bubbles: true}));
        })""", [float(x) for x in l])
        return self.text("#verdict")

    def text(self, selector: str) -> str:
        return self.page.inner_text(selector)


@pytest.fixture(scope="module")
def paper(context, pages):
    opened = Opened(context, pages["paper"][0])
    yield opened, pages["paper"][1]
    opened.page.close()


def test_page_loads_without_errors_or_network(paper):
    opened, c = paper
    opened.page.wait_for_timeout(300)
    assert opened.errors == []
    assert opened.requests == [opened.url]
    assert opened.dialogs == []
    # it opens at the recommended contacts: the stable centre
    assert opened.text("#verdict") == "held"
    assert opened.page.input_value("#l0-num") == "2.500"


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
    ball = (r > 150) & (g < 110) & (b < 110)
    assert ball.sum() > 3000, f"the stable ball is not drawn ({ball.sum()} red pixels)"
    page.evaluate("Plotly.restyle('region-view', {visible: window.before})")


def test_sliders_outside_then_stable_centre(paper):
    opened, c = paper
    out = margin_point(c, held=False)
    assert not in_gfpr(c.hyperplanes, out)
    assert opened.move(out) == "not held"
    assert "0 is not between them" in opened.text("#why")
    assert opened.text("#pieces") == "in no piece"
    inside = margin_point(c, held=True)
    assert opened.move(inside) == "held"
    opened.page.click("#to-centre")
    assert opened.text("#verdict") == "held"
    assert "V^2_12 (the Stable GFPR)" in opened.text("#pieces")
    assert "inside the stable ball" in opened.text("#ball")
    assert [opened.page.input_value(f"#l{i}-num") for i in range(3)] == ["2.500", "3.000",
                                                                         "3.000"]
    # as a user does it: the l2 slider to its left end with the keyboard, l4 typed into its box
    opened.page.focus("#l1")
    opened.page.keyboard.press("Home")
    opened.page.fill("#l2-num", "0.5")
    opened.page.press("#l2-num", "Tab")
    assert [opened.page.input_value(f"#l{i}-num") for i in range(3)] == ["2.500", "0.000",
                                                                         "0.500"]
    l = [Fraction(5, 2), Fraction(0), Fraction(1, 2)]
    gs = [h.g_l(l) for h in c.hyperplanes]
    assert not in_gfpr(c.hyperplanes, l) and max(gs) < -Fraction(1, 10)  # all g_j < 0
    assert opened.text("#verdict") == "not held"
    assert opened.errors == []


def test_icr_corners_held_but_not_the_old_plus_minus_r_box(paper):
    """Every finger at once near its ICR interval's end (all 8 ways): held, and the page says
    every finger is in its interval; the box c_i +- r that the old figure legend promised has
    corners the exact pipeline puts outside the GFPR, and the page says "not held" there."""
    import itertools

    opened, c = paper
    cube, r = c.icr.cube, c.stable.radius
    w = cube.half_width - Fraction(1, 100)  # just inside: a float need not decide a boundary
    for signs in itertools.product((-1, 1), repeat=3):
        l = [x + sg * w for x, sg in zip(cube.center_l, signs)]
        assert in_gfpr(c.hyperplanes, l)
        assert opened.move(l) == "held"
        assert opened.text("#ball").endswith("every finger in its ICR interval: yes")
    outside = 0
    for signs in itertools.product((-1, 1), repeat=3):
        l = [x + sg * r for x, sg in zip(c.stable.ball.center_l, signs)]
        gs = [h.g_l(l) for h in c.hyperplanes]
        if not in_gfpr(c.hyperplanes, l):
            assert min(gs) > Fraction(1, 10) or max(gs) < -Fraction(1, 10)
            assert opened.move(l) == "not held"
            assert "outside it" in opened.text("#ball")
            outside += 1
    assert outside == 4  # 4 of the 8 corners of c +- r (README, tutorial step 6)
    opened.page.click("#to-centre")


def test_float_verdict_agrees_with_exact(paper):
    """The page's float test against regions.in_gfpr on random grid points at least 1e-6 from
    every boundary that decides (there a float cannot err), and its pieces against the exact
    H-representations."""
    opened, c = paper
    rng = random.Random(13)
    eps = Fraction(1, 10 ** 6)
    Ls = [e.length for e in c.edges]
    pts, want, want_pieces = [], [], []
    while len(pts) < 150:
        l = [L * Fraction(rng.randint(0, 40), 40) for L in Ls]
        gs = [h.g_l(l) for h in c.hyperplanes]
        if any(abs(x) <= eps for x in gs):
            continue
        pts.append([float(x) for x in l])
        want.append(in_gfpr(c.hyperplanes, l))
        s = [x / L for x, L in zip(l, Ls)]
        want_pieces.append([pr.piece.name for pr in c.pieces if pr.piece.full_dimensional
                            and all(con.slack(s) >= 0 for con in pr.piece.constraints)])
    got = opened.page.evaluate("pts => pts.map(l => { const v = verdict(l); "
                               "return [v.held, v.pieces]; })", pts)
    assert [g[0] for g in got] == want
    assert [g[1] for g in got] == want_pieces
    assert 20 < sum(want) < 140  # both answers are exercised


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


def test_two_fingers(context, pages):
    path, c = pages["square"]
    opened = Opened(context, path)
    assert opened.errors == [] and opened.requests == [opened.url]
    assert opened.move(margin_point(c, held=False)) == "not held"
    opened.page.click("#to-centre")
    assert opened.text("#verdict") == "held"
    assert c.stable.piece.name in opened.text("#pieces")
    opened.page.close()


def test_four_fingers_sections(context, pages):
    path, c = pages["four"]
    opened = Opened(context, path)
    assert opened.errors == [] and opened.requests == [opened.url]
    pieces = opened.text("#pieces")  # at the stable centre, in many pieces: 12 named
    assert pieces.startswith(f"in {c.stable.piece.name} (the Stable GFPR), ")
    assert pieces.endswith(" more") and pieces.count(",") == 11
    held = opened.page.evaluate("""() => {
        const z = document.getElementById("section-0").data[0].z;
        return [z.length, z[0].length, z.flat().reduce((a, b) => a + b, 0)];
    }""")
    assert held[:2] == [html.GRID, html.GRID] and 0 < held[2] < html.GRID ** 2
    assert opened.move(margin_point(c, held=False, steps=4)) == "not held"
    opened.page.close()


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
    if os.environ.get("EXACTGRASP_UPDATE_SCREENSHOT"):
        shutil.copyfile(shot, SHOT)
    with Image.open(SHOT) as im:
        assert im.format == "PNG" and im.width == VIEWPORT["width"]
