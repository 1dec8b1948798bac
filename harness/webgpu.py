"""Render and validate WGSL ports with wgpu-py (wgpu-native, which carries naga).

`create_shader_module` runs naga's WGSL front end and validator, so validating a port is
compiling it. Rendering is offscreen on whatever adapter wgpu finds: with no GPU that is
the GL back end over EGL on llvmpipe, which cannot render to rgba32float, so the harness
adds one entry point of its own after the port, `forma_bits`, writing the port's colour
as its float bits into an rgba32uint target, read back exactly; where the adapter can
render rgba32float (lavapipe, Mesa's Vulkan driver; a GPU) the port's own fs_main is
drawn. `device()` says which ran. Images come back top row first, as the GL paths'.
"""
from __future__ import annotations

import os
import struct
from collections import OrderedDict
import tempfile
import time
from functools import lru_cache

import numpy as np

from transpile.backends import wgsl as wgsl_port
from transpile.errors import FormaError

from . import cache

PIPELINES = 32  # the texts whose pipelines a device keeps (a chain's passes, a check's ports)

BITS_ENTRY = """
// harness only: the port's colour as its float bits, for a target that can hold them
@fragment
fn forma_bits(@builtin(position) position: vec4<f32>) -> @location(0) vec4<u32> {
    return bitcast<vec4<u32>>(forma_pixel(position));
}
"""


class WebGPU:
    """One adapter: `backend` names one (Vulkan, OpenGL), else wgpu's own choice."""

    def __init__(self, backend: str | None = None):
        try:
            import wgpu
        except ImportError as e:  # pragma: no cover - a dependency of the project
            raise FormaError(f"wgpu-py is not installed ({e})")
        # Mesa's Vulkan loader complains on stderr without one; any private folder serves
        os.environ.setdefault("XDG_RUNTIME_DIR", tempfile.mkdtemp(prefix="forma-xdg-"))
        self.wgpu = wgpu
        prime_types()
        if backend:
            found = [a for a in wgpu.gpu.enumerate_adapters_sync()
                     if a.info.get("backend_type", "").lower() == backend.lower()]
            if not found:
                raise FormaError(f"no WebGPU adapter on the {backend} back end here")
            self.adapter = found[0]
        else:
            self.adapter = wgpu.gpu.request_adapter_sync(power_preference="high-performance")
        if self.adapter is None:
            raise FormaError("no WebGPU adapter: install Mesa's EGL (libegl1 libgl1-mesa-dri) "
                             "or Vulkan driver (mesa-vulkan-drivers)")
        self.device = self.adapter.request_device_sync()
        self.float_target = self._renders_float()
        self.pipelines: OrderedDict = OrderedDict()  # (text, target) -> pipeline (pipeline())

    def _renders_float(self) -> bool:
        fmt = self.wgpu.TextureFormat.rgba32float
        try:
            self.device.create_texture(size=(1, 1, 1), format=fmt,
                                       usage=self.wgpu.TextureUsage.RENDER_ATTACHMENT)
            return self.adapter.info.get("backend_type") != "OpenGL"
        except Exception:
            return False

    @property
    def name(self) -> str:
        i = self.adapter.info
        how = "rgba32float" if self.float_target else "rgba32uint float bits"
        return f"wgpu {i.get('backend_type')} on {i.get('device')} ({how})"

    def module(self, text: str, file: str):
        try:
            return self.device.create_shader_module(code=text)
        except Exception as e:
            raise wgsl_port.naga_error(str(e), file)

    def texture_entries(self, bound: list) -> list:
        """Bind group entries for (texture binding, sampler binding, image, wrap): each
        an rgba16float texture, bottom row first as GL's, a linear sampler clamped to the
        edge or repeating."""
        out = []
        for tb, sb, img, wrap in bound:
            out.append({"binding": tb, "resource": self.upload(img).create_view()})
            if sb is not None:  # a texture only fetched from has no sampler
                out.append({"binding": sb, "resource": self.sampler(wrap)})
        return out

    def upload(self, img: np.ndarray):
        """An image as an rgba16float texture, bottom row first as GL's."""
        wgpu = self.wgpu
        h, w = img.shape[:2]
        tex = self.device.create_texture(size=(w, h, 1), format=wgpu.TextureFormat.rgba16float,
                                         usage=wgpu.TextureUsage.TEXTURE_BINDING | wgpu.TextureUsage.COPY_DST)
        data = np.ascontiguousarray(img[::-1], dtype=np.float16)
        self.device.queue.write_texture({"texture": tex}, data.tobytes(),
                                        {"bytes_per_row": w * 8, "rows_per_image": h}, (w, h, 1))
        return tex

    def sampler(self, wrap: str):
        """The plate's filter (linear) with the input's wrap: repeating or clamped."""
        mode = "repeat" if wrap == "repeat" else "clamp-to-edge"
        return self.device.create_sampler(mag_filter="linear", min_filter="linear",
                                          mipmap_filter="nearest", address_mode_u=mode,
                                          address_mode_v=mode)

    def pixels(self, raw, size) -> np.ndarray:
        """A target's bytes read back, as float32 RGBA (bits reinterpreted, not converted)."""
        w, h = size
        img = np.frombuffer(raw, dtype=np.uint32 if not self.float_target else np.float32)
        img = img.reshape(h, w, 4)
        return np.array(img.view(np.float32), dtype=np.float32)

    def pipeline(self, text: str, file: str, target=None, entry: str = "fs_main"):
        """The port's render pipeline, made once a text (naga's compile and the driver's
        were most of a render's time: a multipass chain renders a pass a frame) and kept
        for the last PIPELINES texts; it is immutable, so any render may use it. Drawn
        into the adapter's own target (`format`: where that is the bits, through
        BITS_ENTRY), or, for a harness shader of its own or a harness entry point added
        to a port, its `entry` into `target`."""
        key = (text, target, entry)
        if key in self.pipelines:
            self.pipelines.move_to_end(key)
            return self.pipelines[key]
        wgpu = self.wgpu
        bits = target is None and not self.float_target
        module = self.module(text + BITS_ENTRY if bits else text, file)
        made = self.device.create_render_pipeline(
            layout="auto",
            vertex={"module": module, "entry_point": "vs_main"},
            fragment={"module": module, "entry_point": "forma_bits" if bits else entry,
                      "targets": [{"format": target or self.format}]},
            primitive={"topology": wgpu.PrimitiveTopology.triangle_list})
        self.pipelines[key] = made
        if len(self.pipelines) > PIPELINES:
            self.pipelines.popitem(last=False)
        return made

    @property
    def format(self):
        fmt = self.wgpu.TextureFormat
        return fmt.rgba32float if self.float_target else fmt.rgba32uint

    def render(self, text: str, size, values: list, file: str, repeat: int = 1, bound=()):
        w, h = size
        wgpu = self.wgpu
        pipeline, fmt = self.pipeline(text, file), self.format
        data = pack(values)
        ubo = self.device.create_buffer_with_data(data=data, usage=wgpu.BufferUsage.UNIFORM)
        group = self.device.create_bind_group(layout=pipeline.get_bind_group_layout(0), entries=[
            {"binding": 0, "resource": {"buffer": ubo, "offset": 0, "size": len(data)}},
            *self.texture_entries(list(bound))])
        tex = self.device.create_texture(size=(w, h, 1), format=fmt,
                                         usage=wgpu.TextureUsage.RENDER_ATTACHMENT | wgpu.TextureUsage.COPY_SRC)
        view = tex.create_view()
        times = []
        for _ in range(repeat):
            start = time.perf_counter()
            enc = self.device.create_command_encoder()
            rp = enc.begin_render_pass(color_attachments=[{
                "view": view, "load_op": wgpu.LoadOp.clear, "store_op": wgpu.StoreOp.store,
                "clear_value": (0, 0, 0, 0)}])
            rp.set_pipeline(pipeline)
            rp.set_bind_group(0, group)
            rp.draw(3)
            rp.end()
            self.device.queue.submit([enc.finish()])
            raw = self.device.queue.read_texture({"texture": tex}, {"bytes_per_row": w * 16},
                                                 (w, h, 1))
            times.append(time.perf_counter() - start)
        return self.pixels(raw, size), times


def prime_types() -> int:
    """Every wgpu struct type wgpu-py asks cffi for ("WGPUX *", "WGPUX[]"), parsed in one
    go; the count primed. wgpu-py's cffi (in-line ABI mode) parses each type string on its
    first use, each parse re-reading every typedef of wgpu.h (about 15 ms): some 40 of
    them, half a second, fell on a process's first render or chain. One parse of all of
    them costs about 30 ms. This reaches into cffi's parser (its private API, cffi 1.15
    to 2.1): where that has moved, nothing is primed and each type is parsed as before;
    the types are the same objects either way (tests/test_wgsl.py)."""
    try:
        from wgpu.backends.wgpu_native._ffi import ffi
        parser = ffi._parser
        names = sorted(n[8:] for n in parser._declarations
                       if n.startswith("typedef ") and "struct " + n[8:] in parser._declarations)
        forms = [(f"{n} *", f"typedef {n} *__forma_t{i};") for i, n in enumerate(names)]
        forms += [(f"{n}[]", f"typedef {n} __forma_a{i}[];") for i, n in enumerate(names)]
        with ffi._lock:
            ast = parser._parse("\n".join(decl for _, decl in forms))[0]
            nodes = ast.ext[-len(forms):]
            for (key, _), node in zip(forms, nodes):
                if key not in ffi._parsed_types:
                    btype = ffi._get_cached_btype(parser._get_type_and_quals(node.type)[0])
                    ffi._parsed_types[key] = (btype, False)
        return len(forms)
    except Exception:  # only time is at stake: the types are parsed on first use instead
        return 0


def pack(values: list) -> bytes:
    """The Params struct's bytes: [(name, WGSL type, offset, value)], size a multiple of 16."""
    end = max(off + (8 if ty.startswith("vec2") else 4) for _, ty, off, _ in values)
    buf = bytearray(-(-end // 16) * 16)
    for _, ty, off, v in values:
        if ty.startswith("vec2"):
            struct.pack_into("<2f", buf, off, *v)
        elif ty == "i32":
            struct.pack_into("<i", buf, off, int(v))
        else:
            struct.pack_into("<f", buf, off, float(v))
    return bytes(buf)


def backends() -> list[str]:
    """The back ends wgpu offers adapters on here (OpenGL; Vulkan with lavapipe)."""
    import wgpu
    return sorted({a.info.get("backend_type", "") for a in wgpu.gpu.enumerate_adapters_sync()})


@lru_cache(maxsize=None)
def context(backend: str | None = None) -> WebGPU:
    """The adapter the WGSL path renders on: FORMA_WGPU_BACKEND (Vulkan or OpenGL) if
    set, else wgpu's choice (Vulkan where lavapipe or a GPU driver is installed)."""
    return WebGPU(backend or os.environ.get("FORMA_WGPU_BACKEND") or None)


def validate(text: str, file: str) -> None:
    """naga's front end and validator on the port, as a located error."""
    key = cache.key("naga", text)
    marker = cache.cache_dir() / "naga" / key[:32]
    if cache.cache_hit(marker):
        return
    context().module(text, file)
    cache.cache_folder("naga")
    marker.touch()


def params(plate, values: dict, size, t: float, options=None) -> list:
    """[(name, WGSL type, offset, value)] of the port's Params struct at `values`, for pack."""
    u = {"u_res": (float(size[0]), float(size[1])), "u_t": float(t)}
    return [(name, ty, off, u[name] if name in u else values.get(name, plate.param(name).default))
            for name, ty, off in wgsl_port.layout(plate, options)]


def render(plate, text: str, values: dict, size, t: float, repeat: int = 1, options=None,
           inputs: list | None = None):
    """The WGSL port of `plate` at `values`: (image, seconds per frame). `inputs`: an
    image per image input of the plate (default: each one's DEFAULT)."""
    from .inputs import digest, for_plate
    filled = params(plate, values, size, t, options)
    images = inputs if inputs is not None else for_plate(plate)
    bound = [(tb, sb, images[im.index], im.wrap)
             for im, tb, sb in wgsl_port.image_bindings(plate, options)]
    ctx = context()
    if repeat > 1:
        return ctx.render(text, size, filled, f"{plate.name}.wgsl", repeat, bound)
    parts = ["wgpu", ctx.name, text, [list(x) for x in filled], list(size),
             [(tb, sb, w) for tb, sb, _, w in bound], digest([img for _, _, img, _ in bound])]
    img = cache.image(parts, lambda: ctx.render(text, size, filled, f"{plate.name}.wgsl", 1, bound)[0])
    return img, []
