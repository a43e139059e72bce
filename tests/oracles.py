"""Independent reference computations the tests compare the exact pipeline with.

Each rebuilds a piece V^side_qr from its two hyperplanes and the box (eqs. 25-26, 38), not from
``Piece.constraints``: :func:`halfspaces_s` (exact rows), :func:`chebyshev_float` and
:func:`lexicographic_centre_float` (scipy LPs, floats: they check, they never decide), and the
``lrs_*`` functions (lrslib, an exact vertex enumerator and volume of its own, when installed).
"""

from __future__ import annotations

from fractions import Fraction

from exactgrasp.core.hyperplanes import Hyperplane

__all__ = ["halfspaces_s", "halfspaces_l_float", "chebyshev_float", "lexicographic_centre_float",
           "lrs_available", "lrs_h_input", "lrs_vertices", "lrs_v_volume", "lrs_misprint",
           "lrs_volume", "run_lrs"]


def halfspaces_s(hq: Hyperplane, hr: Hyperplane, side: int):
    """Rows (c, c0) meaning c . s + c0 >= 0 of V^side_qr, rebuilt from eqs. (25)-(26), (38)."""
    sq, sr = (1, -1) if side == 1 else (-1, 1)
    rows = [(tuple(sq * x for x in hq.c), sq * hq.c0), (tuple(sr * x for x in hr.c), sr * hr.c0)]
    n = len(hq.c)
    for i in range(n):
        e = tuple(Fraction(int(j == i)) for j in range(n))
        rows.append((e, Fraction(0)))
        rows.append((tuple(-x for x in e), Fraction(1)))
    return rows


def halfspaces_l_float(hq: Hyperplane, hr: Hyperplane, side: int):
    """The same piece as A l <= b in arc length (floats), with the row norms |A_j|."""
    import numpy as np
    L = np.sqrt([float(x) for x in hq.lengths2])
    A, b = [], []
    for c, c0 in halfspaces_s(hq, hr, side):
        a = np.array([float(x) for x in c]) / L  # c . s = (c / L) . l
        A.append(-a)
        b.append(float(c0))
    return np.array(A), np.array(b)


def chebyshev_float(hq: Hyperplane, hr: Hyperplane, side: int):
    """Largest inscribed ball in l-coordinates by scipy's LP: (radius, centre) or None."""
    import numpy as np
    from scipy.optimize import linprog
    A, b = halfspaces_l_float(hq, hr, side)
    nrm = np.linalg.norm(A, axis=1)
    n = A.shape[1]
    res = linprog(np.r_[np.zeros(n), -1.0], A_ub=np.c_[A, nrm], b_ub=b,
                  bounds=[(None, None)] * n + [(None, None)], method="highs")
    if res.status != 0:
        return None
    return float(res.x[-1]), res.x[:n]


def lexicographic_centre_float(hq: Hyperplane, hr: Hyperplane, side: int, tol: float = 1e-7,
                               rows=None):
    """The lexicographic max-min centre (balls.py) recomputed with scipy LPs, in l-coordinates,
    over the constraints ``rows`` (indices in the order of halfspaces_l_float; the piece's
    irredundant ones, ``Piece.facets``, for the canonical centre; default all).

    Stage k: maximise t subject to the fixed rows at their distances and the free rows at
    distance >= t; a free row is fixed at t_k when its distance cannot exceed t_k on the optimal
    set (one LP per row). Returns (list of stage radii, centre).
    """
    import numpy as np
    from scipy.optimize import linprog
    A, b = halfspaces_l_float(hq, hr, side)
    if rows is not None:
        A, b = A[list(rows)], b[list(rows)]
    nrm = np.linalg.norm(A, axis=1)
    J, n = A.shape
    fixed: dict[int, float] = {}
    radii = []
    while True:
        free = [j for j in range(J) if j not in fixed]
        A_eq = [np.r_[A[j] / nrm[j], 0.0] for j in fixed] or None
        b_eq = [b[j] / nrm[j] - fixed[j] for j in fixed] or None
        A_ub = np.array([np.r_[A[j] / nrm[j], 1.0] for j in free])
        b_ub = np.array([b[j] / nrm[j] for j in free])
        res = linprog(np.r_[np.zeros(n), -1.0], A_ub=A_ub, b_ub=b_ub, A_eq=A_eq, b_eq=b_eq,
                      bounds=[(None, None)] * (n + 1), method="highs")
        assert res.status == 0, res.message
        t = float(res.x[-1])
        radii.append(t)
        # rows that cannot move away from t on the optimal set {free distances >= t}
        A2 = np.array([A[j] / nrm[j] for j in free])
        b2 = np.array([b[j] / nrm[j] - t + tol * 0.01 for j in free])
        Ae = np.array([A[j] / nrm[j] for j in fixed]) if fixed else None
        be = np.array([b[j] / nrm[j] - fixed[j] for j in fixed]) if fixed else None
        newly = []
        for k, j in enumerate(free):
            # maximise the distance of row j: (b_j - A_j l)/|A_j|
            r = linprog(A[j] / nrm[j], A_ub=A2, b_ub=b2, A_eq=Ae, b_eq=be,
                        bounds=[(None, None)] * n, method="highs")
            assert r.status == 0, r.message
            if b[j] / nrm[j] - r.fun <= t + tol:
                newly.append(j)
        assert newly
        for j in newly:
            fixed[j] = t
        M = np.array([A[j] / nrm[j] for j in fixed])
        if np.linalg.matrix_rank(M, tol=1e-9) == n:
            x, *_ = np.linalg.lstsq(M, np.array([b[j] / nrm[j] - fixed[j] for j in fixed]),
                                    rcond=None)
            return radii, x


def lrs_available() -> bool:
    import shutil
    return shutil.which("lrs") is not None


def run_lrs(text: str) -> str:
    import subprocess
    import tempfile
    with tempfile.NamedTemporaryFile("w", suffix=".ine", delete=False) as f:
        f.write(text)
        path = f.name
    try:
        out = subprocess.run(["lrs", path], capture_output=True, text=True, timeout=60, check=True)
    finally:
        import os
        os.unlink(path)
    return out.stdout


def _lrs_num(tok: str) -> Fraction:
    return Fraction(tok)


def lrs_h_input(rows) -> str:
    """lrs H-representation: each row "b a_1 ... a_n" means b + a . x >= 0."""
    n = len(rows[0][0])
    body = "\n".join(" ".join(str(v) for v in (c0,) + tuple(c)) for c, c0 in rows)
    return f"piece\nH-representation\nbegin\n{len(rows)} {n + 1} rational\n{body}\nend\n"


def _last_block(out: str) -> list[str]:
    """The data lines of the last begin ... end block. lrs 7.1 uses 64-bit arithmetic first and,
    on overflow, restarts in 128 bits (then GMP), printing the header again: the last block is
    the complete one. Comment lines start with '*'."""
    body = out.rsplit("begin", 1)[1].split("end", 1)[0]
    return [ln for ln in body.strip().splitlines() if ln.strip() and not ln.startswith("*")]


def lrs_vertices(rows):
    """Vertices of {c . s + c0 >= 0} by lrs (exact), sorted; asserts there are no rays."""
    out = run_lrs(lrs_h_input(rows))
    verts = []
    for line in _last_block(out.split("V-representation", 1)[1]):
        tok = line.split()
        assert tok[0] == "1", f"lrs reported a ray or line: {line}"
        verts.append(tuple(_lrs_num(t) for t in tok[1:]))
    return sorted(set(verts))


def lrs_v_volume(verts) -> Fraction:
    """lrs's exact volume of conv(verts): V-representation ("1 x_1 ... x_n" rows) + 'volume'."""
    n = len(verts[0])
    body = "\n".join("1 " + " ".join(str(x) for x in v) for v in verts)
    out = run_lrs(f"piece\nV-representation\nbegin\n{len(verts)} {n + 1} rational\n{body}\n"
                   f"end\nvolume\n")
    vol = [line for line in out.splitlines() if line.startswith("*Volume=")]
    assert vol, out
    return Fraction(vol[-1].split("=", 1)[1].strip())  # the last run's (see _last_block)


def lrs_misprint(lrs_value: Fraction, exact: Fraction) -> bool:
    """True when lrs's printed value is ``exact`` with zeros dropped from its digits. lrslib 7.1
    (Debian's 0.71b) prints a number of its 128-bit mode as 10^18-digit chunks without their
    leading zeros: 16077716049085255800 came out as 1677716049085255800."""
    def dropped(a: int, b: int) -> bool:
        sa, sb = str(a), str(b)
        if len(sa) >= len(sb) or sb.replace("0", "") != sa.replace("0", ""):
            return False
        it = iter(sb)
        return all(ch in it for ch in sa)  # sa is a subsequence of sb
    n_ok = lrs_value.numerator == exact.numerator or dropped(lrs_value.numerator, exact.numerator)
    d_ok = lrs_value.denominator == exact.denominator or dropped(lrs_value.denominator,
                                                                exact.denominator)
    return lrs_value != exact and n_ok and d_ok


def lrs_volume(rows) -> Fraction:
    """Exact volume of the H-polytope {c . s + c0 >= 0}: lrs H -> V, then lrs's volume."""
    return lrs_v_volume(lrs_vertices(rows))
