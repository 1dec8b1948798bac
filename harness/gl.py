"""Render a fragment shader with moderngl on a headless EGL context, read back float32.

One full-screen triangle; images come back top row first (the page's orientation),
RGBA float32. Works on whatever EGL offers: llvmpipe here, a GPU where there is one.
"""
from __future__ import annotations

import time
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from transpile.errors import FormaError

from . import cache

ES_VERTEX = """#version 300 es
in vec2 a_pos;
void main(){ gl_Position = vec4(a_pos, 0.0, 1.0); }
"""
# TouchDesigner's own vertex stage hands the pixel shader vUV (origin bottom-left).
TD_VERTEX = """#version {version}
in vec2 a_pos;
layout(location = 0) out vec3 vUV;
void main(){{ vUV = vec3(a_pos * 0.5 + 0.5, 0.0); gl_Position = vec4(a_pos, 0.0, 1.0); }}
"""
TRIANGLE = np.array([-1.0, -1.0, 3.0, -1.0, -1.0, 3.0], dtype="f4")


@dataclass(frozen=True)
class Shader:
    """A render as GL.render draws it, less its images: what a multipass chain on the GPU
    (harness/glchain.py) builds once and draws every frame, binding its own textures."""
    vertex: str
    fragment: str
    uniforms: dict
    samplers: list     # (sampler uniform, wrap) an image, in unit order: GL.render's textures
    what: str
    clock: str = "u_t"  # the uniform holding the time: a frame's uniforms differ in it only


@dataclass
class Device:
    renderer: str
    version: str
    glsl: int          # highest desktop GLSL version the context offers, e.g. 450


class GL:
    def __init__(self):
        import moderngl
        try:
            self.ctx = moderngl.create_standalone_context(backend="egl")
        except Exception as e:  # no EGL, no driver: say what to install
            raise FormaError(f"no headless EGL context ({e}); install Mesa's EGL "
                             "(Debian: libegl1 libgl1-mesa-dri)")
        self.vbo = self.ctx.buffer(TRIANGLE.tobytes())
        self.programs: dict = {}

    @property
    def device(self) -> Device:
        info = self.ctx.info
        return Device(info["GL_RENDERER"], info["GL_VERSION"], self.ctx.version_code)

    def current(self):
        """Make this context current: wgpu's GL back end (harness/webgpu.py) makes its
        own EGL context current in the same process."""
        self.ctx.__enter__()

    def program(self, vertex: str, fragment: str, what: str):
        self.current()
        key = (vertex, fragment)
        if key not in self.programs:
            try:
                self.programs[key] = self.ctx.program(vertex_shader=vertex, fragment_shader=fragment)
            except Exception as e:
                # moderngl's heading, its blank and its ===== line say nothing
                said = [line.strip() for line in str(e).splitlines()
                        if line.strip().strip("=") and line.strip() != "GLSL Compiler failed"]
                raise FormaError(f"the GL driver rejected the {what}: {' '.join(said[:4])}")
        return self.programs[key]

    def render(self, vertex: str, fragment: str, size: tuple[int, int], uniforms: dict,
               what: str = "shader", repeat: int = 1, textures: list | None = None
               ) -> tuple[np.ndarray, list[float]]:
        """Render `repeat` times; the image of the last and each frame's seconds. A single
        render comes from the cache when the same thing was drawn before. `textures`:
        (sampler uniform, image, wrap) in order, wrap "clamp" or "repeat"; a name given
        twice is a sampler array."""
        textures = textures or []
        if repeat == 1:
            from .inputs import digest
            parts = ["gl", self.device.renderer, vertex, fragment, list(size),
                     sorted((k, v) for k, v in uniforms.items()),
                     [(n, w) for n, _, w in textures], digest([im for _, im, _ in textures])]
            img = cache.image(parts, lambda: self.draw(vertex, fragment, size, uniforms, what, 1,
                                                       textures)[0])
            return img, []
        return self.draw(vertex, fragment, size, uniforms, what, repeat, textures)

    def bind(self, prog, textures: list) -> list:
        """Each image as an RGBA16F texture, linear, clamped to the edge or repeating,
        no mipmaps (as a plate's image input is sampled everywhere), bottom row first."""
        made = []
        for unit, (name, img, wrap) in enumerate(textures):
            tex = self.upload(img)
            sampled(tex, wrap)
            tex.use(location=unit)
            made.append(tex)
        assign_units(prog, [name for name, _, _ in textures])
        return made

    def upload(self, img: np.ndarray):
        """An image (top row first) as an RGBA16F texture, bottom row first."""
        h, w = img.shape[:2]
        return self.ctx.texture((w, h), 4, data=np.ascontiguousarray(img[::-1], "f2").tobytes(),
                                dtype="f2")

    def draw(self, vertex, fragment, size, uniforms, what, repeat, textures=()):
        prog = self.program(vertex, fragment, what)
        self.current()
        made = self.bind(prog, list(textures))
        for name, value in uniforms.items():
            if name in prog:
                prog[name].value = value
        vao = self.ctx.vertex_array(prog, [(self.vbo, "2f", "a_pos")])
        fbo = self.ctx.simple_framebuffer(size, components=4, dtype="f4")
        fbo.use()
        times = []
        for _ in range(repeat):
            t0 = time.perf_counter()
            fbo.clear(0.0, 0.0, 0.0, 0.0)
            vao.render()
            self.ctx.finish()
            times.append(time.perf_counter() - t0)
        data = fbo.read(components=4, dtype="f4")
        img = np.frombuffer(data, dtype="f4").reshape(size[1], size[0], 4)[::-1].copy()
        vao.release()
        fbo.release()
        for tex in made:
            tex.release()
        return img, times


def sampled(obj, wrap: str):
    """How every GL path samples an image input, set on a texture or a sampler object:
    bilinear, no mipmaps, clamped to the edge or repeating."""
    import moderngl
    obj.repeat_x = obj.repeat_y = wrap == "repeat"
    obj.filter = (moderngl.LINEAR, moderngl.LINEAR)
    return obj


def assign_units(prog, names: list) -> None:
    """Each sampler uniform its texture unit, the units in the order of `names`; a name
    given twice is a sampler array."""
    units: dict = {}
    for unit, name in enumerate(names):
        units.setdefault(name, []).append(unit)
    for name, us in units.items():
        if name in prog:  # an array is as long as its last element used (GL's rule)
            n = prog[name].array_length
            prog[name].value = us[0] if n == 1 else us[:n]


@lru_cache(maxsize=1)
def context() -> GL:
    """One context per process: creating an EGL context costs more than a card frame."""
    return GL()
