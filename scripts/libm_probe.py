"""How far each transcendental builtin of the reference renderer (the canonical source on
moderngl: llvmpipe here) and of the Blink emulation (g++'s libm) lands from the correctly
rounded float32 value (numpy, in float64, rounded once), in ulps. The input is drawn in
a channel beside the result, so both are read back exactly. A measurement, not a test
(docs/checking.md quotes a run).

    python scripts/libm_probe.py
"""
from __future__ import annotations

import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

# (the GLSL of x from uv, the builtin's GLSL, numpy's)
PROBES = [
    ("uv.x * 2.0 - 1.0", "asin(x)", np.arcsin), ("uv.x * 2.0 - 1.0", "acos(x)", np.arccos),
    ("uv.x * 16.0 - 8.0", "atan(x)", np.arctan), ("uv.x * 60.0 - 30.0", "sin(x)", np.sin),
    ("uv.x * 60.0 - 30.0", "cos(x)", np.cos), ("uv.x * 3.0 - 1.5", "tan(x)", np.tan),
    ("uv.x * 20.0 + 0.001", "log(x)", np.log), ("uv.x * 20.0 + 0.001", "log2(x)", np.log2),
    ("uv.x * 20.0 - 10.0", "exp(x)", np.exp), ("uv.x * 20.0 - 10.0", "exp2(x)", np.exp2),
    ("uv.x * 8.0 + 0.001", "pow(x, 2.7)", lambda x: np.power(x, 2.7)),
    ("uv.x * 100.0", "sqrt(x)", np.sqrt),
    ("uv.x * 100.0 + 0.001", "inversesqrt(x)", lambda x: 1.0 / np.sqrt(x)),
    ("uv.x * 8.0 - 4.0", "tanh(x)", np.tanh), ("uv.x * 8.0 - 4.0", "sinh(x)", np.sinh),
]


def ulps(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The distance in float32 steps (signs handled: the ordered integer line)."""
    def ordered(v):
        i = v.astype(np.float32).view(np.int32).astype(np.int64)
        return np.where(i < 0, -(i & 0x7FFFFFFF), i)
    return np.abs(ordered(a) - ordered(b))


def main() -> None:
    from harness import render
    from harness.targets import TARGETS
    from transpile.plate import kit_text, load_plate
    tmp = Path(tempfile.mkdtemp())
    print(f"{'builtin':16s} {'reference max':>14s} {'mean':>8s} {'blink max':>10s} {'mean':>8s}")
    for x, call, ref in PROBES:
        src = "\n".join(["#version 300 es", "precision highp float;", '/*{"FORMA": 1, "PLATE": 990, '
                         '"TITLE": "probe", "CREDIT": "probe", "FORMULA": [], "PALETTE": "FRACTALS", '
                         '"PHASE": 0.5}*/', kit_text("head").rstrip("\n"),
                         f"vec3 plate(vec2 uv) {{ float x = {x}; return vec3({call}, x, 0.0); }}",
                         kit_text("main").rstrip("\n"), ""])
        (tmp / "p.glsl").write_text(src, encoding="utf-8")
        plate = load_plate(tmp / "p.glsl")
        size = (4096, 2)
        canon = render.render_canonical(plate, plate.defaults(), size)[0]
        blink = TARGETS["blink"].render(plate, plate.defaults(), size, 0.0)[0]
        row = []
        for img in (canon, blink):
            want = ref(img[..., 1].astype(np.float64)).astype(np.float32)
            d = ulps(img[..., 0], want)[np.isfinite(want) & (np.abs(want) > 1e-3)]
            row += [int(d.max()), float(d.mean())]
        print(f"{call:16s} {row[0]:14d} {row[1]:8.2f} {row[2]:10d} {row[3]:8.2f}")


if __name__ == "__main__":
    main()
