"""Checking one golden document: the order of the checks and what each hands to the next.

Every claim is checked against the document's own other values, each of which is checked in
turn, so a document passes only when all of its numbers are consistent with the input polygon
and friction coefficients alone.
"""
from __future__ import annotations

import json
from itertools import combinations

from . import centres, epsilon, geometry, pieces, ranking
from .linalg import sgn
from .report import Ctx, Malformed, Report, get, num, vec

FORMAT = "exactgrasp.certificates/1"


def check_file(path: str, report: Report) -> list[str]:
    """Check one file; failures go to the report. Returns the document's not-certified list
    (as lines). Raises Malformed for an unreadable document."""
    try:
        with open(path, encoding="utf-8") as f:
            doc = json.load(f)
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as e:
        raise Malformed(f"cannot read JSON: {e}") from None
    return check_document(doc, path, report)


def check_document(doc, path: str, report: Report) -> list[str]:
    """Check a parsed document named `path` (see :func:`check_file`)."""
    ctx = Ctx(report, path)
    if not ctx.ok(get(doc, "schema", "document") == "exactgrasp.analysis/2", "schema",
                  f"schema {doc.get('schema')!r} is not exactgrasp.analysis/2"):
        return []
    certs = doc.get("certificates")
    ctx.ok(isinstance(certs, dict) and certs.get("format") == FORMAT, "certificates",
           f"no certificates of format {FORMAT}")
    inp = get(doc, "input", "document", dict)
    verts = [vec(v, f"input.vertices[{i}]") for i, v in enumerate(get(inp, "vertices", "input", list))]
    mus = vec(get(inp, "mu", "input"), "input.mu")
    n = get(inp, "fingers", "input", int)
    if len(mus) != len(verts) or any(len(v) != 2 for v in verts):
        raise Malformed("input: vertices and mu do not match")
    ctx.ok(all(sgn(m) >= 0 for m in mus), "input", "a friction coefficient is negative")
    orient = geometry.check_polygon(ctx, verts)
    edges = geometry.check_edges(ctx, doc, verts)
    ref = epsilon.centroid_and_scale(verts)
    cands = get(doc, "candidates", "document", list)
    want = [list(c) for c in combinations(range(1, len(verts) + 1), n)]
    ctx.ok([c.get("edges") for c in cands] == want, "candidates",
           f"not the {len(want)} combinations of {n} edges in order")
    stables = {}
    for cand in cands:
        labels = get(cand, "edges", "candidate", list)
        if not all(isinstance(x, int) and 1 <= x <= len(verts) for x in labels):
            raise Malformed(f"candidate {labels}: edge labels out of range")
        out = check_candidate(ctx.at("-".join(map(str, labels))), cand, labels, edges, mus, orient, ref, n)
        if out is not None:
            stables[tuple(labels)] = out + (cand,)
    ranking.check_best(ctx, doc, stables)
    return [f"{path}: not certified: {e.get('claim')}: {e.get('reason')}"
            for e in (certs or {}).get("not_certified", [])]


def check_candidate(ctx, cand, labels, edges, mus, orient, ref, n):
    """All claims of one candidate; returns (stable radius, stable volume) or None."""
    graspable = get(cand, "graspable", "candidate", bool)
    cert = cand.get("certificate")
    dirs = [v for lab in labels for v in geometry.cone_directions(edges[lab - 1][1], mus[lab - 1], orient)]
    supports = geometry.minimal_supports(dirs)
    if not ctx.ok(isinstance(cert, dict), "certificate", "the candidate has no certificate"):
        return None
    if not graspable:
        y = pieces.rats(get(get(cert, "no_internal_force", "certificate", dict), "y", "certificate"), "y")
        ctx.ok(not supports and len(y) == 2 and all(sgn(y[0] * v[0] + y[1] * v[1]) > 0 for v in dirs),
               "graspable", "y . e_ic > 0 fails for some cone edge (Gordan): the candidate is graspable")
        return None
    ctx.ok(bool(supports), "graspable", "the cone of eq. (4) is {0}")
    lens = [edges[lab - 1][2] for lab in labels]
    ctx.ok(pieces.vec(get(cand, "lengths", "candidate"), "lengths") == lens, "lengths", "not the edges' L_i")
    cones = geometry.check_cone_edges(ctx, cand, labels, edges, mus, orient)
    spans = geometry.check_span_vectors(ctx, cand, cones)
    hyps = geometry.check_hyperplanes(ctx, cand, labels, edges, cones, spans)
    hs = check_hyperplanes_s(ctx, cert, hyps, lens)
    m = len(hyps)
    keys = [(q, r, s) for q, r in combinations(range(1, m + 1), 2) for s in (1, 2)]
    plist = get(cand, "pieces", "candidate", list)
    ctx.ok([(p.get("q"), p.get("r"), p.get("side")) for p in plist] == keys, "pieces",
           f"not the {len(keys)} pieces (q < r, side 1 and 2) in order")
    full, cubes, centres_s = {}, {}, {}
    for p in plist:
        key = (p.get("q"), p.get("r"), p.get("side"))
        if key in keys:
            check_piece(ctx.at(piece=f"V^{key[2]}_{key[0]},{key[1]}"), p, hs, labels, lens, n, key,
                        full, cubes, centres_s)
    st = ranking.check_stable(ctx, cand, full, lens, edges, labels)
    stable = None
    if st is not None and cand.get("stable"):
        stable = (st[0], full[st[2]][2])
        _epsilon(ctx, "stable_epsilon", cand["stable"].get("epsilon"), cones, edges, labels,
                 centres_s.get(("ball",) + st[2]), ref)
    ranking.check_icr(ctx, cand, cubes, stable, lens, edges, labels)
    bp = (cand.get("icr") or {}).get("best_piece")
    if isinstance(bp, dict):
        key = (bp.get("q"), bp.get("r"), bp.get("side"))
        _epsilon(ctx, "icr_epsilon", bp.get("epsilon"), cones, edges, labels, centres_s.get(("icr",) + key), ref)
    return None if st is None else st[:2]


def check_hyperplanes_s(ctx, cert, hyps, lens) -> list:
    """Claim `hyperplanes_s`: each rational row (c, c0) is a positive multiple of the checked
    hyperplane in s = l / L: (normal_i L_i, offset) = t (c, c0) with t > 0."""
    rows = get(cert, "hyperplanes_s", "certificate", list)
    out = []
    ok = len(rows) == len(hyps)
    for j, (row, (normal, offset)) in enumerate(zip(rows, hyps)):
        c, c0 = pieces.rats(get(row, "c", "hyperplanes_s"), "c"), pieces.rat(get(row, "c0", "hyperplanes_s"), "c0")
        out.append((c, c0))
        u = [a * L for a, L in zip(normal, lens)] + [offset]
        ok = ok and row.get("label") == j + 1 and len(c) == len(lens) and \
            geometry.parallel_positive(u, c + [c0])
    ctx.ok(ok, "hyperplanes_s", "a row is not a positive multiple of its hyperplane in s")
    return out


def check_piece(ctx, p, hs, labels, lens, n, key, full, cubes, centres_s) -> None:
    """All claims of one piece (module :mod:`gfprcheck.pieces`, :mod:`gfprcheck.centres`)."""
    cert = p.get("certificate")
    if not ctx.ok(isinstance(cert, dict), "certificate", "the piece has no certificate"):
        return
    rows = pieces.check_constraints(ctx, p, cert, hs, labels, lens)
    if get(p, "empty", "piece", bool):
        ctx.ok(p.get("full_dimensional") is False, "dimension", "an empty piece is not full-dimensional")
        pieces.check_empty(ctx, cert, rows)
        return
    imp, dim = pieces.check_class(ctx, p, cert, rows, n)
    verts = pieces.check_vertices(ctx, p, cert, rows, lens, n)
    facets = pieces.indices(cert["facets"], "facets", len(rows))
    eqs = pieces.indices(cert["equalities"], "equalities", len(rows))
    pieces.check_facets(ctx, p, cert, rows, verts, facets, eqs, dim, n)
    pieces.check_boundary(ctx, p, cert, rows, verts, facets, imp, dim, lens, n)
    if not p.get("full_dimensional"):
        ctx.ok("inscribed_ball" not in p and "icr" not in p, "dimension",
               "a piece that is not full-dimensional has no ball or cube")
        return
    lens2 = [(L * L).rational() for L in lens]
    vol = num(get(p, "volume", "piece"), "volume")
    for claim, block, weights, store in (
            ("inscribed_ball", "inscribed_ball", centres.ball_weights(rows, lens2), full),
            ("icr", "icr", centres.cube_weights(rows, lens, lens2), cubes)):
        b = get(p, block, "piece", dict)
        cs = centres.check_stages(ctx, claim, b, get(cert, claim, "certificate", dict), rows, facets,
                                  weights, lens, n)
        value = num(b["radius" if claim == "inscribed_ball" else "half_width"], claim)
        store[key] = (value, vol, vec(b["center"], claim))
        centres_s[("ball" if claim == "inscribed_ball" else "icr",) + key] = cs


def _epsilon(ctx, claim, eps, cones, edges, labels, cs, ref) -> None:
    if eps is None:
        return
    if cs is None:
        ctx.ok(False, claim, "no certified centre to take epsilon at")
        return
    contacts = []
    for lab, s in zip(labels, cs):
        start, d, _ = edges[lab - 1]
        contacts.append([start[0] + s * d[0], start[1] + s * d[1]])
    epsilon.check_epsilon(ctx, claim, eps, cones, contacts, ref)
