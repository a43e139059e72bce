"""The ``exactgrasp`` command (also ``python -m exactgrasp``).

    exactgrasp analyze FILE [--fingers N] [--edges 1,2,4] [--mu M] [--format table|json]
                            [--jobs N | --scheduler ADDRESS]
                            [--method lp|paper] [--true-ball] [--true-icr]
                            [--rank-by ball|icr|epsilon] [--torque-scale RHO]
                            [--epsilon-search] [--engine exact|float [--tol T]]
                            [--certificates] [limit options]
    exactgrasp paper [--format table|json]
    exactgrasp compare FILE [--fingers N] [--edges 1,2,4] [--mu M] [--tol T] [--format table|json]
                            [--jobs N | --scheduler ADDRESS] [limit options]
    exactgrasp plot FILE [--fingers N] [--edges 1,2,4] [--mu M] --out DIR [--format png|svg]
                         [limit options]
    exactgrasp html FILE [--fingers N] [--edges 1,2,4] [--mu M] --out DIR [--true-icr]
                         [limit options]
    exactgrasp golden INPUT... --out DIR [--fingers 2,3,4] [--method lp|paper] [--jobs N]
                              [--certificates] [--scheduler ADDRESS] [--task-timeout S]
                              [limit options]
    exactgrasp corpus --count N --seed S --out DIR [--fingers 2,3,4] [--kinds K,...]
                      [--max-pieces P] [--jobs N | --scheduler ADDRESS] [--task-timeout S]
                      [limit options]
    exactgrasp verify GOLDEN THEIRS [--rtol R] [--atol A] [--format table|json|junit]
    exactgrasp verify --schema-only THEIRS
    exactgrasp --version

FILE ``-`` is standard input. The command line overrides the file (inputs.resolve: --edges sets
the combination and so the number of fingers; --fingers N drops the file's edges unless they name
N edges; with neither in the file nor on the command line, 3 fingers).

Limits (each can be raised by its option; limits.Limits): --max-vertices (64), --max-fingers (6),
--max-combinations (500), --max-memory (2000 megabytes of estimated peak memory), --max-digits
(200 digits in one input number), --max-exponent (200, as in 1e-200), --max-file-bytes (1000000;
at most that many bytes plus one are read from any source).

Only this module prints or exits. Exit status: 0 done; 1 (corpus, golden --scheduler) some
task failed or timed out (recorded in the manifest), (verify) something failed, (compare)
exact and float disagree; 2 bad input, bad usage or output that
cannot be written, or (analyze, compare --scheduler) a candidate that failed on the cluster
(one line on stderr); 130 interrupted (Ctrl-C, one line); 141 the reader of
the output went away (a closed pipe; no message, as for a tool stopped by SIGPIPE).
"""

from __future__ import annotations

import argparse
import contextlib
import os
import re
import shutil
import sys
import textwrap

from exactgrasp.errors import GraspError, InputError

__all__ = ["main"]


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, status 2, no usage dump
        raise InputError(f"usage: {message} (see 'exactgrasp --help')")

    def add_argument(self, *args, **kwargs):
        if kwargs.get("type") is int:  # every integer option: ASCII digits only
            kwargs["type"] = _int_option
        return super().add_argument(*args, **kwargs)


def _int_option(text: str) -> int:
    """An integer option's value as the input files read one: the digits 0-9 only (int()
    would also take "1_0" as 10, and Arabic-Indic or full-width digits); a ValueError makes
    argparse's own message ("invalid int value")."""
    from exactgrasp.outputs.inputs import parse_whole

    return parse_whole(text)


_int_option.__name__ = "int"  # argparse names the type in its message


_FILE_HELP = """\
input file (JSON; FILE '-' reads standard input):
  {"vertices": [[2, 7], [2, 2], [13, 2], [8, 7]], "mu": "1/2", "fingers": 3}
  vertices  the polygon's corners in order (clockwise or counter-clockwise);
            edge i runs from vertex i to vertex i+1
  mu        one friction coefficient, or a list of one per edge
  fingers   number of fingers, one per edge (optional)
  edges     one combination of edge labels, e.g. [1, 2, 4] (optional)
  name      a description (optional)
  Numbers are JSON integers, JSON decimals (exact from their text: 0.1 is 1/10)
  or strings ("1/2", "0.5", "3e-9").
"""

_RULE_HELP = """\
fingers and edges (the command line overrides the file):
  --edges chooses one combination and so the number of fingers (--fingers, if
  also given, must agree); --fingers N alone analyses N fingers and drops the
  file's 'edges' unless they name N edges; with neither option the file's
  'fingers' and 'edges' decide (when both are given they must agree); with none
  of them, the default: 3 fingers on every combination of edges. --edges all
  analyses every combination again (of --fingers N, else of the file's count),
  whatever the file's 'edges'. Edges are taken in label order: --edges 4,2,1 is
  the candidate 1-2-4. --mu overrides the file's 'mu' on every edge.
"""

_EXIT_HELP = """\
exit status: 0 done; 2 bad input, bad usage or output that cannot be written
(one line on stderr); 130 interrupted; 141 the reader of the output went away.
"""

_COMPARE_EXIT_HELP = """\
exit status: 0 exact and float agree; 1 they disagree (the report lists every
disagreement); 2 bad input, bad usage, output that cannot be written or, with
--scheduler, a candidate that failed on the cluster (one line on stderr); 130
interrupted; 141 the reader of the output went away.
"""

_ANALYZE_EXIT_HELP = """\
exit status: 0 done; 2 bad input, bad usage, output that cannot be written or,
with --scheduler, a candidate that failed on the cluster (one line on stderr,
nothing on stdout); 130 interrupted; 141 the reader of the output went away.
"""

_TOP_EXIT_HELP = """\
exit status: 0 done; 1 a check found a failure (verify, compare) or tasks did not
finish (corpus, golden --scheduler); 2 bad input, bad usage or output that cannot
be written (one line on stderr); 130 interrupted; 141 the reader of the output
went away.
"""

_GOLDEN_EXIT_HELP = """\
exit status: 0 done; 1 with --scheduler, some tasks failed or timed out (see the
manifest); 2 bad input, bad usage or output that cannot be written (one line on
stderr); 130 interrupted; 141 the reader of the output went away.
"""

#: Options whose value may start with '-' (argparse would take "-1,2,3" for an option).
_VALUE_OPTIONS = ("--edges", "--fingers", "--mu", "--tol", "--rtol", "--atol")


def _join_negative_values(argv: list[str]) -> list[str]:
    """``--edges -1,2,3`` as ``--edges=-1,2,3``, so that the value is checked, not taken for an
    unknown option."""
    out, i = [], 0
    while i < len(argv):
        a = argv[i]
        if a in _VALUE_OPTIONS and i + 1 < len(argv) and re.match(r"-[0-9.]", argv[i + 1]):
            out.append(f"{a}={argv[i + 1]}")
            i += 2
        else:
            out.append(a)
            i += 1
    return out


def _parser() -> argparse.ArgumentParser:
    from exactgrasp import __version__

    p = _Parser(prog="exactgrasp", description=_wrap(
                "Exact analytical grasp planning on polygons: the method of 'An Analytical "
                "Grasp Planning on Given Object with Multifingered Hand' in exact arithmetic."),
                epilog=_TOP_EXIT_HELP, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--version", action="version", version=f"exactgrasp {__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")

    def command(name, help, description, epilog=_EXIT_HELP):
        # raw: the epilogs' line breaks are kept; so the description is wrapped here
        return sub.add_parser(name, help=help, description=_wrap(description), epilog=epilog,
                              formatter_class=argparse.RawDescriptionHelpFormatter)

    a = command("analyze", "analyse an input file",
                "Analyse every combination of N edges of the polygon, N the number of fingers "
                "(or the one combination chosen): graspable candidates, span vectors, boundary "
                "hyperplanes, the pieces of the GFPR with their inscribed balls and volumes, "
                "the Stable GFPR and the best candidate, all exact.",
                _FILE_HELP + "\n" + _RULE_HELP + "\n" + _ANALYZE_EXIT_HELP)
    _input_options(a)
    a.add_argument("--format", choices=["table", "json"], default="table",
                   help="a human table or the JSON schema exactgrasp.analysis/2 "
                        "(default: table)")
    a.add_argument("--method", choices=["lp", "paper"], default="lp",
                   help="inscribed balls by the certified LP or the paper's enumeration "
                        "(default: lp)")
    a.add_argument("--detail", choices=["summary", "pieces", "full"], default=None,
                   help="with --format json only: 'full' (default) every piece with its vertices and "
                        "H-representation; 'pieces' each piece's radius, centre and volume; "
                        "'summary' candidates, stable pieces, balls and the ranking only")
    _jobs_option(a)
    _scheduler_option(a)
    a.add_argument("--engine", choices=["exact", "float"], default="exact",
                   help="'exact' (default), or 'float': the float facade (numpy/scipy, one "
                        "tolerance --tol) written as another implementation's file "
                        "(exactgrasp.implementation/2: {\"float\": x} numbers, the fields it "
                        "does not compute listed in 'omitted'), JSON only: an example input "
                        "for 'exactgrasp verify'")
    a.add_argument("--tol", type=str, default=None,
                   help="with --engine float: the facade's tolerance (default: 1e-9)")
    a.add_argument("--true-ball", action="store_true",
                   help="also the certified largest ball of the whole GFPR of each candidate "
                        "(it may lie in no single piece)")
    a.add_argument("--true-icr", action="store_true",
                   help="also the largest cube of finger positions (independent contact "
                        "regions) of the whole GFPR of each candidate, exact (it may lie in no "
                        "single piece)")
    a.add_argument("--rank-by", choices=["ball", "icr", "epsilon"], default="ball",
                   help="rank candidates by the stable ball's radius (the paper's rule), by "
                        "the largest piece cube, the per-finger freedom, or by the "
                        "Ferrari-Canny epsilon at the stable centre (default: ball)")
    a.add_argument("--torque-scale", type=str, default="radius", metavar="RHO",
                   help="torque scale rho of the Ferrari-Canny epsilon: 'radius' (default; "
                        "GraspIt!'s maxRadius, the largest distance from the centroid to a "
                        "vertex) or a positive number (1: Dex-Net's torque_scaling 1)")
    a.add_argument("--epsilon-search", action="store_true",
                   help="also search the GFPR of each candidate for the finger positions with "
                        "the largest epsilon (floats propose, exact evaluation decides; "
                        "about 0.3 s a 3-finger candidate, 1.2 s at 4)")
    a.add_argument("--certificates", action="store_true",
                   help="with --format json: add to every claim the data that proves it "
                        "(docs/certificates.md; every other byte unchanged)")
    _limit_options(a)
    pp = command("paper", "the paper's section 5, printed numbers beside exact ones",
                 "Every number printed in the paper's section 5 (its example: the trapezoid "
                 "(2,7), (2,2), (13,2), (8,7), mu = 1/2, fingers on edges 1, 2, 4) beside the "
                 "exact value, with a verdict: agrees to the printed 3 decimals, or differs.")
    pp.add_argument("--format", choices=["table", "json"], default="table",
                    help="(default: table)")
    cp = command("compare", "the float facade against the exact pipeline: errors and "
                            "combinatorial disagreements",
                 "Run the float pipeline (numpy/scipy, one tolerance) beside the exact one on "
                 "the same input and report the largest errors per kind of quantity and every "
                 "decision the floats get wrong; a float pipeline that fails on a valid input "
                 "is reported as a disagreement. Exit 0 when exact and float agree, 1 when "
                 "they disagree.",
                 _FILE_HELP + "\n" + _RULE_HELP + "\n" + _COMPARE_EXIT_HELP)
    _input_options(cp)
    cp.add_argument("--tol", type=str, default=None,
                    help="the float facade's tolerance (default: 1e-9)")
    cp.add_argument("--format", choices=["table", "json"], default="table",
                    help="a table or JSON (exactgrasp.compare/1, schemas/compare-1.json; "
                         "default: table)")
    _jobs_option(cp)
    _scheduler_option(cp)
    _limit_options(cp)
    pl = command("plot", "draw the object, GFPR, pieces and balls (the paper's Figs. 7-10)",
                 "Draw one candidate (the chosen edges, or the best candidate): the object with "
                 "its friction cones and finger ranges, and for 2 or 3 fingers the GFPR, its "
                 "pieces and their largest balls. A candidate that is not graspable is an "
                 "error.", _FILE_HELP + "\n" + _RULE_HELP + "\n" + _EXIT_HELP)
    _input_options(pl, edges_help="the combination to draw, e.g. 1,2,4 (default: the best "
                                  "candidate)")
    pl.add_argument("--out", required=True, help="directory for the figures (created if needed)")
    pl.add_argument("--format", choices=["png", "svg"], default="png", help="(default: png)")
    _limit_options(pl)
    hp = command("html", "an interactive teaching page of one candidate (self-contained HTML)",
                 "Write one self-contained HTML page (plotly inlined: it opens with no network) "
                 "for one candidate (the chosen edges, or the best candidate), made from the "
                 "exact results: the object with its friction cones and recommended contacts, "
                 "a slider per finger with a verdict (held or not, and in which piece), the "
                 "region of finger positions (3-D for 3 fingers, the rectangle for 2, sections "
                 "for more) and the exact tables. Needs plotly (pip install "
                 "'exactgrasp[html]'). A candidate that is not graspable is an error.",
                 _FILE_HELP + "\n" + _RULE_HELP + "\n" + _EXIT_HELP)
    _input_options(hp, edges_help="the combination to show, e.g. 1,2,4 (default: the best "
                                  "candidate)")
    hp.add_argument("--out", required=True, help="directory for the page (created if needed)")
    hp.add_argument("--true-icr", action="store_true",
                    help="the independent contact regions drawn are the largest cube of the "
                         "whole GFPR, exact (default: the largest cube of a piece)")
    _limit_options(hp)
    g = command("golden", "write golden analysis files: one per input and finger count, "
                          "OUT/<input stem>-<n>f.json",
                "Write one analysis file (exactgrasp.analysis/2, every combination of n edges) "
                "per input and finger count n, OUT/<input stem>-<n>f.json; the input's own "
                "'fingers' and 'edges' are ignored. Every input is read and checked before "
                "anything is written. A file or a finger count given twice is written once; "
                "two different files with the same stem (a/obj.json, b/obj.json) are "
                "refused.", _FILE_HELP + "\n" + _GOLDEN_EXIT_HELP)
    g.add_argument("inputs", nargs="+", metavar="INPUT", help="input files ('-': standard input)")
    g.add_argument("--out", required=True, help="directory for the files (created if needed)")
    g.add_argument("--fingers", type=str, default=None,
                   help="finger counts, comma-separated (default 2,3,4); a count above an "
                        "input's number of edges is skipped for that input; a count given "
                        "here that is above every input's is an error; every combination of "
                        "edges is analysed")
    g.add_argument("--method", choices=["lp", "paper"], default="lp",
                   help="inscribed balls by the certified LP or the paper's enumeration "
                        "(default: lp)")
    g.add_argument("--certificates", action="store_true",
                   help="add to every claim the data that proves it (docs/certificates.md; "
                        "every other byte unchanged)")
    _jobs_option(g)
    _cluster_options(g, "with it, one Dask task per file, OUT/manifest.json and resumable "
                        "(see 'exactgrasp corpus --help'); without it, the files are computed "
                        "here, all before the first is written")
    _limit_options(g)
    c = command("corpus", "generate inputs and their golden files, on a Dask cluster",
                "Generate COUNT exact input polygons from SEED (the same seed gives the same "
                "bytes), OUT/inputs/<stem>.json, and compute the golden file of each, "
                "OUT/<stem>-<n>f.json, as one task per file on a dask.distributed cluster: "
                "the one at --scheduler, else a local one of --jobs worker processes (--jobs "
                "1: one after another, no cluster). Every file is written atomically; "
                "OUT/manifest.json records each input and output with its sha256, the "
                "versions and each task's status. A task that fails or passes --task-timeout "
                "is recorded and the run goes on; the same command again computes only what "
                "is missing. Into the OUT of an earlier run with other parameters, the files "
                "that run's manifest lists and this run does not draw are removed (and "
                "counted); other files in OUT are left alone.", _CORPUS_HELP + "\n" + _CORPUS_EXIT_HELP)
    c.add_argument("--count", type=int, required=True, metavar="N",
                   help="number of inputs (one golden file each)")
    c.add_argument("--seed", type=int, required=True, metavar="S", help="the seed (>= 0)")
    c.add_argument("--fingers", type=str, default=None,
                   help="finger counts drawn from, comma-separated, each with an optional "
                        "weight N:W (default 2,3,4, i.e. 2:16,3:4,4:1: 4 times rarer per "
                        "finger); many-fingers takes those of 4 to 6, the other kinds those "
                        "of 2 and 3 (all of them when there are none); every file's count is "
                        "one of these")
    c.add_argument("--kinds", type=str, default=None,
                   help="kinds of input, comma-separated, taking turns (default: all; "
                        "many-fingers only when --fingers has a count of 4 to 6, and with "
                        "none of them many-fingers is refused)")
    c.add_argument("--max-pieces", type=int, default=None, metavar="P",
                   help="draw again a polygon with a candidate of more than P pieces (keeps "
                        "the files small; default: no limit)")
    c.add_argument("--out", required=True, help="directory for the files (created if needed)")
    c.add_argument("--method", choices=["lp", "paper"], default="lp",
                   help="inscribed balls by the certified LP or the paper's enumeration "
                        "(default: lp)")
    c.add_argument("--jobs", type=int, default=None, metavar="N",
                   help="worker processes of the local cluster (default and at most: the "
                        "number of cores, unless --oversubscribe); the files are the same "
                        "for every N")
    _oversubscribe_option(c)
    _cluster_options(c, "the files are the same as with a local cluster")
    _limit_options(c)
    v = command("verify", "check another implementation's results against golden files",
                "Check THEIRS, another implementation's results in the analysis schema (plain "
                "JSON numbers, {\"float\": x} or {\"exact\": ..., \"float\": ...} objects), "
                "against GOLDEN, exactgrasp analysis files; files, or directories matched by "
                "file name. Combinatorial answers must match exactly; metric values within "
                "|theirs - golden| <= atol + rtol * |golden|; a centre passes when it is an "
                "optimal centre of the golden piece; a recorded tie within the tolerance passes "
                "either way. Exit 0 when everything passes, 1 when something fails. "
                "'verify --schema-only THEIRS' checks only the form of their files (a file, a "
                "directory of them or -), without golden files: against "
                "schemas/implementation-2.json (or the analysis schema a file claims), one line "
                "per error with its JSON path; docs/implementers.md describes the format.",
                "exit status: 0 everything passed; 1 something failed; 2 bad input or usage\n"
                "(one line on stderr); 130 interrupted; 141 the reader of the output went away.\n"
                "With --schema-only: 0 every file valid; 1 some file invalid; 2 a file cannot\n"
                "be read (not JSON, no such file).\n")
    v.usage = ("exactgrasp verify [-h] GOLDEN THEIRS [--rtol R] [--atol A] "
               "[--format table|json|junit] [--max-file-bytes N]\n"
               "       exactgrasp verify --schema-only THEIRS [--max-file-bytes N]")
    v.add_argument("golden", metavar="GOLDEN", nargs="?",
                   help="a golden file or a directory of them")
    v.add_argument("theirs", metavar="THEIRS", nargs="?",
                   help="their file, or a directory with a file of the same name per golden "
                        "file")
    v.add_argument("--schema-only", action="store_true",
                   help="validate THEIRS (the one file or directory given) against its JSON "
                        "Schema only, without golden files")
    v.add_argument("--rtol", type=str, default=None,
                   help="relative tolerance (default 1e-9), exact from its decimal text")
    v.add_argument("--atol", type=str, default=None,
                   help="absolute tolerance (default 1e-12), exact from its decimal text")
    v.add_argument("--format", choices=["table", "json", "junit"], default="table",
                   help="a table, JSON (exactgrasp.verify/1) or JUnit XML (default: table)")
    v.add_argument("--max-file-bytes", type=int, default=None, metavar="N",
                   help="largest file read, in bytes (default 64000000)")
    return p


_CORPUS_HELP = """\
kinds: convex, star (star-shaped non-convex), near-tie (a symmetric polygon
  with one vertex moved by 10^-k; two radii differ by less than 10^-6),
  parallel (opposite edges parallel),
  frictionless (mu = 0 on some edges), coords-1e9, coords-1e-9 (exact decimal
  and fraction strings), nearly-parallel (edges parallel up to 10^-k),
  many-fingers (4 to 6 fingers on small polygons, one per edge).
on a cluster: start 'dask scheduler' on one machine and 'dask worker
  tcp://HOST:8786' (in an environment with exactgrasp installed) on others, then
  exactgrasp corpus --count 1000 --seed 1 --out corpus --scheduler tcp://HOST:8786
"""

_CORPUS_EXIT_HELP = """\
exit status: 0 every file done; 1 some tasks failed or timed out (see
OUT/manifest.json; run the same command again to complete them); 2 bad input,
bad usage or output that cannot be written (one line on stderr); 130
interrupted.
"""


def _cluster_options(a, scheduler_help: str) -> None:
    a.add_argument("--scheduler", default=None, metavar="ADDRESS",
                   help=f"a running dask scheduler, e.g. tcp://127.0.0.1:8786; {scheduler_help}")
    a.add_argument("--task-timeout", type=float, default=None, metavar="SECONDS",
                   help="stop a task after this many seconds and record it as timed out "
                        "(default: no limit)")


def _scheduler_option(a) -> None:
    a.add_argument("--scheduler", default=None, metavar="ADDRESS",
                   help="a running dask scheduler, e.g. tcp://127.0.0.1:8786: the candidates "
                        "run as tasks on its workers (a worker that dies has its tasks run "
                        "again; the output is the same as with --jobs 1), and the CPU-time "
                        "limit counts the cluster's threads")


def _wrap(text: str) -> str:
    return textwrap.fill(text, 79)


def _input_options(a, edges_help="only this combination, e.g. 1,2,4 (sets the number of "
                                 "fingers)") -> None:
    """FILE, --fingers, --edges, --mu: the options resolved by inputs.resolve."""
    a.add_argument("file", metavar="FILE", help="input file (JSON, see below; '-': standard "
                                                "input)")
    a.add_argument("--fingers", type=str, default=None, metavar="N",
                   help="number of fingers, one per edge (default: from the file, else 3)")
    a.add_argument("--edges", type=str, default=None, metavar="LABELS",
                   help=edges_help + "; 'all': every combination, whatever the file's 'edges'")
    a.add_argument("--mu", type=str, default=None, metavar="M",
                   help="friction coefficient for every edge (overrides the file's 'mu')")


def _jobs_option(a) -> None:
    a.add_argument("--jobs", type=int, default=None, metavar="N",
                   help="worker processes for the candidates (default and at most: the "
                        "number of cores, unless --oversubscribe); the output is the same "
                        "for every N")
    _oversubscribe_option(a)


def _oversubscribe_option(a) -> None:
    a.add_argument("--oversubscribe", action="store_true",
                   help="let --jobs start more worker processes than there are cores")


#: The limit options in the order of --help, each with its help text ({} is its default).
_LIMIT_HELP = (
    ("max_vertices", "MAX_VERTICES", "largest number of polygon vertices (default {})"),
    ("max_fingers", "MAX_FINGERS", "largest number of fingers (default {})"),
    ("max_combinations", "MAX_COMBINATIONS",
     "largest number of edge combinations analysed (default {})"),
    ("max_memory", "MAX_MEMORY",
     "largest estimated peak memory of an analysis, in megabytes (default {})"),
    ("max_digits", "MAX_DIGITS",
     "largest number of digits written in one input number: an integer, p or q of p/q, a "
     "decimal's mantissa (default {})"),
    ("max_exponent", "MAX_EXPONENT",
     "largest decimal exponent in an input number such as 1e-9 (default {})"),
    ("max_file_bytes", "MAX_FILE_BYTES", "largest input file, in bytes (default {}); no more "
     "than that plus one byte is read from any file, device or pipe"))


def _limit_options(a) -> None:
    from exactgrasp.core import limits

    for name, default, text in _LIMIT_HELP:
        a.add_argument("--" + name.replace("_", "-"), type=int, default=None, metavar="N",
                       help=text.format(getattr(limits, default)))


#: The limit options, in the order Limits checks them.
_LIMIT_NAMES = ("max_digits", "max_exponent", "max_file_bytes", "max_vertices", "max_fingers",
                "max_combinations", "max_memory")


def _limits(args):
    """The command's limits.Limits: the ``--max-...`` options given, the defaults for the rest
    (Limits refuses one that is not positive, naming the option). Built once and passed to
    every parser, loader and analysis of the command."""
    from exactgrasp.core.limits import Limits

    given = {k: getattr(args, k) for k in _LIMIT_NAMES if getattr(args, k, None) is not None}
    return Limits(**given)


@contextlib.contextmanager
def _no_int_str_limit():
    """Lift Python's limit on int <-> str conversions for this command (restored afterwards).
    Input numbers are length-checked before int() (Limits.max_digits), so the guard is not
    needed; it would only turn a long exact result into a ValueError while printing. It stays a
    process setting (sys.set_int_max_str_digits is one): it guards no input of ours, only
    Python's own conversions, which every module and worker process shares."""
    old_int = sys.get_int_max_str_digits()
    sys.set_int_max_str_digits(0)
    try:
        yield
    finally:
        sys.set_int_max_str_digits(old_int)


def _finger_list(args) -> list[int] | None:
    """--fingers 2,3,4 as a list (None when not given)."""
    if args.fingers is None:
        return None
    try:
        fingers = [_int_option(x) for x in args.fingers.split(",") if x.strip()]
    except ValueError:
        raise InputError(f"--fingers: {args.fingers!r} is not a comma-separated list of "
                         f"finger counts") from None
    if not fingers:
        raise InputError("--fingers: no finger count given")
    return fingers


def _task_options(args) -> list[str]:
    """The options of each task's ``exactgrasp golden``: method and the limits given."""
    opts = ["--method", args.method]
    if getattr(args, "certificates", False):  # golden only (corpus has no such option)
        opts.append("--certificates")
    for name in ("max_vertices", "max_fingers", "max_combinations", "max_memory", "max_digits",
                 "max_exponent", "max_file_bytes"):
        v = getattr(args, name, None)
        if v is not None:
            opts += [f"--{name.replace('_', '-')}", str(v)]
    return opts


def _check_cluster_options(args) -> int:
    """--jobs, --scheduler and --task-timeout checked (before anything is written or
    removed); the number of local workers."""
    from exactgrasp.outputs import cluster

    if args.scheduler is not None and args.jobs is not None:
        raise InputError("--jobs: not with --scheduler (the cluster's workers run the tasks)")
    cluster.check_timeout(args.task_timeout)
    return _jobs(args)


def _run_cluster(args, tasks, header) -> tuple[str, int]:
    """Run the tasks (cluster.run_tasks) with a progress bar on a terminal; the summary text
    and the exit status (1 when a task did not finish)."""
    from exactgrasp.outputs import cluster
    from exactgrasp.structure import plural

    jobs = _check_cluster_options(args)
    with _progress("files", "file") as tick:
        if tick is not None:
            tick.total = len(tasks)
        res = cluster.run_tasks(tasks, args.out, scheduler=args.scheduler, jobs=jobs,
                                timeout=args.task_timeout, header=header, progress=tick)
    lines = [f"{e['status']} {e['output']}: {e['error']}" for e in res.entries
             if e["status"] != "done"]
    c = res.counts
    lines.append(f"{plural(len(tasks), 'file')}: {c['done']} done ({res.skipped} by an earlier "
                 f"run), "
                 f"{c['failed']} failed, {c['timeout']} timed out, {c['pending']} pending; "
                 f"manifest {res.manifest}")
    return "\n".join(lines) + "\n", 0 if res.ok else 1


def _corpus(args, limits) -> tuple[str, int]:
    from exactgrasp.outputs import corpus

    kinds = None
    if args.kinds is not None:
        kinds = [k.strip() for k in args.kinds.split(",") if k.strip()]
    if args.max_pieces is not None and args.max_pieces < 1:
        raise InputError(f"--max-pieces: {args.max_pieces} is not a positive limit")
    fingers = None
    if args.fingers is not None:  # "2,3,4" or with weights "2:8,3:1"
        try:
            fingers = [tuple(_int_option(y) for y in x.split(":")) if ":" in x
                       else _int_option(x)
                       for x in args.fingers.split(",") if x.strip()]
        except ValueError:
            raise InputError(f"--fingers: {args.fingers!r} is not a comma-separated list of "
                             f"finger counts, each with an optional :weight") from None
        if any(isinstance(x, tuple) and len(x) != 2 for x in fingers):
            raise InputError(f"--fingers: {args.fingers!r}: write a weight as N:W, e.g. 2:8")
    inputs = corpus.generate(args.count, args.seed, fingers, kinds, max_pieces=args.max_pieces,
                             limits=limits)
    weights = corpus.finger_weights(fingers or corpus.DEFAULT_FINGERS, limits.max_fingers)
    _check_cluster_options(args)
    removed = corpus.remove_stale(inputs, args.out)  # before the new manifest replaces the old
    tasks = corpus.write_inputs(inputs, args.out, _task_options(args))
    header = {"command": "corpus",
              "parameters": {"count": args.count, "seed": args.seed,
                             "fingers": [list(p) for p in weights],
                             "kinds": list(corpus.corpus_kinds(kinds, weights)),
                             "max_pieces": args.max_pieces, "options": _task_options(args)}}
    text, rc = _run_cluster(args, tasks, header)
    if removed:
        text = (f"removed {removed} file{'s' if removed != 1 else ''} of an earlier run that "
                f"this run does not draw\n") + text
    return text, rc


def _golden_cluster(args, limits) -> tuple[str, int]:
    from exactgrasp.outputs import cluster

    tasks, skipped = cluster.golden_tasks(args.inputs, _finger_list(args),
                                          options=_task_options(args), limits=limits)
    header = {"command": "golden",
              "parameters": {"inputs": [str(p) for p in args.inputs],
                             "fingers": _finger_list(args), "options": _task_options(args)}}
    text, rc = _run_cluster(args, tasks, header)
    lines = [f"skipped {p} at {n} fingers: {why}" for p, n, why in skipped]
    return "".join(f"{x}\n" for x in lines) + text, rc


def _golden(args, limits) -> str:
    from exactgrasp.outputs import golden

    fingers = _finger_list(args)  # None: golden.DEFAULT_FINGERS, skipped where fewer edges
    if args.task_timeout is not None:
        raise InputError("--task-timeout: only with --scheduler (tasks on a Dask cluster)")
    done = golden.write_golden(args.inputs, args.out, fingers, method=args.method,
                               jobs=_jobs(args), limits=limits,
                               certificates=args.certificates)
    lines = []
    for r in done:
        if r.path is None:
            lines.append(f"skipped {r.input} at {r.fingers} fingers: {r.skipped}")
        else:
            lines.append(f"wrote {r.path} ({r.seconds:.2f} s)")
    return "\n".join(lines) + "\n"


def _problem(args, limits):
    """The input file with the command line's --mu, --fingers and --edges applied, as an
    inputs.Request (inputs.load_request: the command line overrides the file)."""
    from exactgrasp.outputs import inputs

    return inputs.load_request(args.file, fingers=args.fingers, edges=args.edges, mu=args.mu,
                               limits=limits)


def _run(req, **kw):
    """analysis.analyze on a Request, with errors about fingers and edges naming the file."""
    from exactgrasp.core import analysis
    from exactgrasp.outputs import inputs

    with inputs.naming(req.source):
        return analysis.analyze(req.problem.polygon, req.mus, req.fingers, req.edges, **kw)


def _float_engine(args, req) -> str:
    """analyze --engine float: the facade's results in the analysis schema (facade_json)."""
    from exactgrasp.outputs import facade_json

    if args.format != "json":
        raise InputError("--engine float writes JSON only (add --format json; 'exactgrasp "
                         "compare' puts the float results beside the exact ones in a table)")
    for bad, given in (("--true-ball", args.true_ball), ("--method paper", args.method != "lp"),
                       ("--true-icr", args.true_icr), (f"--rank-by {args.rank_by}",
                                                        args.rank_by != "ball"),
                       ("--epsilon-search", getattr(args, "epsilon_search", False)),
                       (f"--torque-scale {args.torque_scale}", args.torque_scale != "radius"),
                       ("--scheduler", args.scheduler is not None)):
        if given:
            raise InputError(f"--engine float: {bad} is for the exact engine only")
    from exactgrasp.outputs import inputs

    with inputs.naming(req.source):
        res = facade_json.float_analyze_request(req.problem.polygon.vertices, req.mus,
                                                req.fingers, req.edges, _tol(args))
    return facade_json.float_analysis_json(res, args.detail)


def _tol(args) -> float:
    """--tol as a finite float >= 0 (the float facade's tolerance; default 1e-9)."""
    from exactgrasp.outputs import compare

    if args.tol is None:
        return compare.DEFAULT_TOL
    try:
        tol = float(args.tol)
    except ValueError:
        raise InputError(f"--tol: {args.tol!r} is not a number") from None
    if not tol >= 0 or tol == float("inf"):
        raise InputError(f"--tol: {args.tol} is not a finite number >= 0")
    return tol


def _analyze(args, limits) -> str:
    from exactgrasp.outputs import report

    if args.detail is None:
        args.detail = "full"
    elif args.format != "json":  # the table has one level of detail
        raise InputError("--detail applies to --format json")
    if args.certificates and (args.format != "json" or args.detail != "full"
                              or args.engine != "exact"):
        raise InputError("--certificates: only with --format json, --detail full and the "
                         "exact engine (a certificate indexes every vertex and facet)")
    req = _problem(args, limits)
    if args.engine == "float":
        return _float_engine(args, req)
    if args.tol is not None:
        raise InputError("--tol: only with --engine float (the exact engine has no tolerance)")
    jobs = _jobs(args)
    with _executor(args) as executor:
        if args.format == "json":  # each candidate's text made as it is done: its pieces dropped
            return _json_in_workers(args, req, limits, jobs, executor=executor)
        res = _exact_analysis(args, req, limits, jobs, executor=executor)
    return report.analysis_table(res, name=req.problem.name)


@contextlib.contextmanager
def _executor(args):
    """With --scheduler, the Dask executor of the candidates (dask_analysis), connected for
    the command's analysis; else None (--jobs: this machine's worker processes)."""
    if getattr(args, "scheduler", None) is None:
        yield None
        return
    if args.jobs is not None:
        raise InputError("--jobs: not with --scheduler (the cluster's workers run the "
                         "candidates)")
    from exactgrasp.outputs import dask_analysis

    with dask_analysis.dask_executor(args.scheduler) as executor:
        yield executor


def _exact_analysis(args, req, limits, jobs: int, **kw):
    """analyze's exact analysis of the request with the command's options (a progress bar on
    a terminal); ``kw``: analyze's render, sink and keep_pieces."""
    with _progress() as progress:
        if progress is not None:
            progress.total = _combinations(req.problem, req.fingers, req.edges)
        # the GFPR's volume only for the table, which prints it (JSON has no field for it)
        return _run(req, method=args.method, jobs=jobs, progress=progress,
                    true_icr=args.true_icr, true_ball=args.true_ball,
                    gfpr_volume=args.format == "table", rank_by=args.rank_by,
                    torque_scale=args.torque_scale, epsilon_search=args.epsilon_search,
                    limits=limits, **kw)


def _json_in_workers(args, req, limits, jobs: int, executor=None):
    """analyze --format json: each candidate's JSON is made as soon as the candidate is (in
    its worker process with --jobs > 1 or on the cluster with --scheduler) and collected in
    order (in a temporary file beyond 64 MB), so that memory holds the pieces of one
    candidate, not of all; the JSON chunks."""
    import functools

    from exactgrasp.outputs import report

    texts = _new_spool()
    pending: list = []  # from the first text a worker could not make: (index, text)

    def sink(i, text):
        if text is None or pending:
            pending.append((i, text))
        else:
            texts.write(("  " if i == 0 else ",\n  ") + text)

    res = _exact_analysis(args, req, limits, jobs, sink=sink, keep_pieces=False,
                          executor=executor,
                          render=functools.partial(report.candidate_json, detail=args.detail,
                                                   certificates=args.certificates))
    for i, text in pending:  # made here, after every candidate, as without workers
        if text is None:
            text = report.candidate_json(res.candidates[i], detail=args.detail,
                                         certificates=args.certificates)
        texts.write(("  " if i == 0 else ",\n  ") + text)
    texts.seek(0)
    return report.analysis_json_chunks(res, detail=args.detail,
                                       candidates_text=iter(lambda: texts.read(1 << 20), ""),
                                       certificates=args.certificates)


def _plot_candidate(req, res):
    """The candidate to draw and why; an error when it is not graspable (nothing to draw)."""
    if req.edges is not None:
        cand = res.candidates[0]
        if not cand.graspable:
            raise InputError(f"{req.source}: candidate {'-'.join(str(x) for x in cand.labels)} "
                             f"is not graspable (no internal force holds the object); nothing "
                             f"to draw")
        if cand.stable is None:
            return cand, "the chosen edges; no piece is full-dimensional"
        return cand, "the chosen edges"
    if res.best is not None:
        return res.best, "the best candidate"
    cand = next((c for c in res.candidates if c.graspable), None)
    if cand is None:
        raise InputError(f"{req.source}: no combination of {req.fingers} edges is graspable; "
                         f"nothing to draw")
    return cand, "the first graspable candidate; no candidate has a full-dimensional piece"


def _jobs(args) -> int:
    from exactgrasp.core import analysis

    jobs = getattr(args, "jobs", None)
    if jobs is not None and jobs < 1:
        raise InputError(f"--jobs: {args.jobs} is not a positive number of processes")
    return analysis.worker_count(jobs, oversubscribe=getattr(args, "oversubscribe", False))


@contextlib.contextmanager
def _progress(desc: str = "candidates", unit: str = "cand"):
    """A progress bar on stderr (tqdm) when stderr is a terminal; nothing otherwise, so that
    scripts, pipes and golden files see no difference. Yields the callback of each finished
    candidate (analyze) or task entry (corpus, golden --scheduler)."""
    try:
        terminal = sys.stderr is not None and sys.stderr.isatty()
    except (AttributeError, OSError, ValueError):  # closed, or not a file
        terminal = False
    if not terminal:
        yield None
        return

    from tqdm import tqdm

    try:
        width, height = os.get_terminal_size(sys.stderr.fileno())
    except OSError:
        width = height = 0
    # a terminal of unknown size reports 0 x 0, and tqdm hides bars below the last row
    bar = tqdm(desc=desc, unit=unit, file=sys.stderr, leave=False,
               ncols=width or 80, nrows=height or 24)
    pieces, counts = [0], {}

    def tick(done):
        if bar.total is None and tick.total:
            bar.total = tick.total
        if isinstance(done, dict):  # a task's manifest entry
            counts[done["status"]] = counts.get(done["status"], 0) + 1
            bar.update(1)
            bar.set_postfix(counts, refresh=False)
            return
        pieces[0] += done.piece_count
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


def _plot(args, limits) -> str:
    from exactgrasp.outputs import inputs, plot

    req = _problem(args, limits)
    cand, why = _plot_candidate(req, _run(req, limits=limits))
    source = "stdin" if args.file == inputs.STDIN else args.file
    written = plot.write_figures(req.problem.polygon, cand, args.out,
                                 plot.file_stem(source, cand), args.format,
                                 name=req.problem.name)
    lines = [f"candidate {'-'.join(str(x) for x in cand.labels)} ({why})"]
    lines += [f"wrote {path}: {what}" for path, what in written]
    if len(cand.edges) > 3:
        lines.append(f"(regions are drawn for 2 and 3 fingers only; {len(cand.edges)} fingers "
                     f"give a {len(cand.edges)}-dimensional region)")
    return "\n".join(lines) + "\n"


def _html(args, limits) -> str:
    from exactgrasp.outputs import html, inputs, plot

    req = _problem(args, limits)
    cand, why = _plot_candidate(req, _run(req, true_icr=args.true_icr, gfpr_volume=True,
                                          limits=limits))
    source = "stdin" if args.file == inputs.STDIN else args.file
    path = html.write_page(req.problem.polygon, cand, args.out, plot.file_stem(source, cand),
                           name=req.problem.name)
    return (f"candidate {'-'.join(str(x) for x in cand.labels)} ({why})\n"
            f"wrote {path}: the interactive page (open it in a browser; it needs no network)\n")


def _compare(args, limits) -> tuple[str, int]:
    """exactgrasp compare: the report, and 0 when exact and float agree, else 1 (as verify)."""
    from exactgrasp.outputs import compare

    tol, jobs = _tol(args), _jobs(args)
    with _executor(args) as executor:
        c = compare.compare_file(args.file, fingers=args.fingers, edges=args.edges, mu=args.mu,
                                 tol=tol, limits=limits, jobs=jobs, executor=executor)
    rc = 0 if c.agree else 1
    if args.format == "json":
        return compare.comparison_json(c), rc
    from exactgrasp.outputs import inputs

    return compare.comparison_table(c, inputs.source_name(args.file)), rc


def _verify(args) -> tuple[str, int]:
    """exactgrasp verify: the report, and 0 when everything passed, else 1."""
    from exactgrasp.outputs import verify, verify_report

    if args.schema_only:
        return _schema_only(args)
    if args.theirs is None:
        missing = "THEIRS" if args.golden is not None else "GOLDEN, THEIRS"
        raise InputError(f"usage: the following arguments are required: {missing} "
                         f"(see 'exactgrasp --help')")
    tol = verify.parse_tolerance(args.rtol, args.atol)
    v = verify.verify_paths(args.golden, args.theirs, tol, limit=args.max_file_bytes)
    fmt = {"table": verify_report.verification_table, "json": verify_report.verification_json,
           "junit": verify_report.verification_junit}[args.format]
    return fmt(v), 0 if v.passed else 1


def _schema_only(args) -> tuple[str, int]:
    """exactgrasp verify --schema-only THEIRS: one line per error, 0 valid / 1 invalid / 2
    unreadable."""
    from exactgrasp.outputs import implementation_schema

    if args.golden is None or args.theirs is not None:
        raise InputError("usage: --schema-only takes one file or directory, THEIRS (no golden "
                         "file) (see 'exactgrasp --help')")
    if args.rtol is not None or args.atol is not None or args.format != "table":
        raise InputError("usage: --schema-only checks the form only: --rtol, --atol and "
                         "--format do not apply (see 'exactgrasp --help')")
    return implementation_schema.check_paths(args.golden, limit=args.max_file_bytes)


def _paper(args) -> str:
    from exactgrasp.outputs import paper

    return paper.paper_json() if args.format == "json" else paper.paper_table()


def main(argv: list[str] | None = None) -> int:
    """The ``exactgrasp`` command: run it on ``argv`` (default: the process's arguments) and
    return its exit status (0 done, 1 a check failed, 2 bad input or usage, 130 interrupted,
    141 the reader went away). Only this function prints or exits.

    Example:
        >>> from exactgrasp.cli import main
        >>> main(["analyze", "no-such-file.json"])  # one line on stderr names the file
        2
    """
    argv = sys.argv[1:] if argv is None else list(argv)
    closed = _fill_closed_streams()
    for stream in (sys.stdout, sys.stderr):
        # a terminal or pipe that cannot show a character (the tables' "…", "≈" under
        # PYTHONIOENCODING=ascii) gets an escape, not a UnicodeEncodeError traceback
        if hasattr(stream, "reconfigure"):
            try:
                stream.reconfigure(errors="backslashreplace")
            except (ValueError, OSError):
                pass
    try:
        args = _parser().parse_args(_join_negative_values(argv))
        if args.command is None:
            _parser().print_help()
            return 2
        if "stdout" in closed and args.command in TO_STDOUT:
            print(f"exactgrasp: {args.command}: standard output is closed: the result has "
                  f"nowhere to go", file=sys.stderr)
            return 2
        limits = _limits(args)
        with _no_int_str_limit():
            text, rc = _command(args, limits)
            if not isinstance(text, str):
                text = _spool(text)
        return _emit(text) or rc
    except GraspError as e:
        print(f"exactgrasp: {_one_line(str(e))}", file=sys.stderr)
        return 2
    except RecursionError:
        print("exactgrasp: the input is nested too deeply", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("exactgrasp: interrupted", file=sys.stderr)
        return 130
    except MemoryError:
        pass  # the message below, once the exception and the work it holds are freed
    print(f"exactgrasp: {_out_of_memory(argv)}", file=sys.stderr)
    return 2


#: The commands whose result is their standard output (the others write files and report).
TO_STDOUT = ("analyze", "compare", "verify", "paper")


def _fill_closed_streams() -> set[str]:
    """Standard input, output or error closed when the command started (``2>&-``): the names
    of those. Each one's file descriptor now reads or writes /dev/null, so no file opened later
    takes its number (a C library's notes on descriptor 2 would land in that file), and
    ``sys.stdout`` and ``sys.stderr`` write there too: what goes to a closed stream is dropped
    without an error, and the stream still open gets its output."""
    closed = set()
    for fd, name in ((0, "stdin"), (1, "stdout"), (2, "stderr")):
        if getattr(sys, name) is not None:
            continue
        closed.add(name)
        try:
            os.fstat(fd)
        except OSError:  # the descriptor is free: /dev/null takes it
            null = os.open(os.devnull, os.O_RDWR)
            if null != fd:
                os.dup2(null, fd)
                os.close(null)
        if name != "stdin":  # standard input stays None: reading '-' says it is closed
            setattr(sys, name, open(fd, "w", encoding="utf-8", errors="backslashreplace",
                                    closefd=False))
    return closed


def _out_of_memory(argv: list[str]) -> str:
    """The one line of a MemoryError: what ran out of memory (the input files named on the
    command line), the process's peak resident memory, and the options that bound the work."""
    try:
        args = _parser().parse_args(_join_negative_values(argv))
    except (SystemExit, Exception):  # the error came before the command line was read
        args = argparse.Namespace(command=None)
    files = ([args.file] if getattr(args, "file", None) else getattr(args, "inputs", None)
             or ([args.golden] if getattr(args, "golden", None) else []))
    files = ["standard input" if f == "-" else f for f in files]
    if len(files) > 3:
        files = files[:3] + [f"{len(files) - 3} more"]
    if args.command == "corpus":
        what = "making the corpus"
    elif files:
        what = f"{'verifying' if args.command == 'verify' else 'analysing'} {', '.join(files)}"
    else:
        what = " ".join(["in exactgrasp"] + ([args.command] if args.command else []))
    hint = ("; limit the work with --edges, --fingers or --max-memory"
            if hasattr(args, "fingers") else "")
    return _one_line(f"out of memory {what}{_peak_memory()}{hint}")


def _peak_memory() -> str:
    """' (peak resident memory 1.4 GB)', or '' where the system does not say (KiB on Linux)."""
    try:
        import resource

        kib = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    except (ImportError, OSError):
        return ""
    if not sys.platform.startswith("linux") or kib <= 0:
        return ""
    return f" (peak resident memory {kib / (1 << 20):.1f} GB)" if kib >= 1 << 20 else \
        f" (peak resident memory {kib >> 10} MB)"


def _command(args, limits) -> tuple[object, int]:
    """Run the command: its output (text or JSON chunks) and exit status."""
    if args.command == "corpus":
        return _corpus(args, limits)
    if args.command == "golden":
        if args.scheduler is not None:
            return _golden_cluster(args, limits)
        return _golden(args, limits), 0
    if args.command == "verify":
        return _verify(args)
    if args.command == "compare":
        return _compare(args, limits)
    if args.command == "paper":
        return _paper(args), 0
    run = {"analyze": _analyze, "plot": _plot, "html": _html}
    return run[args.command](args, limits), 0


def _emit(text) -> int:
    """Write the output (text, or a file from _spool): 0 when written; 2 and one line when it cannot be (a full disk); 141
    and no message when the reader went away (a closed pipe, as for a tool stopped by
    SIGPIPE)."""
    try:
        if isinstance(text, str):
            sys.stdout.write(text)
        else:  # a spooled file (_spool)
            shutil.copyfileobj(text, sys.stdout)
        sys.stdout.flush()
    except BrokenPipeError:
        _drop_stdout()
        return 141
    except OSError as e:
        _drop_stdout()
        print(f"exactgrasp: cannot write the output ({e.strerror or e})", file=sys.stderr)
        return 2
    return 0


def _drop_stdout() -> None:
    """Point standard output at /dev/null: the interpreter flushes it again at exit, and what
    could not be written must not fail a second time with a traceback."""
    try:
        fd = sys.stdout.fileno()
    except (AttributeError, OSError, ValueError):  # not a real file (a test's StringIO)
        return
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, fd)
    os.close(devnull)


def _new_spool():
    import tempfile

    return tempfile.SpooledTemporaryFile(max_size=64 << 20, mode="w+", encoding="utf-8",
                                         newline="")


def _spool(chunks):
    """Collect a large output (JSON chunks, one candidate each) in a temporary file that stays
    in memory up to 64 MB: the whole text is made before anything is written, so an error
    leaves no partial output, and memory stays bounded."""
    buf = _new_spool()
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
