"""Shared test set-up: the helper modules of tests/ (strategies.py, the hypothesis strategies;
oracles.py, independent reference computations; paper_data.py, the paper's object) are
importable by name whatever pytest's import mode."""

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
