"""Shared test set-up: tests/strategies.py (hypothesis strategies for exact random polygons) is
importable as ``strategies`` whatever pytest's import mode."""

import sys
from pathlib import Path

_HERE = str(Path(__file__).resolve().parent)
if _HERE not in sys.path:
    sys.path.insert(0, _HERE)
