"""The exactgrasp exception hierarchy.

Every error a user can cause is an :class:`InputError` whose message names the offending file,
vertex, edge or value; the CLI prints it as one line and exits with status 2.
"""

__all__ = ["GraspError", "InputError", "DegenerateError", "LimitError"]


class GraspError(Exception):
    """Base class of every exception raised on purpose by exactgrasp."""


class InputError(GraspError, ValueError):
    """Bad input: polygon, friction, fingers, edges, a value or a file."""


class DegenerateError(InputError):
    """The input is well formed but geometrically degenerate (zero area, zero-length edge...)."""


class LimitError(InputError):
    """The input is valid but exceeds a documented work limit (raise it with an option)."""
