"""The SIMT build of a Blink port against its scalar build: the same bytes, or a bug in
harness/simt.py or harness/blink/simt.h (tests/test_simt.py, scripts/simt_equal.py).

Both builds render the port's own text at a size whose rows end in a part of a group
of eight lanes, at the plate's published values and at a later time, with the plate's
own input images.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from transpile.backends import blink as blink_port
from transpile.plate import Plate

from . import blink
from .inputs import for_plate

SIZE = (21, 9)  # rows of two groups of eight lanes and a group of five


@dataclass
class Outcome:
    name: str
    build: str      # "simt", "diverged" (its run fell back), "scalar" (not carried: why)
    same: bool      # the two renders' bytes
    why: str = ""


def compare(plate: Plate, size=SIZE, times=(0.0, 1.7)) -> Outcome:
    """One plate's Blink port, rendered by each build."""
    port = blink_port.port(plate)
    face = port.interface
    file = f"{plate.name}.blink"
    binary = blink.compile_kernel(port.text, face.entry, file, port=True)
    scalar = blink.scalar_binary(port.text, face.entry, file, port=True)
    knobs = {n: v for n, v in plate.defaults().items() if n in dict(face.params)}
    images = for_plate(plate)
    images = [images[i] for i, _ in face.inputs]
    same = True
    for t in times if face.timed else times[:1]:
        if face.timed:
            knobs["u_t"] = t
        ours = blink.render(binary, size, knobs, images)
        theirs = blink.render(scalar, size, knobs, images)
        same = same and ours.tobytes() == theirs.tobytes()
    simt = blink.simt_binary([(port.text, face.entry, file)])
    if simt is None:
        return Outcome(plate.name, "scalar", same, blink.not_carried(port.text))
    return Outcome(plate.name, "diverged" if blink.diverged(simt) else "simt", same)


def committed_plates(root: Path) -> list[Path]:
    """Every single-pass plate the repository holds a Blink port of."""
    out = []
    for plates, ports in (("shaders", "ports"), ("tests/plates", "tests/ports"),
                          ("tests/imported/plates", "tests/imported/ports")):
        for path in sorted((root / plates).glob("*.glsl")):
            if (root / ports / f"{path.stem}.blink").exists():
                out.append(path)
    return out
