"""The port targets, each as the check sees it: how to emit, validate and render it."""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import numpy as np

from transpile.backends import td
from transpile.backends.common import Options
from transpile.plate import Plate

from . import render

ROOT = Path(__file__).resolve().parent.parent
PORTS = ROOT / "ports"


@dataclass(frozen=True)
class Target:
    name: str
    title: str
    ext: str
    emit: Callable[[Plate, Options], str]
    validate: Callable[[str, str], None]
    # render the port of `plate` with params at `values`: (image, seconds per frame)
    render: Callable[..., tuple[np.ndarray, list]]

    def path(self, plate: Plate, ports: Path = PORTS) -> Path:
        return ports / f"{plate.name}{self.ext}"


def _render_td(plate: Plate, values: dict, size=render.CARD, t: float = 0.0, repeat: int = 1):
    # TD params are consts, so a tuple is a port emitted at those values
    text = td.emit(plate, Options(values=values))
    return render.render_td(text, size, t, repeat, what=f"TD port of {plate.name}")


TARGETS: dict[str, Target] = {
    "td": Target("td", "TouchDesigner GLSL TOP", ".td.glsl", td.emit, td.validate, _render_td),
}
