"""The render paths a check compares: the canonical source as the page runs it, and
each port as a user pastes it, behind an emulation of what its host declares."""
from __future__ import annotations

import weakref

import numpy as np

from transpile.backends import td
from transpile.backends.common import kit_values
from transpile.plate import Plate

from .gl import ES_VERTEX, TD_VERTEX, Shader, context

CARD = (318, 256)      # the plate's card frame
DRAWER = (890, 593)    # the plate's drawer
# Ours, not the driver's: one float RGBA image of 1 GiB, read back and copied by each
# path, is as far as a render here should go on a 24 GiB machine.
MAX_PIXELS = 64 * 2 ** 20


def check_size(size: tuple[int, int]) -> None:
    """Refuse a size past what the GL driver reports it can draw, or past MAX_PIXELS."""
    from transpile.errors import FormaError
    w, h = size
    if w * h > MAX_PIXELS:
        raise FormaError(f"--size {w}x{h} is {w * h / 2 ** 20:.0f} Mpx; renders here stop at "
                         f"{MAX_PIXELS // 2 ** 20} Mpx (a 1 GiB float image)")
    info = context().ctx.info
    most = min(info["GL_MAX_RENDERBUFFER_SIZE"], *info["GL_MAX_VIEWPORT_DIMS"])
    if max(w, h) > most:
        raise FormaError(f"--size {w}x{h}: {context().device.renderer} draws at most "
                         f"{most} pixels a side (GL_MAX_RENDERBUFFER_SIZE, GL_MAX_VIEWPORT_DIMS)")


def canonical_uniforms(plate: Plate, values: dict, size: tuple[int, int], t: float = 0.0) -> dict:
    """What the page sets: the kit's uniforms and every param at `values`."""
    u = {"u_res": (float(size[0]), float(size[1])), "u_t": float(t),
         "u_phase": float(plate.header["PHASE"])}
    kit = kit_values(plate)
    for n in ("u_pal_a", "u_pal_b", "u_pal_c", "u_pal_d"):
        u[n] = tuple(float(x) for x in kit[n])
    for p in plate.params:
        v = values.get(p.name, p.default)
        u[p.name] = int(v) if p.type.name == "int" else float(v)
    return u


def render_canonical(plate: Plate, values: dict, size=CARD, t: float = 0.0, repeat: int = 1,
                     off=frozenset(), inputs: list | None = None):
    """The canonical file as #version 300 es (canonical_source); with features `off`,
    the plate printed with those switched off (the reference for a port made without
    them). `inputs`: an image per image input (default: each one's DEFAULT,
    harness/inputs.py)."""
    from .inputs import for_plate
    return draw(canonical_shader(plate, values, size, t, off), size,
                inputs if inputs is not None else for_plate(plate), repeat)


def canonical_shader(plate: Plate, values: dict, size=CARD, t: float = 0.0,
                     off=frozenset()) -> Shader:
    """render_canonical's render less its images: the page's source, uniforms and samplers."""
    return Shader(ES_VERTEX, canonical_source(plate, off),
                  canonical_uniforms(plate, values, size, t),
                  [(im.name, im.wrap) for im in plate.images],
                  f"canonical source {plate.path.name}")


def draw(shader: Shader, size, images: list, repeat: int = 1):
    """A Shader rendered with an image a sampler (GL.render, cached)."""
    return context().render(shader.vertex, shader.fragment, size, shader.uniforms,
                            what=shader.what, repeat=repeat,
                            textures=[(n, img, w) for (n, w), img in zip(shader.samplers, images)])


def canonical_textures(plate: Plate, inputs: list | None) -> list:
    """(sampler uniform, image, wrap) for each image input, as the page binds them."""
    from .inputs import for_plate
    images = inputs if inputs is not None else for_plate(plate)
    return [(im.name, img, im.wrap) for im, img in zip(plate.images, images)]


LOWER = ("mediump", "lowp")


def canonical_source(plate: Plate, off=frozenset()) -> str:
    """The source every reference render compiles (moderngl's and the page's): the
    canonical file unmodified, unless features are `off` (canonical_without) or it asks
    for mediump or lowp anywhere, a fragment shader's ints by default: the page's users'
    desktop GPUs run those as highp, and so does every port, where llvmpipe (moderngl,
    ANGLE over Mesa) runs mediump floats in half floats and mediump ints in 16 bits; so
    those are printed as highp (docs/checking.md, "mediump is highp")."""
    key = (id(plate), frozenset(off))
    kept = _PRINTED.get(key)
    # decided and printed once a plate: a check asks for it a render (14 ms a time for
    # the bulb's print; the walk deciding it, up to a millisecond for a plate with no int)
    if kept is None or kept[0]() is not plate or kept[1] is not plate.source:
        text = canonical_without(plate, off) if off or asks_lower_precision(plate) \
            else plate.source
        kept = _PRINTED[key] = (weakref.ref(plate), plate.source, text)
        weakref.finalize(plate, _PRINTED.pop, key, None)
    return kept[2]


# (id of a plate, off) -> (the plate, weakly; the source it was decided for; the text)
_PRINTED: dict = {}


def asks_lower_precision(plate: Plate) -> bool:
    from transpile import ast as A
    if ints_default_to_mediump(plate.unit):
        return True
    for n in plate.unit.walk():
        if isinstance(n, (A.Precision, A.Field)) and n.precision in LOWER:
            return True
        if any(q in LOWER for q in [*(getattr(n, "quals", None) or []),
                                    *(getattr(n, "ret_quals", None) or [])]):
            return True
    return False


def ints_default_to_mediump(unit) -> bool:
    """Whether the unit computes with ints under GLSL ES 3.00's fragment default,
    `precision mediump int`: it states no precision for int, and some value is an int
    (measured on llvmpipe: x * 1000 + y past 16 bits wraps, and float() of a mediump
    int is a mediump float, past 65504 infinite; tests/plates/mediump_int.glsl)."""
    from transpile import ast as A
    if any(isinstance(d, A.Precision) and d.type.name == "int" for d in unit.decls):
        return False
    return any(isinstance(n, A.Expr) and n.ty is not None and n.ty.scalar in ("int", "uint")
               for n in unit.walk())


def as_highp(decls: list) -> None:
    """Every precision statement and qualifier of mediump or lowp becomes highp, on the
    tree (a sampler's lowp default is refused at load: plate.check_sampler_precision)."""
    from transpile import ast as A
    for d in decls:
        for n in d.walk():
            if isinstance(n, (A.Precision, A.Field)) and n.precision in LOWER:
                n.precision = "highp"
            for attr in ("quals", "ret_quals"):
                qs = getattr(n, attr, None)
                if isinstance(qs, list):
                    setattr(n, attr, ["highp" if q in LOWER else q for q in qs])


def canonical_without(plate: Plate, off) -> str:
    """The canonical source with each feature in `off` switched off by its own
    declaration: its `const bool` initialiser becomes `false` and nothing else changes
    (no folding: the specialiser a port goes through is what this checks); mediump and
    lowp as highp (canonical_source)."""
    from transpile import ast as A
    from transpile.writer import Writer
    return Writer().unit(A.Unit(canonical_decls(plate, off), end_comments=plate.unit.end_comments))


def canonical_decls(plate: Plate, off=frozenset()) -> list:
    """A copy of the plate's declarations as canonical_without prints them."""
    from transpile import ast as A
    from transpile.passes.base import lowered_copy
    from transpile.types import BOOL
    names = {f.name for f in plate.features if f.key in off}
    decls = lowered_copy(plate.unit.decls)
    for d in decls:
        if isinstance(d, A.VarDecl) and "const" in d.quals:
            for x in d.declarators:
                if x.name in names:
                    x.init = A.Literal("bool", "false", ty=BOOL, const=True, pos=x.init.pos)
    as_highp(decls)
    if ints_default_to_mediump(plate.unit):  # after #version and #extension, unconditional
        lead = 0
        while lead < len(decls) and isinstance(decls[lead], A.Preproc) and \
                decls[lead].text.lstrip("# \t").split()[:1] in (["version"], ["extension"]):
            lead += 1
        decls.insert(lead, A.Precision("highp", A.TypeSpec("int")))
    return decls


def td_version() -> tuple[str, str]:
    """TouchDesigner compiles GLSL 4.60; a driver that offers less gets its own highest
    version, and the note says so."""
    offered = context().device.glsl
    if offered >= 460:
        return td.VERSION, "TD port compiled as GLSL 4.60, as in TouchDesigner"
    return (f"#version {offered}",
            f"TD port compiled as GLSL {offered / 100:.2f}: the driver offers no 4.60")


def render_td(port_text: str, size=CARD, t: float = 0.0, repeat: int = 1, what="TD port",
              uniforms: dict | None = None, inputs: list | None = None, wraps: list | None = None):
    """The TD port exactly as pasted, behind TouchDesigner's declarations; `uniforms`
    are its live params, as the Vectors page would set them; `inputs` the images wired
    into the TOP's inputs, in order."""
    inputs = inputs or []
    return draw(td_shader(port_text, size, t, what, uniforms, len(inputs), wraps), size, inputs,
                repeat)


def td_shader(port_text: str, size=CARD, t: float = 0.0, what="TD port",
              uniforms: dict | None = None, inputs: int = 0, wraps: list | None = None) -> Shader:
    """render_td's render less its images: the port behind TouchDesigner's declarations
    for `inputs` wired inputs, its uniforms, and sTD2DInputs an input."""
    version, _ = td_version()
    fragment = version + "\n" + td.declared(inputs) + port_text
    vertex = TD_VERTEX.format(version=version.split()[1])
    values = {"uTDOutputInfo.res": (1.0 / size[0], 1.0 / size[1], float(size[0]), float(size[1])),
              "u_t": float(t), **(uniforms or {})}  # an int param's uniform is an int
    return Shader(vertex, fragment, values,
                  [("sTD2DInputs", w) for w in (wraps or ["clamp"] * inputs)[:inputs]], what)


def nonfinite(img: np.ndarray) -> int:
    return int(np.count_nonzero(~np.isfinite(img[..., :3])))


def render_perturbed(plate: Plate, uniforms: dict, size=CARD, off=frozenset(),
                     inputs: list | None = None, source: str | None = None,
                     vertex: str = ES_VERTEX) -> np.ndarray:
    """The canonical render with its uniforms as given (one-ulp nudges of what
    canonical_uniforms sets, harness/sensitivity.py): the same source text, the same
    vertex stage, so only the inputs move; or the `source` given (the map's builtins
    nudged; with its `vertex`, of its version: harness/strict.py). Cached like every
    render."""
    if source is None:
        source = canonical_source(plate, off)  # as the map's reference is drawn
    return context().render(vertex, source, size, uniforms,
                            what=f"canonical source {plate.path.name} (perturbed)",
                            textures=canonical_textures(plate, inputs))[0]
