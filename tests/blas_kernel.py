"""Print the kernel OpenBLAS runs in this process (numpy's and scipy's copies), one line.

`make test-cpus` (tests/cpus.sh) forces a kernel with OPENBLAS_CORETYPE and prints this to show
that the forced kernel is the one running. threadpoolctl reports it when installed; otherwise
the bundled OpenBLAS libraries are asked directly (openblas_get_corename). Exit status 1 when
no OpenBLAS is found (then OPENBLAS_CORETYPE has no effect).
"""

from __future__ import annotations

import ctypes
import glob
import os
import sys


def _threadpoolctl() -> list[str]:
    try:
        from threadpoolctl import threadpool_info
    except ImportError:
        return []
    import numpy  # noqa: F401  (load the libraries first)
    import scipy.linalg  # noqa: F401
    return [f"{os.path.basename(i['filepath'])} {i.get('architecture')}"
            for i in threadpool_info() if i.get("internal_api") == "openblas"]


def _ctypes() -> list[str]:
    import numpy
    import scipy
    out = []
    for mod in (numpy, scipy):
        for lib in sorted(glob.glob(os.path.dirname(mod.__file__) + ".libs/*openblas*.so*")):
            dll = ctypes.CDLL(lib)
            for sym in ("scipy_openblas_get_corename64_", "scipy_openblas_get_corename",
                        "openblas_get_corename64_", "openblas_get_corename"):
                f = getattr(dll, sym, None)
                if f is not None:
                    f.restype = ctypes.c_char_p
                    out.append(f"{os.path.basename(lib)} {f().decode()}")
                    break
    return out


def main() -> int:
    found = _threadpoolctl() or _ctypes()
    if not found:
        print("no OpenBLAS found")
        return 1
    print("; ".join(found))
    return 0


if __name__ == "__main__":
    sys.exit(main())
