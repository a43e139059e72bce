"""`python -m gfprcheck GOLDEN...`: check golden files (or every *.json in given directories).

Exit status 0 when every claim of every file is certified, 1 when a claim fails (one line per
failed claim on stdout: file, candidate, piece, claim, why), 2 when a file cannot be read as a
golden analysis (one line on stderr naming the file and the field).
"""
from __future__ import annotations

import argparse
import os
import sys

from .check import check_file
from .report import Malformed, Report


def _files(paths):
    for p in paths:
        if os.path.isdir(p):
            yield from sorted(os.path.join(p, f) for f in os.listdir(p) if f.endswith(".json"))
        else:
            yield p


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m gfprcheck", description=__doc__.splitlines()[0])
    ap.add_argument("golden", nargs="+", help="golden analysis files or directories of them")
    ap.add_argument("-q", "--quiet", action="store_true", help="print failures only")
    args = ap.parse_args(argv)
    if hasattr(sys, "set_int_max_str_digits"):
        sys.set_int_max_str_digits(0)  # exact strings may hold integers of any length
    report = Report()
    notes = []
    files = list(_files(args.golden))
    if not files:
        print("gfprcheck: no golden files given", file=sys.stderr)
        return 2
    for path in files:
        try:
            notes += check_file(path, report)
        except Malformed as e:
            print(f"{path}: malformed: {e}", file=sys.stderr)
            return 2
        except (KeyError, TypeError, IndexError, ValueError, AttributeError) as e:
            print(f"{path}: malformed: {type(e).__name__} {e}", file=sys.stderr)
            return 2
    for line in report.lines:
        print(line)
    if not args.quiet:
        for line in notes:
            print(line)
        verdict = "FAILED" if report.lines else "all certified"
        print(f"gfprcheck: {len(files)} file(s), {report.checked} claims checked, "
              f"{len(report.lines)} failed, {len(notes)} listed as not certified: {verdict}")
    return 1 if report.lines else 0


if __name__ == "__main__":
    sys.exit(main())
