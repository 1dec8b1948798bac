"""Shared fixtures: the repository's shaders and plates."""
from __future__ import annotations

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
SHARED = ROOT.parent / "shared"
PLATES = sorted((ROOT / "shaders").glob("*.glsl"))
TEST_PLATES = sorted((ROOT / "tests" / "plates").glob("*.glsl"))
TEST_SHADERS = sorted((ROOT / "tests" / "shaders").glob("*.glsl")) + TEST_PLATES
ALL_SHADERS = PLATES + TEST_SHADERS


@pytest.fixture(scope="session")
def bulb():
    from transpile.plate import load_plate
    return load_plate(ROOT / "shaders" / "mandelbulb.glsl")
