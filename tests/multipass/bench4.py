"""The issue's benchmark figure: a 4-pass plate (chain4.json: a pattern, then three
pointwise steps, a pass each) against its single-pass equivalent (chain4_single.glsl:
the same four steps in one mainImage, the same image to float16 rounding), seconds per
frame on every path, cold (no render cache), then warm (every program built), and a GL
path's chain also a render a pass (harness/multipass.py, bench). Prints JSON; asserts
nothing about time.

    python tests/multipass/bench4.py [FRAMES]
"""
from __future__ import annotations

import json
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent.parent))
from forma.cli import main  # noqa: E402


def figure(frames: int) -> dict:
    import numpy as np
    from harness import multipass as chain
    from harness.targets import TARGETS
    from transpile.multipass import load
    from transpile.plate import load_plate
    with tempfile.TemporaryDirectory() as tmp:
        for argv in (["import", "shadertoy", str(HERE / "chain4.json"), "-o",
                      f"{tmp}/chain4.passes.json", "--plate", "1063"],
                     ["import", "shadertoy", str(HERE / "chain4_single.glsl"), "-o",
                      f"{tmp}/chain4_single.glsl", "--plate", "1067"]):
            assert main(argv) == 0
        mp, single = load(f"{tmp}/chain4.passes.json"), load_plate(f"{tmp}/chain4_single.glsl")
        out = chain.bench(mp, single, [TARGETS[t] for t in ("td", "blink", "wgsl")],
                          frames=frames)
        # after the figure: drawn before it, these built the canonical's programs, and
        # its cold run was warm (until 2026-12-18)
        same = chain.run(mp, chain.canonical, chain.SIZE, 0.5)["image"]
        one = chain.canonical(single, chain.SIZE, 0.5, [])
        out["same_image_max_diff"] = float(np.abs(same - one)[..., :3].max())
        return out


if __name__ == "__main__":
    print(json.dumps(figure(int(sys.argv[1]) if len(sys.argv) > 1 else 8), indent=1))
