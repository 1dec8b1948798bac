"""Plate composition: plates compose into one unit that validates, or their clashes are
reported with both places."""
from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest
from conftest import ROOT

from harness import render
from harness.gl import ES_VERTEX, context
from transpile.compose import compose, check_composition
from transpile.errors import FormaError
from transpile.plate import load_plate

SHADERS = ROOT / "shaders"


def plate(name):
    return load_plate(SHADERS / f"{name}.glsl")


def test_a_plate_composes_with_itself(bulb):
    text = check_composition([bulb, bulb])
    assert text.count("float bulb_de(vec3 pos, out float trap)") == 1  # shared, not repeated
    assert text.count("vec3 plate_mandelbulb(vec2 uv)") == 1


def test_plates_compose_and_the_unit_renders(bulb):
    plates = [plate("gabor"), plate("worley"), bulb]
    text = check_composition(plates)
    assert text.count("vec3 ramp(float t)") == 1  # the kit, once
    uniforms = {}
    for p in plates:
        uniforms.update(render.canonical_uniforms(p, p.defaults(), render.CARD))
    img, _ = context().render(ES_VERTEX, text, render.CARD, uniforms, "composition")
    assert np.isfinite(img).all() and img[..., :3].std() > 0.01


def test_clashes_are_reported_with_both_places(bulb):
    _, clashes = compose([bulb, plate("mandelbox")])
    names = [c.name for c in clashes]
    assert names == ["p_elev", "p_az", "p_lightaz", "p_iter", "p_steps"]  # other defaults
    assert str(clashes[0]).startswith(str(SHADERS / "mandelbox.glsl") + ":")
    assert "mandelbulb.glsl:" in str(clashes[0])
    with pytest.raises(FormaError, match="clashes with the declaration at"):
        check_composition([bulb, plate("mandelbox")])


def test_a_helper_declared_differently_clashes(tmp_path):
    src = (SHADERS / "worley.glsl").read_text(encoding="utf-8")
    other = tmp_path / "worley2.glsl"
    other.write_text(src.replace("x *= 0x7feb352du;", "x *= 0x7feb352fu;")
                     .replace('"PLATE": 151', '"PLATE": 951'), encoding="utf-8")
    _, clashes = compose([plate("worley"), load_plate(other)])
    assert [c.name for c in clashes][:1] == ["cell_hash"]


def test_forma_compose_command(tmp_path):
    out = tmp_path / "both.glsl"
    r = subprocess.run([sys.executable, "-m", "forma.cli", "compose", "gabor", "worley", "-o",
                        str(out)], capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0 and out.exists(), r.stderr
    r = subprocess.run([sys.executable, "-m", "forma.cli", "compose", "mandelbulb", "mandelbox"],
                       capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 1 and "5 name clashes" in r.stderr and "p_elev" in r.stderr
