"""Exact real numbers sum_i q_i * sqrt(m_i) (q_i rational, m_i positive integers), standard library only.

A :class:`Num` is a dict {radicand m: Fraction q}. Arithmetic keeps that form: sums merge equal
radicands, products use sqrt(a)*sqrt(b) = g*sqrt((a/g)*(b/g)) with g = gcd(a, b) (true for all
positive integers, square-free or not). Small square factors are pulled out when a radicand is
made (trial division by the primes below 1000), so ordinary radicands are square-free; no
division of numbers is ever needed (the checks cross-multiply).

Zero test (exact). Two different radicand sets may name the same number (sqrt(8) = 2*sqrt(2),
or sqrt(p^2 q) for a large prime p), so before a number is compared with 0 it is rewritten over
a *coprime base*: the gcd-free basis B of its radicands (pairwise coprime integers > 1, found by
splitting two elements by their gcd until none share a factor; an element that is a perfect
square is replaced by its root). Every radicand is a product of powers of elements of B, and
sqrt(prod b^e) = prod b^(e//2) * sqrt(prod_{e odd} b). In that form the square roots of the
distinct products of elements of B are linearly independent over Q: a product b_S of distinct
pairwise coprime non-squares is never a square (a prime dividing b in S divides no other
element, so its exponent in b_S is its exponent in b), hence the classes of the b in Q*/Q*^2 are
independent and [Q(sqrt b : b in B) : Q] = 2^|B| (Besicovitch). So the number is 0 exactly when
every rewritten coefficient is 0.

Sign (exact). A nonzero number is bracketed with integer square roots: for precision k,
s = isqrt(m * 4^k) gives s/2^k <= sqrt(m) < (s+1)/2^k, so each term lies in a rational
interval and so does the sum; k is doubled until the interval excludes 0. This terminates
because the number is known to be nonzero, and every bound is an exact rational: no float
decides anything.
"""
from __future__ import annotations

import functools
import math
import re
from fractions import Fraction

_SMALL_PRIMES = [p for p in range(2, 1000) if all(p % d for d in range(2, math.isqrt(p) + 1))]


def _pull_squares(m: int) -> tuple[int, int]:
    """(a, r) with m = a^2 * r, the squares of the primes below 1000 (and a square m) pulled out."""
    a = 1
    for p in _SMALL_PRIMES:
        if p * p > m:
            break
        while m % (p * p) == 0:
            m //= p * p
            a *= p
    s = math.isqrt(m)
    if s * s == m:
        return a * s, 1
    return a, m


class Num:
    """An exact number sum q_i sqrt(m_i); immutable; supports +, -, *, division by one term
    (:meth:`over`) and exact sign()."""

    __slots__ = ("t",)

    def __init__(self, terms=None):
        self.t = {m: c for m, c in (terms or {}).items() if c}

    @staticmethod
    def of(q) -> "Num":
        """The rational q (int or Fraction) as a Num."""
        return Num({1: Fraction(q)})

    @staticmethod
    def sqrt_int(m: int) -> "Num":
        """sqrt(m) for an integer m >= 0."""
        if m < 0:
            raise ValueError(f"sqrt of negative {m}")
        if m == 0:
            return Num()
        a, r = _pull_squares(m)
        return Num({r: Fraction(a)})

    @staticmethod
    def sqrt_frac(q) -> "Num":
        """sqrt(q) for a rational q >= 0: sqrt(p/d) = sqrt(p*d)/d."""
        q = Fraction(q)
        return Num.sqrt_int(q.numerator * q.denominator) * Fraction(1, q.denominator)

    def is_rational(self) -> bool:
        c = self.canonical()
        return all(m == 1 for m in c.t)

    def rational(self) -> Fraction:
        """The value as a Fraction; ValueError when it is irrational."""
        if not self.t or len(self.t) == 1 and 1 in self.t:
            return self.t.get(1, Fraction(0))
        c = self.canonical()
        if not c.is_rational():
            raise ValueError(f"{self} is not rational")
        return c.t.get(1, Fraction(0))

    @staticmethod
    def _raw(t) -> "Num":
        """A Num from terms known to have nonzero coefficients (the fast paths' constructor)."""
        x = object.__new__(Num)
        x.t = t
        return x

    def __add__(self, o):
        t = dict(self.t)
        if not isinstance(o, Num):  # a rational: one coefficient changes
            c = t.get(1, Fraction(0)) + o  # coefficients stay Fractions
            if c:
                t[1] = c
            else:
                t.pop(1, None)
            return Num._raw(t)
        for m, c in o.t.items():
            t[m] = t.get(m, 0) + c
        return Num(t)

    __radd__ = __add__

    def __neg__(self):
        return Num._raw({m: -c for m, c in self.t.items()})

    def __sub__(self, o):
        return self + (-o)

    def __rsub__(self, o):
        return _num(o) - self

    def __mul__(self, o):
        if not isinstance(o, Num):  # scaling by a rational
            return Num._raw({m: c * o for m, c in self.t.items()}) if o else Num()
        if len(o.t) == 1 and 1 in o.t:  # o is rational: no radicands to combine
            return self * o.t[1]
        if len(self.t) == 1 and 1 in self.t:
            return o * self.t[1]
        t: dict[int, Fraction] = {}
        for m1, c1 in self.t.items():
            for m2, c2 in o.t.items():
                if m1 == 1 or m2 == 1:
                    m, c = m1 * m2, c1 * c2
                else:
                    g = math.gcd(m1, m2)
                    m, c = (m1 // g) * (m2 // g), c1 * c2 * g
                t[m] = t.get(m, 0) + c
        return Num(t)

    __rmul__ = __mul__

    def over(self, L: "Num") -> "Num":
        """self / L for an L of one term q*sqrt(m), q != 0, as an edge length L_i = sqrt(L_i^2)
        is: self * sqrt(m) / (q m). Raises ValueError for any other L."""
        c = L.canonical()
        if len(c.t) != 1:
            raise ValueError(f"{L} is not a rational multiple of one square root")
        (m, q), = c.t.items()
        if len(self.t) == 1 and m in self.t:  # p sqrt(m) / (q sqrt(m)) = p / q
            return Num._raw({1: Fraction(self.t[m]) / q})
        return self * Num({m: Fraction(1)}) * Fraction(1, q * m)

    def canonical(self) -> "Num":
        """The same number over the coprime base of its radicands (module docstring)."""
        keys = [m for m in self.t if m != 1]
        if not keys or (len(keys) == 1 and _pull_squares(keys[0])[1] == keys[0]):
            return self
        base = _coprime_base(keys)
        t: dict[int, Fraction] = {}
        for m, c in self.t.items():
            a, r = _over_base(m, base)
            t[r] = t.get(r, 0) + c * a
        return Num(t)

    def sign(self) -> int:
        """-1, 0 or 1, decided exactly (module docstring)."""
        c = self.canonical()
        if not c.t:
            return 0
        if len(c.t) == 1:  # q sqrt(m) has the sign of q
            q, = c.t.values()
            return 1 if q > 0 else -1
        k = 32
        while True:
            lo = hi = Fraction(0)
            scale = 1 << k
            for m, q in c.t.items():
                if m == 1:
                    lo += q
                    hi += q
                    continue
                s = math.isqrt(m << (2 * k))
                a, b = q * Fraction(s, scale), q * Fraction(s + 1, scale)
                lo, hi = lo + min(a, b), hi + max(a, b)
            if lo > 0:
                return 1
            if hi < 0:
                return -1
            k *= 2

    def __eq__(self, o):
        return (self - _num(o)).sign() == 0

    def __hash__(self):
        raise TypeError("Num is not hashable (equality is decided by sign)")

    def __lt__(self, o):
        return (self - _num(o)).sign() < 0

    def __le__(self, o):
        return (self - _num(o)).sign() <= 0

    def __gt__(self, o):
        return (self - _num(o)).sign() > 0

    def __ge__(self, o):
        return (self - _num(o)).sign() >= 0

    def __float__(self):
        return float(sum(c * Fraction(math.isqrt(m << 200), 1 << 100) for m, c in self.t.items()))

    def __str__(self):
        """The golden files' printed form (:func:`parse` reads it back)."""
        out = ""
        for m, c in sorted(self.canonical().t.items()):
            p, q = abs(c.numerator), c.denominator
            s = (f"{p}" if m == 1 else f"sqrt({m})" if p == 1 else f"{p}*sqrt({m})") + (f"/{q}" if q != 1 else "")
            out = (("-" if c < 0 else "") + s) if not out else out + (" - " if c < 0 else " + ") + s
        return out or "0"

    __repr__ = __str__


def _num(x) -> Num:
    return x if isinstance(x, Num) else Num.of(x)


def _coprime_base(keys: list[int]) -> list[int]:
    """Pairwise coprime non-squares > 1 of which every key is a product of powers."""
    base = sorted(set(keys))
    changed = True
    while changed:
        changed = False
        for i in range(len(base)):
            for j in range(i + 1, len(base)):
                g = math.gcd(base[i], base[j])
                if g > 1:
                    rest = [b for k, b in enumerate(base) if k not in (i, j)]
                    base = sorted({x for x in rest + [base[i] // g, base[j] // g, g] if x > 1})
                    changed = True
                    break
            if changed:
                break
        if not changed:
            roots = [_square_root_of(b) for b in base]
            if any(r != b for r, b in zip(roots, base)):
                base = sorted({r for r in roots if r > 1})
                changed = True
    return base


def _square_root_of(b: int) -> int:
    """b's root while b is a perfect square, else b."""
    s = math.isqrt(b)
    while s * s == b and b > 1:
        b, s = s, math.isqrt(s)
    return b


def _over_base(m: int, base: list[int]) -> tuple[int, int]:
    """(a, r) with sqrt(m) = a*sqrt(r), r a product of distinct elements of the base."""
    a, r = 1, 1
    for b in base:
        e = 0
        while m % b == 0:
            m //= b
            e += 1
        a *= b ** (e // 2)
        if e % 2:
            r *= b
    if m != 1:  # the base was built from m, so nothing is left
        raise AssertionError("radicand not over its coprime base")
    return a, r


# The printed form of the golden files: terms "p", "p/q", "sqrt(m)", "c*sqrt(m)", "c*sqrt(m)/q",
# joined by " + " or " - ", a leading "-" on the first term.
_TERM = re.compile(r"(?:(?:([1-9][0-9]*)\*)?sqrt\(([1-9][0-9]*)\)|(0|[1-9][0-9]*))(?:/([1-9][0-9]*))?")
_SEP = re.compile(r" ([+-]) ")


_RATIONAL = re.compile(r"-?(?:0|[1-9][0-9]*)(?:/[1-9][0-9]*)?")


def parse(text) -> Num:
    """The Num a printed exact string denotes; ValueError when it is not in the printed form."""
    if not isinstance(text, str):
        raise ValueError(f"exact value {text!r} is not a string")
    return _parse(text)


@functools.lru_cache(maxsize=1 << 16)
def _parse(text: str) -> Num:  # Nums are never mutated, so a parsed value can be shared
    if _RATIONAL.fullmatch(text):
        return Num({1: Fraction(text)})
    pos, sign, out = 0, 1, Num()
    if text.startswith("-"):
        pos, sign = 1, -1
    while True:
        m = _TERM.match(text, pos)
        if m is None:
            raise ValueError(f"exact value {text!r} is not in the printed form")
        coeff, radicand, whole, den = m.groups()
        d = int(den) if den else 1
        if radicand is None:
            out = out + Num.of(Fraction(sign * int(whole), d))
        else:
            out = out + Num.sqrt_int(int(radicand)) * Fraction(sign * int(coeff or 1), d)
        pos = m.end()
        if pos == len(text):
            return out
        s = _SEP.match(text, pos)
        if s is None:
            raise ValueError(f"exact value {text!r} is not in the printed form")
        sign = 1 if s.group(1) == "+" else -1
        pos = s.end()
