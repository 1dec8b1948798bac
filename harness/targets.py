"""The port targets as the check sees them: each back end of transpile's registry, with
the compilers its validation needs (injected here, since they are the harness's) and,
for a port that renders, how to render it."""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import numpy as np

from transpile.backends import Backend, Tools, blink as blink_port, registry, td
from transpile.backends.common import Options
from transpile.plate import Plate
from transpile.project import active

from . import blink, blinkchain, nuke_paste, nuke_run, render, setup_run, webgpu, wgpuchain
from .inputs import for_plate


def ports_dir() -> Path:
    """The ports' folder of the project the command works in (its forma.toml's `ports`)."""
    return active().ports


TOOLS = Tools(compile_kernel=lambda text, name, file: blink.compile_kernel(text, name, file, port=True),
              run_setup=setup_run.run, run_nuke=nuke_run.run, paste_nk=nuke_paste.run,
              wgsl=webgpu.validate)


@dataclass(frozen=True)
class Target:
    backend: Backend
    # render the port of `plate` with params at `values`: (image, seconds per frame);
    # None for a file that is checked as text only
    render: Callable[..., tuple[np.ndarray, list]] | None
    # on a GL path, the render of `plate` less its images (a harness/gl.py Shader), for a
    # multipass chain drawn on the GPU (harness/glchain.py); None elsewhere
    shader: Callable | None = None
    # a context in which many renders (a chain's frames) cost less than each alone (the
    # Blink binary kept running: blink.serving); None where there is none
    session: Callable | None = None
    # a multipass chain drawn on the device, its buffers kept there (mp, size, steps,
    # checked) -> {frame: {pass: image}}: WGSL's (harness/wgpuchain.py); None elsewhere
    chain: Callable | None = None

    @property
    def name(self) -> str:
        return self.backend.name

    @property
    def title(self) -> str:
        return self.backend.title

    def emit(self, plate: Plate, options: Options | None = None) -> str:
        return self.backend.emit(plate, options)

    def port(self, plate: Plate, options: Options | None = None):
        """The text and its Interface (knobs, uniforms, inputs), emitted once per plate
        and options (transpile/backends/memo.py)."""
        return self.backend.port(plate, options)

    def validate(self, text: str, file: str, plate: Plate) -> None:
        self.backend.validate(text, file, plate, TOOLS)

    def path(self, plate: Plate, ports: Path | None = None) -> Path:
        return self.backend.path(plate, ports_dir() if ports is None else ports)


def _render_td(plate: Plate, values: dict, size=render.CARD, t: float = 0.0, repeat: int = 1,
               options: Options | None = None, inputs: list | None = None):
    # TD params are consts, so a tuple is a port emitted at those values; live ones are
    # uniforms, set as the Vectors page would
    inputs = inputs if inputs is not None else for_plate(plate)
    return render.draw(_td_shader(plate, values, size, t, options, len(inputs)), size, inputs,
                       repeat)


def _td_shader(plate: Plate, values: dict, size=render.CARD, t: float = 0.0,
               options: Options | None = None, inputs: int | None = None):
    """_render_td's render less its images (a multipass chain on the GPU binds its own)."""
    options = options or Options()
    opts = Options(values=values, live=options.live, bake=options.bake, off=options.off)
    text = td.emit(plate, opts)
    live = {p.name: (int if p.type.name == "int" else float)(values.get(p.name, p.default))
            for p in plate.params if options.live is not None and p.name in options.live}
    return render.td_shader(text, size, t, f"TD port of {plate.name}", live,
                            len(plate.images) if inputs is None else inputs,
                            [im.wrap for im in plate.images])


def _render_blink(plate: Plate, values: dict, size=render.CARD, t: float = 0.0, repeat: int = 1,
                  double: bool = False, options: Options | None = None, inputs: list | None = None):
    # Blink params are knobs: one compile of the port, then each tuple is knob values
    port = blink_port.port(plate, options or Options())  # emitted once (transpile's memo)
    face = port.interface
    binary = blink.compile_kernel(port.text, face.entry, f"{plate.name}.blink", double,
                                  port=True)
    knob_names = {n for n, _ in face.params}
    knobs = {n: v for n, v in values.items() if n in knob_names}  # a knob per reached param
    if face.timed:
        knobs["u_t"] = t
    images = inputs if inputs is not None else for_plate(plate)
    # the inputs the kernel reads, in its order: an image no reached code reads is none
    # of the kernel's (a Shadertoy channel read only in a function plate() never calls)
    return blink.run_kernel_timed(binary, size, knobs, repeat, [images[i] for i, _ in face.inputs])


def _render_wgsl(plate: Plate, values: dict, size=render.CARD, t: float = 0.0, repeat: int = 1,
                 options: Options | None = None, inputs: list | None = None):
    # WGSL params live in a uniform struct: one module, then each tuple is its bytes
    options = options or Options()
    port = registry()["wgsl"].port(plate, options)  # emitted once (transpile's memo)
    live_names = {n for n, _ in port.interface.params}
    live = {n: v for n, v in values.items() if n in live_names}
    return webgpu.render(plate, port.text, live, size, t, repeat, options, inputs)


RENDERS = {"td": _render_td, "blink": _render_blink, "wgsl": _render_wgsl}
SHADERS = {"td": _td_shader}
SESSIONS = {"blink": blink.serving}
CHAINS = {"blink": blinkchain.run, "wgsl": wgpuchain.run}
TARGETS: dict[str, Target] = {n: Target(b, RENDERS.get(n) if b.renders else None,
                                        SHADERS.get(n) if b.renders else None,
                                        SESSIONS.get(n) if b.renders else None,
                                        CHAINS.get(n) if b.renders else None)
                              for n, b in registry().items()}
# every render path: the page's own source, then each port that renders
PATHS = ("canonical",) + tuple(n for n, t in TARGETS.items() if t.render is not None)
