"""The size limits of one run as one frozen value, passed explicitly (never a module global
changed at run time).

Every limit bounds the work or memory an input can ask for: vertices of the polygon, fingers,
edge combinations (and so candidates), digits and decimal exponent of one input number, bytes of
one input file. The command line builds one :class:`Limits` from its ``--max-...`` options and
hands it to the parsers, the loaders and :func:`exactgrasp.analyze`; the library's defaults are
``Limits()``. It lives first in the core because the core's parsers (numbers, polygon) and the
analysis read it; it holds integers only.
"""

from __future__ import annotations

from dataclasses import dataclass, fields

from exactgrasp.errors import InputError, shown

__all__ = ["Limits", "DEFAULT_LIMITS", "MAX_DIGITS", "MAX_EXPONENT", "MAX_FILE_BYTES",
           "MAX_VERTICES", "MAX_FINGERS", "MAX_COMBINATIONS", "MAX_MEMORY"]

#: Largest number of digits accepted in one input number (numerator or denominator).
MAX_DIGITS = 200
#: Largest absolute decimal exponent accepted in an input such as "1e-9".
MAX_EXPONENT = 200
#: Largest input file accepted, in bytes.
MAX_FILE_BYTES = 1_000_000
#: Largest number of polygon vertices.
MAX_VERTICES = 64
#: Largest number of fingers.
MAX_FINGERS = 6
#: Largest number of edge combinations analysed when no limit is given (see Limits).
MAX_COMBINATIONS = 500
#: Largest estimated peak memory of one analysis, in megabytes (analysis.check_work): well
#: within the project's 2-core, 24 GiB machines, and within a laptop's free memory.
MAX_MEMORY = 2000


@dataclass(frozen=True)
class Limits:
    """The seven size limits (``--max-digits``, ``--max-exponent``, ``--max-file-bytes``,
    ``--max-vertices``, ``--max-fingers``, ``--max-combinations``, ``--max-memory``), each a
    positive integer.

    ``max_combinations`` None is the default: MAX_COMBINATIONS and, beside it, the analysis's
    CPU-time estimate (analysis.check_work); a number given lifts the estimate.

    ``max_digits`` counts the digits of a number as written: an integer's, p's and q's of
    "p/q", a decimal's mantissa (leading zeros are no digits of its size); ``max_exponent``
    bounds a decimal's exponent on its own. So each limit is reachable at the defaults
    ("1e200" is read: one digit, exponent 200, although 10^200 has 201 digits), and the value
    of a decimal has at most max_digits + max_exponent digits (numbers.exact).

    ``max_memory`` (megabytes) bounds the analysis's estimated peak memory, whatever the
    combination limit (workload.estimate_work).

    Example:
        >>> from exactgrasp import Limits
        >>> Limits().max_fingers, Limits(max_combinations=2000).max_combinations
        (6, 2000)
        >>> Limits(max_digits=0)
        Traceback (most recent call last):
        ...
        exactgrasp.errors.InputError: --max-digits: 0 is not a positive limit
    """

    max_digits: int = MAX_DIGITS
    max_exponent: int = MAX_EXPONENT
    max_file_bytes: int = MAX_FILE_BYTES
    max_vertices: int = MAX_VERTICES
    max_fingers: int = MAX_FINGERS
    max_combinations: int | None = None
    max_memory: int = MAX_MEMORY

    def __post_init__(self) -> None:
        # in field order, so the first bad option named is the first of the list above
        for f in fields(self):
            v = getattr(self, f.name)
            if v is None and f.name == "max_combinations":
                continue
            if isinstance(v, bool) or not isinstance(v, int) or v < 1:
                raise InputError(f"--{f.name.replace('_', '-')}: {shown(v)} is not a positive "
                                 f"limit")


#: The library's defaults.
DEFAULT_LIMITS = Limits()
