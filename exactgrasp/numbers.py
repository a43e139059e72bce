"""Exact numbers: parsing exact inputs, and the square-root extension type :class:`Radical`.

Number model (DESIGN.md). Combinatorics is rational (:class:`fractions.Fraction`). Metric
quantities (edge lengths L_i, unit normals, inscribed radii, volumes) need square roots; they are
:class:`Radical` values, finite sums

    x = sum_m  c_m * sqrt(m),    c_m in Q \\ {0},  m >= 1 square-free integers, pairwise distinct.

Square roots of distinct square-free integers are linearly independent over Q (Besicovitch), so
this representation is unique: equality and hashing compare the terms, and x == 0 exactly when it
has no term. The set is a field (closed under + - * /), and its order is decided exactly:

* a nonzero x is evaluated in certified ball arithmetic (python-flint ``arb``) at increasing
  precision until the ball excludes 0 -- this always terminates because x != 0 is known exactly
  beforehand, so no float and no tolerance ever decides a sign;
* 1/x is computed by multiplying with conjugates, one splitting radicand p at a time (a
  square-free p > 1 dividing each radicand or coprime to it, found by gcds; a prime would do, but
  factoring is avoided): 1/(a + b*sqrt(p)) = (a - b*sqrt(p)) / (a^2 - p*b^2), where a, b and
  a^2 - p*b^2 no longer contain sqrt(p).

``str(x)`` is a sympy-parsable expression such as ``5*sqrt(2)/4`` or ``1/2 - sqrt(3)/2``.
"""

from __future__ import annotations

import math
import re
from fractions import Fraction
from functools import lru_cache
from numbers import Rational

import flint

from exactgrasp.errors import InputError, LimitError

__all__ = ["exact", "Radical", "sqrt", "to_exact", "is_exact", "MAX_DIGITS", "MAX_EXPONENT",
           "MAX_RADICAND_BITS"]

#: Largest number of digits accepted in one input number (numerator or denominator).
MAX_DIGITS = 200
#: Largest absolute decimal exponent accepted in an input such as "1e-9".
MAX_EXPONENT = 200
#: sqrt(p/q) needs the square-free part of p*q, i.e. its factorisation. Up to this many bits
#: (about 60 digits, about a second at worst) it is factored fully; beyond, only when a partial
#: factorisation leaves proved primes (else LimitError). Edge lengths L_i = sqrt(dx^2 + dy^2)
#: are the square roots the pipeline takes.
MAX_RADICAND_BITS = 200

# re.ASCII: only the digits 0-9 (Python's \d would also take e.g. Arabic-Indic or full-width ones)
_DECIMAL = re.compile(r"^([+-]?)(\d*)(?:\.(\d*))?(?:[eE]([+-]?\d+))?$", re.ASCII)
_FRACTION = re.compile(r"^([+-]?\d+)\s*/\s*([+-]?\d+)$", re.ASCII)


def _check_size(q: Fraction, what: str, text: object) -> Fraction:
    for part in (q.numerator, q.denominator):
        if part and len(str(abs(part))) > MAX_DIGITS:
            raise InputError(f"{what}: {text!s:.60} has more than {MAX_DIGITS} digits")
    return q


def exact(value: object, what: str = "value") -> Fraction:
    """Return ``value`` as an exact :class:`Fraction`.

    Accepts ints, Fractions (any :class:`numbers.Rational`), and strings: integers, ``"p/q"`` and
    decimals (``"0.1"`` is 1/10, ``"2.5e-3"`` is 1/400). A Python float is refused: it is a binary
    fraction, and taking 0.1 as 3602879701896397/36028797018963968 silently would be a bug.
    ``what`` names the value in error messages (e.g. ``"vertex 3, x"``).
    """
    if isinstance(value, bool):
        raise InputError(f"{what}: {value!r} is a boolean, not a number")
    if isinstance(value, float):
        raise InputError(
            f"{what}: {value!r} is a float; give it exactly, e.g. as the string "
            f"'{value!r}' (decimal) or as a fraction 'p/q'")
    if isinstance(value, int):
        return _check_size(Fraction(value), what, value)
    if isinstance(value, Rational):
        return _check_size(Fraction(value.numerator, value.denominator), what, value)
    if isinstance(value, Radical):
        if value.is_rational():
            return value.as_fraction()
        raise InputError(f"{what}: {value} is irrational; a rational value is needed here")
    if isinstance(value, str):
        return _parse_string(value, what)
    raise InputError(f"{what}: {value!r} is not a number (expected an integer, 'p/q' or a decimal)")


def _parse_string(text: str, what: str) -> Fraction:
    s = text.strip()
    m = _FRACTION.match(s)
    if m:
        num, den = m.group(1), m.group(2)
        if len(num.lstrip("+-")) > MAX_DIGITS or len(den.lstrip("+-")) > MAX_DIGITS:
            raise InputError(f"{what}: {text:.60} has more than {MAX_DIGITS} digits")
        if int(den) == 0:
            raise InputError(f"{what}: {text!r} divides by zero")
        return Fraction(int(num), int(den))
    m = _DECIMAL.match(s)
    if m and (m.group(2) or m.group(3)):
        sign, whole, frac, expo = m.group(1), m.group(2) or "", m.group(3) or "", m.group(4)
        if len(whole) + len(frac) > MAX_DIGITS:
            raise InputError(f"{what}: {text:.60} has more than {MAX_DIGITS} digits")
        e = 0
        if expo is not None:
            if len(expo.lstrip("+-")) > 6 or abs(int(expo)) > MAX_EXPONENT:
                raise InputError(
                    f"{what}: {text:.60} has an exponent beyond +-{MAX_EXPONENT}")
            e = int(expo)
        q = Fraction(int(whole + frac or "0"), 10 ** len(frac)) * Fraction(10) ** e
        q = -q if sign == "-" else q
        return _check_size(q, what, text)
    raise InputError(f"{what}: {text!r} is not a number (expected an integer, 'p/q' or a decimal)")


@lru_cache(maxsize=None)
def _factor(n: int) -> tuple[tuple[int, int], ...]:
    """Prime factorisation of n >= 1 (python-flint), cached.

    Up to MAX_RADICAND_BITS a full factorisation. Beyond, a partial one (small factors by
    trial division and ECM); every factor it returns must then be proved prime (or be the
    square of a proved prime), else a LimitError says so: an unproved composite cofactor would
    make the square-free part, and so the exact representation, wrong.
    """
    if n == 1:
        return ()
    z = flint.fmpz(n)
    if n.bit_length() <= MAX_RADICAND_BITS:
        return tuple((int(p), int(e)) for p, e in z.factor())
    out: dict[int, int] = {}
    for p, e in z.factor_smooth(40):
        p = int(p)
        if not flint.fmpz(p).is_prime():
            r = math.isqrt(p)
            if r * r == p and flint.fmpz(r).is_prime():
                p, e = r, 2 * e
            else:
                raise LimitError(f"a square root of a {len(str(n))}-digit number needs its "
                                 f"factorisation, which is beyond the limit of "
                                 f"{MAX_RADICAND_BITS} bits; give the input with fewer digits")
        out[p] = out.get(p, 0) + int(e)
    return tuple(sorted(out.items()))


@lru_cache(maxsize=None)
def _squarefree(n: int) -> tuple[int, int]:
    """n = a^2 * m with m square-free; returns (a, m)."""
    a, m = 1, 1
    for p, e in _factor(n):
        a *= p ** (e // 2)
        if e % 2:
            m *= p
    return a, m


# Coefficients are held as python-flint fmpq (exact rationals in C, about ten times faster than
# Fraction); they never leave this module: terms() and as_fraction() hand out Fractions.
_Q = flint.fmpq


def _coerce_terms(x: object) -> dict[int, "flint.fmpq"] | None:
    if isinstance(x, Radical):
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
            # sqrt(m1)*sqrt(m2) = g*sqrt((m1/g)*(m2/g)) with g = gcd; the result is square-free.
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
    for m, c in terms.items():
        t = flint.arb(c)
        if m != 1:
            t *= flint.arb(m).sqrt()
        s += t
    return s


class Radical:
    """An exact real number sum_m c_m sqrt(m): rational c_m, square-free m (see module doc).

    Build one with ``Radical(q)`` for a rational q or :func:`sqrt` / ``Radical.sqrt(q)`` for the
    square root of a nonnegative rational; combine with + - * / and integer powers; compare with
    < <= == (exact). Mixing with a Python float raises TypeError.
    """

    __slots__ = ("_t", "_hash")

    def __init__(self, value: object = 0):
        terms = _coerce_terms(value)
        if terms is None:
            if isinstance(value, str):
                q = exact(value)
                terms = {1: _Q(q.numerator, q.denominator)} if q else {}
            else:
                raise TypeError(f"cannot make a Radical from {value!r}")
        self._t = dict(terms)
        self._hash = None

    @classmethod
    def _make(cls, terms: dict[int, Fraction]) -> "Radical":
        r = object.__new__(cls)
        r._t = terms
        r._hash = None
        return r

    @classmethod
    def sqrt(cls, value: object) -> "Radical":
        """The exact square root of a nonnegative rational (or of a rational Radical)."""
        if isinstance(value, Radical):
            if not value.is_rational():
                raise ValueError(f"sqrt({value}) is not in the square-root extension")
            q = value.as_fraction()
        elif isinstance(value, Rational) and not isinstance(value, bool):
            # an intermediate (e.g. L^2 of a valid input) is not held to the input size limits
            q = Fraction(value.numerator, value.denominator)
        else:
            q = exact(value)
        if q < 0:
            raise ValueError(f"sqrt of a negative number ({q})")
        if q == 0:
            return cls._make({})
        # sqrt(p/d) = sqrt(p*d)/d; the square-free part of p*d needs its factorisation
        a, m = _squarefree(q.numerator * q.denominator)
        return cls._make({m: _Q(a, q.denominator)})

    # -- structure ---------------------------------------------------------------------------
    def terms(self) -> tuple[tuple[int, Fraction], ...]:
        """The (radicand, coefficient) pairs, radicands increasing (1 = rational part)."""
        return tuple(sorted((m, _fraction(c)) for m, c in self._t.items()))

    def is_rational(self) -> bool:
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
        t = _coerce_terms(other)
        return NotImplemented if t is None else Radical._make(_add_terms(self._t, t))

    __radd__ = __add__

    def __sub__(self, other):
        t = _coerce_terms(other)
        return NotImplemented if t is None else Radical._make(_add_terms(self._t, t, -1))

    def __rsub__(self, other):
        t = _coerce_terms(other)
        return NotImplemented if t is None else Radical._make(_add_terms(t, self._t, -1))

    def __mul__(self, other):
        t = _coerce_terms(other)
        if t is None:
            return NotImplemented
        if len(t) == 1 and 1 in t:  # rational factor: no radicand changes
            c = t[1]
            return Radical._make({m: v * c for m, v in self._t.items()})
        return Radical._make(_mul_terms(self._t, t))

    __rmul__ = __mul__

    def __neg__(self):
        return Radical._make({m: -c for m, c in self._t.items()})

    def __pos__(self):
        return self

    def __abs__(self):
        return -self if self.sign() < 0 else self

    def inverse(self) -> "Radical":
        """1/self by conjugates, one splitting radicand at a time (see module doc)."""
        if not self._t:
            raise ZeroDivisionError("division by an exact zero")
        return Radical._make(_inverse(self._t))

    def __truediv__(self, other):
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
        """Exact sign: -1, 0 or 1 (certified intervals, never a float guess)."""
        t = self._t
        if not t:
            return 0
        signs = {c > 0 for c in t.values()}
        if len(signs) == 1:
            return 1 if True in signs else -1
        return _interval_sign(t)

    def _cmp(self, other) -> int:
        t = _coerce_terms(other)
        if t is None:
            raise TypeError(f"cannot compare a Radical with {other!r}")
        return Radical._make(_add_terms(self._t, t, -1)).sign()

    def __eq__(self, other):
        try:
            t = _coerce_terms(other)
        except TypeError:
            return NotImplemented
        return NotImplemented if t is None else self._t == t

    def __hash__(self):
        if self._hash is None:
            if self.is_rational():
                self._hash = hash(self.as_fraction())
            else:
                self._hash = hash(frozenset(self._t.items()))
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
        return f"Radical('{self}')"

    def to_sympy(self):
        """The same number as a sympy expression."""
        import sympy

        return sympy.Add(*[sympy.Rational(c.numerator, c.denominator) * sympy.sqrt(m)
                           for m, c in self.terms()])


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
    """A square-free r > 1 that divides each radicand or is coprime to it (gcds, no factoring).

    Conjugating by sqrt(r) then works as with a prime: x = a + b*sqrt(r) with a, b free of the
    primes of r, and a - b*sqrt(r) is the image of x under the automorphism flipping the sign of
    sqrt(q) for one prime q | r, so it is nonzero. Re-factoring product radicands (products of
    already-factored square roots, e.g. sqrt(p1)*sqrt(p2) with two 30-digit primes) instead would
    cost seconds to hours.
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
    """The exact square root of a nonnegative rational, as a :class:`Radical`."""
    return Radical.sqrt(value)


def to_exact(value: object) -> Radical:
    """Any exact number (int, Fraction, Radical) as a Radical; floats are refused."""
    if isinstance(value, Radical):
        return value
    if isinstance(value, float):
        raise TypeError(f"{value!r} is a float; exact values only")
    return Radical(value)


def is_exact(value: object) -> bool:
    """True for int, Fraction and Radical values (never for float)."""
    return isinstance(value, (int, Fraction, Radical)) and not isinstance(value, bool)
