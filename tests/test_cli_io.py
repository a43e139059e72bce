"""The command's input and output channels: hostile sources (devices, pipes, large
standard input) are read at most up to the limit, under a memory limit and a timeout; ``-`` is
standard input; a UTF-8 byte-order mark is accepted; Ctrl-C, a full disk and a closed pipe end
with one line (or none) and the documented exit status, never a traceback.

Every case runs the real command in a subprocess.
"""

from __future__ import annotations

import json
import os
import resource
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
PAPER = ROOT / "examples" / "paper.json"
BIN = Path(sys.executable).parent / "exactgrasp"
CMD = [str(BIN)] if BIN.exists() else [sys.executable, "-m", "exactgrasp"]
#: Address-space limit of the hostile runs: a normal run needs under 500 MB (measured).
MEMORY = 1 << 30


def _limited():
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY, MEMORY))


def run(*args, input=None, timeout=60, **kw):
    return subprocess.run(CMD + [str(a) for a in args], input=input, capture_output=True,
                          timeout=timeout, preexec_fn=_limited, cwd=ROOT, **kw)


def one_line(r, code=2) -> str:
    err = r.stderr.decode() if isinstance(r.stderr, bytes) else r.stderr
    assert r.returncode == code, (r.returncode, err[-500:])
    assert "Traceback" not in err
    assert err.count("\n") == 1 and err.startswith("exactgrasp: "), err[-500:]
    return err.rstrip("\n")


# ------------------------------------------------------------------ hostile sources

@pytest.mark.parametrize("device", ["/dev/zero", "/dev/urandom"])
def test_endless_device_is_refused_at_the_limit(device):
    t0 = time.monotonic()
    r = run("analyze", device)
    assert one_line(r) == f"exactgrasp: {device}: more than 1000000 bytes (raise the limit " \
                          f"with --max-file-bytes)"
    assert r.stdout == b""
    assert time.monotonic() - t0 < 30


@pytest.mark.parametrize("name", ["-", "/dev/stdin"])
def test_large_standard_input_is_refused(name):
    big = b'{"vertices": [[0, 0], [1, 0], [0, 1]], "mu": 1, "name": "' + b"x" * 20_000_000 + b'"}'
    r = run("analyze", name, input=big)
    shown = "<stdin>" if name == "-" else name
    assert one_line(r) == f"exactgrasp: {shown}: more than 1000000 bytes (raise the limit " \
                          f"with --max-file-bytes)"


def test_regular_file_over_the_limit_names_its_size(tmp_path):
    f = tmp_path / "big.json"
    f.write_bytes(b" " * 2_000_000)
    assert one_line(run("analyze", f)) == (
        f"exactgrasp: {f}: the file has 2000000 bytes, more than 1000000 (raise the limit "
        f"with --max-file-bytes)")


def test_max_file_bytes_applies_to_standard_input():
    text = PAPER.read_bytes()
    r = run("analyze", "-", "--max-file-bytes", len(text) - 1, input=text)
    assert f"<stdin>: more than {len(text) - 1} bytes" in one_line(r)
    r = run("analyze", "-", "--max-file-bytes", len(text), "--format", "json", input=text)
    assert r.returncode == 0, r.stderr


# ------------------------------------------------------------------ '-' is standard input

def test_dash_is_standard_input_for_analyze():
    by_file = run("analyze", PAPER, "--format", "json")
    by_stdin = run("analyze", "-", "--format", "json", input=PAPER.read_bytes())
    assert by_file.returncode == by_stdin.returncode == 0
    assert by_stdin.stdout == by_file.stdout


@pytest.mark.float_rounding
def test_dash_is_standard_input_for_compare_plot_and_golden(tmp_path):
    text = PAPER.read_bytes()
    r = run("compare", "-", "--edges", "1,2,4", "--format", "json", input=text)
    assert r.returncode == 0 and json.loads(r.stdout)["disagreements"] == []
    r = run("plot", "-", "--edges", "1,3", "--out", tmp_path / "p", input=text)
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "p" / "stdin_1-3_region.png").exists()
    r = run("golden", "-", "--fingers", "2", "--out", tmp_path / "g", input=text)
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "g" / "stdin-2f.json").read_bytes() == (
        ROOT / "tests" / "golden" / "paper-2f.json").read_bytes()


def test_empty_standard_input():
    assert one_line(run("analyze", "-", input=b"")) == "exactgrasp: <stdin>: the file is empty"


def test_utf8_byte_order_mark_is_accepted(tmp_path):
    f = tmp_path / "bom.json"
    f.write_bytes(b"\xef\xbb\xbf" + PAPER.read_bytes())
    r = run("analyze", f, "--format", "json")
    assert r.returncode == 0, r.stderr
    assert r.stdout == run("analyze", PAPER, "--format", "json").stdout
    # only at the start: a second one is not JSON whitespace
    f.write_bytes(b"\xef\xbb\xbf\xef\xbb\xbf" + PAPER.read_bytes())
    assert "invalid JSON" in one_line(run("analyze", f))


# ------------------------------------------------------------------ signals and output errors

def _under_way(pid: int) -> bool:
    """Past its imports (which take well under a second of CPU): 1.5 s of CPU used, or worker
    processes started (--jobs)."""
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    cpu = (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")  # utime + stime
    children = Path(f"/proc/{pid}/task/{pid}/children").read_text().split()
    return cpu >= 1.5 or bool(children)


@pytest.mark.parametrize("jobs", ["1", "2"])
def test_ctrl_c_is_one_line_and_exit_130(jobs):
    # a 4-finger analysis of the hexagon by the paper's enumeration takes minutes; Ctrl-C in a
    # terminal signals the whole process group (the workers of --jobs too); it must end at once
    p = subprocess.Popen(CMD + ["analyze", "examples/hexagon.json", "--fingers", "4",
                                "--method", "paper", "--jobs", jobs],
                         cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         preexec_fn=_limited, start_new_session=True)
    try:
        deadline = time.monotonic() + 60
        while not _under_way(p.pid) and time.monotonic() < deadline:
            time.sleep(0.1)
        time.sleep(0.5)
        assert p.poll() is None, "finished before it was interrupted"
        os.killpg(p.pid, signal.SIGINT)
        t0 = time.monotonic()
        out, err = p.communicate(timeout=60)
        took = time.monotonic() - t0
    finally:
        if p.poll() is None:
            os.killpg(p.pid, signal.SIGKILL)
            p.wait()
    assert (p.returncode, out, err) == (130, b"", b"exactgrasp: interrupted\n")
    assert took < 10  # the pool's queued candidates are not run first


def test_full_disk_is_one_line_and_exit_2():
    with open("/dev/full", "w") as full:
        r = subprocess.run(CMD + ["analyze", str(PAPER)], stdout=full, stderr=subprocess.PIPE,
                           text=True, timeout=60, cwd=ROOT)
    assert one_line(r) == "exactgrasp: cannot write the output (No space left on device)"


def test_closed_pipe_is_quiet():
    p = subprocess.Popen(CMD + ["analyze", str(PAPER), "--format", "json"], cwd=ROOT,
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    p.stdout.close()  # the reader went away, like `| head -0`
    err = p.stderr.read()
    p.wait(timeout=60)
    assert (p.returncode, err) == (141, b"")


# ------------------------------------------------------------------ closed streams

def _closing(*fds):
    """preexec_fn: the memory limit, and the descriptors closed as by the shell's ``2>&-``."""
    def pre():
        _limited()
        for fd in fds:
            os.close(fd)
    return pre


def _expected_table() -> bytes:
    r = run("analyze", PAPER, "--edges", "1,2,4")
    assert r.returncode == 0 and r.stderr == b""
    return r.stdout


@pytest.mark.parametrize("jobs", ["1", "2"])
def test_closed_stderr_still_gives_the_result(jobs):
    r = subprocess.run(CMD + ["analyze", str(PAPER), "--fingers", "3", "--jobs", jobs],
                       stdout=subprocess.PIPE, preexec_fn=_closing(2), cwd=ROOT, timeout=120)
    assert r.returncode == 0
    assert r.stdout == run("analyze", PAPER, "--fingers", "3").stdout
    assert r.stdout.startswith(b"exactgrasp analysis: 4 vertices")


def test_closed_stderr_error_is_not_written_to_stdout():
    r = subprocess.run(CMD + ["analyze", str(PAPER), "--edges", "1,9"],
                       stdout=subprocess.PIPE, preexec_fn=_closing(2), cwd=ROOT, timeout=60)
    assert (r.returncode, r.stdout) == (2, b"")


@pytest.mark.parametrize("command", [["analyze", str(PAPER), "--edges", "1,2,4"],
                                     ["compare", str(PAPER), "--edges", "1,2,4"],
                                     ["paper"]])
def test_closed_stdout_is_one_line_when_the_result_has_nowhere_to_go(command):
    r = subprocess.run(CMD + command, stderr=subprocess.PIPE, preexec_fn=_closing(1), cwd=ROOT,
                       timeout=60)
    assert one_line(r) == (f"exactgrasp: {command[0]}: standard output is closed: the result "
                           f"has nowhere to go")
    both = subprocess.run(CMD + command, preexec_fn=_closing(1, 2), cwd=ROOT, timeout=60)
    assert both.returncode == 2


def test_closed_stdout_files_are_still_written(tmp_path):
    r = subprocess.run(CMD + ["golden", str(PAPER), "--fingers", "3", "--out", str(tmp_path)],
                       stderr=subprocess.PIPE, preexec_fn=_closing(1), cwd=ROOT, timeout=120)
    assert (r.returncode, r.stderr) == (0, b"")
    written = json.loads((tmp_path / "paper-3f.json").read_text())
    assert [c["edges"] for c in written["candidates"]] == [[1, 2, 3], [1, 2, 4], [1, 3, 4],
                                                           [2, 3, 4]]


def test_closed_stderr_and_stdout_page_is_written(tmp_path):
    pytest.importorskip("plotly")
    r = subprocess.run(CMD + ["html", str(PAPER), "--edges", "1,2,4", "--out", str(tmp_path)],
                       preexec_fn=_closing(1, 2), cwd=ROOT, timeout=120)
    assert r.returncode == 0
    page = (tmp_path / "paper_1-2-4.html").read_text(encoding="utf-8")
    assert page.startswith("<!DOCTYPE html>") and page.rstrip().endswith("</html>")


def test_shell_closed_stderr_redirect(tmp_path):
    """The shell's own spelling, ``2>&- > out.txt``."""
    out = tmp_path / "out.txt"
    cmd = " ".join(f"'{c}'" for c in CMD)
    r = subprocess.run(["sh", "-c", f"{cmd} analyze '{PAPER}' --edges 1,2,4 2>&- > '{out}'"],
                       cwd=ROOT, timeout=60, capture_output=True)
    assert (r.returncode, r.stdout, r.stderr) == (0, b"", b"")
    assert out.read_bytes() == _expected_table()


def test_reader_leaving_mid_output_is_quiet():
    """``exactgrasp analyze ... | head -1``: the reader takes a line and goes away."""
    p = subprocess.Popen(CMD + ["analyze", "examples/hexagon.json", "--fingers", "3",
                                "--format", "json"], cwd=ROOT, stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, preexec_fn=_limited)
    first = p.stdout.readline()
    p.stdout.close()
    err = p.stderr.read()
    p.wait(timeout=120)
    assert first == b"{\n"
    assert (p.returncode, err) == (141, b"")
