"""Which channels of a pass read what a plate does not carry between passes.

A pass plate returns RGB (the kit writes alpha 1), so a buffer's alpha on every path is
1 where Shadertoy's is what the pass wrote. A read is sound when it never sees alpha:
a sample swizzled to RGB only, or a sample written straight to the output pass's own
colour (whose alpha is dropped), or a read of a pass that provably writes alpha 1.
And a plate's image input is read bilinear: a channel Shadertoy filters `nearest` or
`mipmap` is sound only where the pass reads it by texelFetch or textureSize."""
from __future__ import annotations

from .. import ast as A
from ..typecheck import int_literal_value

SAMPLERS = {"texture", "textureLod", "textureGrad", "textureOffset", "textureLodOffset",
            "textureGradOffset", "textureProj", "textureProjLod", "textureProjGrad",
            "textureProjOffset", "textureProjLodOffset", "textureProjGradOffset",
            "texelFetch", "texelFetchOffset"}
UNFILTERED = {"texelFetch", "texelFetchOffset", "textureSize"}
RGB = set("rgbxyzstp")


def _parents(decls: list) -> dict:
    out = {}
    for d in decls:
        for n in d.walk():
            for c in n.children():
                out[id(c)] = n
    return out


def _up(n, parents: dict):
    """The node above n, past parentheses."""
    p = parents.get(id(n))
    while isinstance(p, A.Paren):
        n, p = p, parents.get(id(p))
    return p


def _reads(decls: list, channel: str):
    """Each call whose first argument is the channel (a builtin's sampler), or that hands
    the channel to a function of the shader as any argument."""
    for d in decls:
        for n in d.walk():
            if isinstance(n, A.Call) and _channel_arg(n, channel) is not None:
                yield n


def user_function(call: A.Call) -> A.FunctionDef | None:
    """The definition a call of a function of the shader runs (the type checker resolves
    a call to its FunctionInfo, whose defs hold the prototype and the definition); None for
    a builtin or a constructor."""
    defs = getattr(call.fn, "defs", None)
    return next((d for d in defs if d.body is not None), None) if defs else None


def _is_channel(e, channel: str) -> bool:
    return isinstance(e, A.Ident) and e.name == channel \
        and getattr(e.sym, "kind", None) == "uniform"


def _channel_arg(call: A.Call, channel: str) -> int | None:
    """Where the channel is among the call's arguments: first for a builtin, anywhere for a
    function of the shader; None if it is not."""
    if getattr(call.fn, "defs", None):
        return next((i for i, a in enumerate(call.args) if _is_channel(a, channel)), None)
    return 0 if call.args and _is_channel(call.args[0], channel) else None


def _out_param(decls: list):
    fn = next((d for d in decls if isinstance(d, A.FunctionDef) and d.name == "mainImage"
               and d.body is not None), None)
    return fn.params[0] if fn is not None and fn.params else None


def _is_out(e, param) -> bool:
    return isinstance(e, A.Ident) and param is not None and e.sym is getattr(param, "sym", None)


def reads_alpha(decls: list, channel: str, output_pass: bool) -> A.Call | None:
    """The first sample of the channel whose alpha may be read, or None."""
    for call, kind in read_kinds(decls, channel, output_pass):
        if kind == "alpha" or (kind == "out" and not output_pass):
            return call
    return None


def filtered_read(decls: list, channel: str) -> A.Call | None:
    """The first read of the channel that filters (texture(), not texelFetch), or None."""
    return next((c for c in _reads(decls, channel) if c.name not in UNFILTERED), None)


def writes_alpha_one(decls: list) -> bool:
    """Whether every use of mainImage's out colour writes alpha 1 or touches RGB only."""
    param = _out_param(decls)
    return param is not None and alpha_write(decls, lambda n: _is_out(n, param)) is None


def alpha_write(decls: list, is_out) -> A.Node | None:
    """The first use of the output colour (the nodes `is_out` says are it) that neither
    writes alpha 1 nor touches RGB only: where its alpha may be another; or None."""
    parents = _parents(decls)
    for d in decls:
        for n in d.walk():
            if not is_out(n):
                continue
            up = _up(n, parents)
            if isinstance(up, A.Member) and set(up.name) <= RGB:
                continue
            if isinstance(up, A.Assign) and up.op == "=" and up.target is n and _alpha_one(up.value):
                continue
            return n
    return None


def _alpha_one(e) -> bool:
    while isinstance(e, A.Paren):
        e = e.inner
    if not (isinstance(e, A.Call) and e.name == "vec4" and len(e.args) >= 2):
        return False
    last = e.args[-1]
    while isinstance(last, A.Paren):
        last = last.inner
    return isinstance(last, A.Literal) and _value(last) == 1


def _value(lit: A.Literal):
    """A numeric literal's value as written: `vec4(c, 1)` converts its int 1 to 1.0, the
    same alpha as `vec4(c, 1.0)` (GLSL ES 3.00 5.4.2)."""
    if lit.kind == "float":
        return float(lit.text.rstrip("fF"))
    return int_literal_value(lit.text) if lit.kind in ("int", "uint") else None


def read_kinds(decls: list, channel: str, output_pass: bool) -> list:
    """(call, kind) for each sample of the channel: "rgb" (swizzled to RGB only), "out"
    (written whole to mainImage's colour, so its alpha is only that pass's alpha), or
    "alpha" (anything else: its alpha may reach RGB)."""
    parents, param = _parents(decls), _out_param(decls)
    out = []
    for call in _reads(decls, channel):
        fn = user_function(call)
        if getattr(call.fn, "defs", None):  # the channel handed to a function of the shader
            inside = _through(fn, _channel_arg(call, channel), parents, decls) if fn else "opaque"
            if inside == "rgb":
                out.append((call, "rgb"))
                continue
            if inside == "opaque":
                out.append((call, "alpha"))
                continue
        elif call.name not in SAMPLERS:
            continue
        up = _up(call, parents)
        if isinstance(up, A.Member) and set(up.name) <= RGB:
            out.append((call, "rgb"))
        elif isinstance(up, A.Assign) and up.op == "=" and _is_out(up.target, param):
            out.append((call, "out"))
        elif _bound_rgb(call, up, parents, decls):
            out.append((call, "rgb"))
        else:
            out.append((call, "alpha"))
    return out


def _bound_rgb(call, up, parents: dict, decls: list) -> bool:
    """Whether the sample is stored in a variable (`vec4 c = S(...)`, `c = S(...)`) that is
    only ever read as RGB (`c.rgb`, `c.y`) or written: its alpha is then never read."""
    if isinstance(up, A.Declarator) and up.init is not None and _bare(up.init) is call:
        sym = up.sym
    elif isinstance(up, A.Assign) and up.op == "=" and _bare(up.value) is call \
            and isinstance(up.target, A.Ident):
        sym = up.target.sym
    else:
        return False
    if sym is None:
        return False
    for d in decls:
        for n in d.walk():
            if not (isinstance(n, A.Ident) and n.sym is sym):
                continue
            at = _up(n, parents)
            if isinstance(at, A.Member) and set(at.name) <= RGB:
                continue
            if isinstance(at, A.Assign) and _bare(at.target) is n:
                continue
            return False
    return True


def _bare(e):
    while isinstance(e, A.Paren):
        e = e.inner
    return e


def _through(fn, index: int, parents: dict, decls: list, depth: int = 0) -> str:
    """What fn does with the sampler it is handed as argument `index` (the channel, a
    parameter of a function of the shader, as a fetch() helper takes it): "rgb" when every
    sample of it is read as RGB only, "through" when a sample may also be returned as it
    is (the call's result is then the sample, judged where it is used), "opaque" when a
    sample's alpha may go anywhere else, or the sampler is put to another use."""
    if fn is None or fn.body is None or index >= len(fn.params) or depth > 8:
        return "opaque"
    sym = fn.params[index].sym
    kinds = set()
    for n in fn.body.walk():
        if not (isinstance(n, A.Ident) and sym is not None and n.sym is sym):
            continue
        call = parents.get(id(n))
        if not isinstance(call, A.Call) or not any(a is n for a in call.args):
            return "opaque"
        k = next(i for i, a in enumerate(call.args) if a is n)
        if getattr(call.fn, "defs", None):
            inner = _through(user_function(call), k, parents, decls, depth + 1)
            if inner == "rgb":
                kinds.add("rgb")
                continue
            if inner == "opaque":
                return "opaque"
        elif call.name not in SAMPLERS:
            continue  # textureSize(): not a read
        elif k != 0:
            return "opaque"
        up = _up(call, parents)
        if isinstance(up, A.Member) and set(up.name) <= RGB or _bound_rgb(call, up, parents, decls):
            kinds.add("rgb")
        elif isinstance(up, A.Return):
            kinds.add("through")
        else:
            return "opaque"
    return "through" if "through" in kinds else "rgb"


def effects(call: A.Call):
    """The first argument after the sampler that does something (a sample read twice
    must read the same), or None."""
    for arg in call.args[1:]:
        for n in arg.walk():
            if _writes(n) is not None or (isinstance(n, A.Call) and getattr(n.fn, "defs", None)
                                          and not _pure(user_function(n))):
                return n
    return None


def _writes(n):
    """What n assigns (its target), or None."""
    if isinstance(n, A.Assign):
        return n.target
    if isinstance(n, A.Postfix) or (isinstance(n, A.Unary) and n.op in ("++", "--")):
        return n.operand
    return None


def _root(e):
    while isinstance(e, (A.Member, A.Index, A.Paren)):
        e = e.inner if isinstance(e, A.Paren) else e.base
    return e


def _pure(fn, depth: int = 0) -> bool:
    """Whether a function of the shader only computes its result: no out or inout
    parameter, no write but to its own locals and in parameters, and only such calls (a
    warp(uv) helper a sample's coordinate may call twice)."""
    if fn is None or fn.body is None or depth > 8 or any(
            q in ("out", "inout") for prm in fn.params for q in prm.quals):
        return False
    own = {id(prm.sym) for prm in fn.params if prm.sym is not None}
    own |= {id(n.sym) for n in fn.body.walk() if isinstance(n, A.Declarator) and n.sym is not None}
    for n in fn.body.walk():
        target = _writes(n)
        if target is not None and not (isinstance(_root(target), A.Ident)
                                       and id(_root(target).sym) in own):
            return False
        if isinstance(n, A.Call) and getattr(n.fn, "defs", None) \
                and not _pure(user_function(n), depth + 1):
            return False
    return True


def split(decls: list, calls: dict) -> None:
    """Each chosen sample S(K, ...) becomes vec4(S(K, ...).rgb, S(K_alpha, ...).r): its
    RGB from the pass, its alpha from the pass's alpha pass (which draws alpha as RGB);
    `calls`: id(call) -> the alpha channel's name. In place, on the tree."""
    import copy
    from ..passes.base import Rewriter

    class Split(Rewriter):
        def rewrite(self, e):
            if id(e) not in calls:
                return e
            other = copy.deepcopy(e)
            other.args[0] = A.Ident(calls[id(e)], pos=e.args[0].pos)
            return A.Call("vec4", [A.Member(e, "rgb", pos=e.pos), A.Member(other, "r", pos=e.pos)],
                          pos=e.pos)
    Split().run(decls)
