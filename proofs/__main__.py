"""``python -m proofs [--quick] [KEY ...]``: check the paper's claims and print the status table.

Exit status 0 when every check ran as expected (a refutation that was found and certified counts
as expected), 1 when a check failed.
"""

from __future__ import annotations

import argparse
import importlib
import sys
import textwrap
import time

from proofs import EXTRA, MODULES


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m proofs", description=__doc__.splitlines()[0])
    ap.add_argument("keys", nargs="*", help=f"claims to check (default all): {', '.join(MODULES)}"
                    f"; extended: {', '.join(EXTRA)}")
    ap.add_argument("--quick", action="store_true", help="smaller bounds (the fast subset)")
    args = ap.parse_args(argv)
    keys = args.keys or list(MODULES)
    known = {**MODULES, **EXTRA}
    bad = [k for k in keys if k not in known]
    if bad:
        ap.error(f"unknown claim(s) {', '.join(bad)}; choose from {', '.join(known)}")
    mods = []
    for k in keys:
        if known[k] not in mods:
            mods.append(known[k])
    t0 = time.perf_counter()
    results = []
    for name in mods:
        mod = importlib.import_module(f"proofs.{name}")
        t = time.perf_counter()
        rs = mod.run(quick=args.quick, keys=keys)
        print(f"[{name}: {time.perf_counter() - t:.1f} s]", flush=True)
        results += [r for r in rs if r.key in keys]
    failed = False
    for r in results:
        print()
        print(f"== {r.key}: {r.claim}  ({r.paper})")
        print(f"   status: {r.status}   [{r.seconds:.1f} s]")
        for d in r.details:
            print(textwrap.indent(textwrap.fill(d, 110, subsequent_indent="    "), "   "))
        failed = failed or "FAILED" in r.status or "NOT PROVED" in r.status
    print()
    print("Status table")
    w = max(len(r.key) for r in results)
    for r in results:
        print(f"  {r.key.ljust(w)}  {r.paper[:34].ljust(34)}  {r.status}")
    print(f"\ntotal {time.perf_counter() - t0:.1f} s" + ("  (--quick)" if args.quick else ""))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
