"""A multipass chain drawn by the Blink emulation in one process: the Blink path's render
of a multipass plate, as wgpuchain.py is WGSL's and glchain.py the GL paths'. Every
pass's kernel is the object its single render links (blink.kernel_object); one binary
links them all (blink.compile_chain), and `runner --chain` (harness/blink/runner.cpp)
renders each pass as a render of its own renders it (made and define()d afresh, its
knobs, u_t, its inputs, init, every row), then hands its output on in memory, rounded to
float16 as numpy rounds it (runner.cpp's half(), harness/handon.py's rule), as Nuke
hands a node's output to the next. The per-pass path (multipass._per_pass) hands it on
through files and numpy: the same numbers bit for bit (tests/test_multipass.py). A pass
read as a previous frame reads the last frame's output, zeros before frame 0; only the
checked frames come back.
"""
from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np

from transpile.backends import blink as blink_port
from transpile.errors import FormaError

from . import blink, glchain
from .inputs import GENERATED, digest


def run(mp, size, steps: list, checked: set) -> dict:
    """{frame: {pass: its output}} for each frame of `checked`, stepping `steps` in order,
    as glchain.run; cached like a render. Two passes may draw one plate (one kernel,
    linked once); two plates are two names (a manifest's PLATE is a bare file name, its
    kernel Forma_ and its stem)."""
    ports = [blink_port.port(p.plate) for p in mp.passes]
    binary = blink.compile_chain([(port.text, port.interface.entry, f"{p.plate.name}.blink")
                                  for p, port in zip(mp.passes, ports)])
    images = sorted({c.name for p in mp.passes for c in p.channels if c.source == "image"})
    passes = [_pass_line(mp, p, port, images) for p, port in zip(mp.passes, ports)]
    while True:
        parts = ["blink-chain", binary.name, list(size), mp.fps, list(steps), sorted(checked),
                 passes, images, digest([GENERATED[n]() for n in images])]
        try:
            return glchain.stepped(mp, size, steps, checked, parts,
                                   lambda: Chain(binary, size, passes, images))
        except Diverged as e:  # the SIMT build's lanes diverged: the scalar build's chain
            # (once: only a SIMT binary raises Diverged)
            binary = blink.scalar_of(binary, e.said)


def _pass_line(mp, p, port, images: list) -> list:
    """`pass READ TIMED INPUTS KNOB=V...`: whether a channel reads it, whether it has the
    clock knob (set each frame), its inputs in channel order (image, this frame's pass,
    the last frame's), its knobs at the plate's defaults, as the per-pass path sets them."""
    order = [q.name for q in mp.passes]
    face = port.interface
    read = {i for i, _ in face.inputs}  # a channel only unreached code reads is no input
    inputs = [f"i{images.index(c.name)}" if c.source == "image" else
              f"{'l' if c.previous else 'n'}{order.index(c.name)}"
              for k, c in enumerate(p.channels) if k in read]
    knobs = [f"{n}={float(v)!r}" for n, v in p.plate.defaults().items() if n in dict(face.params)]
    return ["pass", "1" if p.name in mp.read else "0", "1" if face.timed else "0",
            ",".join(inputs) or "-", *knobs]


class Diverged(Exception):
    """A SIMT chain's run stopped where its lanes diverged (blink.scalar_of)."""

    def __init__(self, said: str):
        super().__init__(said)
        self.said = said


class Chain:
    """One `runner --chain` process (a blink.Server): its passes and images given once,
    then frames."""

    def __init__(self, binary: Path, size, passes: list, images: list):
        self.size, self.binary = tuple(size), binary
        self.tmp = tempfile.TemporaryDirectory()
        self.server = blink.Server(binary, ("--chain", str(size[0]), str(size[1])))
        self.n = len(passes)
        try:
            for i, name in enumerate(images):  # Nuke's rows run bottom-up
                img = GENERATED[name]()
                raw = Path(self.tmp.name) / f"image{i}.raw"
                np.ascontiguousarray(img[::-1], dtype="<f4").tofile(raw)
                self.ask(["image", f"{raw}:{img.shape[1]}:{img.shape[0]}"])
            for line in passes:
                self.ask(line)
        except BaseException:
            self.release()
            raise

    def ask(self, fields: list) -> None:
        """One line, answered by its status; what the process said, on failing."""
        failed = self.server.render(fields)
        if failed and blink.DIVERGED in failed and self.binary in blink.SCALAR:
            raise Diverged(failed)
        if failed:
            raise FormaError(f"the Blink chain failed to run: {failed}")

    def frame(self, t: float, every: bool = True) -> None:
        """The passes at time t, in order: `every` one, or those some channel reads."""
        self.ask(["frame", repr(float(t)), "1" if every else "0"])
        self.every = every

    def read(self, out: np.ndarray) -> None:
        """Every pass's output of the frame drawn last (frame(every=True)) into out[k],
        top row first, float16 values as float32."""
        if not getattr(self, "every", False):  # a pass no channel reads is of another frame
            raise RuntimeError("a Blink chain is read after a frame that drew every pass only")
        w, h = self.size
        raw = Path(self.tmp.name) / "frame.raw"
        self.ask(["read", str(raw)])
        out[:self.n] = np.fromfile(raw, dtype="<f4").reshape(self.n, h, w, 4)[:, ::-1]

    def release(self) -> None:
        self.server.close()
        self.tmp.cleanup()
