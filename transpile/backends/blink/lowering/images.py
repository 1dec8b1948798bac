"""Image reads as the kernel's own member functions, one set per input.

A plate reads an image input with texture(), textureLod(), texelFetch() and
textureSize(). A Blink kernel declares the input as `Image<eRead, eAccessRandom,
eEdgeClamped>` and reads a pixel with `img(x, y)` at absolute positions, bounds in
`img.bounds` (F 15.2 Image Objects; Random Access). Each read becomes a call of a
member function written for that input (HELPERS), so nothing passes an Image around:
whether a helper may take one as a parameter is not documented.

- texture(img, st): bilinear between the four nearest pixel centres, each read clamped
  to the edge, as GL samples a LINEAR, CLAMP_TO_EDGE texture without mipmaps; st runs
  from the bottom-left, as Nuke's rows do. An input whose WRAP is repeat is declared
  eEdgeNone and read through forma_at_<input>, which wraps the position into its
  bounds as GL's REPEAT does, so no read falls outside them.
- textureLod(img, st, lod), texture(img, st, bias): the same (an input has one level).
- texelFetch(img, p, 0): the pixel at p from the bottom-left corner of its bounds.
- textureSize(img, 0): its width and height.
"""
from __future__ import annotations

from .... import ast as A
from ....passes.base import Rewriter, refuse
from ....types import TEXTURE_FUNCTIONS

KIND = {"texture": "texture", "textureLod": "texture", "texelFetch": "texel",
        "textureSize": "size"}
DECLARATION = {"clamp": "Image<eRead, eAccessRandom, eEdgeClamped>",
               "repeat": "Image<eRead, eAccessRandom>"}
EDGE = {"clamp": "each clamped to the edge", "repeat": "the image repeating"}
REPEAT = """// input {n} repeats: a position outside its bounds reads the image again (GL's REPEAT)
float4 forma_at_{n}(int x, int y) {{
    int w = {n}.bounds.width();
    int h = {n}.bounds.height();
    int i = (x - {n}.bounds.x1) % w;
    int j = (y - {n}.bounds.y1) % h;
    return {n}((i < 0 ? i + w : i) + {n}.bounds.x1, (j < 0 ? j + h : j) + {n}.bounds.y1);
}}"""
HELPERS = {
    "texture": """// GLSL's texture() on input {n}: bilinear between the four nearest pixel centres,
// {edge}; st runs from the bottom-left, as Nuke's rows do
float4 forma_texture_{n}(float2 st) {{
    float x = st.x * float({n}.bounds.width()) - 0.5f;
    float y = st.y * float({n}.bounds.height()) - 0.5f;
    float fx = floor(x);
    float fy = floor(y);
    float ax = x - fx;
    float ay = y - fy;
    int x0 = int(fx) + {n}.bounds.x1;
    int y0 = int(fy) + {n}.bounds.y1;
    float4 below = {read}(x0, y0) * (1.0f - ax) + {read}(x0 + 1, y0) * ax;
    float4 above = {read}(x0, y0 + 1) * (1.0f - ax) + {read}(x0 + 1, y0 + 1) * ax;
    return below * (1.0f - ay) + above * ay;
}}""",
    "texel": """// GLSL's texelFetch() on input {n}: the pixel at p from its bottom-left corner
float4 forma_texel_{n}(int2 p) {{
    return {read}(p.x + {n}.bounds.x1, p.y + {n}.bounds.y1);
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
        self.names = names      # plate's image name -> (the kernel's member name, wrap)
        self.used: set = set()  # (kind, member name, wrap)

    def rewrite(self, e):
        if not (isinstance(e, A.Call) and e.name in TEXTURE_FUNCTIONS and e.args
                and isinstance(e.args[0], A.Ident) and e.args[0].name in self.names):
            return e
        n, wrap = self.names[e.args[0].name]
        kind = KIND[e.name]
        if e.name in ("texelFetch", "textureSize"):
            lod = e.args[-1]
            if not (isinstance(lod, A.Literal) and lod.text in ("0", "0u")):
                raise refuse(e, f"{e.name} at a level other than a literal 0 (an input has one level)",
                             "Blink")
        args = [] if kind == "size" else [e.args[1]]
        self.used.add((kind, n, wrap))
        if wrap == "repeat" and kind != "size":
            self.used.add(("at", n, wrap))  # sorts before the helpers that call it
        return A.Call(f"forma_{kind}_{n}", args, ty=e.ty, fn="helper", pos=e.pos)


def run(decls: list, names: dict) -> set:
    """Rewrite every image read in place; the (kind, member, wrap) helpers used."""
    if not names:
        return set()
    p = Images(names)
    p.run(decls)
    return p.used


def helper_text(kind: str, member: str, wrap: str) -> str:
    if kind == "at":
        return REPEAT.format(n=member)
    read = f"forma_at_{member}" if wrap == "repeat" else member
    return HELPERS[kind].format(n=member, read=read, edge=EDGE[wrap])
