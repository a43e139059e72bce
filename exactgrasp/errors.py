"""The exactgrasp exception hierarchy.

Every error a user can cause is an :class:`InputError` whose message names the offending file,
vertex, edge or value; the CLI prints it as one line and exits with status 2.
"""

__all__ = ["GraspError", "InputError", "InputTypeError", "DegenerateError", "LimitError", "TaskError",
           "shown"]


class GraspError(Exception):
    """Base class of every exception raised on purpose by exactgrasp."""


class InputError(GraspError, ValueError):
    """Bad input: polygon, friction, fingers, edges, a value or a file."""


class InputTypeError(InputError, TypeError):
    """An argument of a type that cannot be taken (a float or None where an exact number is
    needed): an InputError that is also the TypeError Python's own functions raise."""


class DegenerateError(InputError):
    """The input is well formed but geometrically degenerate (zero area, zero-length edge...)."""


class LimitError(InputError):
    """The input is valid but exceeds a documented work limit (raise it with an option)."""


class TaskError(GraspError):
    """Work sent to a Dask cluster failed for good (its workers died more often than the
    scheduler allows, or it raised there); the message names the candidate."""


def shown(value: object, width: int = 60, *, as_str: bool = False) -> str:
    """``repr(value)`` (``str`` with ``as_str``) for a message, at most ``width`` characters;
    an integer beyond Python's int-to-str limit (which would raise ValueError) by its size, a
    structure nested too deeply to print by its type."""
    try:
        text = str(value) if as_str else repr(value)
    except ValueError:
        if isinstance(value, int):
            return f"an integer of about {int(value.bit_length() * 0.30103) + 1} digits"
        return f"a {type(value).__name__} too large to print"
    except RecursionError:
        return f"a {type(value).__name__} nested too deeply"
    return text if len(text) <= width else text[:width - 3] + "..."
