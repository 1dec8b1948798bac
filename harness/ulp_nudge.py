"""The canonical source with every transcendental result nudged an ulp: the map's model
of one float32 libm against another.

GLSL ES 3.00 (section 4.5.1) leaves the transcendental functions' precision to the
implementation, and the ports meet other libms than llvmpipe's: g++'s in the Blink
kernel, Nuke's own, TouchDesigner's driver. A hash at a lattice point has exact inputs,
so no nudge of a uniform moves it, but a last bit of its sin does, and that is where
the ports differ (iq_noise_simplex_2d's fract(sin(p) * 43758.5)). So the map also renders
the canonical tree with each such result moved one ulp in magnitude, up and then down:
a pixel that moves is float32's, not a port's.

The sums GLSL leaves in no order are nudged too: dot, length, distance and normalize
of three or four components. llvmpipe sums a vec3 dot as x + (y + z) or (x + z) + y,
the Blink emulation (and g++) as (x + y) + z: Dave Hoskins' hash12, on countless
Shadertoy shaders, is dot(p3, p3.yzx + 33.33) at a lattice point, a last bit apart at
about one cell in 200, each a star in one render and not the other
(tests/plates/hoskins_hash.glsl).

Products are not nudged: one ulp on every product at once moves every hash of a grain
(99.9 % of noby_film_grain's pixels), where the engines differ at 0.07 %: a model that
loose would judge nothing. Where a plate's ports differ by a product's rounding
(contraction), its THRESHOLDS keep a measured WHY.

The tree is the canonical one (render.canonical_decls): a copy, never a port's pass,
and the nudge is our own fixed GLSL, printed by the same writer.
"""
from __future__ import annotations

from dataclasses import fields

from transpile import ast as A
from transpile.passes import rename
from transpile.passes.base import Namer
from transpile.parser import parse
from transpile.writer import Writer

from . import render

# the builtins whose results GLSL ES does not ask to be correctly rounded
ULP_BUILTINS = frozenset({
    "sin", "cos", "tan", "asin", "acos", "atan", "sinh", "cosh", "tanh", "asinh", "acosh",
    "atanh", "pow", "exp", "log", "exp2", "log2", "sqrt", "inversesqrt"})
# the builtins summing products in an order GLSL ES leaves open (of two terms there is
# one order: those are not nudged)
SUMS = frozenset({"dot", "length", "distance", "normalize"})
ULPS = 1
HELPER = {1: "forma_ulp_up", -1: "forma_ulp_down"}
VECS = ("float", "vec2", "vec3", "vec4")


def helpers(step: int) -> str:
    """GLSL for the nudge of each float type: zero, inf and NaN stay as they are."""
    name, op = HELPER[step], "+" if step > 0 else "-"
    out = [f"float {name}(float x) {{ return x == 0.0 || isinf(x) || isnan(x) ? x : "
           f"uintBitsToFloat(floatBitsToUint(x) {op} {ULPS}u); }}"]
    for n, t in enumerate(VECS[1:], start=2):
        parts = ", ".join(f"{name}(x.{c})" for c in "xyzw"[:n])
        out.append(f"{t} {name}({t} x) {{ return {t}({parts}); }}")
    return "\n".join(out) + "\n"


def inexact(e) -> str | None:
    """What an expression is, where its float result is one the map nudges."""
    if not isinstance(e, A.Expr) or e.ty is None or e.ty.name not in VECS or e.ty.array is not None:
        return None
    if not isinstance(e, A.Call) or e.fn != "builtin":
        return None
    if e.name in ULP_BUILTINS:
        return e.name
    if e.name in SUMS and e.args and e.args[0].ty is not None and e.args[0].ty.name in VECS[2:]:
        return e.name
    return None


def source(plate, off, step: int) -> tuple[set, str]:
    """(what was nudged, the canonical source with those results nudged `step` ulps)."""
    def nudged(e):
        what = inexact(e)
        if what is None:
            return None
        call = A.Call(HELPER[step], [e], ty=e.ty, pos=e.pos)
        call.fn = "helper"
        return what, call
    return rewritten(plate, off, nudged, helpers(step))


def rewritten(plate, off, replace, helper_text: str) -> tuple[set, str]:
    """(what was rewritten, the canonical source with each expression in a function
    rewritten where `replace(e)` gives (what it is, its replacement), `helper_text`'s
    functions before the first of the plate's); (set(), "") where none is."""
    seen, decls = rewritten_decls(plate, off, replace, helper_text)
    if not seen:
        return set(), ""
    return seen, Writer().unit(A.Unit(decls, end_comments=plate.unit.end_comments))


def rewritten_decls(plate, off, replace, helper_text: str) -> tuple[set, list]:
    """rewritten()'s (what was rewritten, its declarations); where nothing was, the
    canonical declarations as they are. A plate's own forma_ names are moved out of the
    helpers' way first, as every back end moves them (passes/rename.py: its own
    `forma_atan` becomes `plate_forma_atan`)."""
    decls = render.canonical_decls(plate, off)
    rename.helper_names(decls, Namer(decls))
    seen: set = set()

    def one(e):
        got = replace(e)
        if got is None:
            return None
        seen.add(got[0])
        return got[1]
    for fn in decls:
        if isinstance(fn, A.FunctionDef) and fn.body:
            rewrite(fn.body, one)
    if seen:
        first = next(i for i, d in enumerate(decls) if isinstance(d, A.FunctionDef))
        decls[first:first] = parse(helper_text).decls
    return seen, decls


def rewrite(node, replace) -> None:
    """Replace each child of `node` (below it first) by `replace(child)` where that is
    not None, in place; a const declaration's initialiser stays a constant expression,
    untouched. The map's rewrites of the canonical tree (this nudge, harness/own_libm.py)."""
    if isinstance(node, A.VarDecl) and "const" in node.quals:
        return
    for f in fields(node):
        if not f.compare:
            continue
        v = getattr(node, f.name)
        items = v if isinstance(v, list) else [v]
        for i, child in enumerate(items):
            if not isinstance(child, A.Node):
                continue
            rewrite(child, replace)
            new = replace(child)
            if new is None:
                continue
            if isinstance(v, list):
                v[i] = new
            else:
                setattr(node, f.name, new)
