"""`--help` states every exit status a command can end with."""

from __future__ import annotations

import contextlib
import io

import pytest

from exactgrasp.cli import main


def _help(*argv: str) -> str:
    out = io.StringIO()
    with contextlib.redirect_stdout(out), pytest.raises(SystemExit) as e:
        main([*argv, "--help"])
    assert e.value.code == 0
    return " ".join(out.getvalue().split())


def test_top_level_help_names_exit_status_1():
    text = _help()
    assert "1 a check found a failure (verify, compare) or tasks did not finish (corpus, golden " \
           "--scheduler)" in text


@pytest.mark.parametrize("command", ["golden", "corpus", "verify"])
def test_commands_that_can_exit_1_say_so(command):
    text = _help(command)
    assert "exit status: 0" in text and " 1 " in text.split("exit status:")[1]


def test_analyze_help_has_no_exit_status_1():
    text = _help("analyze")
    assert "exit status: 0 done; 2 bad input" in text
