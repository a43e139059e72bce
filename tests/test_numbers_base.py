"""Tests of the coprime base behind :class:`exactgrasp.core.numbers.Radical`.

The base is built by gcds, never by factorisation, and it is refined as radicands come in, so
these tests use large primes (30 to 40 digits, beyond the word-size splitting and far beyond
trial division) that the code cannot factor, and an independent oracle that knows their
factorisations: a number sum c * sqrt(prod p^e) over known primes p is, exactly,

    sum c * prod p^(e // 2) * sqrt(prod_{e odd} p),

a dict {frozenset of primes: coefficient} (the square-free form over the primes themselves).
Equal oracles mean equal numbers. Signs are checked against mpmath at 300 digits.
"""

from __future__ import annotations

import json
import math
import pickle
import subprocess
import sys
import time
from fractions import Fraction
from pathlib import Path

import jsonschema
import mpmath
import pytest
import sympy
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from exactgrasp.core import numbers
from exactgrasp.core.numbers import Radical, sqrt

F = Fraction
ROOT = Path(__file__).resolve().parent.parent

PROPS = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])

# primes far beyond trial division and word size; the code never learns them except by gcds
P30 = [int(sympy.nextprime(10**29 * k + 7**k)) for k in range(1, 7)]
P40 = [int(sympy.nextprime(3 * 10**39 + 11**k)) for k in range(1, 4)]
POOL = P30 + P40 + [2, 3, 5, 4099, 1000003]     # with small and medium primes mixed in


# ------------------------------------------------------------------------------ the oracle

def oracle_term(c: Fraction, exps: dict[int, int]) -> dict[frozenset, Fraction]:
    """c * sqrt(prod p^e) over known primes, in the square-free form over those primes."""
    if c == 0:
        return {}
    k = 1
    for p, e in exps.items():
        k *= p ** (e // 2)
    return {frozenset(p for p, e in exps.items() if e % 2): c * k}


def oracle_add(x: dict, y: dict, s: int = 1) -> dict:
    out = dict(x)
    for k, c in y.items():
        out[k] = out.get(k, 0) + s * c
    return {k: c for k, c in out.items() if c}


def oracle_mul(x: dict, y: dict) -> dict:
    out: dict = {}
    for k1, c1 in x.items():
        for k2, c2 in y.items():
            k = k1 ^ k2
            c = c1 * c2 * math.prod(k1 & k2)
            out[k] = out.get(k, 0) + c
    return {k: c for k, c in out.items() if c}


def oracle_of(x: Radical) -> dict:
    """The oracle form of a Radical whose radicands are products of POOL primes."""
    out: dict = {}
    for m, c in x.terms():
        exps = {}
        for p in POOL:
            while m % p == 0:
                m //= p
                exps[p] = exps.get(p, 0) + 1
        assert m == 1, "a radicand outside the pool"
        out = oracle_add(out, oracle_term(c, exps))
    return out


def mp_value(x: Radical, dps: int = 300):
    with mpmath.workdps(dps):
        return mpmath.fsum(mpmath.mpf(c.numerator) / c.denominator * mpmath.sqrt(m)
                           for m, c in x.terms())


exponent_vectors = st.dictionaries(st.sampled_from(POOL), st.integers(1, 4), max_size=3)
coefficients = st.fractions(min_value=-9, max_value=9, max_denominator=7)


@st.composite
def values(draw, max_terms=3):
    """(Radical, oracle) for sum c * sqrt(prod p^e), built side by side, terms in random order."""
    x, o = Radical(0), {}
    for _ in range(draw(st.integers(0, max_terms))):
        c, exps = draw(coefficients), draw(exponent_vectors)
        x = x + c * sqrt(math.prod(p ** e for p, e in exps.items()))
        o = oracle_add(o, oracle_term(c, exps))
    return x, o


# ------------------------------------------------------------------------------ properties

@PROPS
@given(values(), values(), values())
def test_prop_ring_laws_and_oracle(p, q, r):
    (x, ox), (y, oy), (z, oz) = p, q, r
    assert oracle_of(x) == ox and oracle_of(y) == oy
    assert oracle_of(x + y) == oracle_add(ox, oy)
    assert oracle_of(x - y) == oracle_add(ox, oy, -1)
    assert oracle_of(x * y) == oracle_mul(ox, oy)
    assert (x + y) + z == x + (y + z) and (x * y) * z == x * (y * z)
    assert x * (y + z) == x * y + x * z and x * y == y * x
    assert hash((x * y) * z) == hash(x * (y * z))
    assert (x == y) == (ox == oy)
    if ox == oy:
        assert hash(x) == hash(y) and str(x) == str(y)
    if y:
        assert (x / y) * y == x
        assert oracle_of((x / y) * y) == ox


@PROPS
@given(values(), values())
def test_prop_sign_matches_mpmath(p, q):
    x = p[0] - q[0]
    v = mp_value(x)
    if x.is_zero():
        assert p[1] == q[1]
        return
    assert abs(v) > mpmath.mpf(10) ** -250          # nonzero values are far from 0 here
    assert x.sign() == (1 if v > 0 else -1)
    assert (p[0] < q[0]) == (v < 0)
    assert math.isclose(float(x), float(v), rel_tol=1e-15)


@PROPS
@given(values())
def test_prop_pickle_round_trip(p):
    x, o = p
    y = pickle.loads(pickle.dumps(x))
    assert y == x and hash(y) == hash(x) and str(y) == str(x) and oracle_of(y) == o


@PROPS
@given(st.lists(st.integers(2, 10**45), min_size=1, max_size=6))
def test_prop_coprime_base(nums):
    base = numbers._coprime_base(list(nums))
    for i, a in enumerate(base):
        assert a > 1 and not sympy.perfect_power(a)
        for b in base[i + 1:]:
            assert math.gcd(a, b) == 1
    for n in nums:
        for b in base:
            while n % b == 0:
                n //= b
        assert n == 1


# ------------------------------------------------------------------------------ refinements

def fresh_primes(k: int, digits: int = 35) -> list[int]:
    """k primes the process has not seen (time-seeded, so no earlier test used them)."""
    seed = time.perf_counter_ns()
    return [int(sympy.nextprime(10**(digits - 1) + seed * 1000 + 10**6 * i)) for i in range(k)]


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(0, 10**15),
       st.lists(st.lists(st.integers(0, 4), min_size=4, max_size=4), min_size=1, max_size=5))
def test_prop_values_made_before_refinements_equal_those_made_after(seed, recipes):
    # composite radicands first (the base keeps them whole or splits them by gcds), then the
    # primes themselves (the base ends as these primes): every early value must equal, hash and
    # print like the one made afterwards from sqrt(p_i)
    ps = [int(sympy.nextprime(10**34 + seed * 10**5 + 10**3 * i)) for i in range(4)]
    early = [sqrt(math.prod(p**e for p, e in zip(ps, es))) for es in recipes]
    hashes = [hash(x) for x in early]
    index = {x: i for i, x in enumerate(early)}
    roots = [sqrt(p) for p in ps]
    for i, es in enumerate(recipes):
        k = math.prod(p ** (e // 2) for p, e in zip(ps, es))
        m = math.prod(p for p, e in zip(ps, es) if e % 2)
        late = k * math.prod((r for r, e in zip(roots, es) if e % 2), start=Radical(1))
        assert early[i] == late and hash(late) == hashes[i] == hash(early[i])
        assert early[index[late]] == late
        assert str(early[i]) == str(late) == (str(k) if m == 1 else
                                               f"sqrt({m})" if k == 1 else f"{k}*sqrt({m})")


def test_values_made_before_a_refinement_stay_canonical():
    p, q, r = fresh_primes(3)
    v0 = numbers._VERSION
    a = sqrt(p**3 * q)                 # one element p^3 q: nothing smaller is known yet
    assert a.terms() == ((p**3 * q, F(1)),) and str(a) == f"sqrt({p**3 * q})"
    early = {a: "a"}                   # hashed before the refinement
    b = sqrt(p * r) + sqrt(q * r)      # gcd(p r, p^3 q) = p: the base splits p^3 q into p, q
    assert numbers._VERSION > v0
    late_a = p * sqrt(p) * sqrt(q)
    late_b = sqrt(p) * sqrt(r) + sqrt(q) * sqrt(r)
    assert a == late_a and hash(a) == hash(late_a) and str(a) == str(late_a)
    assert early[late_a] == "a" and late_a in early
    assert str(a) == f"{p}*sqrt({p * q})" and a.terms() == ((p * q, F(p)),)
    assert b == late_b and hash(b) == hash(late_b)
    assert b.terms() == ((p * r, F(1)), (q * r, F(1)))
    assert a * a == p**3 * q and (b * b - 2 * r * sqrt(p * q)) == p * r + q * r
    assert a * b == p * p * sqrt(q * r) + p * q * sqrt(p * r)


def test_a_hash_taken_before_the_refinement_stays_valid():
    p, q = fresh_primes(2)
    x = sqrt(p**2 * q) + 3             # p^2 q is one element for now
    assert str(x) == f"3 + sqrt({p**2 * q})"
    h = hash(x)
    s = {x}
    blob = pickle.dumps(x)             # pickled before the refinement, loaded after it
    sqrt(q)                            # the base splits p^2 q = q * p^2: the key of x changes
    y = p * sqrt(q) + 3
    assert hash(x) == h == hash(y) and y in s and x == y
    assert str(x) == f"3 + {p}*sqrt({q})"
    assert str(sqrt(p**2 * q)) == f"{p}*sqrt({q})"      # the cached root is rewritten too
    z = pickle.loads(blob)
    assert z == y and hash(z) == h and str(z) == str(y)


def test_sqrt6_then_sqrt10_and_large_analogue():
    assert sqrt(6) * sqrt(10) == 2 * sqrt(15) and str(sqrt(6) * sqrt(10)) == "2*sqrt(15)"
    p, q, r = fresh_primes(3)
    x = sqrt(p * q)                    # the analogue of sqrt(6) and sqrt(10) with large primes
    y = sqrt(p * r)
    assert x * y == p * sqrt(q * r) and hash(x * y) == hash(p * sqrt(q * r))
    assert str(x * y) == f"{p}*sqrt({q * r})"
    assert (x * y) / x == y and (x + y) ** 2 == p * q + p * r + 2 * p * sqrt(q * r)


def test_big_square_factors_reduce_once_exposed():
    # the example: sqrt(p^2 q) for 30-digit primes is p*sqrt(q), equal and hashing equal
    p, q = fresh_primes(2, digits=30)
    x = sqrt(p * p * q)
    y = p * sqrt(q)
    assert x == y and hash(x) == hash(y) and str(x) == str(y) == f"{p}*sqrt({q})"
    assert sqrt(F(q, p * p)) == sqrt(q) / p
    # perfect powers are found without factoring, even before anything else is known
    s, t = fresh_primes(2, digits=30)
    assert str(sqrt(s**3)) == f"{s}*sqrt({s})" and sqrt(s**4 * t**6) == s * s * t**3
    assert sqrt(F(1, s**2)) == F(1, s)


def test_denominators_with_big_squares():
    # sqrt(n/d) takes n and d into the base separately, so a square d reduces
    p, q = fresh_primes(2)
    assert sqrt(F(2, p * p)) == sqrt(2) / p and str(sqrt(F(2, p * p))) == f"sqrt(2)/{p}"
    assert sqrt(F(q, p)) * sqrt(p) == sqrt(q)
    assert str(sqrt(F(q, p))) == f"sqrt({p * q})/{p}"


def test_inverse_and_sign_with_big_generators():
    p, q, r = fresh_primes(3)
    x = sqrt(p) + sqrt(q) - sqrt(r) + 1
    assert x * x.inverse() == 1
    # a near-cancellation: sqrt(p*q) against its rational approximation isqrt(p*q)
    n = math.isqrt(p * q)
    d = sqrt(p) * sqrt(q) - n
    assert d.sign() == 1 and (d - 1).sign() == -1
    e = sqrt(p * q + 1) - sqrt(p * q)  # about 1/(2*sqrt(pq)) ~ 1e-35
    assert e.sign() == 1 and 0 < float(e) < 1e-30


def test_pickle_across_a_fresh_process():
    # the receiver has its own (empty) base: values are rebuilt through sqrt there
    p, q = fresh_primes(2)
    x = sqrt(p**3 * q) / 7 + sqrt(q) - F(1, 3)
    blob = pickle.dumps([x, sqrt(p * q)])
    code = (
        "import pickle, sys\n"
        "from exactgrasp.core.numbers import sqrt\n"
        f"p, q = {p}, {q}\n"
        "x, y = pickle.loads(sys.stdin.buffer.read())\n"
        "z = p * sqrt(p) * sqrt(q) / 7 + sqrt(q) - 1 / sqrt(9)\n"
        "assert x == z and hash(x) == hash(z), (x, z)\n"
        "assert y * y == p * q and y * sqrt(q) == q * sqrt(p)\n"
        "sys.stdout.buffer.write(pickle.dumps([x * y, str(x)]))\n")
    out = subprocess.run([sys.executable, "-c", code], input=blob, capture_output=True,
                         timeout=120)
    assert out.returncode == 0, out.stderr.decode()
    xy, text = pickle.loads(out.stdout)
    assert xy == x * sqrt(p * q) and hash(xy) == hash(x * sqrt(p * q))
    assert text == str(x) == f"-1/3 + sqrt({q}) + {p}*sqrt({p * q})/7"


def test_no_radicand_limit_is_left():
    assert not hasattr(numbers, "MAX_RADICAND_BITS")
    # a 605-digit radicand as mu = 1e-150 makes: |e| = sqrt(1 + mu^2)
    mu = F(1, 10**150)
    x = sqrt(1 + mu * mu)
    assert x * x == 1 + mu * mu and x > 1 and x - 1 < mu * mu


# ------------------------------------------------------------------------------ end to end

VALIDATOR = jsonschema.Draft202012Validator(
    json.loads((ROOT / "schemas" / "analysis-2.json").read_text()))


def run_cli(*args, timeout=600):
    return subprocess.run([sys.executable, "-m", "exactgrasp", *args], capture_output=True,
                          text=True, timeout=timeout, cwd=ROOT)


@pytest.mark.parametrize("stem", ["octagon-9-decimals", "paper-float-dump", "mu-1e-150"])
def test_inputs_as_people_write_them_are_analysed_exactly(stem):
    # regression: these were refused ("needs its factorisation, which is beyond the
    # limit of 200 bits") or ran for minutes
    t = time.perf_counter()
    out = run_cli("analyze", f"examples/{stem}.json", "--fingers", "3", "--format", "json",
                  "--jobs", "1")
    assert out.returncode == 0 and out.stderr == "", out.stderr
    print(f"{stem}: {time.perf_counter() - t:.1f} s")
    # worker processes build their own bases and send Radicals back pickled: same bytes
    par = run_cli("analyze", f"examples/{stem}.json", "--fingers", "3", "--format", "json",
                  "--jobs", "2", "--oversubscribe")
    assert par.returncode == 0 and par.stdout == out.stdout
    doc = json.loads(out.stdout)
    VALIDATOR.validate(doc)
    assert doc["input"]["fingers"] == 3 and doc["best"] is not None
    for cand in doc["candidates"]:
        if cand.get("stable"):
            # the exact text is the float's value (sympy's evalf raises its precision under
            # cancellation, as float() of a sympy expression does not)
            r = cand["stable"]["radius"]
            exact = sympy.N(sympy.sympify(r["exact"]), 30, maxn=5000)
            assert math.isclose(float(exact), r["float"], rel_tol=1e-12)
    if stem == "paper-float-dump":
        # the paper's object moved by about 1e-15: the best radius moves by about as much, but
        # it is a different exact number (the paper's ties and parallel hyperplanes are broken)
        paper = json.loads((ROOT / "tests" / "golden" / "paper-3f.json").read_text())
        assert doc["best"]["edges"] == paper["best"]["edges"] == [2, 3, 4]
        assert math.isclose(doc["best"]["radius"]["float"], paper["best"]["radius"]["float"],
                            rel_tol=1e-12)
        assert doc["best"]["radius"]["exact"] != paper["best"]["radius"]["exact"]
    if stem == "mu-1e-150":
        # the radius shrinks with mu: about 8*sqrt(2)*mu
        assert math.isclose(doc["best"]["radius"]["float"], 8 * math.sqrt(2) * 1e-150,
                            rel_tol=1e-6)


def test_triangle_of_height_1e_150(tmp_path):
    f = tmp_path / "flat.json"
    f.write_text(json.dumps({"vertices": [[0, 0], [1, 0], ["0.5", "1e-150"]], "mu": "1/2"}))
    out = run_cli("analyze", str(f), "--fingers", "2", "--format", "json")
    assert out.returncode == 0 and out.stderr == "", out.stderr
    doc = json.loads(out.stdout)
    VALIDATOR.validate(doc)
    lengths = [sympy.sympify(e["length"]["exact"]) for e in doc["edges"]]
    assert lengths[0] == 1
    assert sympy.expand(lengths[1] ** 2) == sympy.Rational(1, 4) + sympy.Rational(1, 10**300)
