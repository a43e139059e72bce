"""Output of ``exactgrasp verify``: a table for people, JSON (``exactgrasp.verify/1``) and JUnit
XML for CI systems. Deterministic: no times, no absolute paths beyond those given, files in
the order verified, so two runs give the same bytes.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET

from exactgrasp.outputs.report import dumps, format_table, shorten
from exactgrasp.outputs.verify import KINDS, REFERENCE, FileResult, Verification
from exactgrasp.structure import plural

__all__ = ["verification_dict", "verification_json", "verification_table",
           "verification_junit", "VERIFY_SCHEMA"]

VERIFY_SCHEMA = "exactgrasp.verify/1"


def _g(x: float | None) -> str:
    return "-" if x is None else f"{x:.3g}"


def _errors(errors) -> dict:
    return {k: {"compared": e.count, "max_abs": e.max_abs, "max_rel": e.max_rel,
                "at": e.worst or None} for k, e in errors.items()}


def _total(v: Verification) -> dict:
    """The largest error per kind over all files."""
    out = {}
    for k in KINDS:
        es = [f.errors[k] for f in v.files]
        have = [e for e in es if e.max_abs is not None]
        worst = max(have, key=lambda e: e.max_abs, default=None)
        rels = [e.max_rel for e in es if e.max_rel is not None]
        out[k] = {"compared": sum(e.count for e in es),
                  "max_abs": None if worst is None else worst.max_abs,
                  "max_rel": max(rels) if rels else None,
                  "at": None if worst is None else _where(v, worst)}
    return out


def _where(v: Verification, e) -> str:
    f = next(f for f in v.files if any(x is e for x in f.errors.values()))
    return f"{_short(f.golden)}: {e.worst}"


def _short(path: str) -> str:
    return path.replace("\\", "/").rsplit("/", 1)[-1]


def _file_dict(f: FileResult) -> dict:
    return {"golden": f.golden, "theirs": f.theirs, "passed": f.passed,
            "candidates": f.candidates, "checks": f.checks,
            "failures": f.failures, "ties": f.ties, "notes": f.notes,
            "errors": _errors(f.errors)}


def verification_dict(v: Verification) -> dict:
    """The verification ``v`` as the JSON tree of schema ``exactgrasp.verify/1``.

    Args:
        v: the verification (:func:`~exactgrasp.outputs.verify.verify_paths`).

    Returns:
        A dict: ``schema``, the tolerances ``rtol`` and ``atol`` (exact text), ``passed``,
        one entry per file (its failures, ties, notes and largest errors per kind) and the
        largest errors per kind over all files.

    Example:
        >>> from exactgrasp.outputs.verify_report import verification_dict
        >>> from fractions import Fraction
        >>> from exactgrasp.core.numbers import sqrt
        >>> from exactgrasp.outputs.verify import FileResult, Tolerance, Verification
        >>> res = FileResult("golden/square.json", "theirs/square.json", candidates=1,
        ...                  checks=3, labels=[(1, 3)])
        >>> _ = res.fail((1, 3), "stable radius", sqrt(2) / 6, Fraction(2357, 10000))
        >>> v = Verification(Tolerance(Fraction(1, 10**9), Fraction(1, 10**12)), [res])
        >>> d = verification_dict(v)
        >>> d["passed"], d["rtol"], d["files"][0]["failures"][0]["got"]
        (False, '1/1000000000', '0.235[69999999999999]')
    """
    return {"schema": VERIFY_SCHEMA, "rtol": str(v.tolerance.rtol), "atol": str(v.tolerance.atol),
            "passed": v.passed, "files": [_file_dict(f) for f in v.files],
            "errors": _total(v)}


def verification_json(v: Verification) -> str:
    """The JSON report (schema ``exactgrasp.verify/1``, JSON Schema ``schemas/verify-1.json``),
    laid out as the analysis files are (one key a line, short lists on one line).

    Args:
        v: the verification (:func:`~exactgrasp.outputs.verify.verify_paths`).

    Returns:
        The text of :func:`verification_dict`, ending in a newline; the same bytes run to run.

    Example:
        >>> import json
        >>> from exactgrasp.outputs.verify_report import verification_json
        >>> from fractions import Fraction
        >>> from exactgrasp.core.numbers import sqrt
        >>> from exactgrasp.outputs.verify import FileResult, Tolerance, Verification
        >>> res = FileResult("golden/square.json", "theirs/square.json", candidates=1,
        ...                  checks=3, labels=[(1, 3)])
        >>> _ = res.fail((1, 3), "stable radius", sqrt(2) / 6, Fraction(2357, 10000))
        >>> v = Verification(Tolerance(Fraction(1, 10**9), Fraction(1, 10**12)), [res])
        >>> doc = json.loads(verification_json(v))
        >>> doc["schema"], doc["files"][0]["failures"][0]["candidate"]
        ('exactgrasp.verify/1', [1, 3])
    """
    return dumps(verification_dict(v)) + "\n"


def _cand(c) -> str:
    return "-" if c is None else "-".join(str(x) for x in c)


def verification_table(v: Verification) -> str:
    """The text of ``exactgrasp verify``: a row per file, the largest errors, failures and ties.

    Args:
        v: the verification (:func:`~exactgrasp.outputs.verify.verify_paths`).

    Returns:
        The table text, ending in a newline; the digits where THEIRS departs from the golden
        value are marked ``[like this]``.

    Example:
        >>> from exactgrasp.outputs.verify_report import verification_table
        >>> from fractions import Fraction
        >>> from exactgrasp.core.numbers import sqrt
        >>> from exactgrasp.outputs.verify import FileResult, Tolerance, Verification
        >>> res = FileResult("golden/square.json", "theirs/square.json", candidates=1,
        ...                  checks=3, labels=[(1, 3)])
        >>> _ = res.fail((1, 3), "stable radius", sqrt(2) / 6, Fraction(2357, 10000))
        >>> v = Verification(Tolerance(Fraction(1, 10**9), Fraction(1, 10**12)), [res])
        >>> lines = verification_table(v).splitlines()
        >>> lines[0].split(": ")[-1], lines[-1].split()[-2:]
        ('0 passed, 1 failed', ['0.235[70226039551584]', '0.235[69999999999999]'])
    """
    tol = v.tolerance
    nf = sum(1 for f in v.files if not f.passed)
    out = [f"exactgrasp verify: {plural(len(v.files), 'file')}, "
           f"|theirs - golden| <= atol + rtol * |golden| with rtol = {float(tol.rtol):g}, "
           f"atol = {float(tol.atol):g}: "
           + ("all passed" if not nf else f"{len(v.files) - nf} passed, {nf} failed"), ""]
    out.append(format_table(
        ["file", "candidates", "checks", "failures", "ties", "result"],
        [[_short(f.golden), str(f.candidates), str(f.checks), str(len(f.failures)),
          str(len(f.ties)), "pass" if f.passed else "FAIL"] for f in v.files]))
    out += ["", "Largest error per kind (theirs minus golden; relative to |golden|)"]
    tot = _total(v)
    out.append(format_table(
        ["kind", "compared", "max abs", "max rel", "largest abs at"],
        [[k + (" (reference)" if k in REFERENCE else ""), str(tot[k]["compared"]),
          _g(tot[k]["max_abs"]), _g(tot[k]["max_rel"]), shorten(tot[k]["at"] or "-", 60)]
         for k in KINDS]))
    out.append("  centres: the largest shortfall below the golden radius of a centre's distance to "
               "a facet; canonical centres: distance to the canonical centre (not required)")
    fails = [(f, d) for f in v.files for d in f.failures]
    if fails:  # in full: the digits where THEIRS departs are marked [like this]
        out += ["", f"Failures: {len(fails)}"]
        out.append(format_table(
            ["file", "candidate", "piece", "what", "expected", "got"],
            [[_short(f.golden), _cand(d["candidate"]), d.get("piece", ""), d["what"],
              d["expected"], d["got"]] for f, d in fails]))
    ties = [(f, t) for f in v.files for t in f.ties]
    if ties:
        out += ["", f"Ties (within the tolerance either choice passes): {len(ties)}"]
        out.append(format_table(
            ["file", "candidate", "what", "golden", "tied with", "largest gap", "theirs"],
            [[_short(f.golden), _cand(t["candidate"]), t["what"], t["golden"],
              shorten(", ".join(t["tied"]), 40), _g(t["gap"]), t["theirs"]] for f, t in ties]))
    notes = [(f, n) for f in v.files for n in f.notes]
    if notes:
        out += ["", "Notes"]
        out += [f"  {_short(f.golden)}: {n}" for f, n in notes]
    return "\n".join(out) + "\n"


def verification_junit(v: Verification) -> str:
    """JUnit XML: one test suite per golden file, one test case per candidate and one for the
    file as a whole (input, candidate set, best candidate); a failure per failed check.

    A tie (either choice passes within the tolerance) is a passing case with the tie in its
    ``system-out``.

    Args:
        v: the verification (:func:`~exactgrasp.outputs.verify.verify_paths`).

    Returns:
        The XML text (UTF-8 declaration, indented), the same bytes run to run.

    Example:
        >>> from exactgrasp.outputs.verify_report import verification_junit
        >>> from fractions import Fraction
        >>> from exactgrasp.core.numbers import sqrt
        >>> from exactgrasp.outputs.verify import FileResult, Tolerance, Verification
        >>> res = FileResult("golden/square.json", "theirs/square.json", candidates=1,
        ...                  checks=3, labels=[(1, 3)])
        >>> _ = res.fail((1, 3), "stable radius", sqrt(2) / 6, Fraction(2357, 10000))
        >>> v = Verification(Tolerance(Fraction(1, 10**9), Fraction(1, 10**12)), [res])
        >>> print(verification_junit(v).splitlines()[1])
        <testsuites name="exactgrasp verify" tests="2" failures="1" errors="0">
    """
    root = ET.Element("testsuites", name="exactgrasp verify")
    total = failed = 0
    for f in v.files:
        by: dict[str, list[dict]] = {}
        order = []
        for d in f.failures:
            key = "whole file" if d["candidate"] is None else "candidate " + _cand(d["candidate"])
            if key not in by:
                by[key] = []
                order.append(key)
            by[key].append(d)
        suite = ET.SubElement(root, "testsuite", name=_short(f.golden))
        cases = ["whole file"] + [f"candidate {_cand(c)}" for c in f.labels]
        cases += [k for k in order if k not in cases]
        nfail = 0
        ties: dict[str, list[str]] = {}
        for t in f.ties:
            key = "whole file" if t["candidate"] is None else "candidate " + _cand(t["candidate"])
            ties.setdefault(key, []).append(
                f"tie ({t['what']}): golden {t['golden']}, tied with {', '.join(t['tied'])} "
                f"(largest gap {_g(t['gap'])}); theirs {t['theirs']}")
        for name in cases:
            case = ET.SubElement(suite, "testcase", classname=_short(f.golden), name=name)
            if name in ties:  # a tie passes; CI systems show system-out beside the case
                ET.SubElement(case, "system-out").text = "\n".join(ties[name])
            ds = by.get(name, [])
            if ds:
                nfail += 1
                msg = "; ".join(_line(d) for d in ds)
                ET.SubElement(case, "failure", message=shorten(msg, 500),
                              type="verify").text = "\n".join(_line(d) for d in ds)
        suite.set("tests", str(len(cases)))
        suite.set("failures", str(nfail))
        suite.set("errors", "0")
        total += len(cases)
        failed += nfail
    root.set("tests", str(total))
    root.set("failures", str(failed))
    root.set("errors", "0")
    ET.indent(root)
    return '<?xml version="1.0" encoding="utf-8"?>\n' + ET.tostring(root, encoding="unicode") + "\n"


def _line(d: dict) -> str:
    where = "" if d.get("piece") is None else f" {d['piece']}"
    return f"{d['what']}{where}: expected {d['expected']}, got {d['got']}"
