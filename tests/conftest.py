"""Shared test configuration: the package is importable from this checkout in subprocesses too."""

from __future__ import annotations

import os
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture
def child_env() -> dict[str, str]:
    """Environment for subprocesses that import ``wsm`` from this checkout."""
    path = os.pathsep.join(p for p in (str(ROOT), os.environ.get("PYTHONPATH", "")) if p)
    return {**os.environ, "PYTHONPATH": path}


if str(ROOT) not in sys.path:  # running pytest without installing the package
    sys.path.insert(0, str(ROOT))
