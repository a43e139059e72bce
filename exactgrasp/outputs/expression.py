"""Exact numbers from text in arithmetic spellings: what other implementations write as "exact".

Radical's own format is read by :func:`exactgrasp.core.numbers.parse_radical`, beside the
printer; :func:`parse_exact` accepts that and, for other spellings (``"sqrt(1/2)"``,
``"(1 + sqrt(2))/3"``, ``"2**(1/2)"``, what sympy prints), a small recursive-descent parser in
Radical arithmetic, without sympy and without eval (a file cannot run code).
"""

from __future__ import annotations

import re
from fractions import Fraction

from exactgrasp.core.numbers import Radical, exact, parse_radical, sqrt

__all__ = ["parse_exact"]

_TOKEN = re.compile(r"\s*(?:(\d+(?:\.\d*)?(?:[eE][+-]?\d+)?|\.\d+(?:[eE][+-]?\d+)?)"
                    r"|(\*\*|[-+*/()])|(sqrt))")
_MAX_POWER = 64


class _Expr:
    """Recursive descent over + - * / ** ( ) sqrt(...) and decimal numbers, in Radical arithmetic.

    No eval (unlike sympy.sympify), so a file cannot run code; exponents are limited to
    integers and halves of absolute value <= 64.
    """

    def __init__(self, text: str):
        self.toks: list[tuple[str, str]] = []
        pos = 0
        text = text.rstrip()
        while pos < len(text):
            m = _TOKEN.match(text, pos)
            if m is None or m.end() == pos:
                raise ValueError(f"{text!r:.60}: unexpected {text[pos:pos + 10]!r}")
            num, op, fn = m.groups()
            self.toks.append(("n", num) if num else ("o", op) if op else ("f", fn))
            pos = m.end()
        self.i = 0

    def peek(self):
        return self.toks[self.i] if self.i < len(self.toks) else ("e", "")

    def take(self, kind=None, value=None):
        t = self.peek()
        if t[0] == "e" or (kind and t[0] != kind) or (value and t[1] != value):
            raise ValueError(f"expected {value or kind or 'more'}, got {t[1] or 'the end'!r}")
        self.i += 1
        return t

    def parse(self):
        v = self.expr()
        if self.peek()[0] != "e":
            raise ValueError(f"unexpected {self.peek()[1]!r}")
        return v

    def expr(self):
        v = self.term()
        while self.peek() in (("o", "+"), ("o", "-")):
            op = self.take()[1]
            w = self.term()
            v = v + w if op == "+" else v - w
        return v

    def term(self):
        v = self.unary()
        while self.peek() in (("o", "*"), ("o", "/")):
            op = self.take()[1]
            w = self.unary()
            if op == "*":
                v = v * w
            elif w == 0:
                raise ValueError("division by zero")
            else:
                v = Radical(v) / w
        return v

    def unary(self):
        if self.peek() in (("o", "+"), ("o", "-")):
            op = self.take()[1]
            v = self.unary()
            return -v if op == "-" else v
        return self.power()

    def power(self):
        base = self.atom()
        if self.peek() != ("o", "**"):
            return base
        self.take()
        e = _rational(self.unary(), "an exponent")
        if e.denominator not in (1, 2) or abs(e.numerator) > _MAX_POWER:
            raise ValueError(f"exponent {e} is not an integer or a half of at most {_MAX_POWER}")
        if e.denominator == 2:
            base = sqrt(_rational(base, "a square root"))
        if base == 0 and e < 0:
            raise ValueError("division by zero")
        return Radical(base) ** e.numerator

    def atom(self):
        kind, value = self.take()
        if kind == "n":
            return exact(value)
        if kind == "f":
            self.take("o", "(")
            v = _rational(self.expr(), "a square root")
            self.take("o", ")")
            return sqrt(v)
        if value == "(":
            v = self.expr()
            self.take("o", ")")
            return v
        raise ValueError(f"unexpected {value!r}")


def _rational(v, what: str) -> Fraction:
    if isinstance(v, Radical):
        if not v.is_rational():
            raise ValueError(f"{v} under {what} is irrational")
        v = v.as_fraction()
    if what == "a square root" and v < 0:
        raise ValueError(f"square root of a negative number ({v})")
    return Fraction(v)


def parse_exact(text: str):
    """The exact value of an "exact" string: a Fraction when rational, else a Radical.

    Radical's own format ("-3*sqrt(2)/4 + 1/2") is read by
    :func:`~exactgrasp.core.numbers.parse_radical`, the printer's inverse; anything else must be
    an arithmetic expression in decimal numbers, + - * / ** ( ) and sqrt of rationals (what
    sympy prints for such numbers, e.g. "(1 + sqrt(2))/3", "2**(1/2)"), read without sympy
    and without eval.

    Args:
        text: the number's text, as another program (or sympy) writes it.

    Returns:
        A Fraction or a Radical.

    Raises:
        ValueError: text that is not such a number.

    Example:
        >>> from exactgrasp.outputs.expression import parse_exact
        >>> parse_exact("(1 + sqrt(2))/2"), parse_exact("2**(1/2)"), parse_exact("0.25")
        (Radical('1/2 + sqrt(2)/2'), Radical('sqrt(2)'), Fraction(1, 4))
    """
    if not isinstance(text, str):
        raise ValueError(f"{text!r} is not a string")
    try:
        return parse_radical(text)
    except ValueError:
        pass  # not the printed form: an arithmetic expression
    if len(text) > 100_000:
        raise ValueError(f"{text[:40]}... is too long to parse")
    try:
        v = _Expr(text).parse()
    except RecursionError:
        raise ValueError(f"{text[:40]!r}... is nested too deeply") from None
    except ValueError as e:
        raise ValueError(f"{text!r:.60} is not an exact number ({e})") from None
    if isinstance(v, Radical):
        return v.as_fraction() if v.is_rational() else v
    return Fraction(v)
