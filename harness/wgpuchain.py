"""A multipass chain drawn through wgpu with its buffers kept on the device: the WGSL
path's render of a multipass plate, as glchain.py is the GL paths'. Each pass's port is
one pipeline a run (webgpu.WebGPU.pipeline). What a pass hands on is rounded to float16
on the device into an rgba16float texture, in the pass's own draw (IN_DRAW below) or, for
a pass taking derivatives, a draw of its own (ROUND) after the pass's into a target of
the adapter's own (rgba32float, or the float bits in rgba32uint on wgpu's GL back end),
as a pass no channel reads is drawn. The hand-on is bound straight to the passes that
read it with the input's wrap and the plate's linear filter, as the per-pass path uploads
each output (webgpu.upload): the same texels, so the same picture bit for bit
(tests/test_multipass.py compares the two). A pass read as a previous frame has two
textures (ping-pong), both zero before frame 0, as WebGPU clears a new texture. Only the
checked frames come back.
"""
from __future__ import annotations

import numpy as np

from transpile.backends import registry, wgsl as wgsl_port
from transpile.backends.common import Options

from . import glchain, webgpu
from .inputs import GENERATED, as_input, digest

# Each channel's float bits rounded to float16 (to nearest, ties to even; overflow to
# infinity) and back to float32, in exact arithmetic: harness/handon.py's in WGSL. A
# driver's own conversion on writing a float to rgba16float is its own choice (llvmpipe's
# truncates); a value this makes is a float16, so that write keeps it.
HALF = """
// harness only: the hand-on between the passes of a chain (harness/wgpuchain.py)
fn forma_chain_half(b: vec4<u32>) -> vec4<f32> {
    let a = b & vec4<u32>(0x7fffffffu);
    // a normal float16: the low 13 of float32's 23 bits rounded off
    var x = (a + vec4<u32>(0xfffu) + ((a >> vec4<u32>(13u)) & vec4<u32>(1u))) & vec4<u32>(~0x1fffu);
    // under 2^-14 a float16 is a whole number of 2^-24s: that number rounded as a whole
    // number, ties to even (WGSL's round; the scalings by powers of two are exact)
    let small = bitcast<vec4<u32>>(round(bitcast<vec4<f32>>(a) * 16777216.0) * 5.9604644775390625e-8);
    x = select(x, small, a < vec4<u32>(0x38800000u));
    x = select(x, vec4<u32>(0x7f800000u), a >= vec4<u32>(0x477ff000u));  // 65520 and up
    x = select(x, a, a >= vec4<u32>(0x7f800000u));                         // as they are
    return bitcast<vec4<f32>>((b & vec4<u32>(0x80000000u)) | x);
}
"""
# The rounding as a draw of its own, reading a pass's target. The row is flipped: a
# target comes back top row first, and a texture a pass reads is bottom row first, as GL's.
ROUND = HALF + """
@group(0) @binding(0) var src: texture_2d<SCALAR>;

@vertex
fn vs_main(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    let p = vec2<f32>(f32((i << 1u) & 2u), f32(i & 2u));
    return vec4<f32>(p * 2.0 - 1.0, 0.0, 1.0);
}

@fragment
fn fs_main(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    let height = i32(textureDimensions(src).y);
    return forma_chain_half(BITS(textureLoad(src, vec2<i32>(i32(pos.x), height - 1 - i32(pos.y)), 0)));
}
"""
# The rounding in the pass's own draw: an entry point appended to its port, as
# webgpu.BITS_ENTRY is, calling the port's forma_pixel at the pixel whose row is this
# one's flipped (HEIGHT - y: a pixel centre's, exact), so the row order is the hand-on
# texture's without a draw to flip it. Not for a plate taking derivatives, which the
# flipped rows would change (rounds_in_draw).
IN_DRAW = HALF + """
// harness only: the port's colour handed on to the next pass, rounded, rows flipped
@fragment
fn forma_chain_hand_on(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    let flipped = vec4<f32>(position.x, HEIGHT - position.y, position.z, position.w);
    return forma_chain_half(bitcast<vec4<u32>>(forma_pixel(flipped)));
}
"""
DERIVATIVES = {"dFdx", "dFdy", "fwidth"}


def round_source(float_target: bool) -> str:
    """ROUND reading the adapter's target: float32 texels, or their bits as uint."""
    scalar, bits = ("f32", "bitcast<vec4<u32>>") if float_target else ("u32", "")
    return ROUND.replace("SCALAR", scalar).replace("BITS", bits)


def rounds_in_draw(plate) -> bool:
    """Whether the pass rounds its output in its own draw (IN_DRAW): it takes no
    derivative."""
    from transpile import ast as A
    return not any(isinstance(n, A.Call) and n.name in DERIVATIVES for n in plate.unit.walk())


def port(plate):
    """The pass plate's WGSL port as the per-pass path renders it (its default options)."""
    return registry()["wgsl"].port(plate, Options()).text


def run(mp, size, steps: list, checked: set) -> dict:
    """{frame: {pass: its output}} for each frame of `checked`, stepping `steps` in order,
    as glchain.run; cached like a render."""
    ctx = webgpu.context()
    frames = sorted(checked)
    images = sorted({c.name for p in mp.passes for c in p.channels if c.source == "image"})
    parts = ["wgpu-chain", ctx.name, list(size), mp.fps, list(steps), frames,
             [[p.name, port(p.plate), [list(x) for x in webgpu.params(p.plate, p.plate.defaults(), size, 0.0)],
               [(tb, sb, im.index, im.wrap) for im, tb, sb in wgsl_port.image_bindings(p.plate)],
               [(c.source, c.name, c.previous) for c in p.channels]] for p in mp.passes],
             images, digest([GENERATED[n]() for n in images])]
    return glchain.stepped(mp, size, steps, checked, parts, lambda: Chain(mp, size))


class Pass:
    """One pass's device objects: its pipeline, Params buffer, hand-on textures (none
    where no channel reads it, two where one reads its last frame) and, where it draws
    its output unrounded (no channel reads it, or it takes derivatives), a target."""

    def __init__(self, ctx, p, size, slots: int):
        wgpu, dev = ctx.wgpu, ctx.device
        self.p, self.plate = p, p.plate
        text, file = port(p.plate), f"{p.plate.name}.wgsl"
        # a pass read by a channel draws straight into its hand-on texture where it can
        self.rounds = bool(slots) and rounds_in_draw(p.plate)
        self.pipeline = (ctx.pipeline(text + IN_DRAW.replace("HEIGHT", f"{float(size[1])!r}"),
                                      file, ctx.wgpu.TextureFormat.rgba16float,
                                      "forma_chain_hand_on")
                         if self.rounds else ctx.pipeline(text, file))
        self.bindings = wgsl_port.image_bindings(p.plate)
        # a frame's Params differ in the clock alone: the rest found once
        self.fixed = webgpu.params(p.plate, p.plate.defaults(), size, 0.0)
        self.ubo = dev.create_buffer(size=len(webgpu.pack(self.fixed)),
                                     usage=wgpu.BufferUsage.UNIFORM | wgpu.BufferUsage.COPY_DST)
        self.groups: dict = {}  # the textures it reads (ids) -> its bind group
        use = wgpu.TextureUsage
        self.target = None if self.rounds else dev.create_texture(
            size=(size[0], size[1], 1), format=ctx.format,
            usage=use.RENDER_ATTACHMENT | use.TEXTURE_BINDING | use.COPY_SRC)
        self.slots = [dev.create_texture(size=(size[0], size[1], 1),
                                         format=wgpu.TextureFormat.rgba16float,
                                         usage=use.RENDER_ATTACHMENT | use.TEXTURE_BINDING | use.COPY_SRC)
                      for _ in range(slots)]


class Chain:
    """The device objects of one run, and a frame's passes drawn in order."""

    def __init__(self, mp, size):
        self.ctx = ctx = webgpu.context()
        self.mp, self.size = mp, tuple(size)
        read_last = {c.name for p in mp.passes for c in p.channels
                     if c.source == "pass" and c.previous}
        self.read_by = mp.read
        self.passes = {p.name: Pass(ctx, p, size, 0 if p.name not in self.read_by else
                                    2 if p.name in read_last else 1) for p in mp.passes}
        self.last = {name: s.slots[0] for name, s in self.passes.items() if s.slots}
        self.now: dict = {}
        self.images = {c.name: ctx.upload(GENERATED[c.name]()) for p in mp.passes
                       for c in p.channels if c.source == "image"}
        self.round = (ctx.pipeline(round_source(ctx.float_target), "float16 hand-on",
                                   ctx.wgpu.TextureFormat.rgba16float)
                      if any(s.slots and not s.rounds for s in self.passes.values()) else None)
        self.staging = None  # read(): every pass's texels, made at the first

    def frame(self, t: float, every: bool = True) -> None:
        """The passes at time t, in order, as glchain.Chain.frame; one submission."""
        dev = self.ctx.device
        enc = dev.create_command_encoder()
        self.now = {}
        for p in self.mp.passes:
            if not every and p.name not in self.read_by:
                continue
            s = self.passes[p.name]
            dev.queue.write_buffer(s.ubo, 0, webgpu.pack(
                [(n, ty, off, float(t) if n == "u_t" else v) for n, ty, off, v in s.fixed]))
            read = [self.images[c.name] if c.source == "image" else
                    (self.last if c.previous else self.now)[c.name]
                    for c in (p.channels[im.index] for im, _, _ in s.bindings)]
            # hand on, into the slot the last frame's is not
            slot = glchain.next_slot(s.slots, self.last[p.name]) if s.slots else None
            self.draw(enc, s.pipeline, self.group(s, read), slot if s.rounds else s.target)
            if slot is None:
                continue
            if not s.rounds:
                self.draw(enc, self.round, self.round_group(s), slot)
            self.now[p.name] = slot
        dev.queue.submit([enc.finish()])
        self.last = {**self.last, **self.now}

    def release(self) -> None:
        """Nothing to do: wgpu-py releases a device object when the last reference goes."""

    def group(self, s: Pass, read: list):
        """The pass's bind group reading these textures (its channels' in binding order),
        made at the first frame that reads them: a run's textures are its own."""
        key = tuple(id(tex) for tex in read)
        if key not in s.groups:
            entries = [{"binding": 0, "resource": {"buffer": s.ubo, "offset": 0,
                                                   "size": s.ubo.size}}]
            for (im, tb, sb), tex in zip(s.bindings, read):
                entries.append({"binding": tb, "resource": tex.create_view()})
                if sb is not None:
                    entries.append({"binding": sb, "resource": self.ctx.sampler(im.wrap)})
            s.groups[key] = (self.ctx.device.create_bind_group(
                layout=s.pipeline.get_bind_group_layout(0), entries=entries), read)
        return s.groups[key][0]

    def round_group(self, s: Pass):
        """ROUND's bind group reading the pass's target."""
        if "round" not in s.groups:
            s.groups["round"] = (self.ctx.device.create_bind_group(
                layout=self.round.get_bind_group_layout(0),
                entries=[{"binding": 0, "resource": s.target.create_view()}]), None)
        return s.groups["round"][0]

    def draw(self, enc, pipeline, group, target) -> None:
        rp = enc.begin_render_pass(color_attachments=[{
            "view": target.create_view(), "load_op": self.ctx.wgpu.LoadOp.clear,
            "store_op": self.ctx.wgpu.StoreOp.store, "clear_value": (0, 0, 0, 0)}])
        rp.set_pipeline(pipeline)
        rp.set_bind_group(0, group)
        rp.draw(3)
        rp.end()

    def read(self, out: np.ndarray) -> None:
        """Every pass's output of the frame drawn last into out[k], top row first: a pass
        handed on, its float16 texture; another, its target rounded as inputs.as_input.
        One copy a pass into one buffer, one submission, one map: a read_texture a pass
        waited for the device four times a frame."""
        w, h = self.size
        wgpu, dev = self.ctx.wgpu, self.ctx.device
        layout = []  # (pass, texture, texel bytes, row stride, offset)
        offset = 0
        for p in self.mp.passes:
            s = self.passes[p.name]
            tex, texel = (self.now[p.name], 8) if s.slots else (s.target, 16)
            stride = -(-w * texel // 256) * 256  # a copy's rows are 256-byte aligned
            layout.append((tex, texel, stride, offset))
            offset += stride * h
        if self.staging is None or self.staging.size != offset:
            self.staging = dev.create_buffer(size=offset, usage=wgpu.BufferUsage.MAP_READ |
                                             wgpu.BufferUsage.COPY_DST)
        enc = dev.create_command_encoder()
        for tex, _, stride, at in layout:
            enc.copy_texture_to_buffer({"texture": tex}, {"buffer": self.staging, "offset": at,
                                                          "bytes_per_row": stride, "rows_per_image": h},
                                       (w, h, 1))
        dev.queue.submit([enc.finish()])
        self.staging.map_sync(wgpu.MapMode.READ)
        try:
            raw = np.frombuffer(self.staging.read_mapped(), np.uint8)
        finally:
            self.staging.unmap()
        for k, (tex, texel, stride, at) in enumerate(layout):
            rows = raw[at:at + stride * h].reshape(h, stride)[:, :w * texel]
            if texel == 8:
                out[k] = np.ascontiguousarray(rows).view(np.float16).reshape(h, w, 4)[::-1]
            else:
                out[k] = as_input(self.ctx.pixels(np.ascontiguousarray(rows).tobytes(), self.size))
