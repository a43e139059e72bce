"""Exact numbers: parsing exact inputs, and the square-root extension type :class:`Radical`.

Number model (docs/design.md). Combinatorics is rational (:class:`fractions.Fraction`). Metric
quantities (edge lengths L_i, unit normals, inscribed radii, volumes) need square roots; they are
:class:`Radical` values, finite sums

    x = sum_S  c_S * sqrt(b_S),    c_S in Q \\ {0},   b_S = prod_{b in S} b,

over distinct subsets S of the **coprime base** B = {b_1, ..., b_k}: pairwise coprime integers
> 1, none a perfect power (in particular none a perfect square). b_{} = 1 is the rational part.

Why the representation is unique. (i) No b_S with S nonempty is a square: a prime p dividing
some b in S divides no other element of B, so v_p(b_S) = v_p(b); were b_S a square, every b in S
would be one. (ii) So the classes of b_1, ..., b_k in Q*/Q*^2 are independent over F_2, and by
Kummer theory [Q(sqrt b_1, ..., sqrt b_k) : Q] = 2^k; the 2^k products sqrt(b_S) span that field,
so they are a basis over Q. Hence the coefficients c_S are unique: equality compares the terms,
x == 0 exactly when it has no term, and no factorisation is ever needed. Products stay
in the form: for keys m1 = b_S, m2 = b_T, gcd(m1, m2) = b_{S & T} (the elements are coprime), so
sqrt(m1)*sqrt(m2) = g * sqrt((m1/g)*(m2/g)) with g = gcd(m1, m2), exactly as for square-free
integers.

The base grows (see :func:`_refine`). sqrt(n/d) = sqrt(n)*sqrt(d)/d, and sqrt of an integer
pulls out the primes below :data:`TRIAL_BOUND` by trial division (so ordinary radicands print
square-free, e.g. ``5*sqrt(2)/4``) and splits a cofactor below 2^64 completely (FLINT, in
microseconds); a larger cofactor c is merged into B by gcds: every element b
sharing a factor with c, and c, are replaced by a coprime base of them (a gcd-free basis, found by
splitting two numbers by their gcd until all are pairwise coprime), elements that are perfect
powers replaced by their roots. An element b that was split, b = prod c_j^e_j in the new
elements, is rewritten in every key containing it as

    sqrt(b) = prod c_j^(e_j // 2) * sqrt(prod_{e_j odd} c_j)

(some e_j is odd, as b is no square). Values made before a refinement are rewritten lazily: each
carries the version of B it is written in, and the log of splits takes it to the current
version before it is combined, compared or printed. For large primes p, q, r: sqrt(p^3 q),
made while p^3 q is one element, becomes p*sqrt(p q) once sqrt(p r) has split that element, and
compares equal to p*sqrt(p)*sqrt(q) made later (sqrt(p q) and sqrt(p r) are the analogue of
sqrt(6) and sqrt(10), whose small primes are elements from the start). A
rewrite maps each term to one term of the same value, so the multiset of squared terms
{(sign c_S, c_S^2 b_S)} does not depend on the version: the hash is computed from it and stays
valid. The base is module state, one per process (the pipeline parallelises by processes, and
it is not guarded for threads); a pickled Radical is sent as (radicand, numerator, denominator)
integers and rebuilt in the receiving process through sqrt, i.e. in that process's own base.

Order and division:

* a nonzero x is evaluated in certified ball arithmetic (python-flint ``arb``) at increasing
  precision until the ball excludes 0 -- this always terminates because x != 0 is known exactly
  beforehand, so no float and no tolerance ever decides a sign;
* 1/x is computed by multiplying with conjugates, one splitting radicand r at a time (a product
  of base elements dividing each key or coprime to it, found by gcds):
  1/(a + b*sqrt(r)) = (a - b*sqrt(r)) / (a^2 - r*b^2), where a, b and a^2 - r*b^2 no longer
  contain the elements of r.

``str(x)`` is a sympy-parsable expression such as ``5*sqrt(2)/4`` or ``1/2 - sqrt(3)/2``, and
:func:`parse_radical` (beside the printer) reads it back: ``parse_radical(str(x)) == x``. It is
canonical for the base it is printed in; it can depend on what the process has met only when a
radicand holds the square of a prime above TRIAL_BOUND inside a cofactor above 2^64
(sqrt(p^2 q) prints as such until p or q has come up on its own, then as p*sqrt(q)). Equality,
hashing and signs never depend on it.
"""

from __future__ import annotations

import functools
import math
import re
from fractions import Fraction
from numbers import Rational

import flint

from exactgrasp.core.limits import DEFAULT_LIMITS, MAX_DIGITS, MAX_EXPONENT, Limits
from exactgrasp.errors import InputError, InputTypeError, shown
from exactgrasp.structure import plural

__all__ = ["printing_is_canonical", "exact", "Radical", "sqrt", "to_exact", "is_exact",
           "parse_radical", "MAX_DIGITS", "MAX_EXPONENT", "TRIAL_BOUND", "largest_integer"]

# MAX_DIGITS and MAX_EXPONENT (limits.py) are the defaults of Limits.max_digits / max_exponent

#: sqrt(n) divides out the primes below this bound (trial division, by gcds with their product),
#: so their squares are pulled out of every radicand and the output reads as the square-free form.
#: Larger prime factors never need to be found: the coprime base keeps the representation unique.
TRIAL_BOUND = 1 << 16

# re.ASCII: only the digits 0-9 (Python's \d would also take e.g. Arabic-Indic or full-width ones)
_DECIMAL = re.compile(r"^([+-]?)(\d*)(?:\.(\d*))?(?:[eE]([+-]?\d+))?$", re.ASCII)
_FRACTION = re.compile(r"^([+-]?\d+)\s*/\s*([+-]?\d+)$", re.ASCII)


def _check_size(q: Fraction, what: str, text: object, max_digits: int) -> Fraction:
    # compared with 10^max_digits, not len(str()): str() of an integer beyond Python's
    # int-str limit (4300 digits) raises ValueError, and costs quadratic time before it
    bound = _digit_bound(max_digits)
    for part in (q.numerator, q.denominator):
        if abs(part) >= bound:
            raise InputError(f"{what}: {_quoted(text)} has more than "
                             f"{plural(max_digits, 'digit')}")
    return q


@functools.lru_cache(maxsize=8)
def _digit_bound(max_digits: int) -> int:
    return 10 ** max_digits


def _quoted(text: object) -> str:
    # the input as written, at most 60 characters (an integer too long to print by its size)
    return shown(text, as_str=True)


def exact(value: object, what: str = "value", *, limits: Limits = DEFAULT_LIMITS) -> Fraction:
    """Return ``value`` as an exact :class:`Fraction`.

    A Python float is refused: it is a binary fraction, and taking 0.1 as
    3602879701896397/36028797018963968 silently would be a bug. An input number is held to
    ``limits.max_digits`` digits and ``limits.max_exponent``: the digits as written (an
    integer's, p's and q's of ``"p/q"``, a decimal's mantissa; leading zeros are no digits of
    its size), so ``"1e200"`` is read at the defaults although 10^200 has 201 digits. A
    decimal's value has at most max_digits + max_exponent digits.

    Args:
        value: an int, a Fraction (any :class:`numbers.Rational`), or a string: an integer,
            ``"p/q"`` or a decimal (``"0.1"`` is 1/10, ``"2.5e-3"`` is 1/400).
        what: names the value in error messages (e.g. ``"vertex 3, x"``).
        limits: the digit and exponent limits.

    Returns:
        The exact value.

    Raises:
        InputError: a float, a boolean, text that is not a number, or more digits or a larger
            exponent than ``limits`` allow.

    Example:
        >>> from exactgrasp import exact
        >>> exact("0.1"), exact("2.5e-3"), exact("-7/21")
        (Fraction(1, 10), Fraction(1, 400), Fraction(-1, 3))
        >>> exact(0.1)  # doctest: +ELLIPSIS
        Traceback (most recent call last):
        ...
        exactgrasp.errors.InputError: value: 0.1 is a float; give it exactly, ...
    """
    if not isinstance(limits, Limits):
        raise InputTypeError(f"limits: {shown(limits)} is not a Limits")
    if isinstance(value, bool):
        raise InputError(f"{what}: {value!r} is a boolean, not a number")
    if isinstance(value, float):
        raise InputError(
            f"{what}: {value!r} is a float; give it exactly, e.g. as the string "
            f"'{value!r}' (decimal) or as a fraction 'p/q'")
    if isinstance(value, int):
        return _check_size(Fraction(value), what, value, limits.max_digits)
    if isinstance(value, Rational):
        return _check_size(Fraction(value.numerator, value.denominator), what, value,
                           limits.max_digits)
    if isinstance(value, Radical):
        if value.is_rational():
            return value.as_fraction()
        raise InputError(f"{what}: {value} is irrational; a rational value is needed here")
    if isinstance(value, str):
        return _parse_string(value, what, limits)
    raise InputError(f"{what}: {shown(value)} is not a number (expected an integer, 'p/q' or a "
                     f"decimal)")


def _parse_string(text: str, what: str, limits: Limits) -> Fraction:
    digits, exponent = limits.max_digits, limits.max_exponent
    s = text.strip()
    m = _FRACTION.match(s)
    if m:
        num, den = (g.lstrip("+-").lstrip("0") for g in m.groups())
        if len(num) > digits or len(den) > digits:
            raise InputError(f"{what}: {text:.60} has more than {plural(digits, 'digit')}")
        if not den:
            raise InputError(f"{what}: {text!r} divides by zero")
        sign = -1 if (m.group(1).startswith("-")) != (m.group(2).startswith("-")) else 1
        return Fraction(sign * int(num or "0"), int(den))
    m = _DECIMAL.match(s)
    if m and (m.group(2) or m.group(3)):
        sign, whole, frac, expo = m.group(1), m.group(2) or "", m.group(3) or "", m.group(4)
        whole = whole.lstrip("0")
        if len(whole) + len(frac) > digits:
            raise InputError(f"{what}: {text:.60} has more than {plural(digits, 'digit')}")
        e = 0
        if expo is not None:
            size = expo.lstrip("+-").lstrip("0") or "0"  # "e0001" is e1
            if len(size) > 6 or int(size) > exponent:
                raise InputError(
                    f"{what}: {text:.60} has an exponent beyond +-{exponent}")
            e = -int(size) if expo.startswith("-") else int(size)
        q = Fraction(int(whole + frac or "0"), 10 ** len(frac)) * Fraction(10) ** e
        return -q if sign == "-" else q
    raise InputError(f"{what}: {text!r} is not a number (expected an integer, 'p/q' or a decimal)")


# =============================================================================================
# The coprime base (module doc): small primes by trial division, larger parts by gcds
# =============================================================================================

def _primes_below(n: int) -> tuple[int, ...]:
    sieve = bytearray([1]) * n
    sieve[:2] = b"\0\0"
    for p in range(2, math.isqrt(n - 1) + 1):
        if sieve[p]:
            sieve[p * p::p] = bytes(len(range(p * p, n, p)))
    return tuple(i for i in range(n) if sieve[i])


_SMALL_PRIMES = _primes_below(TRIAL_BOUND)
_PRIMORIAL = flint.fmpz.primorial_ui(TRIAL_BOUND - 1)   # the product of _SMALL_PRIMES
# a cofactor below 2^64 (no prime factor below TRIAL_BOUND) is split completely by FLINT's
# word-size factoring, which takes microseconds; only larger ones go to the coprime base unsplit
_WORD = 1 << 64

# The large elements of the base: pairwise coprime, no prime factor below TRIAL_BOUND, none a
# perfect power. (The small primes that occur are the other elements; they never split.)
_BIG: set[int] = set()
# an integer with exactly the prime factors of the elements of _BIG (a multiple of their product),
# so that gcd(c, _BIG_PRIMES) == 1 says in one gcd that c is coprime to every element
_BIG_PRIMES = flint.fmpz(1)
# _LOG[v] = {b: ((c, e), ...)}: the elements b split on going from version v to v + 1, each with
# its factorisation b = prod c^e over the elements of version v + 1
_LOG: list[dict[int, tuple[tuple[int, int], ...]]] = []
#: The version of the base (== len(_LOG)); a Radical written in an older version is rewritten.
_VERSION = 0
# sqrt of integers: n -> (version, a, key) with sqrt(n) = a*sqrt(key) in that version
_ROOTS: dict[int, tuple[int, int, int]] = {}
_ROOTS_MAX = 1 << 16


def _small_part(n: int) -> tuple[int, int, int]:
    """n = a^2 * k * c with k a product of distinct primes < TRIAL_BOUND and c free of them."""
    g = _PRIMORIAL.gcd(n)
    a = k = 1
    if g == 1:
        return a, k, n
    # g is a product of distinct primes < TRIAL_BOUND: FLINT's trial division splits it at once
    for p, _ in g.factor():
        p = int(p)
        e = 1
        n //= p
        while n % p == 0:
            n //= p
            e += 1
        a *= p ** (e >> 1)
        if e & 1:
            k *= p
    return a, k, n


def _perfect_root(x: int) -> tuple[int, int]:
    """(r, j) with x = r^j, j as large as possible (x > 1)."""
    j = 1
    while x > 1 and flint.fmpz(x).is_perfect_power():
        z = flint.fmpz(x)
        for p in _SMALL_PRIMES:  # 2 first: an element is never a square
            r = int(z.root(p))
            if r ** p == x:
                x, j = r, j * p
                break
        else:  # an odd power beyond the table: not a square, a valid element as it is
            break
    return x, j


def _coprime_base(nums: list[int]) -> list[int]:
    """A coprime base of nums: pairwise coprime integers > 1, none a perfect power, such that
    every number in nums is a product of powers of them.

    Invariant: every input is a product of powers of the numbers in out + todo. Replacing two
    numbers x, y with g = gcd(x, y) > 1 by g, x/g, y/g keeps it and lowers the product of all
    numbers (x*y/g < x*y), so the loop ends; a number is moved to out only when coprime to all
    of out, and replacing it by its root keeps that.
    """
    out: list[int] = []
    todo = [x for x in nums if x > 1]
    while todo:
        x = todo.pop()
        if x == 1:
            continue
        for i, y in enumerate(out):
            g = math.gcd(x, y)
            if g > 1:
                out[i] = out[-1]
                out.pop()
                todo += (g, y // g, x // g)
                break
        else:
            out.append(_perfect_root(x)[0])
    return out


def _exponents(x: int, elements) -> tuple[tuple[int, int], ...]:
    """x = prod c^e over the given pairwise coprime elements (x is known to be such a product)."""
    out = []
    for c in elements:
        if x % c:
            continue
        e = 0
        while x % c == 0:
            x //= c
            e += 1
        out.append((c, e))
    assert x == 1, "not a product of the base elements"
    return tuple(out)


def _refine(nums: list[int]) -> list[tuple[tuple[int, int], ...]]:
    """Merge pairwise coprime integers > 1 free of small primes into the base; return each one
    as ((element, exponent), ...) over the new base.

    The elements sharing a factor with one of nums, and nums, are replaced by a coprime base of
    them (the other elements are coprime to all of it); each replaced element is logged with its
    factorisation in the new elements, and the version goes up.
    """
    global _BIG_PRIMES, _VERSION
    if all(x in _BIG for x in nums):  # e.g. word-size primes seen before
        return [((x, 1),) for x in nums]
    gs = [int(_BIG_PRIMES.gcd(x)) for x in nums]
    if all(g == 1 for g in gs):
        out = []
        for x in nums:
            r, j = _perfect_root(x)
            _BIG.add(r)
            out.append(((r, j),))
        _BIG_PRIMES *= math.prod(nums)
        return out
    shared = math.prod(g for g in gs if g > 1)
    touched = [b for b in _BIG if math.gcd(b, shared) > 1]
    pieces = _coprime_base(touched + list(nums))
    new = set(pieces)
    split = {b: _exponents(b, pieces) for b in touched if b not in new}
    _BIG.difference_update(touched)
    _BIG.update(pieces)
    _BIG_PRIMES *= math.prod(x // g for x, g in zip(nums, gs))
    if split:
        _LOG.append(split)
        _VERSION = len(_LOG)
    return [_exponents(x, pieces) for x in nums]


def _rewrite_key(m: int, v: int) -> tuple[int, int]:
    """A key m of version v in the current version: sqrt(m) = a*sqrt(key); returns (a, key)."""
    a = 1
    for split in _LOG[v:]:
        for b, parts in split.items():
            if m % b:
                continue
            m //= b
            for c, e in parts:
                if e > 1:
                    a *= c ** (e >> 1)
                if e & 1:
                    m *= c
    return a, m


def _split(n: int) -> tuple[int, int, list[tuple[int, int]]]:
    """n = a^2 * k * prod c^e over the returned parts: k a product of distinct primes below
    TRIAL_BOUND, the parts free of them: primes when that rest is below 2^64 (FLINT splits a
    word in microseconds), else the rest itself with e = 1."""
    if n < _WORD:
        a = k = 1
        parts = []
        for p, e in flint.fmpz(n).factor():
            p, e = int(p), int(e)
            if p >= TRIAL_BOUND:
                parts.append((p, e))
                continue
            a *= p ** (e >> 1)
            if e & 1:
                k *= p
        return a, k, parts
    a, k, c = _small_part(n)
    if c == 1:
        return a, k, []
    if c < _WORD:
        return a, k, [(int(p), int(e)) for p, e in flint.fmpz(c).factor()]
    global _UNSPLIT
    _UNSPLIT = True
    return a, k, [(c, 1)]


#: Set once an integer >= 2^64 without small prime factors entered the base unsplit.
_UNSPLIT = False


def printing_is_canonical() -> bool:
    """True while every radicand this process has met was split into primes (trial division,
    word-size factoring): then each value prints the same whatever else the process computed.
    After an unsplit integer of 2^64 or more, a radicand may keep a square factor p^2 hidden
    until p turns up elsewhere, so a printed form can depend on what the process met before
    (equality, hashing and signs never do).

    Returns:
        False once such an unsplit integer has been met, True before.

    Example:
        The flag depends on what the process met before, so only its type is shown here:

        >>> from exactgrasp.core.numbers import printing_is_canonical, sqrt
        >>> str(sqrt(12)), type(printing_is_canonical()).__name__
        ('2*sqrt(3)', 'bool')
    """
    return not _UNSPLIT


def _root_int(n: int) -> tuple[int, int]:
    """sqrt(n) = a*sqrt(key) for an integer n >= 1, key a product of distinct current elements."""
    hit = _ROOTS.get(n)
    if hit is not None:
        v, a, key = hit
        if v == _VERSION:
            return a, key
        a2, key = _rewrite_key(key, v)
        a *= a2
    else:
        a, key, parts = _split(n)
        if parts:
            for (_, e), factors in zip(parts, _refine([p for p, _ in parts])):
                for b, j in factors:
                    j *= e
                    if j > 1:
                        a *= b ** (j >> 1)
                    if j & 1:
                        key *= b
        if len(_ROOTS) >= _ROOTS_MAX:
            _ROOTS.clear()
    _ROOTS[n] = (_VERSION, a, key)
    return a, key


# Coefficients are held as python-flint fmpq (exact rationals in C, about ten times faster than
# Fraction); they never leave this module: terms() and as_fraction() hand out Fractions.
_Q = flint.fmpq


def _coerce_terms(x: object) -> dict[int, "flint.fmpq"] | None:
    # the hot path: exact type tests first (a bool is not an int here, as type(True) is bool)
    tp = type(x)
    if tp is Radical:
        if x._v != _VERSION:
            x._rewrite()
        return x._t
    if tp is Fraction:
        return {1: _Q(x.numerator, x.denominator)} if x else {}
    if tp is int:
        return {1: _Q(x)} if x else {}
    if isinstance(x, Radical):
        if x._v != _VERSION:
            x._rewrite()
        return x._t
    if isinstance(x, bool):
        return None
    if isinstance(x, float):
        raise TypeError(f"exact arithmetic with a float ({x!r}) is refused; use Fraction or str")
    if isinstance(x, int):
        return {1: _Q(x)} if x else {}
    if isinstance(x, Fraction):
        return {1: _Q(x.numerator, x.denominator)} if x else {}
    if isinstance(x, _Q):
        return {1: x} if x else {}
    if isinstance(x, Rational):
        return {1: _Q(int(x.numerator), int(x.denominator))} if x else {}
    return None


def _fraction(c) -> Fraction:
    return Fraction(int(c.p), int(c.q))


def _mul_terms(a: dict[int, Fraction], b: dict[int, Fraction]) -> dict[int, Fraction]:
    out: dict[int, Fraction] = {}
    for m1, c1 in a.items():
        for m2, c2 in b.items():
            # sqrt(b_S)*sqrt(b_T) = b_{S&T} * sqrt(b_{S^T}), and gcd(b_S, b_T) = b_{S&T}
            g = math.gcd(m1, m2)
            m = (m1 // g) * (m2 // g)
            c = c1 * c2 * g
            v = out.get(m)
            out[m] = c if v is None else v + c
    return {m: c for m, c in out.items() if c}


def _add_terms(a: dict[int, Fraction], b: dict[int, Fraction], sign: int = 1) -> dict[int, Fraction]:
    out = dict(a)
    for m, c in b.items():
        v = out.get(m, 0) + (c if sign > 0 else -c)
        if v:
            out[m] = v
        else:
            out.pop(m, None)
    return out


def _arb_value(terms: dict[int, Fraction]):
    s = flint.arb(0)
    prec = flint.ctx.prec
    for m, c in terms.items():
        t = flint.arb(c)
        if m != 1:
            t *= _arb_sqrt(m, prec)
        s += t
    return s


@functools.lru_cache(maxsize=1 << 14)
def _arb_sqrt(m: int, prec: int):
    # the caller's working precision is flint.ctx.prec == prec
    return flint.arb(m).sqrt()


def _square_key(m: int, c) -> tuple[int, int]:
    """c*|c|*m in lowest terms (numerator, denominator): the signed square of the term
    c*sqrt(m), the same in every version of the base; integers, as hashing fmpq is slow."""
    p, q = int(c.p), int(c.q)
    q2 = q * q
    g = math.gcd(m, q2)
    return (p * abs(p) * m // g, q2 // g)


def _sqrt_terms(q: Fraction) -> dict[int, "flint.fmpq"]:
    """sqrt(q) for a rational q > 0: sqrt(n/d) = sqrt(n)*sqrt(d)/d, both roots in the base."""
    n, d = q.numerator, q.denominator
    a, k = _root_int(n)
    if d == 1:
        return {k: _Q(a)}
    v = _VERSION
    b, k2 = _root_int(d)
    if _VERSION != v:  # sqrt(d) refined the base: write sqrt(n) in the new version too
        a2, k = _rewrite_key(k, v)
        a *= a2
    g = math.gcd(k, k2)
    return {(k // g) * (k2 // g): _Q(a * b * g, d)}


def _string_terms(text: str) -> dict:
    """The terms of Radical(text): the form Radical prints (``"5*sqrt(2)/4"``; parse_radical,
    the printer's inverse, so without the input limits), else an exact input number
    (``"0.5"``, ``"1e-3"``; numbers.exact within the default limits)."""
    try:
        printed = _printed_terms(text) is not None
    except ValueError:  # an integer too long for int(): parse_radical says so
        printed = True
    if printed:
        return dict(_coerce_terms(parse_radical(text)))
    q = exact(text, "Radical")
    return {1: _Q(q.numerator, q.denominator)} if q else {}


def _rebuild(items: tuple[tuple[int, int, int], ...]) -> "Radical":
    """Unpickling: the sum of p/q * sqrt(m), each sqrt taken in this process's base (a later
    sqrt may refine the base; the sum then rewrites the earlier terms)."""
    r = Radical._make({})
    for m, p, q in items:
        a, k = (1, 1) if m == 1 else _root_int(m)
        r = r + Radical._make({k: _Q(p * a, q)})
    return r


class Radical:
    """An exact real number sum_S c_S sqrt(b_S) over subsets of the coprime base (module doc).

    Build one with ``Radical(q)`` for a rational q or :func:`sqrt` / ``Radical.sqrt(q)`` for the
    square root of a nonnegative rational; combine with + - * / and integer powers; compare with
    < <= == (exact). Mixing with a Python float raises TypeError.

    Invariant: ``_t`` maps keys b_S (products of distinct elements of the base of version ``_v``)
    to nonzero fmpq coefficients; every public operation first rewrites it to the current version.

    Example:
        >>> from fractions import Fraction
        >>> from exactgrasp import Radical, sqrt
        >>> r = (sqrt(2) + 1) / 3
        >>> print(r, r * (sqrt(2) - 1) * 3)
        1/3 + sqrt(2)/3 1
        >>> sqrt(2) < Fraction(99, 70), Radical("5*sqrt(2)/4") == 5 * sqrt(2) / 4
        (True, True)
    """

    __slots__ = ("_t", "_v", "_hash")

    def __init__(self, value: object = 0):
        try:
            terms = _coerce_terms(value)
        except TypeError:  # a float
            terms = None
        if terms is None:
            if isinstance(value, str):
                terms = _string_terms(value)
            else:
                raise InputTypeError(f"Radical: cannot make a Radical from {shown(value)} "
                                     f"(an int, a Fraction or a string is needed)")
        self._t = dict(terms)
        self._v = _VERSION
        self._hash = None

    @classmethod
    def _make(cls, terms: dict[int, Fraction]) -> "Radical":
        r = object.__new__(cls)
        r._t = terms
        r._v = _VERSION
        r._hash = None
        return r

    def _rewrite(self) -> None:
        """Bring the keys to the current version of the base (module doc); same value."""
        v = self._v
        t = {}
        for m, c in self._t.items():
            if m == 1:
                t[1] = c
            else:
                a, k = _rewrite_key(m, v)
                t[k] = c * a if a != 1 else c
        self._t = t
        self._v = _VERSION

    @classmethod
    def sqrt(cls, value: object) -> "Radical":
        """The exact square root of a nonnegative rational (or of a rational Radical)."""
        if isinstance(value, Radical):
            if not value.is_rational():
                raise InputError(f"sqrt: sqrt({value}) is not in the square-root extension")
            q = value.as_fraction()
        elif isinstance(value, Rational) and not isinstance(value, bool):
            # an intermediate (e.g. L^2 of a valid input) is not held to the input size limits
            q = Fraction(value.numerator, value.denominator)
        else:
            q = exact(value, "sqrt")
        if q < 0:
            raise InputError(f"sqrt: sqrt of a negative number ({_quoted(q)})")
        if q == 0:
            return cls._make({})
        return cls._make(_sqrt_terms(q))

    def __reduce__(self):
        # integers only: the receiving process rebuilds the keys in its own base
        if self._v != _VERSION:
            self._rewrite()
        return (_rebuild, (tuple((m, int(c.p), int(c.q)) for m, c in self._t.items()),))

    # -- structure ---------------------------------------------------------------------------
    def terms(self) -> tuple[tuple[int, Fraction], ...]:
        """The (radicand, coefficient) pairs, radicands increasing (1 = rational part).

        A radicand is a product of distinct base elements, so it is square-free unless a
        large prime enters it squared and the base has not (yet) met that prime on its own;
        radicands below 2^64 and square factors of primes below TRIAL_BOUND always reduce.
        """
        if self._v != _VERSION:
            self._rewrite()
        return tuple(sorted((m, _fraction(c)) for m, c in self._t.items()))

    def enclosure(self) -> "flint.arb":
        """A certified ball (python-flint ``arb``) that contains the value, at the working
        precision of ``flint.ctx``: for filters that decide a sign when the ball excludes 0."""
        return _arb_value(self._t)

    def is_rational(self) -> bool:
        # a key never becomes 1 by a rewrite (a split element keeps an odd exponent)
        return all(m == 1 for m in self._t)

    def as_fraction(self) -> Fraction:
        if not self.is_rational():
            raise ValueError(f"{self} is not rational")
        c = self._t.get(1)
        return Fraction(0) if c is None else _fraction(c)

    def is_zero(self) -> bool:
        return not self._t

    # -- arithmetic --------------------------------------------------------------------------
    def __add__(self, other):
        if self._v != _VERSION:
            self._rewrite()
        t = _coerce_terms(other)
        return NotImplemented if t is None else Radical._make(_add_terms(self._t, t))

    __radd__ = __add__

    def __sub__(self, other):
        if self._v != _VERSION:
            self._rewrite()
        t = _coerce_terms(other)
        return NotImplemented if t is None else Radical._make(_add_terms(self._t, t, -1))

    def __rsub__(self, other):
        if self._v != _VERSION:
            self._rewrite()
        t = _coerce_terms(other)
        return NotImplemented if t is None else Radical._make(_add_terms(t, self._t, -1))

    def __mul__(self, other):
        if self._v != _VERSION:
            self._rewrite()
        t = _coerce_terms(other)
        if t is None:
            return NotImplemented
        if len(t) == 1 and 1 in t:  # rational factor: no radicand changes
            c = t[1]
            return Radical._make({m: v * c for m, v in self._t.items()})
        return Radical._make(_mul_terms(self._t, t))

    __rmul__ = __mul__

    def __neg__(self):
        if self._v != _VERSION:
            self._rewrite()
        return Radical._make({m: -c for m, c in self._t.items()})

    def __pos__(self):
        return self

    def __abs__(self):
        return -self if self.sign() < 0 else self

    def inverse(self) -> "Radical":
        """1/self by conjugates, one splitting radicand at a time (see module doc)."""
        if not self._t:
            raise ZeroDivisionError("division by an exact zero")
        if self._v != _VERSION:
            self._rewrite()
        return Radical._make(_inverse(self._t))

    def __truediv__(self, other):
        if self._v != _VERSION:
            self._rewrite()
        t = _coerce_terms(other)
        if t is None:
            return NotImplemented
        if not t:
            raise ZeroDivisionError("division by an exact zero")
        if len(t) == 1 and 1 in t:
            c = t[1]
            return Radical._make({m: v / c for m, v in self._t.items()})
        return Radical._make(_mul_terms(self._t, _inverse(t)))

    def __rtruediv__(self, other):
        t = _coerce_terms(other)
        if t is None:
            return NotImplemented
        return Radical._make(t) / self

    def __pow__(self, k):
        if not isinstance(k, int) or isinstance(k, bool):
            return NotImplemented
        if k < 0:
            return self.inverse() ** (-k)
        out, base = Radical(1), self
        while k:
            if k & 1:
                out = out * base
            base = base * base
            k >>= 1
        return out

    # -- order -------------------------------------------------------------------------------
    def sign(self) -> int:
        """Exact sign: -1, 0 or 1 (certified intervals, never a float guess).

        The value of each term does not depend on the version of the base, so no rewrite.
        """
        t = self._t
        if not t:
            return 0
        signs = {c > 0 for c in t.values()}
        if len(signs) == 1:
            return 1 if True in signs else -1
        return _interval_sign(t)

    def _cmp(self, other) -> int:
        if self._v != _VERSION:
            self._rewrite()
        t = _coerce_terms(other)
        if t is None:
            raise TypeError(f"cannot compare a Radical with {other!r}")
        return Radical._make(_add_terms(self._t, t, -1)).sign()

    def __eq__(self, other):
        try:
            t = _coerce_terms(other)
        except TypeError:
            return NotImplemented
        if t is None:
            return NotImplemented
        if self._v != _VERSION:
            self._rewrite()
        return self._t == t

    def __hash__(self):
        # from the squared terms (sign c, c^2 * m), which no rewrite of the base changes; a
        # rational equals its Fraction and hashes like it (hash(fmpq) == hash(Fraction))
        if self._hash is None:
            t = self._t
            if all(m == 1 for m in t):
                c = t.get(1)
                self._hash = hash(0 if c is None else _fraction(c))
            else:
                self._hash = hash(frozenset(_square_key(m, c) for m, c in t.items()))
        return self._hash

    def __lt__(self, other):
        return self._cmp(other) < 0

    def __le__(self, other):
        return self._cmp(other) <= 0

    def __gt__(self, other):
        return self._cmp(other) > 0

    def __ge__(self, other):
        return self._cmp(other) >= 0

    def __bool__(self):
        return bool(self._t)

    # -- conversion and display ----------------------------------------------------------------
    def __float__(self):
        if self.is_rational():
            return float(self.as_fraction())
        # A fixed working precision loses everything under cancellation (sqrt(10**40+1) - 10**20
        # would print as 0.0): x != 0 is known exactly, so raise the precision until the ball
        # is relatively accurate to well beyond the 53 bits of a float.
        old = flint.ctx.prec
        prec = 128
        try:
            while True:
                flint.ctx.prec = prec
                v = _arb_value(self._t)
                if v.rel_accuracy_bits() >= 64:
                    return float(v.mid())
                prec *= 2
        finally:
            flint.ctx.prec = old

    def __str__(self):
        # parse_radical (below the class) reads this form back: change the two together.
        if not self._t:
            return "0"
        out = ""
        for m, c in self.terms():
            p, q = c.numerator, c.denominator
            if m == 1:
                s = str(p) if q == 1 else f"{p}/{q}"
            else:
                core = f"sqrt({m})"
                s = core if p == 1 else "-" + core if p == -1 else f"{p}*{core}"
                if q != 1:
                    s += f"/{q}"
            if not out:
                out = s
            elif s.startswith("-"):
                out += " - " + s[1:]
            else:
                out += " + " + s
        return out

    def __repr__(self):
        # Radical(text) reads the printed form: eval(repr(x)) == x
        return f"Radical('{self}')"

    def to_sympy(self):
        """The same number as a sympy expression."""
        import sympy

        return sympy.Add(*[sympy.Rational(c.numerator, c.denominator) * sympy.sqrt(m)
                           for m, c in self.terms()])


# The inverse of Radical.__str__ (and of str(Fraction)): one term is "p", "p/q", "sqrt(m)" or
# "c*sqrt(m)/q", terms joined by " + " / " - ", a leading "-" on the first.
_NAT = r"(?:0|[1-9][0-9]*)"
_POS = r"[1-9][0-9]*"
_PRINTED_TERM = re.compile(rf"(?:(?:({_POS})\*)?sqrt\(({_POS})\)|({_NAT}))(?:/({_POS}))?")
_PRINTED_SEP = re.compile(r" ([+-]) ")


def parse_radical(text: str) -> Fraction | Radical:
    """The value of a string in the form :meth:`Radical.__str__` prints (``"5*sqrt(2)/4"``,
    ``"-3*sqrt(2)/4 + 1/2"``, ``"5/8"``): a Fraction when it is rational, else a Radical.

    The printer's inverse, so ``parse_radical(str(x)) == x`` for every Radical ``x``. A
    radicand that is not square-free (``"sqrt(8)"``) is normalised, like terms are added.
    Raises InputError (a ValueError) for any other spelling (see :func:`exactgrasp.outputs.expression.parse_exact`
    for arithmetic expressions).

    Args:
        text: the printed form of a number.

    Returns:
        A Fraction or a Radical.

    Raises:
        InputError: any other spelling.

    Example:
        >>> from exactgrasp.core.numbers import parse_radical
        >>> parse_radical("5*sqrt(2)/4"), parse_radical("sqrt(8)"), parse_radical("5/8")
        (Radical('5*sqrt(2)/4'), Radical('2*sqrt(2)'), Fraction(5, 8))
    """
    try:
        terms = _printed_terms(text) if isinstance(text, str) else None
    except ValueError:  # int() beyond Python's int-str limit (4300 digits unless lifted)
        raise InputError(f"parse_radical: {shown(text)} holds an integer too long to read "
                         f"(sys.set_int_max_str_digits)") from None
    if terms is None:
        raise InputError(f"parse_radical: {shown(text)} is not in the form Radical prints")
    terms = {r: c for r, c in terms.items() if c}
    if all(r == 1 for r in terms):
        return terms.get(1, Fraction(0))
    v = sum((c * sqrt(r) if r != 1 else Radical(c) for r, c in terms.items()), Radical(0))
    return v.as_fraction() if v.is_rational() else v


def _printed_terms(text: str) -> dict[int, Fraction] | None:
    """{square-free radicand: coefficient} of a printed value, or None when not in that form."""
    pos, sign, n = 0, 1, len(text)
    if text.startswith("-"):
        pos, sign = 1, -1
    terms: dict[int, Fraction] = {}
    while True:
        m = _PRINTED_TERM.match(text, pos)
        if m is None:
            return None
        coeff, radicand, whole, den = m.groups()
        d = int(den) if den else 1
        if radicand is None:
            c, root = Fraction(sign * int(whole), d), 1
        else:
            c = Fraction(sign * (int(coeff) if coeff else 1), d)
            (root, k), = sqrt(int(radicand)).terms()  # normalises a radicand not square-free
            c *= k
        terms[root] = terms.get(root, 0) + c
        pos = m.end()
        if pos == n:
            return terms
        s = _PRINTED_SEP.match(text, pos)
        if s is None:
            return None
        sign = 1 if s.group(1) == "+" else -1
        pos = s.end()


def _interval_sign(terms: dict[int, Fraction]) -> int:
    # x != 0 is known exactly (it has a term), so some precision separates the ball from 0.
    old = flint.ctx.prec
    prec = 64
    try:
        while True:
            flint.ctx.prec = prec
            v = _arb_value(terms)
            if v > 0:
                return 1
            if v < 0:
                return -1
            prec *= 2
    finally:
        flint.ctx.prec = old


def _splitting_radicand(terms: dict[int, Fraction]) -> int:
    """A key r > 1 that divides each key or is coprime to it (gcds, no factoring).

    r is then a product b_R of base elements and every key is b_S with R inside S or disjoint
    from it, so x = a + b*sqrt(r) with a, b free of the elements of R, and a - b*sqrt(r) is the
    image of x under the automorphism flipping the sign of sqrt(b) for one b in R (it exists as
    the sqrt(b_i) are independent, module doc), so it is nonzero. Taking a single element for r
    would do as well; the gcds find one of the products without looking the base up.
    """
    r = max(terms)
    changed = True
    while changed:
        changed = False
        for m in terms:
            g = math.gcd(r, m)
            if 1 < g < r:
                r, changed = g, True
    return r


def _inverse(terms: dict[int, Fraction]) -> dict[int, Fraction]:
    if all(m == 1 for m in terms):
        return {1: 1 / terms[1]}
    if len(terms) == 1:  # c*sqrt(m): 1/(c sqrt m) = sqrt(m)/(c m)
        (m, c), = terms.items()
        return {m: 1 / (c * m)}
    p = _splitting_radicand(terms)
    a = {m: c for m, c in terms.items() if m % p}
    b = {m // p: c for m, c in terms.items() if m % p == 0}
    conj = _add_terms(a, _mul_terms(b, {p: _Q(1)}), -1)          # a - b sqrt(p)
    norm = _add_terms(_mul_terms(a, a), {m: c * p for m, c in _mul_terms(b, b).items()}, -1)
    return _mul_terms(conj, _inverse(norm))


def sqrt(value: object) -> Radical:
    """The exact square root of a nonnegative rational, as a :class:`Radical`.

    Square roots of ints and Fractions are cached: the same L_i^2 and |normal|^2 recur in every
    piece of a candidate (Radicals are immutable, so sharing them is safe).

    Args:
        value: a nonnegative exact rational (an int, a Fraction, or text for numbers.exact).

    Returns:
        sqrt(value), exact: no factorisation is needed, whatever the size of ``value``.

    Raises:
        InputError: a negative or inexact value.

    Example:
        >>> from fractions import Fraction
        >>> from exactgrasp import sqrt
        >>> print(sqrt(8), sqrt(Fraction(9, 4)), sqrt(2) * sqrt(6))
        2*sqrt(2) 3/2 2*sqrt(3)
    """
    if type(value) is Fraction or type(value) is int:
        return _sqrt_cached(value)
    return Radical.sqrt(value)


@functools.lru_cache(maxsize=1 << 16)
def _sqrt_cached(value) -> Radical:
    return Radical.sqrt(value)


def to_exact(value: object) -> Radical:
    """Any exact number (int, Fraction, Radical) as a Radical; floats are refused.

    Args:
        value: an int, Fraction or Radical.

    Returns:
        The same value as a :class:`Radical` (a Radical is returned unchanged).

    Raises:
        TypeError: ``value`` is a float.

    Example:
        >>> from fractions import Fraction
        >>> from exactgrasp.core.numbers import to_exact
        >>> to_exact(Fraction(1, 2))
        Radical('1/2')
    """
    if isinstance(value, Radical):
        return value
    if isinstance(value, float):
        raise TypeError(f"{value!r} is a float; exact values only")
    return Radical(value)


def is_exact(value: object) -> bool:
    """True for int, Fraction and Radical values (never for float).

    Args:
        value: any object.

    Returns:
        Whether ``value`` is an int (not a bool), a Fraction or a Radical.

    Example:
        >>> from fractions import Fraction
        >>> from exactgrasp.core.numbers import is_exact, sqrt
        >>> is_exact(Fraction(1, 3)), is_exact(sqrt(2)), is_exact(0.5), is_exact(True)
        (True, True, False, False)
    """
    return isinstance(value, (int, Fraction, Radical)) and not isinstance(value, bool)


def largest_integer(holds, guess: int, step: int = 1) -> int:
    """The largest integer n with ``holds(n)``, for a predicate that holds up to some integer and
    fails beyond it, each answer decided exactly by the caller (e.g. ``n * n <= x`` for a
    Radical x). ``guess`` and ``step`` (a float's proposal and its error) only start the
    search: the bracket lo, hi with holds(lo) and not holds(hi) grows by doubling, then bisects.

    Args:
        holds: a predicate on integers, true up to the answer and false beyond it.
        guess: a starting estimate of the answer (e.g. from a float).
        step: the half-width of the first bracket around ``guess``.

    Returns:
        The largest n with ``holds(n)``, whatever the quality of ``guess``.

    Example:
        >>> from exactgrasp.core.numbers import largest_integer, sqrt
        >>> x = 10 * sqrt(2)
        >>> largest_integer(lambda n: n * n <= x, 4)
        3
    """

    lo, hi = guess - step, guess + step
    while not holds(lo):
        lo -= 2 * (hi - lo)
    while holds(hi):
        hi += 2 * (hi - lo)
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if holds(mid):
            lo = mid
        else:
            hi = mid
    return lo
