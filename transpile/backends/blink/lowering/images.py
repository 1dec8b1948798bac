"""Image reads as the kernel's own member functions, one set per input.

A plate reads an image input with texture(), textureLod(), texelFetch() and
textureSize(). A Blink kernel declares the input as `Image<eRead, eAccessRandom,
eEdgeClamped>` and reads a pixel with `img(x, y)` at absolute positions, bounds in
`img.bounds` (F 15.2 Image Objects; Random Access). Each read becomes a call of a
member function written for that input (HELPERS), so nothing passes an Image around:
whether a helper may take one as a parameter is not documented.

- texture(img, st): bilinear between the four nearest pixel centres, each read clamped
  to the edge, as GL samples a LINEAR, CLAMP_TO_EDGE texture without mipmaps; st runs
  from the bottom-left, as Nuke's rows do.
- textureLod(img, st, lod): the same (an input has one level).
- texelFetch(img, p, 0): the pixel at p from the bottom-left corner of its bounds.
- textureSize(img, 0): its width and height.
"""
from __future__ import annotations

from .... import ast as A
from ....passes.base import Rewriter, refuse
from ....types import TEXTURE_FUNCTIONS

KIND = {"texture": "texture", "textureLod": "texture", "texelFetch": "texel",
        "textureSize": "size"}
HELPERS = {
    "texture": """// GLSL's texture() on input {n}: bilinear between the four nearest pixel centres,
// each clamped to the edge; st runs from the bottom-left, as Nuke's rows do
float4 forma_texture_{n}(float2 st) {{
    float x = st.x * float({n}.bounds.width()) - 0.5f;
    float y = st.y * float({n}.bounds.height()) - 0.5f;
    float fx = floor(x);
    float fy = floor(y);
    float ax = x - fx;
    float ay = y - fy;
    int x0 = int(fx) + {n}.bounds.x1;
    int y0 = int(fy) + {n}.bounds.y1;
    float4 below = {n}(x0, y0) * (1.0f - ax) + {n}(x0 + 1, y0) * ax;
    float4 above = {n}(x0, y0 + 1) * (1.0f - ax) + {n}(x0 + 1, y0 + 1) * ax;
    return below * (1.0f - ay) + above * ay;
}}""",
    "texel": """// GLSL's texelFetch() on input {n}: the pixel at p from its bottom-left corner
float4 forma_texel_{n}(int2 p) {{
    return {n}(p.x + {n}.bounds.x1, p.y + {n}.bounds.y1);
}}""",
    "size": """// GLSL's textureSize() on input {n}: its width and height in pixels
int2 forma_size_{n}() {{
    return int2({n}.bounds.width(), {n}.bounds.height());
}}""",
}


def member_name(name: str, reserved: set) -> str:
    """An input's member name: the plate's, unless Blink or the kernel has it (dst)."""
    while name in reserved or name == "dst":
        name += "_"
    return name


class Images(Rewriter):
    target = "Blink"

    def __init__(self, names: dict):
        super().__init__()
        self.names = names      # plate's image name -> the kernel's member name
        self.used: set = set()  # (kind, member name)

    def rewrite(self, e):
        if not (isinstance(e, A.Call) and e.name in TEXTURE_FUNCTIONS and e.args
                and isinstance(e.args[0], A.Ident) and e.args[0].name in self.names):
            return e
        n = self.names[e.args[0].name]
        kind = KIND[e.name]
        if e.name in ("texelFetch", "textureSize"):
            lod = e.args[-1]
            if not (isinstance(lod, A.Literal) and lod.text in ("0", "0u")):
                raise refuse(e, f"{e.name} at a level other than a literal 0 (an input has one level)",
                             "Blink")
        args = [] if kind == "size" else [e.args[1]]
        self.used.add((kind, n))
        return A.Call(f"forma_{kind}_{n}", args, ty=e.ty, fn="helper", pos=e.pos)


def run(decls: list, names: dict) -> set:
    """Rewrite every image read in place; the (kind, member) helpers used."""
    if not names:
        return set()
    p = Images(names)
    p.run(decls)
    return p.used


def helper_text(kind: str, member: str) -> str:
    return HELPERS[kind].format(n=member)
