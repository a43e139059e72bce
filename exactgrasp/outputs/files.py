"""Written files, each whole or not at all.

Every file a command writes (golden files, the corpus and its manifest, figures, the page)
goes through :func:`write_atomic` or :func:`stage` and :func:`commit`: it is written under a
temporary name in its own directory and renamed into place only when complete, so a reader,
a full disk, an error or an interruption at any point leaves the old file or the whole new
one, never a part.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import BinaryIO, Callable, Union

from exactgrasp.errors import InputError

__all__ = ["write_atomic", "stage", "commit", "Data"]

#: What a file receives: text (UTF-8, ``\n`` line ends), bytes, or a function writing into
#: the open binary file (a figure's ``savefig``).
Data = Union[str, bytes, Callable[[BinaryIO], None]]


def _cannot(target: Path, e: OSError) -> InputError:
    return InputError(f"--out: cannot write {target} ({e.strerror or e})")


def stage(target: str | Path, data: Data) -> Path:
    """Write ``data`` completely under a temporary name beside ``target`` (a dot file ending
    in ``.partial``) and return that name; :func:`commit` gives it the name ``target``.
    Whatever fails on the way (an OSError, which becomes an InputError naming ``target``, or
    any other exception, re-raised) removes the temporary file.

    Args:
        target: the file's final name; its directory must exist.
        data: text (written as UTF-8), bytes, or a function writing into the open binary
            file.

    Returns:
        The temporary file's path, for :func:`commit`.

    Raises:
        InputError: the file cannot be written (its message names ``target``).

    Example:
        >>> import os, tempfile
        >>> from pathlib import Path
        >>> with tempfile.TemporaryDirectory() as tmp:
        ...     part = stage(Path(tmp, "a.txt"), b"xy")
        ...     print(part.name.endswith(".partial"), os.listdir(tmp) == [part.name])
        True True
    """
    target = Path(target)
    part = target.with_name(f".{target.name}.{os.getpid()}.partial")
    try:
        # 0o666: the new file gets the permissions the umask gives any other new file
        fd = os.open(part, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o666)
    except OSError as e:
        raise _cannot(target, e) from None
    try:
        with open(fd, "wb") as f:
            if isinstance(data, str):
                f.write(data.encode("utf-8"))
            elif isinstance(data, (bytes, bytearray, memoryview)):
                f.write(data)
            else:
                data(f)
            f.flush()
            os.fsync(f.fileno())  # the bytes on disk before the name: no empty file after a crash
    except OSError as e:
        part.unlink(missing_ok=True)
        raise _cannot(target, e) from None
    except BaseException:
        part.unlink(missing_ok=True)
        raise
    return part


def commit(part: Path, target: str | Path) -> Path:
    """Rename the staged file ``part`` (from :func:`stage`) to ``target``, replacing any file
    of that name in one step; the temporary file is removed if that fails.

    Args:
        part: the temporary file :func:`stage` returned.
        target: the final name.

    Returns:
        ``target`` as a Path.

    Raises:
        InputError: the rename fails (its message names ``target``).

    Example:
        >>> import tempfile
        >>> from pathlib import Path
        >>> with tempfile.TemporaryDirectory() as tmp:
        ...     target = Path(tmp, "a.txt")
        ...     print(commit(stage(target, "hello\\n"), target).read_text(), end="")
        hello
    """
    target = Path(target)
    try:
        os.replace(part, target)
    except OSError as e:
        part.unlink(missing_ok=True)
        raise _cannot(target, e) from None
    return target


def write_atomic(target: str | Path, data: Data) -> Path:
    """Write ``data`` to ``target`` under a temporary name in the same directory, then rename
    it: the old file or the whole new one, never a part. Text is written as UTF-8 with its
    ``\\n`` line ends as they are. An OSError becomes an InputError naming ``target``.

    Args:
        target: the file to write; its directory must exist.
        data: text, bytes, or a function writing into the open binary file.

    Returns:
        ``target`` as a Path.

    Raises:
        InputError: the file cannot be written, e.g. its directory does not exist.

    Example:
        >>> import tempfile
        >>> from pathlib import Path
        >>> with tempfile.TemporaryDirectory() as tmp:
        ...     print(write_atomic(Path(tmp, "a.txt"), "hello\\n").read_text(), end="")
        hello
    """
    return commit(stage(target, data), target)
