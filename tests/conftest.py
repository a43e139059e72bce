"""Shared test set-up: tests/strategies.py (hypothesis strategies for exact random polygons) is
importable as ``strategies`` whatever pytest's import mode."""

import sys
from pathlib import Path

_HERE = str(Path(__file__).resolve().parent)
if _HERE not in sys.path:
    sys.path.insert(0, _HERE)

# Property-based tests: on CI (CI=true, as .ci/run is started) the examples are derandomized, so
# a run is reproducible and a submission's result does not depend on the draw; at a developer's
# desk they are random, and hypothesis's example database keeps what it found.
import os

from hypothesis import settings

settings.register_profile("ci", derandomize=True, print_blob=True)
if os.environ.get("CI", "").lower() in ("1", "true", "yes"):
    settings.load_profile("ci")
