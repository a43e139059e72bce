"""Tests of exactgrasp.core.numbers: exact input parsing and the Radical square-root extension type.

Oracles are independent of the code under test: literal expected Fractions, exact integer
reasoning (sqrt(a) > r  <=>  a > r*r for r >= 0), sympy expressions built in parallel with the
Radicals (sympy canonicalises sums of rational multiples of square roots of integers), and mpmath
at 100 significant digits for signs that are clearly nonzero.
"""

from __future__ import annotations

import math
import os
import subprocess
import sys
import textwrap
from fractions import Fraction

import pytest
import sympy
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

import exactgrasp.core.numbers
from exactgrasp.errors import InputError
from exactgrasp.core.numbers import (MAX_DIGITS, MAX_EXPONENT, Radical, exact, is_exact,
                                     parse_radical, sqrt, to_exact)

F = Fraction
S = sympy.Rational


def sym(q) -> sympy.Expr:
    """A Fraction/int as a sympy Rational."""
    q = Fraction(q)
    return sympy.Rational(q.numerator, q.denominator)


def close(a: float, b: float, rel: float = 1e-12) -> bool:
    return math.isclose(a, b, rel_tol=rel, abs_tol=1e-300)


# =============================================================================================
# 1. exact()
# =============================================================================================

@pytest.mark.parametrize("value, expected", [
    (0, F(0)), (7, F(7)), (-12, F(-12)), (10 ** 50, F(10 ** 50)),
    (F(3, 4), F(3, 4)), (F(-6, 8), F(-3, 4)),
    ("3/4", F(3, 4)), (" 3 / 4 ", F(3, 4)), ("-3/4", F(-3, 4)), ("+3/4", F(3, 4)),
    ("3/-4", F(-3, 4)), ("-3/-4", F(3, 4)), ("6/8", F(3, 4)), ("0/5", F(0)),
    ("\t-10 /  4\n", F(-5, 2)),
    ("42", F(42)), ("-42", F(-42)), ("+42", F(42)), ("  17  ", F(17)),
    ("0.1", F(1, 10)), ("-2.50", F(-5, 2)), (".5", F(1, 2)), ("5.", F(5)), ("-.25", F(-1, 4)),
    ("2.5e-3", F(1, 400)), ("1E+2", F(100)), ("1e2", F(100)), ("-1.5E1", F(-15)),
    ("0.000", F(0)), ("007", F(7)), ("3.14159", F(314159, 100000)),
    ("0.30000000000000004", F(30000000000000004, 10 ** 17)),
])
def test_exact_accepts(value, expected):
    got = exact(value)
    assert type(got) is Fraction
    assert got == expected


def test_exact_decimal_is_not_the_binary_float():
    assert exact("0.1") == F(1, 10)
    assert exact("0.1") != F(0.1)          # 3602879701896397/36028797018963968
    assert exact("0.1") + exact("0.2") == exact("0.3")


def test_exact_refuses_float_naming_the_value():
    with pytest.raises(InputError) as ei:
        exact(0.1)
    assert "0.1" in str(ei.value)
    assert "float" in str(ei.value)
    with pytest.raises(InputError) as ei:
        exact(2.5, what="vertex 3, x")
    assert "2.5" in str(ei.value) and "vertex 3, x" in str(ei.value)
    with pytest.raises(InputError):
        exact(1.0)          # even an integral float
    # InputError is a ValueError (documented hierarchy)
    assert issubclass(InputError, ValueError)


@pytest.mark.parametrize("value", [
    True, False, None, [1, 2], (1,), {"x": 1}, object(), complex(1, 0),
    "abc", "1/0", "-3/0", "nan", "NaN", "inf", "-inf", "Infinity", "", "   ", ".", "-", "+",
    "e5", "1e", "1.2.3", "1/2/3", "1 2", "0x10", "1_000", "1/2.5", "sqrt(2)", "--1", "1e1.5",
])
def test_exact_refuses(value):
    with pytest.raises(InputError):
        exact(value)


def test_exact_what_appears_in_message():
    for bad in ("abc", "1/0", None, True, 0.5, "", "nan", "1e999999", "9" * 1000):
        with pytest.raises(InputError) as ei:
            exact(bad, what="friction coefficient")
        assert "friction coefficient" in str(ei.value), (bad, str(ei.value))


def test_exact_exponent_limit():
    with pytest.raises(InputError) as ei:
        exact("1e999999", what="edge 2")
    assert "exponent" in str(ei.value) and "edge 2" in str(ei.value)
    for text in ("1e999999", "1e-999999", "1E+99999999999999999999", f"1e{MAX_EXPONENT + 1}",
                 f"1e-{MAX_EXPONENT + 1}"):
        with pytest.raises(InputError):
            exact(text)
    assert exact("1e150") == 10 ** 150
    assert exact("1e-150") == F(1, 10 ** 150)


def test_exact_digit_limit():
    with pytest.raises(InputError) as ei:
        exact("1" * 1000, what="vertex 0, y")
    msg = str(ei.value)
    assert "vertex 0, y" in msg and "digits" in msg
    assert len(msg) < 300        # the message does not echo the whole 1000-digit string
    for bad in ("1" * 1000, "-" + "1" * 1000, "0." + "1" * 1000, "1/" + "3" * 1000,
                "3" * 1000 + "/7", "1" * (MAX_DIGITS + 1), 10 ** (MAX_DIGITS + 5),
                F(1, 10 ** (MAX_DIGITS + 5))):
        with pytest.raises(InputError):
            exact(bad)
    ok = "9" * MAX_DIGITS
    assert exact(ok) == int(ok)
    assert exact("1/" + ok) == F(1, int(ok))


def test_exact_of_radical():
    assert exact(Radical(F(2, 3))) == F(2, 3)
    assert type(exact(Radical(F(2, 3)))) is Fraction
    assert exact(sqrt(4)) == 2
    with pytest.raises(InputError):
        exact(sqrt(2), what="edge length")


def test_to_exact_and_is_exact():
    assert to_exact(3) == 3 and isinstance(to_exact(3), Radical)
    assert to_exact(F(1, 3)) == F(1, 3)
    r = sqrt(2)
    assert to_exact(r) is r
    with pytest.raises(TypeError):
        to_exact(0.5)
    assert is_exact(1) and is_exact(F(1, 2)) and is_exact(sqrt(2))
    assert not is_exact(0.5) and not is_exact(True) and not is_exact("1")


# =============================================================================================
# 2. Radical: exact identities
# =============================================================================================

def test_products_and_squares():
    assert sqrt(2) * sqrt(3) == sqrt(6)
    assert (sqrt(2) + sqrt(3)) ** 2 == 5 + 2 * sqrt(6)
    assert sqrt(8) == 2 * sqrt(2)
    assert sqrt(2) * sqrt(2) == 2
    assert sqrt(6) * sqrt(10) == 2 * sqrt(15)
    assert sqrt(12) * sqrt(18) == 6 * sqrt(6)
    assert (sqrt(2) * sqrt(3)).terms() == ((6, F(1)),)
    assert sqrt(8).terms() == ((2, F(2)),)
    assert sqrt(4) == 2 and sqrt(4).is_rational()
    assert sqrt(F(9, 4)) == F(3, 2)
    assert sqrt(F(1, 2)) == sqrt(2) / 2
    assert sqrt("0.25") == F(1, 2)
    assert sqrt(Radical(F(9, 16))) == F(3, 4)


def test_inverse_by_conjugates():
    assert 1 / (sqrt(2) + 1) == sqrt(2) - 1
    assert 1 / (sqrt(3) - sqrt(2)) == sqrt(3) + sqrt(2)
    assert 1 / sqrt(2) == sqrt(2) / 2
    assert 1 / (2 * sqrt(3)) == sqrt(3) / 6
    x = 1 + sqrt(2) + sqrt(3) + sqrt(5)
    assert x * (1 / x) == 1
    assert x * x.inverse() == 1
    assert x / x == 1
    assert (sqrt(6) + sqrt(10)) / sqrt(2) == sqrt(3) + sqrt(5)
    # 1/(1 + sqrt(2) + sqrt(3)) = (2 + sqrt(2) - sqrt(6)) / 4  (rationalised by hand)
    assert 1 / (1 + sqrt(2) + sqrt(3)) == (2 + sqrt(2) - sqrt(6)) / 4


def test_inverse_of_composite_radicands_is_fast():
    # sqrt(p1)*sqrt(p2) has the radicand p1*p2, a 120-digit semiprime: the inverse must not
    # factor it again (regression: it used to take minutes). Run in a child process with a
    # timeout, since a factoring loop in C cannot be interrupted from Python.
    code = textwrap.dedent("""
        import sympy
        from exactgrasp.core.numbers import sqrt
        p1, p2, p3 = 10 ** 59 + 19, 3 * 10 ** 59 + 17, 7 * 10 ** 59 + 43   # primes
        a, b, c = sqrt(p1), sqrt(p2), sqrt(p3)
        x = 1 + a * b + b * c - a * c + a
        y = 1 / x
        assert x * y == 1
        # sympy does not canonicalise products of huge composite radicands: check numerically
        assert abs(sympy.N(y.to_sympy() * x.to_sympy() - 1, 100)) < sympy.Float("1e-80", 100)
        print("ok")
    """)
    # the child imports the same exactgrasp package as this process
    package_root = os.path.dirname(os.path.dirname(os.path.abspath(exactgrasp.core.numbers.__file__)))
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(
        [package_root] + [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p]))
    try:
        out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                             timeout=30, cwd=package_root, env=env)
    except subprocess.TimeoutExpired:
        pytest.fail("1/x with 120-digit composite radicands took longer than 30 s")
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "ok"


def test_str_format():
    assert str(sqrt(F(25, 8))) == "5*sqrt(2)/4"
    assert sqrt(F(25, 8)) == 5 * sqrt(2) / 4
    assert str(sqrt(2)) == "sqrt(2)"
    assert str(-sqrt(2)) == "-sqrt(2)"
    assert str(Radical(0)) == "0"
    assert str(Radical(F(-3, 7))) == "-3/7"
    assert str(Radical(5)) == "5"
    assert str(F(1, 2) - sqrt(3) / 2) == "1/2 - sqrt(3)/2"
    assert str(1 / (sqrt(2) + 1)) == "-1 + sqrt(2)"
    assert str(3 * sqrt(2) - 2 * sqrt(3) / 5) == "3*sqrt(2) - 2*sqrt(3)/5"
    assert repr(sqrt(2)) == "Radical('sqrt(2)')"


def test_zero_and_errors():
    assert sqrt(0) == 0
    assert sqrt(0).is_zero() and not sqrt(0) and sqrt(0).sign() == 0
    assert bool(sqrt(2))
    with pytest.raises(ValueError):
        sqrt(-1)
    with pytest.raises(ValueError):
        sqrt(F(-1, 4))
    with pytest.raises(ValueError):
        sqrt(sqrt(2))          # not a square root of a rational
    with pytest.raises(InputError):
        sqrt(2.0)
    for zero in (0, F(0), Radical(0), sqrt(2) - sqrt(2)):
        with pytest.raises(ZeroDivisionError):
            sqrt(2) / zero
        with pytest.raises(ZeroDivisionError):
            1 / Radical(zero)
    with pytest.raises(ZeroDivisionError):
        Radical(0).inverse()
    with pytest.raises(ZeroDivisionError):
        Radical(0) ** -1
    assert Radical(0) ** 0 == 1


def exact_sign_sqrt_minus(a, r) -> int:
    """sign(sqrt(a) - r) for rationals a >= 0, r, by exact integer reasoning."""
    a, r = F(a), F(r)
    assert a >= 0
    if r < 0:
        return 1
    d = a - r * r
    return (d > 0) - (d < 0)


def test_near_cancellation_beyond_floats():
    n = 10 ** 6
    d = sqrt(n * n + 1) - n
    assert d > 0
    assert d < F(1, 2 * n)
    assert d.sign() == 1

    N = 10 ** 10
    d = sqrt(N * N + 1) - N
    upper = F(1, 2 * N)
    lower = F(1, 2 * N) - F(1, 8 * N ** 3)
    # the exact truth, by integer reasoning: N < sqrt(N^2+1) < N + upper, and > N + lower
    assert exact_sign_sqrt_minus(N * N + 1, N + upper) == -1
    assert exact_sign_sqrt_minus(N * N + 1, N + lower) == 1
    assert lower < d < upper
    assert d < upper and d > lower and d != upper and d != lower
    assert (d - upper).sign() == -1 and (d - lower).sign() == 1
    # next Taylor term: d < 1/(2N) - 1/(8N^3) + 1/(16N^5)
    assert d < lower + F(1, 16 * N ** 5)
    # ... and all of it is far below double resolution
    assert float(sqrt(N * N + 1)) - N == 0.0
    assert float(N * N + 1) == float(N * N)
    assert float(upper) - float(lower) == 0.0
    # float() of the small difference itself is still accurate (no catastrophic cancellation)
    assert close(float(d), 1 / (2 * N))


@pytest.mark.parametrize("k", [10, 20, 30, 50])
def test_float_of_cancelling_difference(k):
    # regression: float() used a fixed 128-bit ball and gave 0.0 from k = 20 on
    N = 10 ** k
    d = sqrt(N * N + 1) - N
    ref = float(sympy.N(sympy.sqrt(sympy.Integer(N * N + 1)) - N, 30))
    assert close(float(d), ref)
    assert close(float(-d), -ref)
    assert d.sign() == 1 and (-d).sign() == -1


# =============================================================================================
# 3. equality, hashing, floats refused
# =============================================================================================

def test_equality_and_hash_with_rationals():
    half = Radical(F(1, 2))
    assert half == F(1, 2) and F(1, 2) == half
    assert hash(half) == hash(F(1, 2))
    assert Radical(3) == 3 and 3 == Radical(3) and hash(Radical(3)) == hash(3)
    assert Radical(0) == 0 and hash(Radical(0)) == hash(0)
    assert sqrt(4) == 2 and hash(sqrt(4)) == hash(2)
    assert Radical("0.5") == half
    assert sqrt(2) != 1 and sqrt(2) != F(141421356, 10 ** 8)
    assert sqrt(8) == 2 * sqrt(2) and hash(sqrt(8)) == hash(2 * sqrt(2))
    assert sqrt(2) + sqrt(3) == sqrt(3) + sqrt(2)
    assert hash(sqrt(2) + sqrt(3)) == hash(sqrt(3) + sqrt(2))
    assert sqrt(2) + sqrt(3) != sqrt(2) - sqrt(3)
    assert (sqrt(2) == "sqrt(2)") is False
    assert (sqrt(2) == None) is False  # noqa: E711


def test_set_and_dict_behaviour():
    s = {Radical(F(1, 2)), F(1, 2), sqrt(F(1, 4)), Radical("0.5")}
    assert len(s) == 1
    s = {sqrt(8), 2 * sqrt(2), sqrt(2) * 2, sqrt(2) + sqrt(2), sqrt(2), 1 + sqrt(2)}
    assert len(s) == 3
    d = {1 + sqrt(2): "a", Radical(7): "b"}
    assert d[(3 + 2 * sqrt(2)) / (1 + sqrt(2))] == "a"      # (1+sqrt2)^2 / (1+sqrt2)
    assert d[7] == "b" and d[F(14, 2)] == "b"
    assert (sqrt(2) - 1) not in d
    d2 = {F(3, 4): 1}
    assert d2[Radical(F(3, 4))] == 1


@pytest.mark.parametrize("op", [
    lambda x: x + 0.5, lambda x: 0.5 + x, lambda x: x - 0.5, lambda x: 0.5 - x,
    lambda x: x * 1.0, lambda x: 1.0 * x, lambda x: x / 2.0, lambda x: 2.0 / x,
    lambda x: x < 1.5, lambda x: x <= 1.5, lambda x: x > 1.5, lambda x: x >= 1.5,
    lambda x: 1.5 < x, lambda x: 1.5 <= x, lambda x: 1.5 > x, lambda x: 1.5 >= x,
    lambda x: x ** 0.5, lambda x: Radical(1.5),
])
@pytest.mark.parametrize("x", [sqrt(2), Radical(F(3, 2)), Radical(0)])
def test_float_mixing_raises(op, x):
    with pytest.raises(TypeError):
        op(x)


def test_float_equality_is_never_true():
    # == cannot raise for dict/list lookups, but a float is never taken as the exact value
    assert (Radical(1) == 1.0) is False
    assert (Radical(F(1, 2)) == 0.5) is False
    assert Radical(F(1, 2)) != 0.5


def test_bool_and_other_types_refused():
    with pytest.raises(TypeError):
        Radical(True)
    with pytest.raises(TypeError):
        Radical(None)
    with pytest.raises(TypeError):
        sqrt(2) + "1"
    with pytest.raises(TypeError):
        sqrt(2) < "1"
    with pytest.raises(TypeError):
        sqrt(2) ** sqrt(2)


# =============================================================================================
# 4. str is sympy-parsable
# =============================================================================================

FIXED_VALUES = [
    Radical(0), Radical(1), Radical(-1), Radical(F(-3, 7)), Radical(10 ** 30 + 1),
    sqrt(2), -sqrt(2), sqrt(F(25, 8)), -sqrt(F(25, 8)), sqrt(F(1, 3)),
    1 / (sqrt(2) + 1), F(1, 2) - sqrt(3) / 2, -F(1, 2) - sqrt(3) / 2,
    1 / (sqrt(2) + sqrt(3) + sqrt(5)), (sqrt(2) + sqrt(3) + 1) ** 3,
    sqrt(10 ** 20 + 1) - 10 ** 10, F(-7, 3) * sqrt(30) + F(5, 11) * sqrt(7) - 1,
    sqrt(F(2, 3)) * sqrt(F(5, 7)) - sqrt(F(1, 35)), (1 - sqrt(5)) / 2,
]


@pytest.mark.parametrize("x", FIXED_VALUES, ids=str)
def test_str_round_trips_through_sympy(x):
    parsed = sympy.sympify(str(x))
    assert parsed == x.to_sympy()
    assert sympy.simplify(parsed - x.to_sympy()) == 0
    assert close(float(x), float(sympy.N(parsed, 40)))


def test_to_sympy_matches_independent_sympy():
    s2, s3, s5 = sympy.sqrt(2), sympy.sqrt(3), sympy.sqrt(5)
    cases = [
        (sqrt(2) * sqrt(3), sympy.sqrt(6)),
        ((sqrt(2) + sqrt(3)) ** 2, sympy.expand((s2 + s3) ** 2)),
        (1 / (sqrt(2) + 1), sympy.radsimp(1 / (s2 + 1))),
        (sqrt(F(25, 8)), sympy.sqrt(S(25, 8))),
        ((sqrt(2) - sqrt(5)) ** 3, sympy.expand((s2 - s5) ** 3)),
        (Radical(F(2, 3)), S(2, 3)),
        (Radical(0), sympy.Integer(0)),
    ]
    for x, e in cases:
        assert sympy.expand(x.to_sympy() - e) == 0, (x, e)
        assert sympy.sympify(str(x)) == sympy.expand(e)


# =============================================================================================
# 5. property tests
# =============================================================================================

SQUAREFREE = [1, 2, 3, 5, 6, 7, 10, 11, 13, 15]
PROPS = settings(max_examples=200, deadline=None,
                 suppress_health_check=[HealthCheck.too_slow])
# sympy oracles are the expensive part: fewer examples where each one calls sympy
SYMPY_PROPS = settings(max_examples=100, deadline=None,
                       suppress_health_check=[HealthCheck.too_slow])
SLOW_PROPS = settings(max_examples=60, deadline=None,
                      suppress_health_check=[HealthCheck.too_slow])

coefficients = st.fractions(min_value=-20, max_value=20, max_denominator=12)
radicands = st.one_of(
    st.sampled_from(SQUAREFREE).map(Fraction),
    st.fractions(min_value=0, max_value=60, max_denominator=9),
    st.tuples(st.sampled_from(SQUAREFREE), st.integers(1, 6)).map(lambda t: F(t[0] * t[1] ** 2)),
)


@st.composite
def pairs(draw, max_terms=4):
    """(Radical, sympy expression) for sum_i c_i sqrt(q_i), built side by side."""
    n = draw(st.integers(0, max_terms))
    x, e = Radical(0), sympy.Integer(0)
    for _ in range(n):
        c, q = draw(coefficients), draw(radicands)
        x = x + c * sqrt(q)
        e = e + sym(c) * sympy.sqrt(sym(q))
    return x, e


nonzero_pairs = pairs().filter(lambda p: not p[0].is_zero())


def mp_sign(e: sympy.Expr) -> int | None:
    """Sign of a sympy number from 100 significant digits, None unless clearly nonzero."""
    if e == 0:
        return 0
    v = sympy.N(e, 100)
    if v == 0 or abs(v) < sympy.Float("1e-60", 100):
        return None
    return 1 if v > 0 else -1


def check_value(x: Radical, e: sympy.Expr):
    """x equals the sympy number e: exactly, and as floats."""
    assert sympy.expand(x.to_sympy() - e) == 0
    assert sympy.sympify(str(x)) == sympy.expand(e)
    assert close(float(x), float(sympy.N(e, 40)))


@SYMPY_PROPS
@given(pairs())
def test_prop_construction_matches_sympy(p):
    x, e = p
    check_value(x, e)
    # uniqueness: the square-free radicands are distinct, nonzero coefficients
    ms = [m for m, _ in x.terms()]
    assert ms == sorted(set(ms))
    assert all(c != 0 for _, c in x.terms())
    for m, _ in x.terms():
        assert m >= 1 and all(m % (k * k) for k in range(2, 40))


@PROPS
@given(pairs(), pairs(), pairs())
def test_prop_ring_laws(p, q, r):
    x, y, z = p[0], q[0], r[0]
    assert (x + y) + z == x + (y + z)
    assert (x * y) * z == x * (y * z)
    assert x * (y + z) == x * y + x * z
    assert (x + y) * z == x * z + y * z
    assert x + y == y + x and x * y == y * x
    assert x - y == x + (-y) and -(-x) == x
    assert x + 0 == x and x * 1 == x and x * 0 == 0 and 0 * x == 0
    assert hash((x + y) + z) == hash(x + (y + z))
    zero = x - x
    assert zero == 0 and zero.sign() == 0 and zero.is_zero() and str(zero) == "0"
    expansion = (x + y) ** 2 - (x * x + 2 * x * y + y * y)
    assert expansion.sign() == 0 and expansion == 0
    diff_sq = (x + y) * (x - y) - (x * x - y * y)
    assert diff_sq.sign() == 0 and not diff_sq


@SLOW_PROPS
@given(pairs(max_terms=3), pairs(max_terms=3))
def test_prop_products_match_sympy(p, q):
    (x, ex), (y, ey) = p, q
    check_value(x * y, sympy.expand(ex * ey))
    check_value(x + y, ex + ey)
    check_value(x - y, ex - ey)
    if not y.is_zero():
        # exact check of the quotient against sympy: (x/y) * y == x in sympy's arithmetic
        assert sympy.expand((x / y).to_sympy() * ey - ex) == 0
        assert close(float(x / y), float(sympy.N(ex / ey, 40)))


@SYMPY_PROPS
@given(nonzero_pairs)
def test_prop_inverse(p):
    x, e = p
    inv = 1 / x
    assert x * inv == 1 and inv * x == 1
    assert x.inverse() == inv
    assert inv.inverse() == x
    assert sympy.expand(inv.to_sympy() * e) == 1
    assert inv.sign() == x.sign()
    assert close(float(inv), 1 / float(sympy.N(e, 40)))
    assert x / x == 1


@SLOW_PROPS
@given(pairs(max_terms=3), st.integers(-3, 5))
def test_prop_integer_powers(p, k):
    x, e = p
    if x.is_zero() and k < 0:
        with pytest.raises(ZeroDivisionError):
            x ** k
        return
    xk = x ** k
    naive = Radical(1)
    for _ in range(abs(k)):
        naive = naive * x
    if k < 0:
        naive = 1 / naive
    assert xk == naive
    if k >= 0:
        check_value(xk, sympy.expand(e ** k))
    else:
        assert sympy.expand(xk.to_sympy() * sympy.expand(e ** (-k))) == 1
        assert close(float(xk), float(sympy.N(e, 40)) ** k, rel=1e-10)
    assert x ** 0 == 1 and x ** 1 == x


def assert_order_consistent(x, y, s: int):
    assert (x - y).sign() == s
    assert (y - x).sign() == -s
    assert (x < y) == (s < 0)
    assert (x <= y) == (s <= 0)
    assert (x == y) == (s == 0)
    assert (x != y) == (s != 0)
    assert (x > y) == (s > 0)
    assert (x >= y) == (s >= 0)
    assert (y < x) == (s > 0)
    assert (y >= x) == (s <= 0)


@SYMPY_PROPS
@given(pairs(), pairs())
def test_prop_sign_and_comparisons_match_sympy(p, q):
    (x, ex), (y, ey) = p, q
    s = (x - y).sign()
    assert s in (-1, 0, 1)
    expected = mp_sign(ex - ey)
    if s == 0:
        # exact zero: sympy's canonical form of the difference must be literally 0
        assert sympy.expand(ex - ey) == 0
    else:
        assume(expected is not None)
        assert s == expected
    assert_order_consistent(x, y, s)
    sx = mp_sign(ex)
    assume(sx is not None)
    assert x.sign() == sx


@SYMPY_PROPS
@given(pairs(), coefficients)
def test_prop_compare_with_rationals(p, r):
    x, e = p
    s = (x - r).sign()
    if s:
        assert s == mp_sign(e - sym(r))
    else:
        assert x == r and x.is_rational() and x.as_fraction() == r
    assert_order_consistent(x, r, s)
    assert_order_consistent(x, Radical(r), s)
    # reflected operators with a Fraction on the left
    assert (r < x) == (s > 0) and (r >= x) == (s <= 0) and (r == x) == (s == 0)


@SYMPY_PROPS
@given(pairs())
def test_prop_abs(p):
    x, e = p
    a = abs(x)
    assert a >= 0
    assert a == (x if x >= 0 else -x)
    assert abs(-x) == a and abs(a) == a
    assert (a == 0) == x.is_zero()
    assert sympy.expand(a.to_sympy() - (e if x.sign() >= 0 else -e)) == 0
    assert close(float(a), abs(float(sympy.N(e, 40))))


# --- near-cancellation -----------------------------------------------------------------------

@PROPS
@given(st.integers(10 ** 6, 10 ** 13), st.integers(-50, 50), st.integers(-50, 50))
def test_prop_close_huge_square_roots(n, i, j):
    a, b = n * n + i, n * n + j
    d = sqrt(a) - sqrt(b)
    s = (a > b) - (a < b)        # sqrt is strictly increasing
    assert d.sign() == s
    assert_order_consistent(sqrt(a), sqrt(b), s)
    if s:
        # |d| = |a-b| / (sqrt(a)+sqrt(b)) ~ |i-j|/(2n), far below double resolution of sqrt(a)
        ref = (a - b) / (2 * n)
        assert close(float(d), ref, rel=1e-6)


@PROPS
@given(st.integers(10 ** 6, 10 ** 13), st.integers(1, 50),
       st.fractions(min_value=-3, max_value=3, max_denominator=10 ** 9))
def test_prop_huge_root_against_close_rational(n, i, t):
    a = n * n + i
    r = n + F(i, 2 * n) + t / n ** 3          # within ~1/n^3 of sqrt(a) (Taylor)
    s = exact_sign_sqrt_minus(a, r)
    assert (sqrt(a) - r).sign() == s
    assert_order_consistent(sqrt(a), r, s)


@PROPS
@given(st.integers(10 ** 4, 10 ** 9), st.integers(1, 30), st.integers(-30, 30),
       st.sampled_from([2, 3, 5, 7]), st.integers(-3, 3))
def test_prop_cancelling_sums_of_roots(n, u, v, k, w):
    # sqrt(k*(n^2+u)) vs sqrt(k) * (n + (u + w/n^2)/(2n)): both ~ sqrt(k)*n and agree to
    # ~1/n^3; sign(x - y) = sign(sqrt(a) - r) after dividing by sqrt(k) > 0.
    a = n * n + u
    r = n + (F(u) + F(w, n * n)) / (2 * n)
    x = sqrt(k * a)            # one square-free form (k may divide a)
    y = sqrt(k) * r
    s = exact_sign_sqrt_minus(a, r)
    assert (x - y).sign() == s
    assert_order_consistent(x, y, s)
    # and with a common irrational offset that cancels exactly
    off = v * sqrt(11) - sqrt(13)
    assert ((x + off) - (y + off)).sign() == s


@PROPS
@given(st.integers(10 ** 6, 10 ** 12), st.integers(-20, 20))
def test_prop_root_fractions(n, i):
    # sqrt(p/q) vs sqrt(p'/q') with huge close fractions
    a = F(n * n + i, 7)
    b = F(n * n, 7)
    s = (a > b) - (a < b)
    assert (sqrt(a) - sqrt(b)).sign() == s
    assert (sqrt(a) > sqrt(b)) == (a > b)


def test_sqrt_of_huge_radicand_needs_no_factorisation():
    # regression: beyond 200 bits sqrt needed a factorisation and refused
    # ("... needs its factorisation, which is beyond the limit of 200 bits"). The coprime base
    # takes any radicand; perfect squares and smooth numbers still reduce.
    assert sqrt(Fraction(10**80)) == 10**40
    assert sqrt(Fraction(10**80, 9)) == Fraction(10**40, 3)
    p, q = 2**127 - 1, 2**521 - 1          # two (Mersenne) primes
    assert sqrt(p * p * 6) == p * sqrt(6)
    assert str(sqrt(p * p * 6)) == f"{p}*sqrt(6)"
    assert sqrt(q * 4) == 2 * sqrt(q)
    r1, r2 = sympy.nextprime(10**45), sympy.nextprime(10**50)  # ECM can't split their product fast
    x = sqrt(r1 * r2 * 3)
    assert x.terms() == ((3 * r1 * r2, F(1)),)
    assert x * x == 3 * r1 * r2 and x * sqrt(3) == 3 * sqrt(r1 * r2)
    assert x == sqrt(r1) * sqrt(3 * r2) and (x - sqrt(r1) * sqrt(r2) * sqrt(3)).is_zero()


@pytest.mark.parametrize("text", ["\u0663", "\uff13", "1/\u0663", "\u0661.5"])
def test_only_ascii_digits_are_numbers(text):
    # regression: Python's \d matched Arabic-Indic and full-width digits, taking them as 3
    with pytest.raises(InputError):
        exact(text)


# ------------------------------------------------------------------------------ parse_radical

_terms = st.lists(st.tuples(st.sampled_from([1, 2, 3, 5, 6, 7, 10, 30, 2 * 3 * 5 * 7 * 11 * 13]),
                            st.fractions(max_denominator=10 ** 12)), max_size=5)


@settings(max_examples=200, deadline=None)
@given(_terms)
def test_parse_radical_reads_what_radical_prints(terms):
    x = sum((c * sqrt(m) for m, c in terms), Radical(0))
    v = parse_radical(str(x))
    assert v == x and str(v) == str(x)
    assert isinstance(v, Fraction) == x.is_rational()
    if terms and len(terms) <= 2:
        assert sympy.simplify(sympy.sympify(str(x)) - x.to_sympy()) == 0




@pytest.mark.parametrize("text,value", [
    ("0", F(0)), ("-5/7", F(-5, 7)), ("sqrt(8)", 2 * sqrt(2)), ("sqrt(2) - sqrt(2)", F(0)),
    ("3*sqrt(12)/2 + 1", 1 + 3 * sqrt(3)), ("-sqrt(3)/2", -sqrt(3) / 2)])
def test_parse_radical_normalises(text, value):
    v = parse_radical(text)
    assert v == value and isinstance(v, Fraction) == (not isinstance(value, Radical))


@pytest.mark.parametrize("text", [
    "", "+1", "1 +", "1+1", "0.5", "sqrt(1/2)", "(1 + sqrt(2))/3", "2**(1/2)", "1/sqrt(3)",
    "-007", "sqrt(0)", "1/0", " 1", "2*sqrt(2)*sqrt(3)", 5])
def test_parse_radical_refuses_other_spellings(text):
    with pytest.raises(ValueError):
        parse_radical(text)
