"""An independent render of a Shadertoy shader: pygfx's wgpu-shadertoy, which wraps the
original text its own way (into GLSL 4.50 for naga) and draws it through wgpu.

It needs wgpu 0.21.1 while this project runs a newer wgpu, so it lives in its own
virtual environment (`.cache/shadertoy-env`, made on first use with pip) and runs in a
child process with WGPU_FORCE_OFFSCREEN=true (../shared/docs/runtimes.md). Its
snapshots are 8-bit RGBA, top row first, as the canonical render is.
"""
from __future__ import annotations

import os
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

from transpile.errors import FormaError
from transpile.files import cache_dir

PINS = ["wgpu-shadertoy==0.2.0", "wgpu==0.21.1", "numpy"]
# argv: shader, width, height, out.npy, channels.json, times...; channels.json lists, per
# channel 0..3, null or [an uint8 RGBA .npy, top row first, and its wrap]. The frame,
# time step and date are what the plate maps iFrame, iTimeDelta and iDate to
# (transpile/importers/shadertoy.py), so both sides see the same inputs.
CHILD = """import json, math, sys
import numpy as np
from wgpu_shadertoy import Shadertoy
from wgpu_shadertoy.inputs import ShadertoyChannelTexture
src = open(sys.argv[1], encoding="utf-8").read()
w, h, out = int(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
chans = [None if c is None else ShadertoyChannelTexture(np.load(c[0]), wrap=c[1], vflip=True)
         for c in json.load(open(sys.argv[5]))]
shader = Shadertoy(src, resolution=(w, h), offscreen=True, inputs=chans)
shots = [np.asarray(shader.snapshot(float(t), time_delta=1.0 / 60.0, frame=int(math.floor(float(t) * 60.0)),
                                    date=(0.0, 0.0, 0.0, float(t)))) for t in sys.argv[6:]]
np.save(out, np.stack(shots))
"""


def environment() -> Path:
    """The interpreter of the reference's own environment, made once."""
    env = cache_dir() / "shadertoy-env"
    python = env / "bin" / "python"
    if python.exists():
        return python
    made = subprocess.run([sys.executable, "-m", "venv", str(env)], capture_output=True, text=True)
    pip = subprocess.run([str(python), "-m", "pip", "install", "--quiet", *PINS],
                         capture_output=True, text=True) if made.returncode == 0 else made
    if pip.returncode != 0:
        import shutil
        shutil.rmtree(env, ignore_errors=True)
        last = (pip.stderr or pip.stdout).strip().splitlines()[-1:] or ["?"]
        raise FormaError(f"could not make the wgpu-shadertoy environment ({' '.join(PINS)}): "
                         f"{last[0]}")
    return python


def snapshots(source: str, size: tuple[int, int], times: list[float],
              channels: dict | None = None) -> np.ndarray:
    """(len(times), h, w, 4) uint8: the original text as wgpu-shadertoy draws it.
    `channels`: {k: (uint8 RGBA image, top row first, wrap)} on iChannel k."""
    import json
    python = environment()
    with tempfile.TemporaryDirectory() as tmp:
        src, script, out = Path(tmp) / "shader.glsl", Path(tmp) / "child.py", Path(tmp) / "out.npy"
        src.write_text(source, encoding="utf-8")
        script.write_text(CHILD, encoding="utf-8")
        chans = []
        for k in range(4):
            if k in (channels or {}):
                img, wrap = channels[k]
                np.save(Path(tmp) / f"chan{k}.npy", np.ascontiguousarray(img, np.uint8))
                chans.append([str(Path(tmp) / f"chan{k}.npy"), wrap])
            else:
                chans.append(None)
        (Path(tmp) / "channels.json").write_text(json.dumps(chans), encoding="utf-8")
        env = dict(os.environ, WGPU_FORCE_OFFSCREEN="true")
        proc = subprocess.run([str(python), str(script), str(src), str(size[0]), str(size[1]),
                               str(out), str(Path(tmp) / "channels.json"), *map(repr, times)],
                              capture_output=True, text=True, env=env, timeout=600)
        if proc.returncode != 0:
            tail = proc.stderr.strip().splitlines()[-1:] or ["?"]
            raise FormaError(f"wgpu-shadertoy failed: {tail[0]}")
        return np.load(out)


def levels(img: np.ndarray) -> np.ndarray:
    """A float render as the 8 bits a snapshot holds: RGB clamped and rounded."""
    return np.round(np.clip(np.nan_to_num(img[..., :3]), 0.0, 1.0) * 255.0).astype(np.int16)
