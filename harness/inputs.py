"""The images a check feeds a plate's image inputs: the same pixels to every path.

A few are generated here (a ramp, a checker, a noise, an image with an alpha edge), and
any image OpenImageIO reads can be given (`--input 0=FILE`). Every image is RGBA
float32, top row first like a render, its values rounded to float16: the GL paths
upload RGBA16F textures (filterable in WebGL2 and WebGPU, where RGBA32F is not), so the
texels every path reads are the same numbers. A GL path uploads the bottom row first,
so texture t runs up as in TouchDesigner and Nuke, and the image stands upright.
"""
from __future__ import annotations

import hashlib
from pathlib import Path

import numpy as np

from transpile.errors import FormaError

SIZE = (192, 144)   # not the card's size, so sampling scales and filters


def _grid(size):
    w, h = size
    y, x = np.mgrid[0:h, 0:w].astype(np.float64)
    return (x + 0.5) / w, (y + 0.5) / h


def ramp(size=SIZE) -> np.ndarray:
    u, v = _grid(size)
    return as_input(np.stack([u, 1.0 - v, 0.5 * (u + v), np.ones_like(u)], -1))


def checker(size=SIZE, cells: int = 8) -> np.ndarray:
    u, v = _grid(size)
    on = (np.floor(u * cells) + np.floor(v * cells * size[1] / size[0])) % 2
    c = np.where(on[..., None] > 0, [0.9, 0.85, 0.2, 1.0], [0.1, 0.2, 0.6, 1.0])
    return as_input(c)


def noise(size=SIZE, seed: int = 14) -> np.ndarray:
    rng = np.random.default_rng(seed)
    c = rng.random((size[1], size[0], 4))
    c[..., 3] = 1.0
    return as_input(c)


def alpha_edge(size=SIZE) -> np.ndarray:
    """Colour everywhere, alpha falling from 1 to 0 across a soft diagonal edge."""
    u, v = _grid(size)
    a = np.clip((u + v - 0.8) * 4.0, 0.0, 1.0)
    return as_input(np.stack([0.8 * u, 0.4 + 0.2 * v, 1.0 - u, a], -1))


GENERATED = {"ramp": ramp, "checker": checker, "noise": noise, "alpha-edge": alpha_edge}


def as_input(c: np.ndarray) -> np.ndarray:
    """An RGBA array as every path reads it: float32 holding float16 values."""
    return np.ascontiguousarray(c.astype(np.float16).astype(np.float32))


def from_file(path: Path) -> np.ndarray:
    """Any image OpenImageIO reads, as RGBA (opaque if it has no alpha)."""
    from .images import read_image
    img = read_image(Path(path))
    if img.shape[2] == 3:
        img = np.concatenate([img, np.ones(img.shape[:2] + (1,), np.float32)], -1)
    return as_input(np.nan_to_num(img[..., :4]))


def for_plate(plate, given: dict | None = None) -> list[np.ndarray]:
    """One image per input of the plate, in its order: given by index, else its DEFAULT."""
    given = given or {}
    check_indices(plate, given)
    return [given[i] if i in given else GENERATED[im.default]() for i, im in enumerate(plate.images)]


def check_indices(plate, given: dict) -> None:
    extra = sorted(set(given) - set(range(len(plate.images))))
    if extra:
        raise FormaError(f"--input {extra[0]}: {plate.name} has {len(plate.images)} image "
                         "input(s), numbered from 0")


def check_plates(paths: list, given: dict) -> None:
    """--input's indexes held to every plate before a check starts: in the check's units
    an index a plate lacks would be that plate's failed row, where it is the command
    line's mistake (exit 2, as forma render says it). A plate that does not load is left
    to the check, whose row says why."""
    from transpile.plate import load_plate
    for path in paths:
        try:
            plate = load_plate(path)
        except FormaError:
            continue
        check_indices(plate, given)


def parse(pairs: list[str]) -> dict:
    """--input INDEX=FILE or INDEX=GENERATED, as {index: image}."""
    out = {}
    for pair in pairs or []:
        index, sep, what = pair.partition("=")
        if not sep or not index.strip().isdigit() or not what:
            raise FormaError(f"--input takes INDEX=FILE (or INDEX={'|'.join(GENERATED)}), not {pair!r}")
        if int(index) in out:
            raise FormaError(f"--input gives image input {int(index)} twice")
        if what not in GENERATED and not Path(what).exists():
            raise FormaError(f"--input {pair}: no such image file (the generated ones are "
                             f"{', '.join(GENERATED)})")
        out[int(index)] = GENERATED[what]() if what in GENERATED else from_file(Path(what))
    return out


def digest(images: list[np.ndarray]) -> list[str]:
    """What a cache key holds of the inputs: their shapes and bytes, hashed."""
    return [f"{im.shape}:{hashlib.sha256(im.tobytes()).hexdigest()[:24]}" for im in images]
