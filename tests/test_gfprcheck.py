"""gfprcheck, the independent checker of certified golden files: it accepts certified files, it
imports only the standard library, its square-root arithmetic decides signs exactly, and every
planted error -- in a value or in a certificate crafted for it -- fails as the right claim."""

import ast
import copy
import json
import subprocess
import sys
from fractions import Fraction
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gfprcheck.check import check_document
from gfprcheck.numbers import Num, parse
from gfprcheck.report import Report

ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT / "tests" / "data" / "gfprcheck"


def _load(name):
    return json.loads((DATA / name).read_text())


DOCS = {name: _load(name) for name in ("paper-2f.json", "triangle-3f.json", "rectangle-mu0-3f.json")}
# (tests/data/gfprcheck holds `exactgrasp golden examples/<stem>.json --fingers <n> --certificates`)


def _failures(doc):
    report = Report()
    check_document(doc, "doc", report)
    return report.lines


def _run(*args):
    return subprocess.run([sys.executable, "-m", "gfprcheck", *map(str, args)], cwd=ROOT,
                          capture_output=True, text=True)


# --- the package itself ---------------------------------------------------------------------

def test_imports_only_the_standard_library():
    """Every import of gfprcheck is of the standard library or of gfprcheck itself."""
    seen = set()
    for path in (ROOT / "gfprcheck").glob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                names = [] if node.level else [node.module]
            else:
                continue
            for name in names:
                top = name.split(".")[0]
                seen.add(top)
                assert top in sys.stdlib_module_names or top == "gfprcheck", f"{path.name} imports {name}"
    assert "fractions" in seen and "exactgrasp" not in seen


def test_distribution_ships_gfprcheck():
    import tomllib

    find = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]["packages"]["find"]
    assert "gfprcheck*" in find["include"]


def test_certified_files_pass_through_the_cli():
    r = _run(DATA)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "3 file(s)" in r.stdout and "0 failed" in r.stdout and r.stderr == ""


@pytest.mark.slow
@pytest.mark.parametrize("folder", ["tests/golden", "tests/golden_certified"])
def test_shipped_certified_golden_files_pass(folder):
    """Every golden file that carries certificates is certified by the checker."""
    files = [f for f in sorted((ROOT / folder).glob("*.json")) if '"certificates": {' in f.read_text()]
    if not files:
        pytest.skip(f"no certified files in {folder}")
    r = _run(*files)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr
    assert f"{len(files)} file(s)" in r.stdout and "0 failed" in r.stdout


def test_every_claim_of_the_sample_is_checked():
    report = Report()
    check_document(DOCS["triangle-3f.json"], "doc", report)
    assert report.lines == [] and report.checked > 400


def test_unreadable_file_exits_2_with_one_line(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text("{not json")
    r = _run(bad)
    assert r.returncode == 2 and r.stdout == "" and len(r.stderr.strip().splitlines()) == 1
    doc = copy.deepcopy(DOCS["paper-2f.json"])
    doc["edges"][0]["length"]["exact"] = "sqrt(-2)"
    bad.write_text(json.dumps(doc))
    r = _run(bad)
    assert r.returncode == 2 and "edges[0]" in r.stderr and len(r.stderr.strip().splitlines()) == 1


def test_a_failing_claim_exits_1_naming_file_candidate_piece_claim(tmp_path):
    doc = copy.deepcopy(DOCS["triangle-3f.json"])
    p = _piece(doc, lambda p: p.get("dimension") == 3)
    p["volume"]["exact"] = "1"
    f = tmp_path / "t.json"
    f.write_text(json.dumps(doc))
    r = _run(f)
    assert r.returncode == 1
    line = f"{f}: candidate 1-2-3: piece V^{p['side']}_{p['q']},{p['r']}: claim volume:"
    assert any(x.startswith(line) for x in r.stdout.splitlines()), r.stdout


# --- planted errors -------------------------------------------------------------------------

def _cand(doc, labels=None):
    return next(c for c in doc["candidates"] if c.get("graspable") and (labels is None or c["edges"] == labels))


def _piece(doc, pred, skip=0):
    c = _cand(doc)
    st = c["stable"]
    ps = [p for p in c["pieces"] if pred(p) and (p["q"], p["r"], p["side"]) != (st["q"], st["r"], st["side"])]
    return ps[skip]


def _full(p):
    return p.get("dimension") == 3


def _x(v):
    return {"exact": str(v), "float": float(v)}


def radius_changed(doc):
    p = _piece(doc, _full)
    p["inscribed_ball"]["radius"] = _x(parse(p["inscribed_ball"]["radius"]["exact"]) * Fraction(1, 2))
    return p, "inscribed_ball"


def weaker_dual(doc):
    # the stage's multipliers stay those of the true optimum: they prove r <= r*, not r <= r*/2
    p = _piece(doc, _full)
    half = parse(p["inscribed_ball"]["radius"]["exact"]) * Fraction(1, 2)
    p["inscribed_ball"]["radius"] = _x(half)
    p["certificate"]["inscribed_ball"]["stages"][0]["value"] = _x(half)
    return p, "inscribed_ball"


def multiplier_negated(doc):
    p = _piece(doc, _full)
    m = p["certificate"]["inscribed_ball"]["stages"][0]["multipliers"][0]
    m["y"] = _x(-parse(m["y"]["exact"]))
    return p, "inscribed_ball"


def multiplier_scaled(doc):
    p = _piece(doc, lambda p: not p["empty"] and p["dimension"] < 3)
    y = p["certificate"]["implicit_multipliers"]
    k = next(i for i, v in enumerate(y) if v["exact"] != "0")
    y[k] = _x(parse(y[k]["exact"]) * 3)
    return p, "implicit_equalities"


def icr_multiplier_negated(doc):
    p = _piece(doc, _full)
    m = p["certificate"]["icr"]["stages"][0]["multipliers"][0]
    m["y"] = _x(-parse(m["y"]["exact"]))
    return p, "icr"


def _renumber(cert, drop):
    b = cert["boundary"]
    b["facets"] = [dict(g, simplices=[[v - (v > drop) for v in s] for s in g["simplices"] if drop not in s])
                   for g in b["facets"]]
    for k, fv in enumerate(cert["facet_vertices"]):
        cert["facet_vertices"][k] = [v - (v > drop) for v in fv if v != drop]


def vertex_dropped(doc):
    p = _piece(doc, lambda p: _full(p) and len(p["vertices"]) > 4)
    cert = p["certificate"]
    for key, lst in (("vertices", p), ("vertex_tight", cert)):
        del lst[key][-1]
    _renumber(cert, len(p["vertices"]))
    return p, "boundary"


def vertex_moved(doc):
    p = _piece(doc, _full)
    cert = p["certificate"]
    lens = [parse(x["exact"]) for x in _cand(doc)["lengths"]]
    s = [parse(x["exact"]).over(L) for x, L in zip(p["vertices"][0], lens)]  # s_i = l_i / L_i
    s[0] = s[0] * Fraction(1, 2) + Fraction(1, 4)
    p["vertices"][0] = [_x(L * v) for L, v in zip(lens, s)]
    return p, "vertices"


def triangulation_hole(doc):
    p = _piece(doc, _full)
    del p["certificate"]["boundary"]["facets"][0]["simplices"][0]
    return p, "boundary"


def simplex_doubled(doc):
    p = _piece(doc, _full)
    for g in p["certificate"]["boundary"]["facets"]:
        g["simplices"].extend(copy.deepcopy(g["simplices"]))  # every ridge in four simplices
    return p, "boundary"


def projection_not_injective(doc):
    # a segment projected on a coordinate that is constant along it: its ends collapse
    p = _piece(doc, lambda p: not p["empty"] and p["dimension"] == 1)
    a, b = ([parse(x["exact"]) for x in v] for v in p["vertices"])  # equal in l iff in s
    p["certificate"]["boundary"]["coordinates"] = [next(i for i in range(3) if a[i] == b[i])]
    return p, "boundary"


def called_empty(doc):
    p = _piece(doc, _full)
    for k in list(p):
        if k not in ("q", "r", "side"):
            del p[k]
    p.update(empty=True, full_dimensional=False)
    rows = 2 * 3 + 2  # P_q, P_r and the box
    p["certificate"] = {"facets": [], "equalities": [], "farkas": [_x(1)] + [_x(0)] * (rows - 1)}
    return p, "empty"


def farkas_scaled(doc):
    p = _piece(doc, lambda p: p["empty"])
    y = p["certificate"]["farkas"]
    k = next(i for i, v in enumerate(y) if v["exact"] != "0")
    y[k] = _x(parse(y[k]["exact"]) * 2)
    return p, "empty"


def dimension_wrong(doc):
    p = _piece(doc, lambda p: not p["empty"] and p["dimension"] == 1)
    p["dimension"] = 2
    return p, "dimension"


def facet_dropped(doc):
    p = _piece(doc, _full)
    del p["inequalities"][0]
    del p["certificate"]["facets"][0]
    del p["certificate"]["facet_vertices"][0]
    # the triangulation's simplices on that facet no longer lie on a listed one
    b = p["certificate"]["boundary"]
    b["facets"] = [dict(g, facet=g["facet"] - 1) for g in b["facets"] if g["facet"] != 0]
    return p, "boundary"


def witness_not_violating(doc):
    p = _piece(doc, lambda p: not p["empty"] and p["dimension"] < 3 and p["certificate"]["witnesses"])
    cert = p["certificate"]
    cert["witnesses"][0] = cert["point_s"]  # satisfies every row, so it shows nothing
    return p, "facets"


def implied_wrong(doc):
    p = _piece(doc, lambda p: not p["empty"] and p["dimension"] < 3 and any(
        v["exact"] != "0" for im in p["certificate"]["implied"] for v in im["equalities"]))
    im = next(im for im in p["certificate"]["implied"] if any(v["exact"] != "0" for v in im["equalities"]))
    k = next(i for i, v in enumerate(im["equalities"]) if v["exact"] != "0")
    im["equalities"][k] = _x(parse(im["equalities"][k]["exact"]) * 2)
    return p, "facets"


PIECE_PLANTS = [witness_not_violating, implied_wrong, radius_changed, weaker_dual, multiplier_negated, multiplier_scaled, icr_multiplier_negated,
                vertex_dropped, vertex_moved, triangulation_hole, projection_not_injective, simplex_doubled, called_empty,
                farkas_scaled, dimension_wrong, facet_dropped]


@pytest.mark.parametrize("plant", PIECE_PLANTS, ids=lambda f: f.__name__)
def test_planted_piece_error_fails_as_its_claim(plant):
    doc = copy.deepcopy(DOCS["triangle-3f.json"])
    p, claim = plant(doc)
    where = f"doc: candidate 1-2-3: piece V^{p['side']}_{p['q']},{p['r']}: claim {claim}:"
    lines = _failures(doc)
    assert any(x.startswith(where) for x in lines), lines


def stable_swapped(doc):
    c = _cand(doc)
    p = _piece(doc, _full)
    c["stable"].update(q=p["q"], r=p["r"], side=p["side"], radius=p["inscribed_ball"]["radius"],
                       volume=p["volume"], center=p["inscribed_ball"]["center"])
    return "1-2-3", "stable"


def span_vector_removed(doc):
    c = _cand(doc)
    del c["span_vectors"][-1]
    return "1-2-3", "span_vectors"


def hyperplane_offset(doc):
    c = _cand(doc)
    h = c["hyperplanes"][0]
    h["offset"] = _x(parse(h["offset"]["exact"]) + 1)
    return "1-2-3", "hyperplanes"


def cone_edge_rotated(doc):
    c = _cand(doc)
    e = c["cone_edges"][0]["e"]
    e[0], e[1] = e[1], e[0]
    return "1-2-3", "cone_edges"


def nearest_farther(doc):
    eps = _cand(doc)["stable"]["epsilon"]
    cert = eps["certificate"]
    names = [ce["name"] for ce in _cand(doc)["cone_edges"]]
    t = next(i for i, tri in enumerate(cert["triangles"])
             if {names[k] for k in tri} != set(eps["facet"]))
    cert["nearest"] = t
    eps["facet"] = sorted(names[k] for k in cert["triangles"][t])
    return "1-2-3", "stable_epsilon_nearest"


def epsilon_triangle_dropped(doc):
    del _cand(doc)["stable"]["epsilon"]["certificate"]["triangles"][0]
    return "1-2-3", "stable_epsilon_hull"


def epsilon2_changed(doc):
    eps = _cand(doc)["stable"]["epsilon"]
    eps["epsilon2"] = _x(parse(eps["epsilon2"]["exact"]) * Fraction(101, 100))
    return "1-2-3", "stable_epsilon_nearest"


def epsilon_called_zero(doc):
    # the origin is strictly inside the hull: no half-space through it holds every wrench
    eps = _cand(doc)["stable"]["epsilon"]
    eps.update(status="outside", epsilon2=_x(0), bounds=[_x(0), _x(0)], expression="sqrt(0)")
    eps.pop("epsilon", None)
    eps["certificate"] = {k: v for k, v in eps["certificate"].items() if k in ("reference", "wrenches")}
    eps["certificate"]["normal"] = [_x(0), _x(0), _x(1)]
    return "1-2-3", "stable_epsilon_hull"


def tie_planted(doc):
    c = _cand(doc)
    p = _piece(doc, _full)
    c["stable"]["ties"].append({"q": p["q"], "r": p["r"], "side": p["side"], "radius_gap": _x(0)})
    return "1-2-3", "stable_ties"


def contact_point_moved(doc):
    cp = _cand(doc)["stable"]["contact_points"][0]
    cp[0] = _x(parse(cp[0]["exact"]) + Fraction(1, 100))
    return "1-2-3", "contact_points"


def icr_best_swapped(doc):
    c = _cand(doc)
    p = _piece(doc, lambda p: _full(p) and (p["q"], p["r"], p["side"]) != (
        c["icr"]["best_piece"]["q"], c["icr"]["best_piece"]["r"], c["icr"]["best_piece"]["side"]))
    c["icr"]["best_piece"].update(q=p["q"], r=p["r"], side=p["side"], volume=p["volume"],
                                  half_width=p["icr"]["half_width"], center=p["icr"]["center"])
    return "1-2-3", "icr_best_piece"


CAND_PLANTS = [epsilon_called_zero, stable_swapped, span_vector_removed, hyperplane_offset, cone_edge_rotated, nearest_farther,
               epsilon_triangle_dropped, epsilon2_changed, tie_planted, contact_point_moved, icr_best_swapped]


@pytest.mark.parametrize("plant", CAND_PLANTS, ids=lambda f: f.__name__)
def test_planted_candidate_error_fails_as_its_claim(plant):
    doc = copy.deepcopy(DOCS["triangle-3f.json"])
    cand, claim = plant(doc)
    lines = _failures(doc)
    assert any(x.startswith(f"doc: candidate {cand}: claim {claim}:") for x in lines), lines


def gordan_negated(doc):
    c = next(c for c in doc["candidates"] if not c["graspable"])
    y = c["certificate"]["no_internal_force"]["y"]
    c["certificate"]["no_internal_force"]["y"] = [_x(-parse(v["exact"])) for v in y]
    return "doc: candidate " + "-".join(map(str, c["edges"])) + ": claim graspable:"


def best_swapped(doc):
    other = next(c for c in doc["candidates"] if c.get("stable") and c["edges"] != doc["best"]["edges"])
    doc["best"]["edges"] = other["edges"]
    return "doc: claim best:"


def edge_length(doc):
    doc["edges"][1]["length"] = _x(parse(doc["edges"][1]["length"]["exact"]) + 1)
    return "doc: claim edges:"


def candidate_missing(doc):
    del doc["candidates"][0]
    return "doc: claim candidates:"


def polygon_not_simple(doc):
    v = doc["input"]["vertices"]
    v[0], v[1] = v[1], v[0]  # a bow tie
    return "doc: claim polygon:"


@pytest.mark.parametrize("plant", [gordan_negated, best_swapped, edge_length, candidate_missing],
                         ids=lambda f: f.__name__)
def test_planted_document_error_fails_as_its_claim(plant):
    doc = copy.deepcopy(DOCS["paper-2f.json"])
    prefix = plant(doc)
    lines = _failures(doc)
    assert any(x.startswith(prefix) for x in lines), lines


def test_a_bow_tie_is_not_simple():
    doc = copy.deepcopy(DOCS["paper-2f.json"])
    prefix = polygon_not_simple(doc)
    assert any(x.startswith(prefix) for x in _failures(doc))


# --- exact square roots ---------------------------------------------------------------------

def _sign_by_squaring(a, b, d):
    """sign(a + b sqrt(d)) for rationals a, b and an integer d >= 0, by squaring once."""
    sa, sb = (a > 0) - (a < 0), (b > 0) - (b < 0)
    if sb == 0 or d == 0:
        return sa
    if sa == 0 or sa == sb:
        return sb
    t = a * a - b * b * d
    return sa * ((t > 0) - (t < 0))


rationals = st.fractions(min_value=-10 ** 6, max_value=10 ** 6, max_denominator=10 ** 6)


@settings(max_examples=300, deadline=None)
@given(rationals, rationals, st.integers(0, 10 ** 12), st.integers(1, 10 ** 4))
def test_sign_matches_squaring(a, b, d, k):
    x = Num.of(a) + Num.sqrt_int(d) * b
    assert x.sign() == _sign_by_squaring(a, b, d)
    # a perfect square factor (also above the trial-division primes) changes nothing
    y = Num.of(a) + Num.sqrt_int(d * k * k) * (b / k)
    assert (x - y).sign() == 0 and y.sign() == x.sign()


@settings(max_examples=200, deadline=None)
@given(rationals, rationals, rationals, st.integers(2, 10 ** 6), st.integers(2, 10 ** 6))
def test_two_radicals_against_squaring(a, b, c, d, e):
    # x = a + b sqrt(d) + c sqrt(e): x > 0 iff a + b sqrt(d) > -c sqrt(e), decided by squaring
    # twice (both sides' signs known, each squared side of the form p + q sqrt(d))
    x = Num.of(a) + Num.sqrt_int(d) * b + Num.sqrt_int(e) * c
    left = _sign_by_squaring(a, b, d)
    right = -((c > 0) - (c < 0))  # sign of -c sqrt(e)
    if left != right:
        want = 1 if left > right else -1
    else:
        # same sign s: compare squares a^2 + b^2 d + 2ab sqrt(d) vs c^2 e
        s = _sign_by_squaring(a * a + b * b * d - c * c * e, 2 * a * b, d)
        want = s * left if left else 0
    assert x.sign() == want


def test_parse_prints_back_and_normalises():
    for s in ["3/2 + 9*sqrt(2)/8 - 3*sqrt(34)/8", "-sqrt(5)/5", "0", "-7/3", "5*sqrt(58)/58"]:
        assert str(parse(s)) == s
    p = 1000003  # a prime above the trial-division bound
    assert parse(f"sqrt({p * p * 3})") == parse(f"{p}*sqrt(3)")
    assert (parse("sqrt(6)") * parse("sqrt(10)") - parse("2*sqrt(15)")).sign() == 0
    for bad in ["1/0", "sqrt(-2)", "1 +2", "2*sqrt(3)*2", "0.5", ""]:
        with pytest.raises(ValueError):
            parse(bad)


def _certified_copies(out: Path, golden_files) -> list[Path]:
    """`exactgrasp golden --certificates` of each golden file's input (examples/ for
    tests/golden, the corpus's inputs/) and finger count, written into out under its name."""
    from exactgrasp.outputs import golden, inputs

    written = []
    for g in golden_files:
        stem, n = g.stem.rsplit("-", 1)  # <stem>-<n>f.json
        source = ROOT / "examples" if g.parent.name == "golden" else g.parent / "inputs"
        problem = inputs.load_problem(str(source / f"{stem}.json"))
        f = out / g.name
        f.write_text(golden.golden_text(problem, int(n[:-1]), certificates=True))
        written.append(f)
    return written


@pytest.mark.slow
def test_every_shipped_golden_file_with_certificates_is_certified(tmp_path):
    """tests/golden (30 files) and the shipped corpus tests/corpus (200 files), written again
    with certificates: the checker certifies every claim of every file."""
    corpus = sorted((ROOT / "tests" / "corpus").glob("s*.json"))
    files = _certified_copies(tmp_path, sorted((ROOT / "tests" / "golden").glob("*.json")) + corpus)
    r = _run(*files)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr
    assert f"{len(files)} file(s)" in r.stdout and " 0 failed" in r.stdout
    assert len(files) == 30 + len(corpus) and len(corpus) == 200
