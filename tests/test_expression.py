"""Exact numbers from text (exactgrasp.outputs.expression.parse_exact): Radical's printed form
and arithmetic spellings (what sympy prints), read without sympy and without eval; everything
else refused with ValueError. Expected values are built with Radical arithmetic, not parsed.
"""

from __future__ import annotations

from fractions import Fraction

import pytest

from exactgrasp.core.numbers import Radical, sqrt
from exactgrasp.outputs.expression import parse_exact

F = Fraction


@pytest.mark.parametrize("text,value", [
    ("0", F(0)), ("7", F(7)), ("-5/7", F(-5, 7)), ("sqrt(2)", sqrt(2)),
    ("-sqrt(3)/2", -sqrt(3) / 2), ("5*sqrt(2)/4", 5 * sqrt(2) / 4),
    ("-3*sqrt(2)/4 + 1/2", F(1, 2) - 3 * sqrt(2) / 4),
    ("783/4 - 135*sqrt(2) + 189*sqrt(17)/4 - 135*sqrt(34)/4",
     F(783, 4) - 135 * sqrt(2) + 189 * sqrt(17) / 4 - 135 * sqrt(34) / 4),
    # not Radical's own format: normalised, or read by the expression parser
    ("sqrt(8)", 2 * sqrt(2)), ("sqrt(2) - sqrt(2)", F(0)), ("(1 + sqrt(2))/3", (1 + sqrt(2)) / 3),
    ("sqrt(1/2)", sqrt(2) / 2), ("1/sqrt(3)", sqrt(3) / 3), ("0.25", F(1, 4)), ("-007", F(-7)),
    ("2**(1/2)", sqrt(2)), ("-(2)**-2", F(-1, 4)), ("2**-1/2", F(1, 4)), (" 1e-9 ", F(1, 10 ** 9)),
    ("(sqrt(2) + 1)**2", 3 + 2 * sqrt(2)), ("sqrt(12)*sqrt(3)", F(6)),
])
def test_parse_exact_values(text, value):
    v = parse_exact(text)
    assert v == value
    assert isinstance(v, Fraction) == (not isinstance(value, Radical) or value.is_rational())


@pytest.mark.parametrize("text", [
    "", "x", "2**(1/3)", "1/0", "0**-1", "sqrt(-2)", "nan", "1 +", "pi", "sqrt(1 + sqrt(2))",
    "9**9**9", "__import__('os').system('echo unsafe')", "(" * 5000 + "1" + ")" * 5000, "1e999"])
def test_parse_exact_refusals(text):
    with pytest.raises(ValueError):
        parse_exact(text)
