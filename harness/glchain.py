"""A multipass chain drawn on the GPU: the GL paths' render of a multipass plate (the
canonical source and the TD emulation; harness/multipass.py picks it for a path that
gives a Shader, harness/gl.py). Each pass's program is built once a run and drawn every
frame: a pass some channel reads straight into its RGBA16F hand-on texture, rounding its
output to float16 in its own draw (below), another into an RGBA32F framebuffer, as
Shadertoy draws its float buffers. What a pass hands on stays on the GPU, bound straight
to the samplers of the passes that read it, with the channel's wrap and the plate's
bilinear filter (gl.sampled, the per-pass path's sampling, on a sampler object a
channel, so two channels may read one texture two ways). A pass read as a previous frame
has two (ping-pong): this frame's is written while the last one's is read; both start
cleared, the zeros before frame 0. Only what a check compares comes back: every pass's
output at the frames of its times; a pass no channel reads (the image) is drawn at those
frames only.

Float16, kept: a pass hands on its RGBA32F output rounded to float16, in an RGBA16F
texture, as the per-pass path does (multipass.py, inputs.as_input). Blink and WGSL stay
on that path, and WGSL must: WebGPU filters RGBA16F but not RGBA32F (no float32-filterable
without a feature), as WebGL2 without OES_texture_float_linear. A GL chain handing on
float32 would be another chain than theirs, and a check would compare the two. So every
path's buffers are Shadertoy's RGBA32F written, float16 read. The rounding is
harness/handon.py's, in the pass's own draw into that texture where the pass's output is
found among its tokens, else a draw of its own after the pass's (handon.ROUND). What
comes back is that texture (for a pass no channel reads, its RGBA32F target rounded by
numpy): the per-pass path's numbers, bit for bit (tests/test_multipass.py compares the
two, and the rounding with numpy).
"""
from __future__ import annotations

import numpy as np

from transpile.errors import FormaError

from . import cache
from .gl import ES_VERTEX, Shader, assign_units, context, sampled
from .handon import ROUND, in_draw
from .inputs import GENERATED, as_input, digest


def run(mp, shader, size, steps: list, checked: set) -> dict:
    """{frame: {pass: its output}} for each frame of `checked`, stepping `steps` in order;
    `shader(plate, size, t)` is the path's Shader of a pass, made once a run, at the first
    frame (a later frame's differs in its clock uniform only: that is set each frame).
    Cached like a render, the key holding those Shaders, the channels, the images read and
    the frames."""
    frames = sorted(checked)
    first = steps[0] / mp.fps
    drawn = {p.name: shader(p.plate, size, first) for p in mp.passes}
    images = sorted({c.name for p in mp.passes for c in p.channels if c.source == "image"})
    parts = ["gl-chain", context().device.renderer, list(size), mp.fps, list(steps), frames,
             [[p.name, s.vertex, s.fragment, sorted(s.uniforms.items()), s.samplers, s.clock,
               [(c.source, c.name, c.previous) for c in p.channels]]
              for p, s in zip(mp.passes, drawn.values())],
             images, digest([GENERATED[n]() for n in images])]
    return stepped(mp, size, steps, checked, parts, lambda: Chain(mp, drawn, size))


def stepped(mp, size, steps: list, checked: set, parts: list, make) -> dict:
    """A device chain's run (this module's, harness/wgpuchain.py's), cached like a render
    under `parts`: `make()` its Chain, drawn at each of `steps`, read at the `checked`
    frames, released at the end; {frame: {pass: its output}}."""
    frames, n = sorted(checked), len(mp.passes)

    def compute():
        out = np.empty((len(frames) * n, size[1], size[0], 4), np.float32)
        chain = make()
        try:
            for f in steps:
                chain.frame(f / mp.fps, every=f in checked)
                if f in checked:
                    chain.read(out[frames.index(f) * n:][:n])
            return out
        finally:
            chain.release()
    stack = cache.image(parts, compute)
    return {f: {p.name: stack[i * n + k] for k, p in enumerate(mp.passes)}
            for i, f in enumerate(frames)}


def next_slot(slots: list, last):
    """Where a pass hands on this frame: the slot its last frame's is not (ping-pong)."""
    return slots[1] if len(slots) > 1 and last is slots[0] else slots[0]


class Chain:
    """The GPU objects of one run: a program, its vertex array and a sampler a channel a
    pass; the RGBA16F hand-on texture(s) of a pass some channel reads (two for one read
    as the previous frame), and an RGBA32F target for a pass that draws it unrounded
    (no channel reads it, or its output was not found: handon.in_draw); the generated
    images uploaded once; released by release(). `drawn`: {pass: its Shader}."""

    def __init__(self, mp, drawn: dict, size):
        self.gl = context()
        self.gl.current()
        ctx = self.gl.ctx
        self.mp, self.size = mp, tuple(size)
        self.made: list = []
        self.read_by = mp.read
        self.passes = {}       # pass -> (Shader, program, vertex array, a sampler a channel)
        self.rounds = set()    # the passes rounding their output in their own draw
        for p in mp.passes:
            s = drawn[p.name]
            prog = self.rounding(s) if p.name in self.read_by else None
            if prog is not None:
                self.rounds.add(p.name)
            else:
                prog = self.gl.program(s.vertex, s.fragment, s.what)
            assign_units(prog, [n for n, _ in s.samplers])
            for name, value in s.uniforms.items():
                if name in prog:
                    prog[name].value = value
            samplers = [self.keep(sampled(ctx.sampler(), wrap)) for _, wrap in s.samplers]
            self.passes[p.name] = (s, prog, self.vao(prog), samplers)
        read_last = {c.name for p in mp.passes for c in p.channels
                     if c.source == "pass" and c.previous}
        self.target = {}       # pass -> its RGBA32F framebuffer
        self.slots = {}        # pass -> [(RGBA16F texture, its framebuffer)]
        for p in mp.passes:
            if p.name not in self.rounds:
                target = self.keep(ctx.texture(size, 4, dtype="f4"))
                self.target[p.name] = self.keep(ctx.framebuffer([target]))
            self.slots[p.name] = []
            for _ in range(0 if p.name not in self.read_by else 2 if p.name in read_last else 1):
                tex = self.keep(ctx.texture(size, 4, dtype="f2"))
                fbo = self.keep(ctx.framebuffer([tex]))
                fbo.clear(0.0, 0.0, 0.0, 0.0)
                self.slots[p.name].append((tex, fbo))
        # the frame before 0: zeros
        self.last = {name: slots[0] for name, slots in self.slots.items() if slots}
        self.now: dict = {}
        self.images = {c.name: self.keep(self.gl.upload(GENERATED[c.name]()))
                       for p in mp.passes for c in p.channels if c.source == "image"}
        self.round = None      # handon.ROUND's program and vertex array, where a pass needs it
        if any(p.name in self.read_by and p.name not in self.rounds for p in mp.passes):
            prog = self.gl.program(ES_VERTEX, ROUND, "float16 hand-on")
            prog["src"].value = 0
            self.round = (prog, self.vao(prog))

    def rounding(self, s: Shader):
        """The pass's program rounding its output in its draw (handon.in_draw), or None:
        its output not found, or that program not compiling where the pass alone may
        (then the pass alone is built, and its error, if any, is its own)."""
        fragment = in_draw(s.fragment)
        if fragment is None:
            return None
        try:
            return self.gl.program(s.vertex, fragment, s.what)
        except FormaError:
            return None

    def keep(self, obj):
        self.made.append(obj)
        return obj

    def vao(self, prog):
        return self.keep(self.gl.ctx.vertex_array(prog, [(self.gl.vbo, "2f", "a_pos")]))

    def frame(self, t: float, every: bool = True) -> None:
        """The passes at time t, in order: `every` one, or (a frame not compared) those
        some channel reads, the others drawing nothing any frame reads. This frame's
        hand-on becomes the last frame's."""
        self.gl.current()
        self.now = {}
        for p in self.mp.passes:
            if not every and p.name not in self.read_by:
                continue
            s, prog, vao, samplers = self.passes[p.name]
            for unit, (c, sampler) in enumerate(zip(p.channels, samplers)):
                sampler.texture = (self.images[c.name] if c.source == "image" else
                                   (self.last if c.previous else self.now)[c.name][0])
                sampler.use(location=unit)
            if s.clock in prog:
                prog[s.clock].value = float(t)
            slots = self.slots[p.name]
            # hand on, into the slot the last frame's is not
            slot = next_slot(slots, self.last[p.name]) if slots else None
            target = slot[1] if p.name in self.rounds else self.target[p.name]
            target.use()
            target.clear(0.0, 0.0, 0.0, 0.0)
            vao.render()
            if slot is None:
                continue
            if p.name not in self.rounds:
                # unit 0 with no pass's sampler (this one's, or the last pass's left bound):
                # ROUND reads texels whole, and a linear float sampler needs an extension
                self.gl.ctx.clear_samplers(0, 1)
                target.color_attachments[0].use(location=0)
                slot[1].use()
                self.round[1].render()
            self.now[p.name] = slot
        self.last = {**self.last, **self.now}

    def read(self, out: np.ndarray) -> None:
        """Every pass's output of the frame drawn last (frame(every=True)) into out[k],
        pass by pass, top row first, float16 values as float32: a pass handed on, its
        hand-on texture; another, its RGBA32F target rounded as inputs.as_input rounds."""
        self.gl.current()
        w, h = self.size
        full = np.empty((h, w, 4), np.float32)
        for k, p in enumerate(self.mp.passes):
            if self.slots[p.name]:
                # read as float32: the driver widens each float16 exactly, no numpy pass
                self.now[p.name][1].read_into(full, components=4, dtype="f4")
            else:
                self.target[p.name].read_into(full, components=4, dtype="f4")
                full = as_input(full)
            out[k] = full[::-1]

    def release(self) -> None:
        self.gl.current()
        for obj in reversed(self.made):
            obj.release()
        self.made.clear()
