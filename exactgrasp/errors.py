"""The exactgrasp exception hierarchy.

Every error a user can cause is an :class:`InputError` whose message names the offending file,
vertex, edge or value; the CLI prints it as one line and exits with status 2.
"""

__all__ = ["GraspError", "InputError", "InputTypeError", "DegenerateError", "LimitError", "TaskError",
           "shown"]


class GraspError(Exception):
    """Base class of every exception raised on purpose by exactgrasp.

    Example:
        >>> from exactgrasp import GraspError, exact
        >>> try:
        ...     exact("one half")
        ... except GraspError as e:
        ...     print(type(e).__name__, e)
        InputError value: 'one half' is not a number (expected an integer, 'p/q' or a decimal)
    """


class InputError(GraspError, ValueError):
    """Bad input: polygon, friction, fingers, edges, a value or a file.

    It is also a ValueError, so code that catches ValueError catches it.

    Example:
        >>> from exactgrasp import InputError, friction_coefficients
        >>> try:
        ...     friction_coefficients(["1/2", "1/3"], 3)
        ... except InputError as e:
        ...     print(e)
        mu: a list of friction coefficients needs one value per edge (3), got 2
    """


class InputTypeError(InputError, TypeError):
    """An argument of a type that cannot be taken (a float or None where an exact number is
    needed): an InputError that is also the TypeError Python's own functions raise.

    Example:
        >>> from exactgrasp import InputError, parse_problem
        >>> try:
        ...     parse_problem(None)
        ... except TypeError as e:
        ...     print(type(e).__name__, isinstance(e, InputError), e)
        InputTypeError True input: the text None is not a string
    """


class DegenerateError(InputError):
    """The input is well formed but geometrically degenerate (zero area, zero-length edge...).

    Example:
        >>> from exactgrasp import DegenerateError, make_polygon
        >>> try:
        ...     make_polygon([[0, 0], [1, 1], [2, 2]])
        ... except DegenerateError as e:
        ...     print(e)
        polygon: the polygon has zero area (all 3 vertices lie on one line)
    """


class LimitError(InputError):
    """The input is valid but exceeds a documented work limit (raise it with an option).

    Example:
        >>> from exactgrasp import Limits, LimitError, analyze, friction_coefficients
        >>> from exactgrasp import make_polygon
        >>> square = make_polygon([[0, 0], [1, 0], [1, 1], [0, 1]])
        >>> try:
        ...     analyze(square, friction_coefficients(0, 4), 3, limits=Limits(max_fingers=2))
        ... except LimitError as e:
        ...     print(e)
        fingers: 3 exceeds the limit of 2 (raise it with --max-fingers)
    """


class TaskError(GraspError):
    """Work sent to a Dask cluster failed for good (its workers died more often than the
    scheduler allows, or it raised there); the message names the candidate.

    It is not an InputError: the input was fine, the cluster was not.

    Example:
        >>> from exactgrasp.errors import GraspError, InputError, TaskError
        >>> issubclass(TaskError, GraspError), issubclass(TaskError, InputError)
        (True, False)
    """


def shown(value: object, width: int = 60, *, as_str: bool = False) -> str:
    """``repr(value)`` (``str`` with ``as_str``) for a message, at most ``width`` characters;
    an integer beyond Python's int-to-str limit (which would raise ValueError) by its size, a
    structure nested too deeply to print by its type.

    Args:
        value: the value a message quotes.
        width: the most characters returned; a longer text is cut and ends in "...".
        as_str: quote ``str(value)`` instead of ``repr(value)``.

    Returns:
        The text for the message.

    Example:
        >>> from exactgrasp.errors import shown
        >>> shown("one half"), shown("one half", as_str=True), shown(list(range(50)), 20)
        ("'one half'", 'one half', '[0, 1, 2, 3, 4, 5...')
    """

    try:
        text = str(value) if as_str else repr(value)
    except ValueError:
        if isinstance(value, int):
            return f"an integer of about {int(value.bit_length() * 0.30103) + 1} digits"
        return f"a {type(value).__name__} too large to print"
    except RecursionError:
        return f"a {type(value).__name__} nested too deeply"
    return text if len(text) <= width else text[:width - 3] + "..."
