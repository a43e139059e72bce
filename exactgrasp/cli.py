"""The ``exactgrasp`` command (also ``python -m exactgrasp``).

    exactgrasp analyze FILE [--fingers N] [--edges 1,2,4] [--mu M] [--format table|json]
                            [--true-ball]
    exactgrasp paper [--format table|json]
    exactgrasp compare FILE [--fingers N] [--edges 1,2,4] [--mu M] [--tol T] [--format table|json]
    exactgrasp plot FILE [--fingers N] [--edges 1,2,4] [--mu M] --out DIR [--format png|svg]
    exactgrasp golden INPUT... --out DIR [--fingers 2,3,4] [--method lp|paper]

Limits (analyze and golden; each can be raised by its option): --max-vertices (64),
--max-fingers (4), --max-combinations (500), --max-digits (200 digits in one input number),
--max-exponent (200, as in 1e-200), --max-file-bytes (1000000).

Only this module prints or exits. A bad input ends with exit status 2 and one line on stderr.
"""

from __future__ import annotations

import argparse
import contextlib
import shutil
import sys

from exactgrasp.errors import GraspError, InputError

__all__ = ["main"]


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, status 2, no usage dump
        raise InputError(f"usage: {message} (see 'exactgrasp --help')")


def _edges_arg(text: str) -> list[int]:
    try:
        return [int(x) for x in text.split(",") if x.strip()]
    except ValueError:
        raise InputError(f"--edges: {text!r} is not a comma-separated list of edge labels") from None


def _parser() -> argparse.ArgumentParser:
    p = _Parser(prog="exactgrasp", description="Exact analytical grasp planning on polygons.")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")
    a = sub.add_parser("analyze", help="analyse an input file")
    a.add_argument("file")
    a.add_argument("--fingers", type=str, default=None, help="number of fingers (one per edge)")
    a.add_argument("--edges", type=str, default=None, help="only this combination, e.g. 1,2,4")
    a.add_argument("--mu", type=str, default=None, help="friction coefficient for every edge")
    a.add_argument("--format", choices=["table", "json"], default="table")
    a.add_argument("--method", choices=["lp", "paper"], default="lp",
                   help="inscribed balls by the certified LP (default) or the paper's enumeration")
    a.add_argument("--detail", choices=["summary", "pieces", "full"], default="full",
                   help="JSON output: 'full' (default) every piece with its vertices and "
                        "H-representation; 'pieces' each piece's radius, centre and volume; "
                        "'summary' candidates, stable pieces, balls and the ranking only")
    _jobs_option(a)
    a.add_argument("--true-ball", action="store_true",
                   help="also the certified largest ball of the whole GFPR of each candidate "
                        "(it may lie in no single piece)")
    _limit_options(a)
    pp = sub.add_parser("paper", help="the paper's section 5, printed numbers beside exact ones")
    pp.add_argument("--format", choices=["table", "json"], default="table")
    cp = sub.add_parser("compare", help="the float facade against the exact pipeline: errors and "
                                        "combinatorial disagreements")
    cp.add_argument("file")
    cp.add_argument("--fingers", type=str, default=None, help="number of fingers (one per edge)")
    cp.add_argument("--edges", type=str, default=None, help="only this combination, e.g. 1,2,4")
    cp.add_argument("--mu", type=str, default=None, help="friction coefficient for every edge")
    cp.add_argument("--tol", type=str, default=None, help="the float facade's tolerance (1e-9)")
    cp.add_argument("--format", choices=["table", "json"], default="table")
    _jobs_option(cp)
    pl = sub.add_parser("plot", help="draw the object, GFPR, pieces and balls (the paper's Figs. 7-10)")
    pl.add_argument("file")
    pl.add_argument("--fingers", type=str, default=None, help="number of fingers (one per edge)")
    pl.add_argument("--edges", type=str, default=None,
                    help="the combination to draw, e.g. 1,2,4 (default: the best candidate)")
    pl.add_argument("--mu", type=str, default=None, help="friction coefficient for every edge")
    pl.add_argument("--out", required=True, help="directory for the figures (created if needed)")
    pl.add_argument("--format", choices=["png", "svg"], default="png")
    g = sub.add_parser("golden", help="write golden analysis files: one per input and finger "
                                      "count, OUT/<input stem>-<n>f.json")
    g.add_argument("inputs", nargs="+", metavar="INPUT")
    g.add_argument("--out", required=True, help="directory for the files (created if needed)")
    g.add_argument("--fingers", type=str, default="2,3,4",
                   help="finger counts, comma-separated (default 2,3,4; counts above the "
                        "number of edges are skipped); every combination of edges is analysed")
    g.add_argument("--method", choices=["lp", "paper"], default="lp",
                   help="inscribed balls by the certified LP (default) or the paper's enumeration")
    _jobs_option(g)
    _limit_options(g)
    return p


def _jobs_option(a) -> None:
    a.add_argument("--jobs", type=int, default=None, metavar="N",
                   help="worker processes for the candidates (default: the number of cores); "
                        "the output is the same for every N")


def _limit_options(a) -> None:
    from exactgrasp import analysis, inputs, numbers, polygon

    a.add_argument("--max-vertices", type=int, default=None, metavar="N",
                   help=f"largest number of polygon vertices (default {polygon.MAX_VERTICES})")
    a.add_argument("--max-fingers", type=int, default=None, metavar="N",
                   help=f"largest number of fingers (default {analysis.MAX_FINGERS})")
    a.add_argument("--max-combinations", type=int, default=None, metavar="N",
                   help=f"largest number of edge combinations analysed "
                        f"(default {analysis.MAX_COMBINATIONS})")
    a.add_argument("--max-digits", type=int, default=None, metavar="N",
                   help=f"largest number of digits in one input number, numerator or "
                        f"denominator (default {numbers.MAX_DIGITS})")
    a.add_argument("--max-exponent", type=int, default=None, metavar="N",
                   help=f"largest decimal exponent in an input number such as 1e-9 "
                        f"(default {numbers.MAX_EXPONENT})")
    a.add_argument("--max-file-bytes", type=int, default=None, metavar="N",
                   help=f"largest input file (default {inputs.MAX_FILE_BYTES})")


@contextlib.contextmanager
def _limits(args):
    """Raise the module-level size limits for this command only (restored afterwards)."""
    from exactgrasp import inputs, numbers

    saved = []
    for opt, mod, name in (("max_digits", numbers, "MAX_DIGITS"),
                           ("max_exponent", numbers, "MAX_EXPONENT"),
                           ("max_file_bytes", inputs, "MAX_FILE_BYTES")):
        v = getattr(args, opt, None)
        if v is not None:
            if v < 1:
                raise InputError(f"--{opt.replace('_', '-')}: {v} is not a positive limit")
            saved.append((mod, name, getattr(mod, name)))
            setattr(mod, name, v)
    for opt in ("max_vertices", "max_fingers", "max_combinations"):
        v = getattr(args, opt, None)
        if v is not None and v < 1:
            raise InputError(f"--{opt.replace('_', '-')}: {v} is not a positive limit")
    # Input numbers are length-checked before int() (MAX_DIGITS), so Python's guard against
    # slow int <-> str conversions is not needed; it would only turn a long exact result into a
    # ValueError.
    old_int = sys.get_int_max_str_digits()
    sys.set_int_max_str_digits(0)
    try:
        yield
    finally:
        sys.set_int_max_str_digits(old_int)
        for mod, name, v in reversed(saved):
            setattr(mod, name, v)


def _golden(args) -> str:
    from exactgrasp import golden

    try:
        fingers = [int(x) for x in args.fingers.split(",") if x.strip()]
    except ValueError:
        raise InputError(f"--fingers: {args.fingers!r} is not a comma-separated list of "
                         f"finger counts") from None
    if not fingers:
        raise InputError("--fingers: no finger count given")
    done = golden.write_golden(args.inputs, args.out, fingers, method=args.method,
                               jobs=_jobs(args),
                               max_vertices=args.max_vertices,
                               max_combinations=args.max_combinations,
                               max_fingers=args.max_fingers)
    lines = []
    for r in done:
        if r.path is None:
            lines.append(f"skipped {r.input} at {r.fingers} fingers: {r.skipped}")
        else:
            lines.append(f"wrote {r.path} ({r.seconds:.2f} s)")
    return "\n".join(lines) + "\n"


def _problem(args, max_vertices=None):
    """The input file with the command line's --mu, --fingers and --edges applied.

    --edges on the command line also sets the number of fingers, unless --fingers is given.
    """
    from exactgrasp import inputs, polygon
    from exactgrasp.friction import friction_coefficients
    from exactgrasp.numbers import exact

    prob = inputs.load_problem(args.file, max_vertices=max_vertices or polygon.MAX_VERTICES)
    mus = prob.mus
    if args.mu is not None:
        mus = friction_coefficients(args.mu, len(prob.polygon.edges), source="--mu")
    fingers = prob.fingers
    if args.fingers is not None:
        f = exact(args.fingers, "--fingers")
        if f.denominator != 1:
            raise InputError(f"--fingers: {args.fingers} is not a whole number")
        fingers = int(f)
    edges = prob.edges
    if args.edges is not None:
        edges = tuple(_edges_arg(args.edges))
        if args.fingers is None:
            fingers = len(edges)
    if fingers is None and edges:
        fingers = len(edges)
    if fingers is None:
        raise InputError(f"{args.file}: no 'fingers' given (add it to the file or use --fingers)")
    return prob, mus, fingers, edges


def _run(args, prob, mus, fingers, edges, **kw):
    """analysis.analyze, with errors about fingers and edges naming the file."""
    from exactgrasp import analysis

    try:
        return analysis.analyze(prob.polygon, mus, fingers, edges, **kw)
    except InputError as e:
        if str(e).startswith(args.file):
            raise
        raise type(e)(f"{args.file}: {e}") from None


def _analyze(args) -> str:
    from exactgrasp import analysis, report

    prob, mus, fingers, edges = _problem(args, args.max_vertices)
    with _progress() as progress:
        if progress is not None:
            progress.total = _combinations(prob, fingers, edges)
        res = _run(args, prob, mus, fingers, edges, method=args.method,
                   max_combinations=args.max_combinations,
                   max_fingers=args.max_fingers or analysis.MAX_FINGERS,
                   jobs=_jobs(args), progress=progress)
    if args.true_ball:
        from exactgrasp import trueball

        for c in res.candidates:
            if c.graspable and c.pieces:
                c.gfpr_ball = trueball.candidate_true_ball(c)
    if args.format == "json":
        return report.analysis_json_chunks(res, detail=args.detail)
    return report.analysis_table(res, name=prob.name)


def _jobs(args) -> int:
    from exactgrasp import analysis

    if getattr(args, "jobs", None) is None:
        return analysis.default_jobs()
    if args.jobs < 1:
        raise InputError(f"--jobs: {args.jobs} is not a positive number of processes")
    return args.jobs


@contextlib.contextmanager
def _progress():
    """A progress bar on stderr (tqdm) when stderr is a terminal; nothing otherwise, so that
    scripts, pipes and golden files see no difference. Yields the per-candidate callback."""
    if not sys.stderr.isatty():
        yield None
        return
    import os

    from tqdm import tqdm

    try:
        width, height = os.get_terminal_size(sys.stderr.fileno())
    except OSError:
        width = height = 0
    # a terminal of unknown size reports 0 x 0, and tqdm hides bars below the last row
    bar = tqdm(desc="candidates", unit="cand", file=sys.stderr, leave=False,
               ncols=width or 80, nrows=height or 24)
    pieces = [0]

    def tick(cand):
        if bar.total is None and tick.total:
            bar.total = tick.total
        pieces[0] += len(cand.pieces)
        bar.update(1)
        bar.set_postfix(pieces=pieces[0], refresh=False)

    tick.total = None
    try:
        yield tick
    finally:
        bar.close()


def _combinations(prob, fingers, edges) -> int | None:
    import math

    if edges is not None:
        return 1
    n = len(prob.polygon.edges)
    return math.comb(n, fingers) if isinstance(fingers, int) and 0 <= fingers <= n else None


def _plot(args) -> str:
    from exactgrasp import plot

    prob, mus, fingers, edges = _problem(args)
    res = _run(args, prob, mus, fingers, edges)
    cand = res.best
    why = "the best candidate" if edges is None else "the chosen edges"
    if cand is None:  # nothing with a Stable GFPR: draw what there is
        cand = next((c for c in res.candidates if c.graspable), res.candidates[0])
        why = "no candidate has a full-dimensional piece"
    written = plot.write_figures(prob.polygon, cand, args.out, plot.file_stem(args.file, cand),
                                 args.format, name=prob.name)
    lines = [f"candidate {'-'.join(str(x) for x in cand.labels)} ({why})"]
    lines += [f"wrote {path}: {what}" for path, what in written]
    if cand.graspable and len(cand.edges) > 3:
        lines.append(f"(regions are drawn for 2 and 3 fingers only; {len(cand.edges)} fingers "
                     f"give a {len(cand.edges)}-dimensional region)")
    return "\n".join(lines) + "\n"


def _compare(args) -> str:
    from exactgrasp import compare

    tol = compare.DEFAULT_TOL
    if args.tol is not None:
        try:
            tol = float(args.tol)
        except ValueError:
            raise InputError(f"--tol: {args.tol!r} is not a number") from None
        if not tol >= 0 or tol == float("inf"):
            raise InputError(f"--tol: {args.tol} is not a finite number >= 0")
    edges = None if args.edges is None else _edges_arg(args.edges)
    c = compare.compare_file(args.file, fingers=args.fingers, edges=edges, mu=args.mu, tol=tol,
                             jobs=_jobs(args))
    if args.format == "json":
        return compare.comparison_json(c)
    return compare.comparison_table(c, args.file)


def _paper(args) -> str:
    from exactgrasp import paper

    return paper.paper_json() if args.format == "json" else paper.paper_table()


def main(argv: list[str] | None = None) -> int:
    try:
        args = _parser().parse_args(argv)
        with _limits(args):
            if args.command == "golden":
                text = _golden(args)
            elif args.command == "analyze":
                text = _analyze(args)
            elif args.command == "paper":
                text = _paper(args)
            elif args.command == "compare":
                text = _compare(args)
            elif args.command == "plot":
                text = _plot(args)
            else:
                _parser().print_help()
                return 2
            if not isinstance(text, str):
                text = _spool(text)
    except GraspError as e:
        print(f"exactgrasp: {_one_line(str(e))}", file=sys.stderr)
        return 2
    except RecursionError:
        print("exactgrasp: the input is nested too deeply", file=sys.stderr)
        return 2
    if isinstance(text, str):
        sys.stdout.write(text)
    else:
        shutil.copyfileobj(text, sys.stdout)
    return 0


def _spool(chunks):
    """Collect a large output (JSON chunks, one candidate each) in a temporary file that stays
    in memory up to 64 MB: the whole text is made before anything is written, so an error
    leaves no partial output, and memory stays bounded."""
    import tempfile

    buf = tempfile.SpooledTemporaryFile(max_size=64 << 20, mode="w+", encoding="utf-8",
                                        newline="")
    for chunk in chunks:
        buf.write(chunk)
    buf.seek(0)
    return buf


#: Longest error message printed (a message may quote a value from the input).
MAX_MESSAGE = 1000


def _one_line(msg: str) -> str:
    """The message as one printable line: line breaks and other unprintable characters from
    quoted input escaped (``\\n``), at most MAX_MESSAGE characters."""
    out = "".join(c if c.isprintable() else c.encode("unicode_escape").decode("ascii")
                  for c in msg)
    return out if len(out) <= MAX_MESSAGE else out[:MAX_MESSAGE] + "..."
